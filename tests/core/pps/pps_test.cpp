// updatePps on hand-made scenes: stimuli outside the field, several stimuli, modulation,
// the per-part aggregation (P_C, n_C, a_PPS, cause) against values computed by hand from
// the profile's formula, and no heap allocation in the update.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "core/pps/pps.hpp"

namespace pps = ppsbed::core::pps;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using ppsbed::core::Keypoint;
using ppsbed::core::kNumSkinParts;
using ppsbed::core::Obstacle;
using ppsbed::core::Obstacles;
using ppsbed::core::PpsReading;
using ppsbed::core::SkinPart;

// Counts heap allocations while `g_counting` is set (the whole test binary shares it).
static std::atomic<bool> g_counting{false};
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

const pps::ActivationProfile& profile() {
  static const pps::ActivationProfile p =
      pps::loadNamedProfile(pps::defaultPpsModelDir(), "hri2018");
  return p;
}

pps::Taxel taxel(int id, Vector3d p, Vector3d n) { return {id, p, n.normalized()}; }

// One taxel per part at the part frame's origin, normal +z.
pps::PpsModel singleTaxelModel() {
  pps::TaxelLayout l;
  for (auto& part : l.parts) part.push_back(taxel(0, Vector3d::Zero(), Vector3d::UnitZ()));
  return pps::makePpsModel(l, profile());
}

std::array<Isometry3d, kNumSkinParts> identityPoses() {
  std::array<Isometry3d, kNumSkinParts> X;
  X.fill(Isometry3d::Identity());
  return X;
}

// Hidden-away skin parts: translated 100 m so no obstacle of the test reaches them.
std::array<Isometry3d, kNumSkinParts> onlyLeftForearm(const Isometry3d& X_RS) {
  std::array<Isometry3d, kNumSkinParts> X;
  for (int s = 0; s < kNumSkinParts; ++s)
    X[s] = Isometry3d(Eigen::Translation3d(100.0 * (s + 1), 0, 0));
  X[0] = X_RS;
  return X;
}

Obstacle obstacle(Keypoint part, Vector3d p, double valence = 0.0, double radius = 0.035) {
  Obstacle o;
  o.part = part;
  o.p_R = p;
  o.valence = valence;
  o.radius = radius;
  return o;
}

}  // namespace

TEST(Pps, StimulusOutsideTheConeGivesZero) {
  const auto model = singleTaxelModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  // 70° off the normal as seen from the taxel, 0.2 m away: outside the 50° sector, whose
  // apex lies 0.0587 m behind the skin (so 60° from the taxel would still be inside).
  const double r = 0.2, angle = 70.0 * M_PI / 180.0;
  obs.items = {
      obstacle(Keypoint::kHead, Vector3d(r * std::sin(angle), 0, r * std::cos(angle)), 0.0, 0.0)};
  pps::updatePps(model, state, identityPoses(), obs, out);
  for (int s = 0; s < kNumSkinParts; ++s) {
    EXPECT_EQ(state.activation[s], 0.0);
    EXPECT_EQ(state.cause[s], -1);
    EXPECT_EQ(out.parts[s].a_pps, 0.0);
    EXPECT_FALSE(out.parts[s].active);
    EXPECT_EQ(out.parts[s].cause, -1);
  }
  // The same distance on the axis is inside and strongly active.
  obs.items[0].p_R = Vector3d(0, 0, r);
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_NEAR(state.activation[0], pps::parzenActivation(profile(), r), 1e-5);
  // Behind the skin (on the other side of the arm): nothing.
  obs.items[0].p_R = Vector3d(0, 0, -r);
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_EQ(state.activation[0], 0.0);
}

