#include "core/perception/keypoints/keypoints_config.hpp"

#include <gtest/gtest.h>

namespace ppsbed::core::keypoints {
namespace {

namespace cfg = ppsbed::core::config;

TEST(KeypointsConfig, DefaultsAreBlazePoseLite) {
  const auto c =
      keypointsConfigFromNode(cfg::resolve(*keypointsSchema(), YAML::Load("{}"), "s.yaml"));
  EXPECT_EQ(c.backend, "blazepose");
  EXPECT_EQ(c.blazepose.model, LandmarkModel::kLite);
  EXPECT_EQ(c.blazepose.threads, 2);
  EXPECT_DOUBLE_EQ(c.blazepose.visibility_min, 0.1);  // the plausibility stage decides
  EXPECT_DOUBLE_EQ(c.oracle.noise_px, 1.0);
  EXPECT_DOUBLE_EQ(c.latency_s, 0.0);
}

TEST(KeypointsConfig, OracleFromFileAndOverride) {
  auto schema = keypointsSchema();
  YAML::Node doc =
      YAML::Load("backend: oracle2d\noracle2d: {noise_px: 2.0, dropout: 0.1, seed: 42}");
  cfg::applyOverride(*schema, doc, "oracle2d.noise_px=3.5");
  const auto c = keypointsConfigFromNode(cfg::resolve(*schema, doc, "s.yaml"));
  EXPECT_EQ(c.backend, "oracle2d");
  EXPECT_DOUBLE_EQ(c.oracle.noise_px, 3.5);
  EXPECT_DOUBLE_EQ(c.oracle.dropout, 0.1);
  EXPECT_EQ(c.oracle.seed, 42u);
  auto est = makeKeypointsEstimator(c);
  EXPECT_STREQ(est->backendName(), "oracle2d");
}

TEST(KeypointsConfig, ModelChoiceIsRead) {
  const auto c = keypointsConfigFromNode(cfg::resolve(
      *keypointsSchema(), YAML::Load("blazepose: {model: heavy, threads: 1}"), "s.yaml"));
  EXPECT_EQ(c.blazepose.model, LandmarkModel::kHeavy);
  EXPECT_EQ(c.blazepose.threads, 1);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
