// Approach episodes on hand-made control periods: when an episode starts and ends, its onset,
// and the switches of its own part's bounds (not the other control point's).
#include "scenarios/episodes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ppsbed::scenarios {
namespace {
using core::Keypoint;
using core::SkinPart;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One joint, nominal bounds ±0.4; `hand_hi` / `forearm_lo`: each control point's own
// reshaped bound (NaN: that point does not act this period).
core::control::ControlStep step(double t, double hand_hi, double forearm_lo) {
  core::control::ControlStep c;
  c.t = t;
  c.num_vars = 1;
  c.vel_nominal_lo = c.vel_adapted_lo = core::control::VecN::Constant(1, -0.4);
  c.vel_nominal_hi = c.vel_adapted_hi = core::control::VecN::Constant(1, 0.4);
  auto add = [&](SkinPart part, double lo, double hi) {
    const int k = c.num_control_points++;
    c.control_point_part[k] = part;
    c.point_lo[k] = core::control::VecN::Constant(1, lo);
    c.point_hi[k] = core::control::VecN::Constant(1, hi);
    c.vel_adapted_lo = c.vel_adapted_lo.cwiseMax(c.point_lo[k]);
    c.vel_adapted_hi = c.vel_adapted_hi.cwiseMin(c.point_hi[k]);
  };
  if (!std::isnan(hand_hi)) add(SkinPart::kLeftHand, -0.4, hand_hi);
  if (!std::isnan(forearm_lo)) add(SkinPart::kLeftForearm, forearm_lo, 0.4);
  return c;
}

// The head seen by both parts from t = 0.1 on at paper distance d, activation a.
core::PpsReading seen(double d, double a) {
  core::PpsReading r;
  for (SkinPart p : {SkinPart::kLeftHand, SkinPart::kLeftForearm}) {
    auto& part = r.parts[static_cast<int>(p)];
    part.part = p;
    part.d_keypoint.fill(kNaN);
    part.d_keypoint[static_cast<int>(Keypoint::kHead)] = d;
    part.a_keypoint[static_cast<int>(Keypoint::kHead)] = a;
    part.a_pps = a;
    part.cause = static_cast<int>(Keypoint::kHead);
  }
  return r;
}

TEST(Episodes, EachPartCountsOnlyItsOwnBoundsSwitches) {
  EpisodeTracker tracker({SkinPart::kLeftForearm, SkinPart::kLeftHand}, 0.2, 0.2);
  auto clearance = [](SkinPart, Keypoint) { return 0.3; };
  int onsets = 0;
  auto onset = [&](const Episode&) { ++onsets; };
  double t = 0.0;
  auto run = [&](int periods, double d, double a, double hand_hi, double forearm_lo) {
    for (int i = 0; i < periods; ++i, t += 0.02)
      tracker.update(t, seen(d, a), step(t, hand_hi, forearm_lo), clearance, onset);
  };
  run(5, 0.35, 0.1, kNaN, kNaN);  // seen, below the threshold: no bound moves
  // The hand's upper bound goes on (moved 100 % of 0.4), off, on, off; the forearm's lower
  // bound goes on once and stays. A 5 % wobble of the hand's bound is not a switch.
  run(5, 0.25, 0.3, 0.0, -0.2);
  run(5, 0.25, 0.3, 0.38, -0.2);  // moved 5 %: stays on (off only below 2 %)
  run(5, 0.25, 0.3, 0.4, -0.2);   // off
  run(5, 0.25, 0.3, 0.0, -0.2);   // on
  run(5, 0.25, 0.3, 0.4, -0.2);   // off
  const std::vector<Episode> e = tracker.finish();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(onsets, 2);
  for (const Episode& ep : e) {
    EXPECT_EQ(ep.human, Keypoint::kHead);
    EXPECT_NEAR(ep.t_enter, 0.0, 1e-12);
    EXPECT_NEAR(ep.onset_time, 0.10, 1e-12);
    EXPECT_DOUBLE_EQ(ep.onset_pps_d, 0.25);
    EXPECT_DOUBLE_EQ(ep.min_pps_d, 0.25);
    if (ep.robot == SkinPart::kLeftHand)
      EXPECT_EQ(ep.switches, 4) << "on, off, on, off";
    else
      EXPECT_EQ(ep.switches, 1) << "the forearm's bound went on once; the hand's are not its";
  }
}

TEST(Episodes, AnEpisodeEndsWhenNoFieldHasSeenThePartForTheLeaveTime) {
  EpisodeTracker tracker({SkinPart::kLeftHand}, 0.2, 0.1);
  auto clearance = [](SkinPart, Keypoint) { return 0.3; };
  auto none = [](const Episode&) {};
  core::PpsReading gone = seen(kNaN, 0.0);
  double t = 0.0;
  for (int i = 0; i < 3; ++i, t += 0.02)
    tracker.update(t, seen(0.3, 0.1), step(t, kNaN, kNaN), clearance, none);
  for (int i = 0; i < 3; ++i, t += 0.02)
    tracker.update(t, gone, step(t, kNaN, kNaN), clearance, none);  // 0.06 s: same episode
  for (int i = 0; i < 3; ++i, t += 0.02)
    tracker.update(t, seen(0.3, 0.1), step(t, kNaN, kNaN), clearance, none);
  for (int i = 0; i < 8; ++i, t += 0.02)
    tracker.update(t, gone, step(t, kNaN, kNaN), clearance, none);  // 0.16 s: ends
  for (int i = 0; i < 3; ++i, t += 0.02)
    tracker.update(t, seen(0.3, 0.1), step(t, kNaN, kNaN), clearance, none);
  const std::vector<Episode> e = tracker.finish();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0].t_leave, 0.16, 1e-12);
  EXPECT_NEAR(e[1].t_enter, 0.34, 1e-12);
  EXPECT_FALSE(e[0].onset);
}

}  // namespace
}  // namespace ppsbed::scenarios
