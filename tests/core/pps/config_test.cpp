// The `pps:` scenario section: defaults, overrides, and errors that name the scenario.
#include <gtest/gtest.h>

#include "core/pps/config.hpp"

namespace pps = ppsbed::core::pps;
namespace cfg = ppsbed::core::config;

TEST(PpsConfig, DefaultsGiveThePapersModel) {
  const YAML::Node r = cfg::resolve(*pps::ppsConfigSchema(), YAML::Load("{}"), "scen.yaml");
  const pps::PpsModel m = pps::loadPpsModelFromConfig(r, "scen.yaml");
  EXPECT_EQ(m.profile.name, "hri2018");
  EXPECT_EQ(m.threshold, 0.2);
  EXPECT_EQ(m.numTaxels(), 58);
}

TEST(PpsConfig, OverridesAndErrors) {
  YAML::Node doc = YAML::Load("{profile: released-2017}");
  cfg::applyOverride(*pps::ppsConfigSchema(), doc, "threshold=0.3");
  const pps::PpsModel m =
      pps::loadPpsModelFromConfig(cfg::resolve(*pps::ppsConfigSchema(), doc, "s.yaml"), "s.yaml");
  EXPECT_EQ(m.profile.name, "released-2017");
  EXPECT_EQ(m.threshold, 0.3);
  try {
    pps::loadPpsModelFromConfig(
        cfg::resolve(*pps::ppsConfigSchema(), YAML::Load("{profile: hri2108}"), "s.yaml"),
        "s.yaml");
    FAIL() << "no error";
  } catch (const cfg::ConfigError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("s.yaml: key 'pps.profile'"), std::string::npos) << w;
    EXPECT_NE(w.find("did you mean 'hri2018'"), std::string::npos) << w;
  }
  try {
    cfg::resolve(*pps::ppsConfigSchema(), YAML::Load("{threshold: 0}"), "s.yaml");
    FAIL() << "no error";
  } catch (const cfg::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("threshold"), std::string::npos);
  }
}
