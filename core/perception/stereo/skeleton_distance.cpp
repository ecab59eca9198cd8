#include "core/perception/stereo/skeleton_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/perception/stereo/plausibility.hpp"

namespace ppsbed::core::stereo {

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distanceToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double edges = std::min(
      {distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, c, a)});
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (!(n2 > 1e-18)) return edges;
  // Barycentric coordinates of p's projection onto the plane: inside, the plane's distance
  // is the nearest; outside, the nearest point lies on an edge.
  const Eigen::Vector3d ap = p - a;
  const double u = (c - b).cross(p - b).dot(n) / n2, v = (a - c).cross(p - c).dot(n) / n2;
  const double w = 1.0 - u - v;
  if (u >= 0.0 && v >= 0.0 && w >= 0.0) return std::abs(ap.dot(n)) / std::sqrt(n2);
  return edges;
}

double distanceToSkeleton(const std::array<Eigen::Vector3d, kNumKeypoints>& k,
                          const Eigen::Vector3d& p) {
  using K = Keypoint;
  const auto at = [&](K key) -> const Eigen::Vector3d& { return k[static_cast<int>(key)]; };
  double d =
      std::min(distanceToTriangle(p, at(K::kLeftShoulder), at(K::kRightShoulder), at(K::kLeftHip)),
               distanceToTriangle(p, at(K::kRightShoulder), at(K::kRightHip), at(K::kLeftHip)));
  for (const LimbDef& limb : kLimbPriors)
    d = std::min(d, distanceToSegment(p, at(limb.a), at(limb.b)));
  return d;
}

}  // namespace ppsbed::core::stereo
