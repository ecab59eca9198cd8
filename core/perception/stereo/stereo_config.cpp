#include "core/perception/stereo/stereo_config.hpp"

#include <cmath>
#include <vector>

namespace ppsbed::core::stereo {
namespace cfg = config;
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<std::string> keypointNameList() {
  std::vector<std::string> out;
  for (auto n : kKeypointNames) out.emplace_back(n);
  return out;
}

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw cfg::ConfigError(file + ": key '" + path + "': " + what);
}

Keypoint keypointOrFail(const std::string& name, const std::string& file, const std::string& path) {
  if (auto k = keypointFromName(name)) return *k;
  std::string what = "'" + name + "' is not a keypoint name";
  if (auto m = cfg::closestMatch(name, keypointNameList())) what += " (did you mean '" + *m + "'?)";
  fail(file, path, what);
}

cfg::NodePtr rectifySchema() {
  const RectifyParams r;
  return cfg::Map(
      {{"alpha", cfg::Double(r.alpha,
                             "cv::stereoRectify free scaling: -1 keeps the focal "
                             "length, 0 valid pixels only, 1 all pixels",
                             -1.0, 1.0)},
       {"recompute_tol_rad",
        cfg::Double(r.recompute_tol_rad,
                    "relative eye rotation change that triggers new maps (rad)", 0.0)},
       {"recompute_tol_m",
        cfg::Double(r.recompute_tol_m, "relative eye translation change that triggers new maps (m)",
                    0.0)},
       {"max_relative_rotation_deg",
        cfg::Double(60.0,
                    "eyes rotated more than this relative to each other: "
                    "degenerate, no 3D (deg)",
                    0.0, 180.0)},
       {"max_baseline_angle_deg", cfg::Double(45.0,
                                              "baseline further than this from the left camera's x "
                                              "axis: degenerate, no 3D (deg)",
                                              0.0, 90.0)}},
      "stereo rectification from the eye poses");
}

cfg::NodePtr sgbmSchema() {
  const SgbmParams s;
  return cfg::Map(
      {{"num_disparities",
        cfg::Int(s.num_disparities, "disparity search range (px), multiple of 16", 16, 1024)},
       {"min_disparity", cfg::Int(s.min_disparity, "smallest disparity (px)", 0, 1024)},
       {"block_size", cfg::Int(s.block_size, "matching block size (px), odd", 1, 21)},
       {"p1_per_pixel",
        cfg::Int(s.p1_per_pixel, "P1 = p1_per_pixel * block_size^2 (small jumps)", 0)},
       {"p2_per_pixel",
        cfg::Int(s.p2_per_pixel, "P2 = p2_per_pixel * block_size^2 (large jumps), > P1", 1)},
       {"disp12_max_diff",
        cfg::Int(s.disp12_max_diff, "OpenCV's internal left-right check (px), -1 off", -1)},
       {"pre_filter_cap", cfg::Int(s.pre_filter_cap, "prefilter clip", 1, 63)},
       {"uniqueness_ratio", cfg::Int(s.uniqueness_ratio, "best-vs-second cost margin (%)", 0, 100)},
       {"speckle_window_size",
        cfg::Int(s.speckle_window_size, "speckles up to this area (px) are removed, 0 off", 0)},
       {"speckle_range", cfg::Int(s.speckle_range, "disparity variation inside a region (px)", 0)},
       {"mode", cfg::String(s.mode, "SGBM variant", {"sgbm", "hh", "sgbm_3way", "hh4"})},
       {"lr_check_px",
        cfg::Double(s.lr_check_px, "explicit left-right consistency threshold (px), 0 off", 0.0)},
       {"pad_left", cfg::Bool(s.pad_left,
                              "pad the pair on the left so the first columns get a "
                              "full search range")}},
      "OpenCV StereoSGBM disparity");
}

