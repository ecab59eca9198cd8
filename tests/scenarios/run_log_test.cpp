// RunLog's ISO/TS 15066 figures from hand-made control periods: time below S_p counts
// periods (N samples span N − 1 periods, so never more than the run), with the default and
// with the measured human speed; a PFL contact's row is the two-body model's numbers.
#include "scenarios/run_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenarios/power_force.hpp"

namespace sc = ppsbed::scenarios;
namespace core = ppsbed::core;

namespace {
struct Periods {
  core::control::ControlStep step;
  std::vector<std::string> joints = std::vector<std::string>(core::control::kChainJoints, "j");
  core::PpsReading pps;
  std::vector<ppsbed::sim::clearance::ClearanceSample> clearance =
      std::vector<ppsbed::sim::clearance::ClearanceSample>(sc::kNumPairs);
  core::Skeleton3D perceived;

  sc::TickRecord record(double t, double margin, double margin_measured, double v_h) {
    sc::TickRecord r;
    r.t = t;
    r.control = &step;
    r.joint_names = &joints;
    r.pps = &pps;
    r.clearance = &clearance;
    r.perceived = &perceived;
    r.margin_m.fill(margin);
    r.margin_measured_m.fill(margin_measured);
    r.human_speed.fill(v_h);
    return r;
  }
};

std::string freshDir(const std::string& tag) {
  const std::string d = testing::TempDir() + "/run_log_" + tag;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace

TEST(RunLog, TimeBelowProtectiveSeparationCountsPeriods) {
  Periods p;
  sc::RunLog log(freshDir("sp"), true, 0.2, 0.02, {core::SkinPart::kLeftHand});
  // 51 samples over 1.0 s, every one below the default S_p; below the measured one from
  // sample 26 on (25 periods).
  for (int k = 0; k <= 50; ++k) log.tick(p.record(0.02 * k, -0.5, k >= 26 ? -0.1 : 0.2, 0.3));
  const auto s = log.finish(1.0);
  const auto& iso = s.at("iso15066");
  EXPECT_NEAR(iso.at("time_below_protective_separation_s").at("head").get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(iso.at("time_below_protective_separation_measured_s").at("head").get<double>(), 0.5,
              1e-9);
  EXPECT_NEAR(iso.at("min_margin_measured_m").at("l_hand").get<double>(), -0.1, 1e-9);
  EXPECT_NEAR(iso.at("max_human_speed_m_s").at("torso").get<double>(), 0.3, 1e-9);
}

TEST(RunLog, PflContactRowIsTheTwoBodyModel) {
  Periods p;
  sc::RunLog log(freshDir("pfl"), false, 0.2, 0.02, {core::SkinPart::kLeftHand});
  log.tick(p.record(0.0, 1.0, 1.0, 0.0));
  log.pflContact(0.0, core::HumanPart::kRightHand, "l_palm", 2.0, 0.25);
  const auto s = log.finish(0.0);
  const auto& rows = s.at("iso15066").at("pfl_contacts");
  ASSERT_EQ(rows.size(), 1u);
  const auto& c = rows[0];
  // Worked by hand in power_force_test.cpp: μ = 6/13 kg, E = 0.014423 J of 0.52267 J.
  EXPECT_EQ(c.at("human_part").get<std::string>(), "r_hand");
  EXPECT_EQ(c.at("body_region").get<std::string>(), "hand and fingers");
  EXPECT_EQ(c.at("robot_link").get<std::string>(), "l_palm");
  EXPECT_NEAR(c.at("reduced_mass_kg").get<double>(), 6.0 / 13.0, 1e-9);
  EXPECT_NEAR(c.at("energy_j").get<double>(), 0.0144231, 1e-6);
  EXPECT_NEAR(c.at("energy_limit_j").get<double>(), 0.5226667, 1e-6);
  EXPECT_TRUE(c.at("within").get<bool>());
}

// A hand in view that is never passed on has no error statistics: null in summary.json, not
// 0 (which would read as a hand seen without error); its dropout is 1.
TEST(RunLog, AHandNeverPassedOnHasNullStatisticsNotZero) {
  Periods p;
  sc::RunLog log(freshDir("null_stats"), true, 0.2, 0.02, {core::SkinPart::kLeftHand});
  core::Skeleton3D truth, estimate;
  core::Keypoints2D truth2d, estimate2d;
  const auto head = static_cast<int>(core::Keypoint::kHead);
  const auto hand = static_cast<int>(core::Keypoint::kRightHand);
  for (int k : {head, hand}) {
    truth.points[k].valid = true;
    truth.points[k].p_R = Eigen::Vector3d(-0.8, 0.0, 0.1 * k);
    truth2d.points[k].valid = true;
  }
  estimate.points[head] = truth.points[head];
  estimate.points[head].p_R.x() += 0.02;  // the head seen 2 cm off
  estimate2d.points[head] = truth2d.points[head];
  std::array<bool, core::kNumKeypoints> whole{};
  whole[head] = true;  // the hand only partly in view: no frame for dropout_in_view
  const Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  for (int f = 0; f < 5; ++f)
    log.perceptionErrors().add(estimate, truth, estimate2d, truth2d, &eye, &whole);
  log.addPlausibility({});
  log.tick(p.record(0.0, 1.0, 1.0, 0.0));
  const auto s = log.finish(0.0);
  const auto& pe = s.at("perception_error_m");
  EXPECT_NEAR(pe.at("head").at("median").get<double>(), 0.02, 1e-9);
  const auto& r = pe.at("r_hand");
  EXPECT_EQ(r.at("frames").get<int>(), 5);
  EXPECT_EQ(r.at("dropout").get<double>(), 1.0);
  for (const char* stat : {"median", "p95", "p99", "median_2d_px"})
    EXPECT_TRUE(r.at(stat).is_null()) << stat << ": " << r.at(stat).dump();
  const auto& far = r.at("by_range").at(">=0.5");
  EXPECT_TRUE(far.at("median").is_null()) << far.dump();
  EXPECT_TRUE(far.at("p99").is_null()) << far.dump();
  EXPECT_EQ(far.at("frames_in_view").get<int>(), 0);
  EXPECT_TRUE(far.at("dropout_in_view").is_null()) << far.dump();
  EXPECT_EQ(pe.at("all").at("samples").get<int>(), 5);
  // Nothing passed on for a hidden part: the hidden entry has no statistics either.
  EXPECT_EQ(pe.at("hidden").at("samples").get<int>(), 0);
  EXPECT_TRUE(pe.at("hidden").at("p99").is_null()) << pe.at("hidden").dump();
  EXPECT_EQ(pe.at("passed").at("samples").get<int>(), 5);
}

// What the network guessed for a hidden part goes into summary.json's `hidden` (per keypoint
// and pooled, with the count at least 0.25 m off) and `passed` (seen and hidden together);
// the seen statistics (`all`, the keypoint's median and p99) leave it out.
TEST(RunLog, HiddenTruthEstimatesAreScoredInTheirOwnEntry) {
  Periods p;
  sc::RunLog log(freshDir("hidden"), true, 0.2, 0.02, {core::SkinPart::kLeftHand});
  core::Skeleton3D truth, estimate;
  core::Keypoints2D truth2d, estimate2d;
  const auto hand = static_cast<int>(core::Keypoint::kRightHand);
  const Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  truth.points[hand].p_R = Eigen::Vector3d(-0.8, 0.0, 0.0);
  estimate.points[hand] = {Eigen::Vector3d(-0.8, 0.0, 0.01), true};
  for (int f = 0; f < 4; ++f) {  // seen 1 cm off, then hidden and guessed 0.5 m off
    truth.points[hand].valid = f < 2;
    if (f == 2) estimate.points[hand].p_R.y() += 0.5;
    log.perceptionErrors().add(estimate, truth, estimate2d, truth2d, &eye, nullptr,
                               core::stereo::HiddenTruth::kScored);
  }
  log.addPlausibility({});
  log.tick(p.record(0.0, 1.0, 1.0, 0.0));
  const auto s = log.finish(0.0);
  const auto& pe = s.at("perception_error_m");
  EXPECT_NEAR(pe.at("all").at("p99").get<double>(), 0.01, 1e-9);
  EXPECT_NEAR(pe.at("r_hand").at("p99").get<double>(), 0.01, 1e-9);
  const auto& hk = pe.at("r_hand").at("hidden");
  EXPECT_EQ(hk.at("samples").get<int>(), 2);
  EXPECT_NEAR(hk.at("p99").get<double>(), std::hypot(0.5, 0.01), 1e-9);
  EXPECT_EQ(hk.at("samples_ge_0_25_m").get<int>(), 2);
  EXPECT_EQ(pe.at("hidden").at("samples_ge_0_25_m").get<int>(), 2);
  EXPECT_NEAR(pe.at("passed").at("max").get<double>(), std::hypot(0.5, 0.01), 1e-9);
  EXPECT_EQ(pe.at("passed").at("samples").get<int>(), 4);
}
