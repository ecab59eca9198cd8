#pragma once
// True human–robot clearance: the minimum distance between every robot part and every
// human part, with witness points, from Bullet's convex distance queries (GJK, EPA for
// penetration; double-precision Bullet). Frame W, metres; negative distance = penetration.
//
// Robot geometry: the URDF <collision> boxes, cylinders and spheres of each link, and
// meshes as the convex hull of their vertices (a conservative stand-in for a non-convex
// mesh), read by sim/world's loadTriangleMesh within sim/import's checks. A mesh that cannot
// be read is a core::InputError naming it: a clearance without it would be too large.
// Links are grouped into RobotParts by name:
//   l_hand      : l_hand, l_wrist_*, l_palm, l_hand_*       (and r_ likewise)
//   l_forearm   : l_forearm*, l_elbow_*
//   l_upper_arm : l_upper_arm, l_shoulder_*
//   torso       : root_link, torso_*, chest
//   head        : head, neck_*, eyes_*, l_eye*, r_eye*
// Other links belong to no part. Human geometry: one capsule per core::HumanPart.
//
// update() allocates nothing: the shapes are built once; each call moves them and runs
// one GJK query per (robot shape, human capsule) pair, keeping the minimum per part pair.
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/kinematics/robot_model.hpp"
#include "sim/clearance/clearance_sample.hpp"
#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::clearance {

// One convex robot shape, hand-made (tests) or taken from a URDF collision element.
struct RobotShape {
  RobotPart part = RobotPart::kLeftHand;
  int link = 0;  // index into the link poses given to update()
  core::kinematics::GeometryType type = core::kinematics::GeometryType::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents; cylinder: (r, r, length)
                                                   // along z; sphere: (r, r, r)
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  std::vector<Eigen::Vector3d>
      hull;  // mesh: its vertices (scaled, shape frame); the query uses their convex hull
};

// The part a link belongs to by the naming rule above, or nullopt.
std::optional<RobotPart> robotPartOfLink(const std::string& link_name);

// Links assigned to parts by name (a robot profile's `parts`), before the naming rule.
using LinkParts = std::map<std::string, RobotPart>;

// The collision shapes of a robot model, grouped into parts: a link in `parts` belongs to
// that part, the others by the naming rule. Throws core::InputError for a mesh it cannot read.
std::vector<RobotShape> robotShapes(const core::kinematics::RobotModel& robot,
                                    const LinkParts& parts = {});

class ClearanceProbe {
 public:
  explicit ClearanceProbe(std::vector<RobotShape> shapes);
  explicit ClearanceProbe(const core::kinematics::RobotModel& robot, const LinkParts& parts = {});
  ~ClearanceProbe();
  ClearanceProbe(ClearanceProbe&&) noexcept;
  ClearanceProbe& operator=(ClearanceProbe&&) noexcept;

  // X_WL: pose in W of every link the shapes refer to (indexed by RobotShape::link; for a
  // RobotModel, by link index). human: the posed capsules. Fills samples() (t stamped).
  void update(double t, const std::vector<Eigen::Isometry3d>& X_WL,
              const std::array<human::Capsule, core::kNumHumanParts>& human);

  // kNumRobotParts × kNumHumanParts samples, robot-major: index = robot * 13 + human.
  const std::vector<ClearanceSample>& samples() const { return samples_; }
  const ClearanceSample& sample(RobotPart r, core::HumanPart h) const {
    return samples_[static_cast<int>(r) * core::kNumHumanParts + static_cast<int>(h)];
  }
  // The smallest distance over all pairs (invalid if the robot has no shape).
  const ClearanceSample& minimum() const { return samples_[min_index_]; }
  const std::vector<RobotShape>& shapes() const { return shapes_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<RobotShape> shapes_;
  std::vector<ClearanceSample> samples_;
  int min_index_ = 0;
};

// Distance between two shapes alone (one GJK/EPA query), witness points in W. For tests
// and tools; allocates the Bullet shapes on the stack.
struct PairDistance {
  double distance = 0.0;
  Eigen::Vector3d p_Wa = Eigen::Vector3d::Zero(), p_Wb = Eigen::Vector3d::Zero();
};
PairDistance shapeCapsuleDistance(const RobotShape& shape, const Eigen::Isometry3d& X_WL,
                                  const human::Capsule& capsule);
PairDistance capsuleCapsuleDistance(const human::Capsule& a, const human::Capsule& b);

}  // namespace ppsbed::sim::clearance