cfg::NodePtr skeletonSchema() {
  const Skeleton3DParams k;
  return cfg::Map(
      {{"window", cfg::Int(k.window, "sampling window around a keypoint (px), odd", 1, 31)},
       {"step", cfg::Int(k.step, "sampling step inside the window (px)", 1, 31)},
       {"hand_slide",
        cfg::Double(k.hand_slide,
                    "a hand the right eye cannot see slides at most this fraction of the "
                    "way to its elbow (0 off)",
                    0.0, 1.0)},
       {"sampling", cfg::String("median",
                                "a window's 3D point: the mean of its samples (the "
                                "paper's), of its front-most surface's, or of those "
                                "near its median depth",
                                {"mean", "front", "median"})},
       {"band_m", cfg::Double(k.band_m, "depth band of front and median sampling (m)", 0.001, 1.0)},
       {"max_depth_m", cfg::Double(k.max_depth_m, "farthest valid depth (m)", 0.01)},
       {"min_confidence",
        cfg::Double(k.min_confidence, "2D keypoints below are dropped", 0.0, 1.0)},
       {"min_valid_samples",
        cfg::Int(k.min_valid_samples, "valid window samples needed for a 3D point", 1)},
       {"limb_constraints",
        cfg::Bool(k.limbs.enabled, "apply the biomechanical limb-length constraints")},
       {"hand_beyond_wrist_m",
        cfg::Double(k.limbs.hand_beyond_wrist_m,
                    "a corrected forearm puts the hand this far beyond the wrist (m)")},
       {"median_window",
        cfg::Int(k.median_window, "temporal median window (frames), 1 = off", 1, kMaxMedianWindow)},
       {"hold_time_s", cfg::Double(k.hold_time_s, "a lost keypoint is kept this long (s)", 0.0)},
       {"obstacle_radius_m", cfg::Double(k.obstacle_radius_m, "radius of each obstacle (m)", 0.0)},
       {"valence", cfg::NamedMap(keypointNameList(), cfg::Double(0.0, "valence theta", -1.0, 1.0),
                                 "valence per keypoint name (others 0), e.g. "
                                 "{head: 1.0, l_hand: -0.5, r_hand: -0.5}")},
       {"obstacle_parts", cfg::List(cfg::RequiredString("keypoint name", keypointNameList()),
                                    "keypoints that become obstacles (empty: all)")}},
      "3D skeleton from the 2D keypoints and the disparity");
}

cfg::NodePtr plausibilitySchema() {
  const PlausibilityParams g;
  return cfg::Map(
      {{"enabled", cfg::Bool(g.enabled, "drop measured 3D keypoints this body cannot have")},
       {"image_margin_px",
        cfg::Int(g.image_margin_px, "a 2D keypoint this near the image border is dropped (px)", 0,
                 100)},
       {"self_margin_m",
        cfg::Double(g.self_margin_m, "a keypoint this near the robot's own body is the robot's (m)",
                    0.0, 0.5)},
       {"background_m",
        cfg::Double(g.background_m,
                    "a keypoint this far behind the trunk's depth is the background (m)", 0.01,
                    5.0)},
       {"occluder_m",
        cfg::Double(g.occluder_m,
                    "a shoulder or hip this far in front of the trunk's depth is occluded (m)",
                    0.01, 5.0)},
       {"duplicate_m",
        cfg::Double(g.duplicate_m,
                    "an unheld elbow or hand this near the other arm is that arm (m)", 0.0, 1.0)},
       {"trunk_tolerance",
        cfg::Double(g.trunk_tolerance, "the same for the trunk's limbs (fraction)", 0.0, 1.0)},
       {"trunk_tolerance_m",
        cfg::Double(g.trunk_tolerance_m, "the same for the trunk's limbs (m)", 0.0, 1.0)},
       {"symmetry",
        cfg::Double(g.symmetry, "left and right limbs agree within this fraction to be learned",
                    0.0, 1.0)},
       {"disparity_noise_px",
        cfg::Double(g.disparity_noise_px, "disparity noise behind the length tolerance (px)", 0.0,
                    10.0)},
       {"limb_tolerance",
        cfg::Double(g.limb_tolerance, "allowed limb-length change, fraction of the learned", 0.0,
                    1.0)},
       {"limb_tolerance_m",
        cfg::Double(g.limb_tolerance_m, "allowed limb-length change, at least (m)", 0.0, 1.0)},
       {"learn_samples",
        cfg::Int(g.learn_samples, "accepted frames before a limb's length is learned", 1,
                 kLimbHistory)},
       {"max_speed_mps",
        cfg::Double(g.max_speed_mps, "fastest a human keypoint moves (m/s)", 0.1, 20.0)},
       {"speed_margin_m",
        cfg::Double(g.speed_margin_m, "measurement noise allowed on top of the speed (m)", 0.0,
                    1.0)},
       {"reacquire_s", cfg::Double(g.reacquire_s,
                                   "a keypoint's last position stops bounding its speed "
                                   "after this long (s)",
                                   0.01, 10.0)},
       {"reacquire_frames",
        cfg::Int(g.reacquire_frames, "... or after this many speed rejections in a row", 1, 1000)},
       {"confirm_confidence",
        cfg::Double(g.confirm_confidence,
                    "below this 2D confidence a keypoint needs an accepted neighbour holding it",
                    0.0, 1.0)},
       {"new_track_confirm",
        cfg::Bool(g.new_track_confirm,
                  "a new track nothing anchors needs the next frame's measurement within reach")},
       {"new_track_near_m",
        cfg::Double(g.new_track_near_m,
                    "... except this near the robot's body (m), where it starts at once", 0.0,
                    2.0)},
       {"duplicate_ends_hold",
        cfg::Bool(g.duplicate_ends_hold,
                  "an elbow or hand dropped as the other arm labelled twice ends its hold")},
       {"body_speed_mps",
        cfg::Double(g.body_speed_mps,
                    "the whole body (its trunk's depth) moves no faster than this (m/s)", 0.01,
                    20.0)},
       {"body_margin_m",
        cfg::Double(g.body_margin_m, "... plus this spread of the trunk points' depth (m)", 0.0,
                    5.0)}},
      "the plausibility stage: drops measured keypoints inconsistent with the body");
}

