#include "sim/clearance/clearance.hpp"

#include <btBulletCollisionCommon.h>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/world/mesh_loader.hpp"

namespace ppsbed::sim::clearance {
namespace {

using core::kinematics::GeometryType;

bool startsWith(const std::string& s, std::string_view p) { return s.rfind(p, 0) == 0; }

btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.rotation();
  const Eigen::Vector3d p = X.translation();
  return btTransform(
      btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      btVector3(p.x(), p.y(), p.z()));
}

Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// A capsule [a, b] as Bullet sees it: a segment along z of the shape frame, centred.
btTransform capsuleFrame(const human::Capsule& c, double& length) {
  const Eigen::Vector3d d = c.p_Wb - c.p_Wa;
  length = d.norm();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (length > 1e-12) q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = 0.5 * (c.p_Wa + c.p_Wb);
  return toBt(X);
}

// Builds the Bullet shape of a robot shape. Boxes and cylinders get a zero collision margin
// so that their corners and rims are sharp (Bullet otherwise rounds them by the margin).
std::unique_ptr<btConvexShape> makeShape(const RobotShape& s) {
  switch (s.type) {
    case GeometryType::kBox: {
      auto b = std::make_unique<btBoxShape>(
          btVector3(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5 * s.size.z()));
      b->setMargin(0.0);
      return b;
    }
    case GeometryType::kCylinder: {
      auto c =
          std::make_unique<btCylinderShapeZ>(btVector3(s.size.x(), s.size.x(), 0.5 * s.size.z()));
      c->setMargin(0.0);
      return c;
    }
    case GeometryType::kSphere:
      return std::make_unique<btSphereShape>(s.size.x());
    case GeometryType::kMesh: {
      if (s.hull.empty()) break;
      auto h = std::make_unique<btConvexHullShape>();
      for (const auto& p : s.hull) h->addPoint(btVector3(p.x(), p.y(), p.z()), false);
      h->recalcLocalAabb();
      h->setMargin(0.0);
      return h;
    }
  }
  throw std::invalid_argument("clearance: a mesh collision shape without vertices");
}

// One GJK (+ EPA when the cores overlap) query. Witness points in W.
PairDistance query(const btConvexShape& a, const btTransform& X_Wa, const btConvexShape& b,
                   const btTransform& X_Wb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput in;
  in.m_transformA = X_Wa;
  in.m_transformB = X_Wb;
  in.m_maximumDistanceSquared = BT_LARGE_FLOAT;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  PairDistance r;
  if (!out.m_hasResult) {
    r.distance = std::numeric_limits<double>::infinity();
    return r;
  }
  r.distance = out.m_distance;
  r.p_Wb = toEigen(out.m_pointInWorld);
  r.p_Wa = toEigen(out.m_pointInWorld + out.m_normalOnBInWorld * out.m_distance);
  return r;
}

}  // namespace

std::optional<RobotPart> robotPartFromName(std::string_view name) {
  for (int i = 0; i < kNumRobotParts; ++i)
    if (kRobotPartNames[i] == name) return static_cast<RobotPart>(i);
  return std::nullopt;
}

std::optional<RobotPart> robotPartOfLink(const std::string& n) {
  if (startsWith(n, "l_eye") || startsWith(n, "r_eye") || startsWith(n, "eyes") ||
      startsWith(n, "neck") || n == "head")
    return RobotPart::kHead;
  if (n == "root_link" || startsWith(n, "torso") || n == "chest") return RobotPart::kTorso;
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == 0 ? "l_" : "r_";
    const int o = side == 0 ? 0 : 3;
    if (startsWith(n, p + "hand") || startsWith(n, p + "wrist") || startsWith(n, p + "palm"))
      return static_cast<RobotPart>(o + 0);
    if (startsWith(n, p + "forearm") || startsWith(n, p + "elbow"))
      return static_cast<RobotPart>(o + 1);
    if (startsWith(n, p + "upper_arm") || startsWith(n, p + "shoulder"))
      return static_cast<RobotPart>(o + 2);
  }
  return std::nullopt;
}

std::vector<RobotShape> robotShapes(const core::kinematics::RobotModel& robot,
                                    const LinkParts& parts) {
  std::vector<RobotShape> shapes;
  for (int l = 0; l < static_cast<int>(robot.links.size()); ++l) {
    const auto listed = parts.find(robot.links[l].name);
    const auto part = listed != parts.end() ? listed->second : robotPartOfLink(robot.links[l].name);
    if (!part) continue;
    for (const auto& g : robot.links[l].collisions) {
      RobotShape s{*part, l, g.type, g.size, g.X_LG, {}};
      // The mesh as the world reads it for its collisions (sim/import's checks; throws
      // core::InputError naming an unreadable file): its vertices bound the convex hull.
      if (g.type == GeometryType::kMesh)
        s.hull = world::loadTriangleMesh(g.mesh_path, g.mesh_scale).vertices;
      shapes.push_back(std::move(s));
    }
  }
  return shapes;
}

