// readOutcome on fixture run folders: a summary.json with episodes (the runner's coming
// format) and one without (today's): typed values, NULLs where there is nothing.
#include "tools/batch/outcome.hpp"

#include <gtest/gtest.h>

namespace bt = ppsbed::tools::batch;

namespace {
std::string fixture(const std::string& name) {
  return std::string(PPSBED_SOURCE_DIR) + "/tests/tools/batch/fixtures/" + name;
}

const std::optional<bt::Value>& column(const bt::Outcome& o, const std::string& name) {
  const auto& cols = bt::outcomeColumns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].name == name) return o.values[i];
  static const std::optional<bt::Value> none;
  ADD_FAILURE() << "no column " << name;
  return none;
}
}  // namespace

TEST(Outcome, ReadsEpisodesAndTypedFigures) {
  const bt::Outcome o = bt::readOutcome(fixture("run_with_episodes"));
  ASSERT_EQ(o.values.size(), bt::outcomeColumns().size());
  EXPECT_DOUBLE_EQ(column(o, "min_clearance_m")->number, -0.004);
  EXPECT_EQ(column(o, "min_clearance_pair")->text, "l_forearm/r_hand");
  EXPECT_DOUBLE_EQ(column(o, "dmin__l_hand__head")->number, 0.31);
  EXPECT_FALSE(column(o, "dmin__torso__head"));  // not in the summary: NULL
  EXPECT_EQ(column(o, "contacts")->type, bt::Value::Type::kInteger);
  EXPECT_DOUBLE_EQ(column(o, "contacts")->number, 2);
  EXPECT_DOUBLE_EQ(column(o, "avoidance_onset_m__l_hand")->number, 0.21);
  EXPECT_FALSE(column(o, "avoidance_onset_m__head"));  // null onset
  EXPECT_DOUBLE_EQ(column(o, "iso_min_margin_m__l_hand")->number, -0.4);
  EXPECT_DOUBLE_EQ(column(o, "iso_time_below_measured_s__l_hand")->number, 0.4);
  // Two PFL contacts, the head's over its limit at twice the permissible energy.
  EXPECT_EQ(column(o, "pfl_contacts")->type, bt::Value::Type::kInteger);
  EXPECT_DOUBLE_EQ(column(o, "pfl_contacts")->number, 2);
  EXPECT_DOUBLE_EQ(column(o, "pfl_over_limit")->number, 1);
  EXPECT_DOUBLE_EQ(column(o, "pfl_max_energy_j")->number, 0.05);
  EXPECT_DOUBLE_EQ(column(o, "pfl_max_energy_ratio")->number, 2.0);
  EXPECT_DOUBLE_EQ(column(o, "ee_error_median_m")->number, 0.004);
  // Camera perception: the seen p99, everything passed, the guessed hidden parts.
  EXPECT_DOUBLE_EQ(column(o, "perception_p99_m")->number, 0.09);
  EXPECT_DOUBLE_EQ(column(o, "perception_passed_p99_m")->number, 0.6);
  EXPECT_DOUBLE_EQ(column(o, "perception_hidden_off_skeleton_p99_m")->number, 0.12);
  EXPECT_EQ(column(o, "perception_hidden_samples")->type, bt::Value::Type::kInteger);
  EXPECT_DOUBLE_EQ(column(o, "perception_hidden_samples")->number, 50);
  EXPECT_DOUBLE_EQ(column(o, "perception_median_m__l_hand")->number, 0.031);
  EXPECT_DOUBLE_EQ(column(o, "perception_dropout__l_hand")->number, 0.125);
  EXPECT_FALSE(column(o, "perception_median_m__r_hand"));  // never passed on: NULL, not 0
  EXPECT_DOUBLE_EQ(column(o, "perception_dropout__r_hand")->number, 1.0);
  EXPECT_DOUBLE_EQ(column(o, "real_time_factor")->number, 150.5);
  EXPECT_DOUBLE_EQ(column(o, "target_unreachable")->number, 1);
  EXPECT_EQ(column(o, "run_status")->text, "ok");
  EXPECT_DOUBLE_EQ(column(o, "episodes")->number, 3);
  // The earliest onset is the head's at 1.1 s; the smallest episode clearance −0.004 m.
  EXPECT_DOUBLE_EQ(column(o, "first_onset_time_s")->number, 1.1);
  EXPECT_DOUBLE_EQ(column(o, "first_onset_pps_d_m")->number, 0.35);
  EXPECT_DOUBLE_EQ(column(o, "first_onset_clearance_m")->number, 0.3);
  EXPECT_DOUBLE_EQ(column(o, "min_episode_clearance_m")->number, -0.004);
  ASSERT_EQ(o.episodes.size(), 3u);
  EXPECT_EQ(o.episodes[1].robot_part, "l_forearm");
  EXPECT_FALSE(o.episodes[1].onset_pps_d_m);
  EXPECT_EQ(*o.episodes[0].switches, 4);
}

TEST(Outcome, SummaryWithoutEpisodesGivesNulls) {
  const bt::Outcome o = bt::readOutcome(fixture("run_without_episodes"));
  EXPECT_FALSE(column(o, "episodes"));
  EXPECT_FALSE(column(o, "first_onset_pps_d_m"));
  EXPECT_FALSE(column(o, "run_status"));
  EXPECT_FALSE(column(o, "pfl_contacts"));      // an older summary: no PFL figures
  EXPECT_FALSE(column(o, "perception_p99_m"));  // nor perception
  EXPECT_TRUE(o.episodes.empty());
  EXPECT_DOUBLE_EQ(column(o, "target_unreachable")->number, 0);
  EXPECT_DOUBLE_EQ(column(o, "contact_time_s")->number, 0.18);
}

TEST(Outcome, MissingSummaryNamesTheFile) {
  try {
    bt::readOutcome("/nonexistent/run");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run/summary.json"), std::string::npos);
  }
}