RectifyParams rectifyFromNode(const YAML::Node& r) {
  RectifyParams p;
  p.alpha = r["alpha"].as<double>();
  p.recompute_tol_rad = r["recompute_tol_rad"].as<double>();
  p.recompute_tol_m = r["recompute_tol_m"].as<double>();
  p.max_relative_rotation_rad = r["max_relative_rotation_deg"].as<double>() * kDegToRad;
  p.max_baseline_angle_rad = r["max_baseline_angle_deg"].as<double>() * kDegToRad;
  return p;
}

SgbmParams sgbmFromNode(const YAML::Node& s, const std::string& file, const std::string& ks) {
  SgbmParams p;
  p.num_disparities = s["num_disparities"].as<int>();
  if (p.num_disparities % 16 != 0)
    fail(file, ks + ".num_disparities",
         "expected a multiple of 16, got " + std::to_string(p.num_disparities));
  p.min_disparity = s["min_disparity"].as<int>();
  p.block_size = s["block_size"].as<int>();
  if (p.block_size % 2 == 0)
    fail(file, ks + ".block_size", "expected an odd number, got " + std::to_string(p.block_size));
  p.p1_per_pixel = s["p1_per_pixel"].as<int>();
  p.p2_per_pixel = s["p2_per_pixel"].as<int>();
  if (p.p2_per_pixel <= p.p1_per_pixel)
    fail(file, ks + ".p2_per_pixel",
         "expected more than p1_per_pixel (" + std::to_string(p.p1_per_pixel) + "), got " +
             std::to_string(p.p2_per_pixel));
  p.disp12_max_diff = s["disp12_max_diff"].as<int>();
  p.pre_filter_cap = s["pre_filter_cap"].as<int>();
  p.uniqueness_ratio = s["uniqueness_ratio"].as<int>();
  p.speckle_window_size = s["speckle_window_size"].as<int>();
  p.speckle_range = s["speckle_range"].as<int>();
  p.mode = s["mode"].as<std::string>();
  p.lr_check_px = s["lr_check_px"].as<double>();
  p.pad_left = s["pad_left"].as<bool>();
  return p;
}