struct ClearanceProbe::Impl {
  std::vector<std::unique_ptr<btConvexShape>> robot;
  std::vector<btTransform> X_LG;
};

ClearanceProbe::ClearanceProbe(std::vector<RobotShape> shapes)
    : impl_(std::make_unique<Impl>()), shapes_(std::move(shapes)) {
  for (const auto& s : shapes_) {
    impl_->robot.push_back(makeShape(s));
    impl_->X_LG.push_back(toBt(s.X_LG));
  }
  samples_.resize(kNumRobotParts * core::kNumHumanParts);
  for (int r = 0; r < kNumRobotParts; ++r)
    for (int h = 0; h < core::kNumHumanParts; ++h) {
      auto& s = samples_[r * core::kNumHumanParts + h];
      s.robot = static_cast<RobotPart>(r);
      s.human = static_cast<core::HumanPart>(h);
      s.distance = std::numeric_limits<double>::infinity();
    }
}

ClearanceProbe::ClearanceProbe(const core::kinematics::RobotModel& robot, const LinkParts& parts)
    : ClearanceProbe(robotShapes(robot, parts)) {}

ClearanceProbe::~ClearanceProbe() = default;
ClearanceProbe::ClearanceProbe(ClearanceProbe&&) noexcept = default;
ClearanceProbe& ClearanceProbe::operator=(ClearanceProbe&&) noexcept = default;

void ClearanceProbe::update(double t, const std::vector<Eigen::Isometry3d>& X_WL,
                            const std::array<human::Capsule, core::kNumHumanParts>& human) {
  for (auto& s : samples_) {
    s.t = t;
    s.valid = false;
    s.distance = std::numeric_limits<double>::infinity();
  }
  // Human capsules: built on the stack (no heap), once per update.
  std::array<btCapsuleShapeZ*, core::kNumHumanParts> caps{};
  alignas(btCapsuleShapeZ) unsigned char storage[core::kNumHumanParts][sizeof(btCapsuleShapeZ)];
  std::array<btTransform, core::kNumHumanParts> X_WC;
  for (int h = 0; h < core::kNumHumanParts; ++h) {
    double length = 0.0;
    X_WC[h] = capsuleFrame(human[h], length);
    caps[h] = new (storage[h]) btCapsuleShapeZ(human[h].radius, length);
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const int link = shapes_[i].link;
    if (link < 0 || link >= static_cast<int>(X_WL.size()))
      throw std::out_of_range("ClearanceProbe::update: no pose for link " + std::to_string(link));
    const btTransform X_WG = toBt(X_WL[link]) * impl_->X_LG[i];
    const int r = static_cast<int>(shapes_[i].part);
    for (int h = 0; h < core::kNumHumanParts; ++h) {
      const PairDistance d = query(*impl_->robot[i], X_WG, *caps[h], X_WC[h]);
      auto& s = samples_[r * core::kNumHumanParts + h];
      if (!s.valid || d.distance < s.distance) {
        s.valid = std::isfinite(d.distance);
        s.distance = d.distance;
        s.p_W_robot = d.p_Wa;
        s.p_W_human = d.p_Wb;
      }
    }
  }
  for (auto* c : caps) c->~btCapsuleShapeZ();
  min_index_ = 0;
  for (int k = 0; k < static_cast<int>(samples_.size()); ++k)
    if (samples_[k].valid &&
        (!samples_[min_index_].valid || samples_[k].distance < samples_[min_index_].distance))
      min_index_ = k;
}

PairDistance shapeCapsuleDistance(const RobotShape& shape, const Eigen::Isometry3d& X_WL,
                                  const human::Capsule& capsule) {
  const auto s = makeShape(shape);
  double length = 0.0;
  const btTransform X_WC = capsuleFrame(capsule, length);
  btCapsuleShapeZ c(capsule.radius, length);
  return query(*s, toBt(X_WL) * toBt(shape.X_LG), c, X_WC);
}

PairDistance capsuleCapsuleDistance(const human::Capsule& a, const human::Capsule& b) {
  double la = 0.0, lb = 0.0;
  const btTransform Xa = capsuleFrame(a, la), Xb = capsuleFrame(b, lb);
  btCapsuleShapeZ ca(a.radius, la), cb(b.radius, lb);
  return query(ca, Xa, cb, Xb);
}

}  // namespace ppsbed::sim::clearance
