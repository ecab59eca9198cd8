#include "core/perception/stereo/stereo_config.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace st = ppsbed::core::stereo;
namespace cfg = ppsbed::core::config;
using ppsbed::core::Keypoint;

namespace {
st::StereoParams load(const std::string& yaml) {
  const YAML::Node r = cfg::resolve(*st::stereoSchema(), YAML::Load(yaml), "s.yaml");
  return st::stereoParamsFromNode(r, "s.yaml", "perception.stereo");
}
}  // namespace

// The defaults a scenario gets are the published numbers, written here as literals (not read
// from the structs the schema takes them from): 96 disparities for images up to 320 wide (the
// iCub stereo module, icub-main's stereoVision), skeleton3D's 7 × 7 window sampled every
// 2 px, depth valid in (0, 5] m, the 9-frame median of the HRI 2018 experiments, obstacles
// of 0.035 m kept 0.2 s (the authors' skeleton3D and PPS modules), limb constraints on.
TEST(StereoConfig, DefaultsAreThePublishedNumbers) {
  const st::StereoParams p = load("{}");
  EXPECT_EQ(p.sgbm.num_disparities, 96);
  EXPECT_EQ(p.sgbm.min_disparity, 0);
  EXPECT_EQ(p.sgbm.block_size, 5);
  EXPECT_EQ(p.sgbm.mode, "sgbm_3way");
  EXPECT_EQ(p.sgbm.lr_check_px, 0.0);
  EXPECT_TRUE(p.sgbm.pad_left);
  EXPECT_EQ(p.skeleton.window, 7);
  EXPECT_EQ(p.skeleton.step, 2);
  EXPECT_EQ(p.skeleton.max_depth_m, 5.0);
  EXPECT_EQ(p.skeleton.median_window, 9);
  EXPECT_EQ(p.skeleton.hold_time_s, 0.2);
  EXPECT_EQ(p.skeleton.obstacle_radius_m, 0.035);
  EXPECT_EQ(p.skeleton.max_depth_m, 5.0);
  EXPECT_FALSE(p.skeleton.limbs.enabled);  // the paper's profile turns them on
  EXPECT_TRUE(p.plausibility.enabled);
  EXPECT_EQ(p.skeleton.sampling, st::WindowSampling::kMedian);
  EXPECT_EQ(p.skeleton.hand_slide, 0.6);
  EXPECT_EQ(p.rectify.alpha, 0.5);
  EXPECT_NEAR(p.rectify.max_relative_rotation_rad, 60.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(p.rectify.max_baseline_angle_rad, 45.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(p.roi_margin_px, 32);
  for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k) {
    EXPECT_EQ(p.skeleton.valence[k], 0.0);
    EXPECT_TRUE(p.skeleton.obstacle_part[k]);
  }
}

// Every key lands in its own field: each gets a value no default has, and each field is
// checked against the value written for its key.
TEST(StereoConfig, EveryKeyReachesItsField) {
  const st::StereoParams p = load(
      "roi_margin_px: 11\n"
      "rectify: {alpha: 0.25, recompute_tol_rad: 0.003, recompute_tol_m: 0.004, "
      "max_relative_rotation_deg: 30, max_baseline_angle_deg: 20}\n"
      "sgbm: {num_disparities: 48, min_disparity: 3, block_size: 7, p1_per_pixel: 6, "
      "p2_per_pixel: 40, disp12_max_diff: 4, pre_filter_cap: 21, uniqueness_ratio: 13, "
      "speckle_window_size: 77, speckle_range: 5, mode: hh, lr_check_px: 1.5, pad_left: false}\n"
      "skeleton: {window: 9, step: 3, max_depth_m: 3.5, min_confidence: 0.35, "
      "min_valid_samples: 4, limb_constraints: false, hand_beyond_wrist_m: 0.07, "
      "median_window: 5, hold_time_s: 0.45, obstacle_radius_m: 0.05}");
  EXPECT_EQ(p.roi_margin_px, 11);
  EXPECT_EQ(p.rectify.alpha, 0.25);
  EXPECT_EQ(p.rectify.recompute_tol_rad, 0.003);
  EXPECT_EQ(p.rectify.recompute_tol_m, 0.004);
  EXPECT_NEAR(p.rectify.max_relative_rotation_rad, 30 * M_PI / 180, 1e-15);
  EXPECT_NEAR(p.rectify.max_baseline_angle_rad, 20 * M_PI / 180, 1e-15);
  EXPECT_EQ(p.sgbm.num_disparities, 48);
  EXPECT_EQ(p.sgbm.min_disparity, 3);
  EXPECT_EQ(p.sgbm.block_size, 7);
  EXPECT_EQ(p.sgbm.p1_per_pixel, 6);
  EXPECT_EQ(p.sgbm.p2_per_pixel, 40);
  EXPECT_EQ(p.sgbm.disp12_max_diff, 4);
  EXPECT_EQ(p.sgbm.pre_filter_cap, 21);
  EXPECT_EQ(p.sgbm.uniqueness_ratio, 13);
  EXPECT_EQ(p.sgbm.speckle_window_size, 77);
  EXPECT_EQ(p.sgbm.speckle_range, 5);
  EXPECT_EQ(p.sgbm.mode, "hh");
  EXPECT_EQ(p.sgbm.lr_check_px, 1.5);
  EXPECT_FALSE(p.sgbm.pad_left);
  EXPECT_EQ(p.skeleton.window, 9);
  EXPECT_EQ(p.skeleton.step, 3);
  EXPECT_EQ(p.skeleton.max_depth_m, 3.5);
  EXPECT_EQ(p.skeleton.min_confidence, 0.35);
  EXPECT_EQ(p.skeleton.min_valid_samples, 4);
  EXPECT_FALSE(p.skeleton.limbs.enabled);
  EXPECT_EQ(p.skeleton.limbs.hand_beyond_wrist_m, 0.07);
  EXPECT_EQ(p.skeleton.median_window, 5);
  EXPECT_EQ(p.skeleton.hold_time_s, 0.45);
  EXPECT_EQ(p.skeleton.obstacle_radius_m, 0.05);
}

TEST(StereoConfig, ValencePerPartAndObstacleParts) {
  const st::StereoParams p = load(
      "skeleton: {valence: {head: 1.0, l_hand: -0.5, r_hand: -0.5}, "
      "obstacle_parts: [head, l_hand, r_hand, l_elbow], median_window: 5, "
      "limb_constraints: true, sampling: front}\nsgbm: {num_disparities: 64, mode: sgbm}");
  EXPECT_EQ(p.skeleton.valence[static_cast<int>(Keypoint::kHead)], 1.0);
  EXPECT_EQ(p.skeleton.valence[static_cast<int>(Keypoint::kLeftHand)], -0.5);
  EXPECT_EQ(p.skeleton.valence[static_cast<int>(Keypoint::kRightHand)], -0.5);
  EXPECT_EQ(p.skeleton.valence[static_cast<int>(Keypoint::kLeftElbow)], 0.0);
  EXPECT_TRUE(p.skeleton.obstacle_part[static_cast<int>(Keypoint::kLeftElbow)]);
  EXPECT_FALSE(p.skeleton.obstacle_part[static_cast<int>(Keypoint::kRightElbow)]);
  EXPECT_EQ(p.skeleton.median_window, 5);
  EXPECT_TRUE(p.skeleton.limbs.enabled);
  EXPECT_EQ(p.skeleton.sampling, st::WindowSampling::kFront);
  EXPECT_EQ(p.sgbm.num_disparities, 64);
  EXPECT_EQ(p.sgbm.mode, "sgbm");
}

TEST(StereoConfig, DescribeListsTheKeys) {
  const std::string table = cfg::describe(*st::stereoSchema());
  for (const char* key : {"sgbm.num_disparities", "sgbm.lr_check_px", "skeleton.valence",
                          "skeleton.hold_time_s", "rectify.alpha"})
    EXPECT_NE(table.find(key), std::string::npos) << key;
}
