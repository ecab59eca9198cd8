// Bookkeeping: a control period's clearances, ISO/TS 15066 margins, contact events and
// timing row, recorded on the worker thread from copies, match closed forms and give the
// bytes of the inline (serial) bookkeeping.
#include "scenarios/bookkeeping.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppsbed::scenarios {
namespace {
namespace fs = std::filesystem;
using core::HumanPart;
using sim::clearance::RobotPart;

constexpr double kSphere = 0.04;   // the robot's "hand": a sphere on link 0
constexpr double kCapsule = 0.03;  // the human's hand capsule
constexpr int kTicks = 12;

// The human hand's capsule at tick i: a segment along y at height z_i above the sphere's
// centre (the origin), coming down and going back up; the other parts far away.
double heightAt(int i) { return 0.30 - 0.04 * std::min(i, kTicks - 1 - i); }
double speedAt(int i) { return 0.05 * i; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// Runs kTicks periods through a Bookkeeping into `dir`.
void record(const fs::path& dir, bool parallel) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  sim::clearance::RobotShape sphere;
  sphere.part = RobotPart::kLeftHand;
  sphere.link = 0;
  sphere.type = core::kinematics::GeometryType::kSphere;
  sphere.size = Eigen::Vector3d::Constant(kSphere);
  sim::clearance::ClearanceProbe probe({sphere});
  RunLog log(dir.string(), true, 0.2, 0.02,
             {core::SkinPart::kLeftForearm, core::SkinPart::kLeftHand});
  AtomicFile timing((dir / "timing.csv").string());
  const std::vector<std::string> joints = {"torso_pitch", "torso_roll", "torso_yaw", "a0", "a1",
                                           "a2",          "a3",         "a4",        "a5", "a6"};
  SafetyParams safety;
  double distance_stage_wall_s = 0, log_wall_s = 0;
  const std::string link = "l_hand";
  const auto start = std::chrono::steady_clock::now();
  {
    Bookkeeping b(probe, log, timing, joints, safety, 1, parallel, distance_stage_wall_s,
                  log_wall_s);
    for (int i = 0; i < kTicks; ++i) {
      TickInputs& in = b.next();
      in.t = 0.02 * i;
      in.step = core::control::ControlStep{};
      in.step.q_cmd = core::control::VecN::Zero(core::control::kChainJoints);
      in.step.solve_time_s = 1e-5 * i;
      in.pps = core::PpsReading{};
      in.X_WL[0] = Eigen::Isometry3d::Identity();
      for (auto& c : in.capsules)
        c = {Eigen::Vector3d(5, -0.1, 0), Eigen::Vector3d(5, 0.1, 0), 0.05};
      const double z = heightAt(i);
      in.capsules[static_cast<int>(HumanPart::kLeftHand)] = {Eigen::Vector3d(0, -0.1, z),
                                                             Eigen::Vector3d(0, 0.1, z), kCapsule};
      in.robot_speed = speedAt(i);
      in.touches.clear();
      if (i >= 4 && i <= 6) in.touches.push_back({HumanPart::kLeftHand, &link, 0.002});
      in.frame_render_s = 0.001 * i;
      in.frame_keypoints_s = 0.002 * i;
      in.frame_stereo_s = 0.003 * i;
      b.submit();
    }
    b.drain();
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing.commit();
  log.finish(kTicks * 0.02);
  // The two parts' wall times (durations, not clearances: the distance-query stage's and the
  // log's; the clearances and margins are checked against closed forms in the next test):
  // each did work in every period, on one thread at a time, so each is positive and within
  // the whole block's wall time.
  EXPECT_GT(distance_stage_wall_s, 0.0) << "expected the distance stage's wall time accumulated";
  EXPECT_LE(distance_stage_wall_s, elapsed_s)
      << "expected within the block's " << elapsed_s << " s";
  EXPECT_GT(log_wall_s, 0.0) << "expected the log part's wall time accumulated";
  EXPECT_LE(log_wall_s, elapsed_s) << "expected within the block's " << elapsed_s << " s";
}

TEST(Bookkeeping, ClearanceMarginContactsAndTimingMatchTheClosedForms) {
  const fs::path dir = fs::path(testing::TempDir()) / "bookkeeping_serial";
  record(dir, false);
  const auto ts = csv(dir / "timeseries.csv");
  ASSERT_EQ(ts.size(), static_cast<std::size_t>(kTicks + 1));
  const auto& h = ts[0];
  auto column = [&](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return static_cast<std::size_t>(it - h.begin());
  };
  const std::size_t d_col = column("d_l_hand__l_hand"), far_col = column("d_l_forearm__l_hand");
  const std::size_t sp_col = column("iso_sp"), m_col = column("iso_margin_l_hand");
  SafetyParams sp;
  for (int i = 0; i < kTicks; ++i) {
    const auto& row = ts[i + 1];
    // Sphere at the origin, capsule segment straight above it: centre distance = height.
    const double d = heightAt(i) - kSphere - kCapsule;
    EXPECT_NEAR(std::stod(row[d_col]), d, 1e-6) << i;
    EXPECT_EQ(row[far_col], "-1");  // no forearm shape: invalid
    // S_p = v_h (T_r + T_s) + v_r T_r + v_r T_s / 2 + 8 (d − 0.014) + Z_d + Z_r
    const double S_p = 1.6 * 0.4 + speedAt(i) * 0.1 + speedAt(i) * 0.15 + 8 * 0.026 + 0.045;
    EXPECT_NEAR(std::stod(row[sp_col]), S_p, 1e-6) << i;
    EXPECT_NEAR(std::stod(row[m_col]), d - S_p, 1e-6) << i;
    (void)sp;
  }
  // One contact, from the first touching period to the first free one.
  const auto ev = csv(dir / "events.csv");
  std::vector<std::string> physics;
  for (const auto& e : ev)
    if (e.size() >= 2 && e[1].rfind("physics_contact", 0) == 0)
      physics.push_back(e[0] + " " + e[1] + " " + (e.size() > 2 ? e[2] : ""));
  ASSERT_EQ(physics.size(), 2u);
  EXPECT_EQ(physics[0], "0.080000 physics_contact_start l_hand touches l_hand (0.0020 m deep)");
  EXPECT_EQ(physics[1], "0.140000 physics_contact_end l_hand");
  // timing.csv: the period's own numbers, in order.
  const auto tm = csv(dir / "timing.csv");
  ASSERT_EQ(tm.size(), static_cast<std::size_t>(kTicks));
  for (int i = 0; i < kTicks; ++i) {
    ASSERT_EQ(tm[i].size(), 5u);
    EXPECT_NEAR(std::stod(tm[i][0]), 0.02 * i, 1e-9);
    EXPECT_NEAR(std::stod(tm[i][1]), 1e-5 * i, 1e-12);
    EXPECT_NEAR(std::stod(tm[i][2]), 0.001 * i, 1e-12);
    EXPECT_NEAR(std::stod(tm[i][3]), 0.002 * i, 1e-12);
    EXPECT_NEAR(std::stod(tm[i][4]), 0.003 * i, 1e-12);
  }
}

TEST(Bookkeeping, TheWorkerThreadGivesTheBytesOfTheInlineBookkeeping) {
  const fs::path a = fs::path(testing::TempDir()) / "bookkeeping_a";
  const fs::path b = fs::path(testing::TempDir()) / "bookkeeping_b";
  record(a, false);
  record(b, true);
  for (const char* f : {"timeseries.csv", "events.csv", "timing.csv"}) {
    const std::string sa = slurp(a / f);
    EXPECT_FALSE(sa.empty()) << f;
    EXPECT_EQ(sa, slurp(b / f)) << f;
  }
}

}  // namespace
}  // namespace ppsbed::scenarios