TEST(Pps, TwoStimuliGiveTheStronger) {
  const auto model = singleTaxelModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  // Near neutral obstacle vs a farther one with valence +1.
  obs.items = {obstacle(Keypoint::kLeftHand, Vector3d(0, 0, 0.035 + 0.20)),
               obstacle(Keypoint::kHead, Vector3d(0, 0, 0.035 + 0.25), 1.0)};
  const double a_hand = pps::parzenActivation(profile(), 0.20);
  const double a_head = 2.0 * pps::parzenActivation(profile(), 0.25);
  ASSERT_GT(a_head, a_hand);  // the scene is built so the farther one wins
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_NEAR(state.activation[0], a_head, 1e-5);
  EXPECT_NEAR(state.distance[0], 0.25, 1e-12);
  EXPECT_EQ(state.cause[0], 1);
  EXPECT_EQ(out.parts[0].cause, static_cast<int>(Keypoint::kHead));
  EXPECT_NEAR(out.parts[0].a_pps, a_head, 1e-5);
  // Swap the order: same answer (max does not depend on order).
  std::swap(obs.items[0], obs.items[1]);
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_NEAR(state.activation[0], a_head, 1e-5);
  EXPECT_EQ(state.cause[0], 0);
  // Neutral head: now the nearer hand wins.
  obs.items[0].valence = 0.0;
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_NEAR(state.activation[0], a_hand, 1e-5);
  EXPECT_EQ(out.parts[0].cause, static_cast<int>(Keypoint::kLeftHand));
}

TEST(Pps, ModulationBounds) {
  const auto model = singleTaxelModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  obs.items = {obstacle(Keypoint::kHead, Vector3d(0, 0, 0.035 + 0.1))};
  const double a = pps::parzenActivation(profile(), 0.1);
  for (double th : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    obs.items[0].valence = th;
    pps::updatePps(model, state, identityPoses(), obs, out);
    EXPECT_NEAR(state.activation[0], a * (1 + th), 2e-5) << th;
    EXPECT_GE(state.activation[0], 0.0);
    EXPECT_LE(state.activation[0], 2.0 * a + 2e-5);
  }
  obs.items[0].valence = -1.0;  // a fully "safe" stimulus never activates anything
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_EQ(out.parts[0].a_pps, 0.0);
  EXPECT_FALSE(out.parts[0].active);
}

// Three taxels on the left forearm, 1 m apart so each sees only its own obstacle, in a
// rotated and translated part frame. Activations 0.2 < a: two of them count.
TEST(Pps, AggregationOfAHandMadeExample) {
  pps::TaxelLayout l;
  l.parts[0] = {taxel(0, Vector3d(0, 0, 0), Vector3d(0, 0, 1)),
                taxel(1, Vector3d(1, 0, 0), Vector3d(1, 0, 0)),
                taxel(2, Vector3d(0, 1, 0), Vector3d(0, 1, 1))};
  for (int s = 1; s < kNumSkinParts; ++s)
    l.parts[s] = {taxel(0, Vector3d::Zero(), Vector3d::UnitZ())};
  const auto model = pps::makePpsModel(l, profile(), 0.2);
  pps::PpsState state(model);
  PpsReading out;

  Isometry3d X_RS = Isometry3d::Identity();
  X_RS.linear() = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_RS.translation() = Vector3d(-0.3, 0.2, 0.1);
  const double d[3] = {0.10, 0.15, 0.40};  // the last is below threshold
  const double th[3] = {0.0, 0.5, 0.0};
  Obstacles obs;
  obs.t = 1.25;
  const Keypoint kp[3] = {Keypoint::kRightElbow, Keypoint::kRightHand, Keypoint::kHead};
  for (int j = 0; j < 3; ++j) {
    const auto& t = l.parts[0][j];
    obs.items.push_back(obstacle(kp[j], X_RS * (t.p_LT + (d[j] + 0.035) * t.n_L), th[j]));
  }
  pps::updatePps(model, state, onlyLeftForearm(X_RS), obs, out);

  double a[3];
  for (int j = 0; j < 3; ++j) a[j] = pps::parzenActivation(profile(), d[j]) * (1 + th[j]);
  ASSERT_GT(a[0], 0.2);
  ASSERT_GT(a[1], 0.2);
  ASSERT_LT(a[2], 0.2);
  ASSERT_GT(a[1], a[0]);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(state.activation[j], a[j], 2e-5) << j;

  const Vector3d p_SC = (a[0] * l.parts[0][0].p_LT + a[1] * l.parts[0][1].p_LT) / (a[0] + a[1]);
  const Vector3d n_SC = (a[0] * l.parts[0][0].n_L + a[1] * l.parts[0][1].n_L).normalized();
  const auto& r = out.parts[0];
  EXPECT_EQ(out.t, 1.25);
  EXPECT_EQ(r.part, SkinPart::kLeftForearm);
  EXPECT_TRUE(r.active);
  EXPECT_NEAR(r.a_pps, a[1], 2e-5);
  EXPECT_EQ(r.cause, static_cast<int>(Keypoint::kRightHand));
  EXPECT_EQ(state.cause_obstacle[0], 1);
  EXPECT_LT((r.p_RC - X_RS * p_SC).norm(), 1e-4);
  EXPECT_LT((r.n_RC - X_RS.linear() * n_SC).norm(), 1e-4);
  EXPECT_NEAR(r.n_RC.norm(), 1.0, 1e-12);
  EXPECT_LT((state.p_SC[0] - p_SC).norm(), 1e-4);
  // The taxel poses in the root frame.
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT((state.p_RT[j] - X_RS * l.parts[0][j].p_LT).norm(), 1e-12);
    EXPECT_LT((state.n_RT[j] - X_RS.linear() * l.parts[0][j].n_L).norm(), 1e-12);
  }
  for (int s = 1; s < kNumSkinParts; ++s) {
    EXPECT_FALSE(out.parts[s].active);
    EXPECT_EQ(out.parts[s].a_pps, 0.0);
    EXPECT_EQ(out.parts[s].p_RC, Vector3d::Zero());
  }
}

