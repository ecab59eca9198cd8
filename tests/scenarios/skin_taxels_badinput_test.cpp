// Bad skin parts of a robot profile, as a run meets them (scenarios/skin_taxels.hpp): a taxel
// file that is malformed or has no row of its part, a region that holds none of the link's
// surface. Each is one config::ConfigError naming the profile file and the key. (A taxel file
// that does not exist and a link without geometry are the profile check's:
// tests/core/robot/profile_check_test.cpp; exit status 2 on the command line:
// tests/tools/cli_profile_badinput_test.cpp.)
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "scenarios/skin_taxels.hpp"
#include "tests/scenarios/icub_models_package.hpp"

namespace sc = ppsbed::scenarios;

namespace {
// The error of building the run's PPS model of static_reach with the icub-models package and
// its profile with `skin_line` for the left palm ("" if none).
std::string errorWith(const std::string& skin_line, const std::string& name) {
  std::ifstream in(std::string(PPSBED_SOURCE_DIR) + "/models/robots/icub_models.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string profile = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(profile) << std::regex_replace(
      text.str(), std::regex("l_hand: \\{link: l_hand_dh_frame\\}"), skin_line);
  try {
    const sc::Scenario s =
        sc::loadScenario(std::string(PPSBED_SOURCE_DIR) + "/scenarios/static_reach.yaml",
                         ppsbed::test::icubModelsSets(profile));
    sc::runPpsModel(s, sc::loadRobot(s));
  } catch (const ppsbed::core::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string csv(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(SkinTaxelsBadInput, AMalformedTaxelFileNamesTheKeyTheFileAndTheLine) {
  const std::string f =
      csv("bad_taxels.csv", "part,id,x,y,z,nx,ny,nz\nl_hand,0,0.1,zero,0,0,0,1\n");
  const std::string e =
      errorWith("l_hand: {link: l_hand_dh_frame, taxels: " + f + "}", "malformed");
  EXPECT_NE(e.find("malformed.yaml: key 'skin.l_hand.taxels': " + f +
                   ":2: column 'y': expected a "
                   "finite number, got 'zero'"),
            std::string::npos)
      << e;
  const std::string h = csv("no_header.csv", "l_hand,0,0,0,0,0,0,1\n");
  const std::string eh = errorWith("l_hand: {link: l_hand_dh_frame, taxels: " + h + "}", "header");
  EXPECT_NE(eh.find("key 'skin.l_hand.taxels': " + h + ":1: expected the header"),
            std::string::npos)
      << eh;
}

TEST(SkinTaxelsBadInput, ATaxelFileWithoutRowsOfItsPart) {
  const std::string f = csv("right_only.csv", "part,id,x,y,z,nx,ny,nz\nr_hand,0,0,0,0,0,0,1\n");
  const std::string e = errorWith("l_hand: {link: l_hand_dh_frame, taxels: " + f + "}", "other");
  EXPECT_NE(
      e.find("key 'skin.l_hand.taxels': expected rows of part 'l_hand' in '" + f + "', got none"),
      std::string::npos)
      << e;
}

TEST(SkinTaxelsBadInput, ARegionThatHoldsNoneOfTheSurface) {
  const std::string e = errorWith(
      "l_hand: {link: l_hand, generate: {density_per_m2: 1000, geometry: visual, "
      "region_min: [1, 1, 1], region_max: [2, 2, 2]}}",
      "region");
  EXPECT_NE(e.find("region.yaml: key 'skin.l_hand.generate': expected taxels on the visual "
                   "surface of link 'l_hand', got none: no part of the surface lies inside "
                   "the region"),
            std::string::npos)
      << e;
}