PlausibilityParams plausibilityFromNode(const YAML::Node& g) {
  PlausibilityParams p;
  p.enabled = g["enabled"].as<bool>();
  p.image_margin_px = g["image_margin_px"].as<int>();
  p.self_margin_m = g["self_margin_m"].as<double>();
  p.background_m = g["background_m"].as<double>();
  p.occluder_m = g["occluder_m"].as<double>();
  p.duplicate_m = g["duplicate_m"].as<double>();
  p.trunk_tolerance = g["trunk_tolerance"].as<double>();
  p.trunk_tolerance_m = g["trunk_tolerance_m"].as<double>();
  p.symmetry = g["symmetry"].as<double>();
  p.disparity_noise_px = g["disparity_noise_px"].as<double>();
  p.limb_tolerance = g["limb_tolerance"].as<double>();
  p.limb_tolerance_m = g["limb_tolerance_m"].as<double>();
  p.learn_samples = g["learn_samples"].as<int>();
  p.max_speed_mps = g["max_speed_mps"].as<double>();
  p.speed_margin_m = g["speed_margin_m"].as<double>();
  p.reacquire_s = g["reacquire_s"].as<double>();
  p.reacquire_frames = g["reacquire_frames"].as<int>();
  p.confirm_confidence = g["confirm_confidence"].as<double>();
  p.new_track_confirm = g["new_track_confirm"].as<bool>();
  p.new_track_near_m = g["new_track_near_m"].as<double>();
  p.duplicate_ends_hold = g["duplicate_ends_hold"].as<bool>();
  p.body_speed_mps = g["body_speed_mps"].as<double>();
  p.body_margin_m = g["body_margin_m"].as<double>();
  return p;
}

Skeleton3DParams skeletonFromNode(const YAML::Node& k, const std::string& file,
                                  const std::string& kk) {
  Skeleton3DParams p;
  p.window = k["window"].as<int>();
  if (p.window % 2 == 0)
    fail(file, kk + ".window", "expected an odd number, got " + std::to_string(p.window));
  p.step = k["step"].as<int>();
  const std::string sampling = k["sampling"].as<std::string>();
  p.sampling = sampling == "front"    ? WindowSampling::kFront
               : sampling == "median" ? WindowSampling::kMedian
                                      : WindowSampling::kMean;
  p.band_m = k["band_m"].as<double>();
  p.hand_slide = k["hand_slide"].as<double>();
  p.max_depth_m = k["max_depth_m"].as<double>();
  p.min_confidence = k["min_confidence"].as<double>();
  p.min_valid_samples = k["min_valid_samples"].as<int>();
  p.limbs.enabled = k["limb_constraints"].as<bool>();
  p.limbs.hand_beyond_wrist_m = k["hand_beyond_wrist_m"].as<double>();
  p.median_window = k["median_window"].as<int>();
  p.hold_time_s = k["hold_time_s"].as<double>();
  p.obstacle_radius_m = k["obstacle_radius_m"].as<double>();
  p.valence.fill(0.0);
  for (const auto& kv : k["valence"]) {
    const std::string name = kv.first.as<std::string>();
    const Keypoint part = keypointOrFail(name, file, kk + ".valence." + name);
    p.valence[static_cast<int>(part)] = kv.second.as<double>();
  }
  const YAML::Node parts = k["obstacle_parts"];
  if (parts && parts.size() > 0) {
    p.obstacle_part.fill(false);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string name = parts[i].as<std::string>();
      p.obstacle_part[static_cast<int>(
          keypointOrFail(name, file, kk + ".obstacle_parts." + std::to_string(i)))] = true;
    }
  } else {
    p.obstacle_part.fill(true);
  }
  return p;
}

}  // namespace

cfg::NodePtr stereoSchema() {
  const StereoParams sp;
  return cfg::Map(
      {{"roi_margin_px",
        cfg::Int(sp.roi_margin_px,
                 "disparity only around the last frame's keypoints, grown by this (px); 0 = the "
                 "whole image",
                 0, 4096)},
       {"rectify", rectifySchema()},
       {"sgbm", sgbmSchema()},
       {"skeleton", skeletonSchema()},
       {"plausibility", plausibilitySchema()}},
      "stereo perception: rectification, disparity, 3D skeleton");
}

StereoParams stereoParamsFromNode(const YAML::Node& n, const std::string& file,
                                  const std::string& key) {
  // Read in this order (rectify, sgbm, plausibility, skeleton): the first bad key is the one
  // reported.
  StereoParams p;
  p.roi_margin_px = n["roi_margin_px"].as<int>();
  p.rectify = rectifyFromNode(n["rectify"]);
  p.sgbm = sgbmFromNode(n["sgbm"], file, key + ".sgbm");
  p.plausibility = plausibilityFromNode(n["plausibility"]);
  p.skeleton = skeletonFromNode(n["skeleton"], file, key + ".skeleton");
  return p;
}

}  // namespace ppsbed::core::stereo
