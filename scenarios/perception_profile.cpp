#include "scenarios/perception_profile.hpp"

#include "core/perception/stereo/stereo_config.hpp"

namespace ppsbed::scenarios {

void applyPerceptionProfile(const std::string& profile, PerceptionConfig& c) {
  if (profile != "paper") return;
  c.keypoints.hand_point = core::keypoints::HandPoint::kWrist;
  c.keypoints.blazepose.hand_point = core::keypoints::HandPoint::kWrist;
  c.stereo.plausibility.enabled = false;
  c.stereo.skeleton.limbs.enabled = true;
  c.stereo.skeleton.sampling = core::stereo::WindowSampling::kMean;
  c.stereo.skeleton.hand_slide = 0.0;
  c.stereo.skeleton.surface_to_centre = false;
  c.stereo.skeleton.temporal = core::stereo::Skeleton3DParams::Temporal::kMedian;
  c.stereo.rectify.alpha = -1.0;  // OpenCV's default scaling: the paper does not set one
  // The paper drops keypoints below a confidence floor it does not give: here the network's
  // own line between seen and not seen.
  c.keypoints.blazepose.visibility_min = 0.5;
  c.stereo.skeleton.min_confidence = 0.5;
}

PerceptionConfig perceptionConfig(const Scenario& s) {
  PerceptionConfig c;
  YAML::Node pose = YAML::Clone(section(s, "perception.pose"));
  pose["backend"] = s.perception == PerceptionMode::kBlazePose ? "blazepose" : "oracle2d";
  pose["latency_s"] = 0.0;  // the runner delays the whole perception result
  c.keypoints = core::keypoints::keypointsConfigFromNode(pose);
  c.keypoints.oracle.seed = s.seed * 7919 + 1;
  c.stereo = core::stereo::stereoParamsFromNode(section(s, "perception.stereo"), s.file,
                                                "perception.stereo");
  c.stereo.skeleton.valence = s.valence;
  c.stereo.skeleton.obstacle_radius_m = s.obstacle_radius_m;
  c.stereo.skeleton.hold_time_s = s.obstacle_hold_s;
  applyPerceptionProfile(s.perception_profile, c);
  return c;
}

}  // namespace ppsbed::scenarios