TEST(Pps, BelowThresholdReportsMaxButIsInactive) {
  const auto model = singleTaxelModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  obs.items = {obstacle(Keypoint::kHead, Vector3d(0, 0, 0.035 + 0.40))};
  pps::updatePps(model, state, identityPoses(), obs, out);
  EXPECT_FALSE(out.parts[0].active);
  EXPECT_NEAR(out.parts[0].a_pps, pps::parzenActivation(profile(), 0.40), 1e-5);
  EXPECT_GT(out.parts[0].a_pps, 0.0);
  EXPECT_EQ(out.parts[0].cause, static_cast<int>(Keypoint::kHead));
  EXPECT_EQ(out.parts[0].n_RC, Vector3d::Zero());
}

TEST(Pps, OpposedNormalsFallBackToTheStrongestTaxel) {
  pps::TaxelLayout l;
  l.parts[0] = {taxel(0, Vector3d(0, 0, 0.01), Vector3d(0, 0, 1)),
                taxel(1, Vector3d(0, 0, -0.01), Vector3d(0, 0, -1))};
  for (int s = 1; s < kNumSkinParts; ++s)
    l.parts[s] = {taxel(0, Vector3d::Zero(), Vector3d::UnitZ())};
  const auto model = pps::makePpsModel(l, profile());
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;  // symmetric: one obstacle above, one below, same distance
  obs.items = {obstacle(Keypoint::kLeftHand, Vector3d(0, 0, 0.2)),
               obstacle(Keypoint::kRightHand, Vector3d(0, 0, -0.2))};
  pps::updatePps(model, state, onlyLeftForearm(Isometry3d::Identity()), obs, out);
  ASSERT_NEAR(state.activation[0], state.activation[1], 1e-12);
  EXPECT_TRUE(out.parts[0].active);
  EXPECT_NEAR(out.parts[0].n_RC.norm(), 1.0, 1e-12);  // never a zero or NaN normal
  EXPECT_EQ(out.parts[0].n_RC, Vector3d(0, 0, 1));    // tie → lower index
}

TEST(Pps, UpdateAllocatesNothingAndIsDeterministic) {
  const auto model = pps::loadPpsModel();
  pps::PpsState state(model);
  PpsReading out, again;
  Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k)
    obs.items.push_back(
        obstacle(static_cast<Keypoint>(k), Vector3d(0.02 * k, 0.01 * k, -0.1), -0.5 + k / 13.0));
  const auto X = identityPoses();
  g_allocations = 0;
  g_counting = true;
  pps::updatePps(model, state, X, obs, out);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  const std::vector<double> first = state.activation;
  pps::updatePps(model, state, X, obs, again);
  EXPECT_EQ(first, state.activation);
  for (int s = 0; s < kNumSkinParts; ++s) {
    EXPECT_EQ(out.parts[s].a_pps, again.parts[s].a_pps);
    EXPECT_EQ(out.parts[s].p_RC, again.parts[s].p_RC);
  }
  double total = 0;
  for (double a : first) total += a;
  EXPECT_GT(total, 0.0);  // the scene does reach some taxels
}
