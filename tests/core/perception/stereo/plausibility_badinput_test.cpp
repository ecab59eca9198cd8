// Bad parameters of the plausibility stage: one StereoInputError naming the field, and in a
// scenario file one ConfigError naming file and key.
#include <gtest/gtest.h>

#include "core/perception/stereo/plausibility.hpp"
#include "core/perception/stereo/stereo_config.hpp"

namespace st = ppsbed::core::stereo;
namespace cfg = ppsbed::core::config;

namespace {
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlausibilityBadInput, ParametersOutOfRangeNameTheField) {
  const auto err = [](auto change) {
    st::PlausibilityParams p;
    change(p);
    return errorOf([&] { st::PlausibilityGate gate(p); });
  };
  EXPECT_NE(err([](auto& p) { p.image_margin_px = -1; }).find("image_margin_px"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.background_m = 0.0; }).find("background_m"), std::string::npos);
  EXPECT_NE(err([](auto& p) { p.limb_tolerance = 1.5; }).find("limb_tolerance"), std::string::npos);
  EXPECT_NE(err([](auto& p) { p.limb_tolerance_m = -0.1; }).find("limb_tolerance_m"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.learn_samples = st::kLimbHistory + 1; }).find("learn_samples"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.max_speed_mps = std::nan(""); }).find("max_speed_mps"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.speed_margin_m = -1.0; }).find("speed_margin_m"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.reacquire_s = 0.0; }).find("reacquire_s"), std::string::npos);
  EXPECT_NE(err([](auto& p) { p.reacquire_frames = 0; }).find("reacquire_frames"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.confirm_confidence = 1.5; }).find("confirm_confidence"),
            std::string::npos);
  EXPECT_NE(err([](auto& p) { p.body_speed_mps = 0.0; }).find("body_speed_mps"), std::string::npos);
  EXPECT_NE(err([](auto& p) { p.body_margin_m = -0.1; }).find("body_margin_m"), std::string::npos);
  EXPECT_NE(err([](auto& p) { p.new_track_near_m = -0.1; }).find("new_track_near_m"),
            std::string::npos);
  EXPECT_EQ(err([](auto&) {}), "");
}

TEST(PlausibilityBadInput, ConfigErrorsNameFileAndKey) {
  const auto err = [](const std::string& yaml) {
    return errorOf([&] {
      const YAML::Node r = cfg::resolve(*st::stereoSchema(), YAML::Load(yaml), "scen.yaml");
      st::stereoParamsFromNode(r, "scen.yaml", "perception.stereo");
    });
  };
  std::string m = err("plausibility: {max_speed_mps: -1}");
  EXPECT_NE(m.find("scen.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("plausibility.max_speed_mps"), std::string::npos) << m;
  m = err("plausibility: {enable: false}");
  EXPECT_NE(m.find("did you mean 'enabled'"), std::string::npos) << m;
  m = err("plausibility: {learn_samples: 0}");
  EXPECT_NE(m.find("plausibility.learn_samples"), std::string::npos) << m;
  m = err("plausibility: {confirm_confidence: -0.1}");
  EXPECT_NE(m.find("plausibility.confirm_confidence"), std::string::npos) << m;
  m = err("plausibility: {body_speed_mps: 0}");
  EXPECT_NE(m.find("plausibility.body_speed_mps"), std::string::npos) << m;
  m = err("plausibility: {new_track_near_m: 3}");
  EXPECT_NE(m.find("plausibility.new_track_near_m"), std::string::npos) << m;
  m = err("plausibility: {new_track_confirm: maybe}");
  EXPECT_NE(m.find("plausibility.new_track_confirm"), std::string::npos) << m;
  m = err("plausibility: {duplicate_ends_hold: 1.5}");
  EXPECT_NE(m.find("plausibility.duplicate_ends_hold"), std::string::npos) << m;
}
