// The named perception profiles: near_field keeps the keys as set, paper forces the paper's
// pipeline whatever they say; a profile that does not exist is one error naming the key.
#include "scenarios/perception_profile.hpp"

#include <gtest/gtest.h>

namespace ppsbed::scenarios {
namespace {

std::string staticReach() {
  return std::string(PPSBED_SOURCE_DIR) + "/scenarios/static_reach.yaml";
}

TEST(PerceptionProfile, NearFieldIsTheDefaultAndKeepsTheKeys) {
  const PerceptionConfig c = perceptionConfig(loadScenario(staticReach()));
  EXPECT_EQ(c.keypoints.hand_point, core::keypoints::HandPoint::kCentre);
  EXPECT_EQ(c.keypoints.blazepose.hand_point, core::keypoints::HandPoint::kCentre);
  EXPECT_TRUE(c.stereo.plausibility.enabled);
  EXPECT_FALSE(c.stereo.skeleton.limbs.enabled);
  EXPECT_EQ(c.keypoints.blazepose.visibility_min, 0.1);  // weakly seen keypoints measured
  EXPECT_EQ(c.stereo.skeleton.min_confidence, 0.1);
  EXPECT_EQ(c.stereo.plausibility.confirm_confidence, 0.5);
  const PerceptionConfig d =
      perceptionConfig(loadScenario(staticReach(), {"perception.stereo.plausibility.enabled=false",
                                                    "perception.pose.hand_point=wrist",
                                                    "perception.stereo.skeleton.sampling=front"}));
  EXPECT_FALSE(d.stereo.plausibility.enabled);
  EXPECT_EQ(d.keypoints.hand_point, core::keypoints::HandPoint::kWrist);
  EXPECT_EQ(d.stereo.skeleton.sampling, core::stereo::WindowSampling::kFront);
}

TEST(PerceptionProfile, PaperForcesThePapersPipeline) {
  const PerceptionConfig c = perceptionConfig(loadScenario(
      staticReach(), {"perception.profile=paper", "perception.stereo.plausibility.enabled=true",
                      "perception.stereo.skeleton.sampling=front"}));
  EXPECT_EQ(c.keypoints.hand_point, core::keypoints::HandPoint::kWrist);
  EXPECT_EQ(c.keypoints.blazepose.hand_point, core::keypoints::HandPoint::kWrist);
  EXPECT_FALSE(c.stereo.plausibility.enabled);
  EXPECT_TRUE(c.stereo.skeleton.limbs.enabled);
  EXPECT_EQ(c.stereo.skeleton.sampling, core::stereo::WindowSampling::kMean);
  EXPECT_EQ(c.stereo.skeleton.hand_slide, 0.0);
  EXPECT_EQ(c.stereo.rectify.alpha, -1.0);  // OpenCV's default scaling, not near_field's 0.5
  EXPECT_EQ(c.keypoints.blazepose.visibility_min, 0.5);  // its confidence floor, not 0.1
  EXPECT_EQ(c.stereo.skeleton.min_confidence, 0.5);
  EXPECT_EQ(c.stereo.skeleton.window, 7);  // untouched keys stay
}

TEST(PerceptionProfileBadInput, AnUnknownProfileNamesTheKey) {
  try {
    loadScenario(staticReach(), {"perception.profile=fast"});
    FAIL() << "no error";
  } catch (const core::config::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("perception.profile"), std::string::npos) << m;
    EXPECT_NE(m.find("fast"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ppsbed::scenarios
