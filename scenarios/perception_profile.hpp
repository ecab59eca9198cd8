#pragma once
// The camera perception's configuration of a scenario: perception.pose and perception.stereo
// resolved, then the named profile `perception.profile` applied.
//
//   near_field  (default) the keys as they are; their defaults are the near-field pipeline:
//               the hand keypoint at the hand's centre (perception.pose.hand_point),
//               the plausibility stage on (perception.stereo.plausibility), the paper's
//               limb-length rules off (they set a 1.6 m person's shoulders 0.5 m apart and
//               doubled the shoulders' error; the plausibility stage drops such limbs
//               instead), keypoints down to confidence 0.1 measured (pose.blazepose.
//               visibility_min, stereo.skeleton.min_confidence: a weakly seen hand is a
//               few pixels off, and the plausibility stage's `unconfirmed` check, not the
//               confidence, holds back the network's guesses).
//   paper       the paper's perception whatever those keys say: the hand at the wrist, the
//               mean of the 7 × 7 window, the paper's limb rules, no plausibility stage,
//               keypoints below confidence 0.5 dropped, OpenCV's default rectification.
// The other keys (model, window, median filter, SGBM, ...) apply to both.
#include <string>

#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/perception/stereo/stereo_pipeline.hpp"
#include "scenarios/scenario.hpp"

namespace ppsbed::scenarios {

inline constexpr const char* kPerceptionProfiles[] = {"near_field", "paper"};

struct PerceptionConfig {
  core::keypoints::KeypointsConfig keypoints;  // backend from perception.keypoints (oracle:
                                               // oracle2d's settings, unused)
  core::stereo::StereoParams stereo;           // valence, radius, hold from perception.*
};

// Throws core::config::ConfigError naming the file and key for bad values.
PerceptionConfig perceptionConfig(const Scenario& s);

// Applies a profile to a configuration (see the file comment).
void applyPerceptionProfile(const std::string& profile, PerceptionConfig& c);

}  // namespace ppsbed::scenarios
