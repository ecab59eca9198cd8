// The control step allocates nothing: a counting global operator new for this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/control/controller.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace ppsbed::core::control {
namespace {

long countAllocations(ReachingController& c, const PpsReading& pps, int steps, double& t) {
  const Eigen::VectorXd q = c.commandedPositions();  // allocated before counting starts
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < steps; ++i) {
    t += 0.02;
    c.step(t, q, pps);
  }
  g_counting = false;
  return g_allocations.load();
}

TEST(ControllerAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);  // the counter works, so a zero below means something
}

TEST(ControllerAllocation, StepAllocatesNothing) {
  for (const bool torso : {false, true}) {
    for (const FilterMode mode : {FilterMode::kTarget, FilterMode::kVelocity}) {
      ControllerParams p;
      p.use_torso = torso;
      p.filter = mode;
      ReachingController c(testing::icub(), p);
      Eigen::VectorXd q0 = Eigen::VectorXd::Zero(kChainJoints);
      q0[3] = -0.5;
      q0[4] = 0.6;
      q0[6] = 1.2;
      double t = 0.0;
      c.reset(t, q0);
      c.setTarget(t, Eigen::Vector3d(-0.3, -0.15, 0.1));
      PpsReading pps;
      for (int i = 0; i < kNumSkinParts; ++i) pps.parts[i].part = static_cast<SkinPart>(i);
      EXPECT_EQ(countAllocations(c, pps, 50, t), 0);
      // With both control points acting, and with a non-finite input.
      const Eigen::Vector3d p_RE = c.handPose(q0).translation();
      pps.parts[0].a_pps = 0.9;
      pps.parts[0].p_RC = p_RE + Eigen::Vector3d(0, 0, 0.08);
      pps.parts[0].n_RC = Eigen::Vector3d::UnitX();
      pps.parts[1].a_pps = 0.5;
      pps.parts[1].p_RC = p_RE;
      pps.parts[1].n_RC = Eigen::Vector3d::UnitZ();
      EXPECT_EQ(countAllocations(c, pps, 50, t), 0);
      pps.parts[1].n_RC.x() = std::nan("");
      EXPECT_EQ(countAllocations(c, pps, 5, t), 0);
    }
  }
}

}  // namespace
}  // namespace ppsbed::core::control
