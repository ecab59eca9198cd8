// The per-tick path allocates nothing after setup: motion → pose → skinning, colliders,
// keypoints → clearance queries. Counts calls of the global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/kinematics/robot_model.hpp"
#include "sim/clearance/clearance.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"

// Our operator new/delete pair malloc/free; GCC cannot see that through inlining.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace ppsbed::sim::clearance {
namespace {

TEST(NoAllocation, TickAllocatesNothing) {
  const auto robot = core::kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                                    "/models/icub/icub_upper_body.urdf");
  ClearanceProbe probe(robot);
  std::vector<Eigen::Isometry3d> X_RL, X_WL;
  core::kinematics::linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
  for (const auto& X : X_RL) X_WL.push_back(human::defaultX_WR() * X);
  human::Mannequin m = human::Mannequin::procedural(1.75);
  const auto schema = core::config::Map({{"human", human::humanSchema()}});
  const YAML::Node h = core::config::resolve(*schema, YAML::Load(R"(
human:
  position: [-0.6, 0, 0]
  keyframes:
    - {t: 0, joints_deg: {r_elbow_flexion: 10}}
    - {t: 2, joints_deg: {r_elbow_flexion: 80, spine_flexion: 10}}
  pelvis:
    - {t: 0}
    - {t: 3, offset: [0.1, 0, 0]}
  targets:
    - {part: l_hand, frame: root, p: [-0.3, 0.15, 0.4], t_arrive: 2.0, hold: 1.0}
    - {part: head, frame: root, p: [-0.4, 0.0, 0.8], t_arrive: 2.5, hold: 0.5}
)"),
                                             "test")["human"];
  const auto motion = human::makeMotion(h, m.skeleton(), "test", "", human::defaultX_WR());
  human::HumanPose pose;
  human::MotionStatus st;
  motion->poseAt(0.0, pose, &st);  // warm-up
  m.setPose(pose);
  probe.update(0.0, X_WL, m.capsules_W());
  const long before = g_allocations.load();
  ASSERT_GT(before, 0);  // the counter sees the setup's allocations
  for (double t = 0; t < 5.0; t += 0.02) {
    motion->poseAt(t, pose, &st);
    m.setPose(pose);
    probe.update(t, X_WL, m.capsules_W());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(probe.minimum().valid);
}

}  // namespace
}  // namespace ppsbed::sim::clearance
