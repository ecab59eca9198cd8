#include "sim/world/link_surface.hpp"

#include <cmath>

#include "sim/world/mesh_loader.hpp"

namespace ppsbed::sim::world {
namespace {
namespace kin = core::kinematics;
using Surface = core::pps::SurfaceMesh;

constexpr int kSides = 64;

// The triangle (a, b, c) of points given in the geometry frame G, counter-clockwise seen
// from outside; its normal at each corner.
void triangle(Surface& s, const Eigen::Isometry3d& X_LG, const Eigen::Vector3d& a,
              const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = X_LG.linear() * (b - a).cross(c - a).normalized();
  for (const Eigen::Vector3d* p : {&a, &b, &c}) {
    s.indices.push_back(static_cast<int>(s.vertices.size()));
    s.vertices.push_back(X_LG * *p);
    s.normals.push_back(n);
  }
}

void box(Surface& s, const Eigen::Isometry3d& X_LG, const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      // Face centre c, in-face axes u, v with u × v = sign · e_axis (outward).
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero(),
                      v = Eigen::Vector3d::Zero();
      c[axis] = sign * h[axis];
      u[i] = h[i];
      v[j] = sign * h[j];
      triangle(s, X_LG, c - u - v, c + u - v, c + u + v);
      triangle(s, X_LG, c - u - v, c + u + v, c - u + v);
    }
}

void cylinder(Surface& s, const Eigen::Isometry3d& X_LG, double r, double length) {
  const double h = length / 2;
  const Eigen::Vector3d top(0, 0, h), bottom(0, 0, -h);
  for (int k = 0; k < kSides; ++k) {
    const double a0 = 2 * M_PI * k / kSides, a1 = 2 * M_PI * (k + 1) / kSides;
    const Eigen::Vector3d p0(r * std::cos(a0), r * std::sin(a0), 0),
        p1(r * std::cos(a1), r * std::sin(a1), 0);
    triangle(s, X_LG, p0 + bottom, p1 + bottom, p1 + top);
    triangle(s, X_LG, p0 + bottom, p1 + top, p0 + top);
    triangle(s, X_LG, top, p0 + top, p1 + top);
    triangle(s, X_LG, bottom, p1 + bottom, p0 + bottom);
  }
}

void sphere(Surface& s, const Eigen::Isometry3d& X_LG, double r) {
  auto at = [r](int ring, int k) {
    const double theta = M_PI * ring / (kSides / 2), phi = 2 * M_PI * k / kSides;
    return Eigen::Vector3d(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                           r * std::cos(theta));
  };
  for (int ring = 0; ring < kSides / 2; ++ring)
    for (int k = 0; k < kSides; ++k) {
      if (ring > 0) triangle(s, X_LG, at(ring, k), at(ring + 1, k), at(ring, k + 1));
      if (ring + 1 < kSides / 2)
        triangle(s, X_LG, at(ring, k + 1), at(ring + 1, k), at(ring + 1, k + 1));
    }
}

void mesh(Surface& s, const kin::Geometry& g) {
  const TriangleMesh m = loadTriangleMesh(g.mesh_path, g.mesh_scale);
  const int base = static_cast<int>(s.vertices.size());
  for (const Eigen::Vector3d& v : m.vertices) s.vertices.push_back(g.X_LG * v);
  if (m.normals.size() == m.vertices.size())
    for (const Eigen::Vector3d& n : m.normals) s.normals.push_back(g.X_LG.linear() * n);
  for (std::uint32_t i : m.indices) s.indices.push_back(base + static_cast<int>(i));
}

}  // namespace

Surface linkSurface(const kin::Link& link, bool visual) {
  Surface s;
  for (const kin::Geometry& g : visual ? link.visuals : link.collisions) {
    switch (g.type) {
      case kin::GeometryType::kBox:
        box(s, g.X_LG, g.size);
        break;
      case kin::GeometryType::kCylinder:
        cylinder(s, g.X_LG, g.size.x(), g.size.z());
        break;
      case kin::GeometryType::kSphere:
        sphere(s, g.X_LG, g.size.x());
        break;
      case kin::GeometryType::kMesh:
        mesh(s, g);
        break;
    }
  }
  if (s.normals.size() != s.vertices.size()) s.normals.clear();  // a mesh without: winding
  return s;
}

}  // namespace ppsbed::sim::world
