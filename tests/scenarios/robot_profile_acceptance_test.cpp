// The paper's three scenarios run from another robot description: the repository's iCub
// written as an icub-models package (tools/gen_icub_models_naming.py: package:// meshes, the
// end effector l_hand_dh_frame, no palm or camera links) with the icub_models profile. It is
// the same robot under other names, so every control period's true clearances (robot part ×
// human part, from the simulator's geometry) must be those of the run on the repository's
// URDF: the reference is the other description, not the code's own output.
#include <gtest/gtest.h>

#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/scenarios/icub_models_package.hpp"

namespace sc = ppsbed::scenarios;

namespace {
using ppsbed::test::timeseriesColumns;

std::string runOf(const std::string& name, std::vector<std::string> sets, bool icub_models,
                  const std::string& tag) {
  if (icub_models)
    for (const std::string& o : ppsbed::test::icubModelsSets()) sets.push_back(o);
  const sc::Scenario s =
      sc::loadScenario(std::string(PPSBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml", sets);
  sc::RunOptions o;
  o.out_dir = testing::TempDir() + "/profile_acceptance_" + name + "_" + tag +
              (icub_models ? "_icub_models" : "_icub");
  o.force = true;
  o.quiet = true;
  sc::runScenario(s, o);
  return o.out_dir;
}

// The largest difference between the two runs' per-period clearances (d_<robot>__<human>),
// and how many values it compared.
std::pair<double, std::size_t> clearanceDifference(const std::string& a, const std::string& b) {
  const auto ca = timeseriesColumns(a, "d_"), cb = timeseriesColumns(b, "d_");
  EXPECT_EQ(ca.size(), cb.size());
  EXPECT_GE(ca.size(), 8u * 13u);
  double worst = 0;
  std::size_t n = 0;
  for (const auto& [name, values] : ca) {
    const auto it = cb.find(name);
    if (it == cb.end() || it->second.size() != values.size()) {
      ADD_FAILURE() << name << " differs in presence or length";
      continue;
    }
    for (std::size_t i = 0; i < values.size(); ++i, ++n) worst = std::max(worst, std::abs(values[i] - it->second[i]));
  }
  return {worst, n};
}

class ProfileAcceptance : public testing::TestWithParam<std::string> {};
}  // namespace

// Oracle perception, the whole scenario: the clearances agree to 1e-6 m every period.
TEST_P(ProfileAcceptance, OracleRunsFromTheIcubModelsNamingGiveTheSameClearances) {
  const std::vector<std::string> sets = {"perception.keypoints=oracle"};
  const auto [worst, n] =
      clearanceDifference(runOf(GetParam(), sets, false, "oracle"), runOf(GetParam(), sets, true, "oracle"));
  EXPECT_GT(n, 1000u);
  EXPECT_LE(worst, 1e-6) << GetParam() << ": over " << n << " values";
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, ProfileAcceptance,
                         testing::Values("static_reach", "hand_vs_head", "circle"));
