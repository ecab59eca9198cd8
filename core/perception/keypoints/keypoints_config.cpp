#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/input/input_error.hpp"

namespace ppsbed::core::keypoints {

namespace cfg = ppsbed::core::config;

cfg::NodePtr keypointsSchema() {
  return cfg::Map(
      {{"backend", cfg::String("blazepose", "2D keypoint backend", {"blazepose", "oracle2d"})},
       {"latency_s", cfg::Double(0.0,
                                 "delay (sim time) before a frame's keypoints are used; "
                                 "applied by the runner",
                                 0.0, 1.0)},
       {"hand_point", cfg::String("centre",
                                  "where a hand keypoint is: the hand's centre (between the "
                                  "index and little-finger knuckles) or the wrist (the paper's)",
                                  {"centre", "wrist"})},
       {"blazepose",
        cfg::Map(
            {{"model", cfg::String("lite", "landmark network", {"lite", "full", "heavy"})},
             {"model_dir", cfg::String("",
                                       "directory of the ONNX models (empty: "
                                       "$PPSBED_POSE_MODELS or models/pose/onnx)")},
             {"threads",
              cfg::Int(2, "OpenCV DNN threads (process-wide; 1 and 2 give the same bytes)", 1, 64)},
             {"detector_score_min", cfg::Double(0.5, "minimum person-detector score", 0.0, 1.0)},
             {"pose_presence_min",
              cfg::Double(0.5, "pose flag below which tracking is lost", 0.0, 1.0)},
             {"visibility_min",
              cfg::Double(BlazePoseParams{}.visibility_min,
                          "landmark visibility below which a keypoint is invalid (the stereo "
                          "stage's skeleton.min_confidence applies after it)",
                          0.0, 1.0)},
             {"refine_from_heatmap",
              cfg::Bool(true, "refine landmarks from the network's heatmaps (as MediaPipe)")},
             {"roi_keep_hands",
              cfg::Bool(false, "grow the tracked region to keep the hands' landmarks inside")}},
            "BlazePose (detector + landmark network through OpenCV DNN)")},
       {"oracle2d",
        cfg::Map(
            {{"noise_px",
              cfg::Double(1.0, "std. dev. of the pixel noise per axis (px)", 0.0, 100.0)},
             {"dropout", cfg::Double(0.0, "probability a visible keypoint is missed", 0.0, 1.0)},
             {"seed", cfg::Int(1, "seed of the noise and dropout", 0, 9.007199254740992e15)}},
            "true keypoints with Gaussian noise and dropout")}},
      "2D human keypoints in the left image");
}

KeypointsConfig keypointsConfigFromNode(const YAML::Node& n) {
  KeypointsConfig c;
  c.backend = n["backend"].as<std::string>();
  c.latency_s = n["latency_s"].as<double>();
  c.hand_point = handPointFromName(n["hand_point"].as<std::string>());
  const YAML::Node b = n["blazepose"];
  c.blazepose.model = landmarkModelFromName(b["model"].as<std::string>());
  c.blazepose.model_dir = b["model_dir"].as<std::string>();
  c.blazepose.threads = b["threads"].as<int>();
  c.blazepose.detector_score_min = b["detector_score_min"].as<double>();
  c.blazepose.pose_presence_min = b["pose_presence_min"].as<double>();
  c.blazepose.visibility_min = b["visibility_min"].as<double>();
  c.blazepose.refine_from_heatmap = b["refine_from_heatmap"].as<bool>();
  c.blazepose.hand_point = c.hand_point;
  c.blazepose.roi_keep_hands = b["roi_keep_hands"].as<bool>();
  const YAML::Node o = n["oracle2d"];
  c.oracle.noise_px = o["noise_px"].as<double>();
  c.oracle.dropout = o["dropout"].as<double>();
  c.oracle.seed = o["seed"].as<std::uint64_t>();
  return c;
}

HandPoint handPointFromName(const std::string& name) {
  if (name == "centre") return HandPoint::kCentre;
  if (name == "wrist") return HandPoint::kWrist;
  throw core::InputError(
      core::input::expectedGot("hand_point", "centre or wrist", core::input::quote(name)));
}

const char* handPointName(HandPoint h) { return h == HandPoint::kCentre ? "centre" : "wrist"; }

std::unique_ptr<Keypoints2DEstimator> makeKeypointsEstimator(const KeypointsConfig& c) {
  if (c.backend == "blazepose") return std::make_unique<BlazePose>(c.blazepose);
  if (c.backend == "oracle2d") return std::make_unique<Oracle2D>(c.oracle);
  throw core::InputError("perception.keypoints.backend: unknown backend '" + c.backend +
                         "' (expected blazepose or oracle2d)");
}

}  // namespace ppsbed::core::keypoints
