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
    for (std::size_t i = 0; i < values.size(); ++i, ++n)
      worst = std::max(worst, std::abs(values[i] - it->second[i]));
  }
  return {worst, n};
}

class ProfileAcceptance : public testing::TestWithParam<std::string> {};
}  // namespace

// Oracle perception, the whole scenario: the clearances agree to 1e-6 m every period.
TEST_P(ProfileAcceptance, OracleRunsFromTheIcubModelsNamingGiveTheSameClearances) {
  const std::vector<std::string> sets = {"perception.keypoints=oracle"};
  const auto [worst, n] = clearanceDifference(runOf(GetParam(), sets, false, "oracle"),
                                              runOf(GetParam(), sets, true, "oracle"));
  EXPECT_GT(n, 1000u);
  EXPECT_LE(worst, 1e-6) << GetParam() << ": over " << n << " values";
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, ProfileAcceptance,
                         testing::Values("static_reach", "hand_vs_head", "circle"));

// BlazePose on a short window (static_reach to 3.5 s takes in the hand's first approach and
// the avoidance's onset at 2.7 s; the others their first 2 s): the eyes of the icub_models
// profile (the eye links turned 90° about x) are the URDF's eye camera frames to the last bit,
// so the renders, the network's keypoints and everything after them are the same; asserted as
// the same clearances and the same perceived keypoints to 1e-6 (m) every period. (Measured:
// the two runs' timeseries.csv are identical byte for byte.)
struct Window {
  std::string scenario;
  double duration_s;
};
void PrintTo(const Window& w, std::ostream* os) { *os << w.scenario; }
class ProfileAcceptanceBlazePose : public testing::TestWithParam<Window> {};

TEST_P(ProfileAcceptanceBlazePose, BlazePoseRunsFromTheIcubModelsNamingPerceiveTheSame) {
  const std::vector<std::string> sets = {"perception.keypoints=blazepose",
                                         "duration_s=" + std::to_string(GetParam().duration_s)};
  const std::string a = runOf(GetParam().scenario, sets, false, "blazepose");
  const std::string b = runOf(GetParam().scenario, sets, true, "blazepose");
  const auto [worst, n] = clearanceDifference(a, b);
  EXPECT_GT(n, 1000u);
  EXPECT_LE(worst, 1e-6) << GetParam().scenario;
  const auto pa = timeseriesColumns(a, "perc_"), pb = timeseriesColumns(b, "perc_");
  ASSERT_EQ(pa.size(), pb.size());
  std::size_t seen = 0;
  for (const auto& [name, values] : pa)
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double o = pb.at(name).at(i);
      EXPECT_EQ(std::isnan(values[i]), std::isnan(o)) << name << " row " << i;
      if (std::isnan(values[i]) || std::isnan(o)) continue;
      EXPECT_NEAR(values[i], o, 1e-6) << name << " row " << i;
      ++seen;
    }
  EXPECT_GT(seen, 100u) << "BlazePose perceived nobody";
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, ProfileAcceptanceBlazePose,
                         testing::Values(Window{"static_reach", 3.5}, Window{"hand_vs_head", 2.0},
                                         Window{"circle", 2.0}));
