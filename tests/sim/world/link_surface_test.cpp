// A link's surface for taxels (sim/world/link_surface.hpp) against the geometry the URDF
// gives: a cylinder's facets on its radius, facing out; a mesh file's triangles, read here
// from the OBJ text itself, under the geometry's scale and origin; and taxels spread on that
// surface lying on those triangles.
#include "sim/world/link_surface.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <fstream>
#include <sstream>

#include "core/pps/surface_taxels.hpp"

namespace ppsbed::sim::world {
namespace {
namespace kin = core::kinematics;

Eigen::Isometry3d someOrigin() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
  return X;
}

// The triangles of an OBJ file ("v x y z", "vn x y z" and "f a//n b//n c//n" lines), scaled,
// in L, each with the sum of its corners' normals (the file's outward side).
struct ObjTriangle {
  std::array<Eigen::Vector3d, 3> p;
  Eigen::Vector3d n_file;
};
std::vector<ObjTriangle> objTriangles(const std::string& path, const Eigen::Vector3d& scale,
                                      const Eigen::Isometry3d& X_LG) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> v, vn;
  std::vector<ObjTriangle> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    Eigen::Vector3d a;
    if (tag == "v" && s >> a.x() >> a.y() >> a.z()) v.push_back(X_LG * a.cwiseProduct(scale));
    if (tag == "vn" && s >> a.x() >> a.y() >> a.z())
      vn.push_back(X_LG.linear() * a.cwiseQuotient(scale));  // normals take the inverse scale
    if (tag != "f") continue;
    ObjTriangle t{{}, Eigen::Vector3d::Zero()};
    for (auto& c : t.p) {
      std::string w;
      s >> w;
      c = v[std::stoul(w.substr(0, w.find('/'))) - 1];
      t.n_file += vn[std::stoul(w.substr(w.rfind('/') + 1)) - 1];
    }
    out.push_back(t);
  }
  return out;
}

// Whether p lies on the triangle (within tol of its plane, barycentric coordinates ≥ −tol).
bool onTriangle(const Eigen::Vector3d& p, const std::array<Eigen::Vector3d, 3>& t, double tol) {
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  if (std::abs((p - t[0]).dot(n.normalized())) > tol) return false;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& a = t[k];
    const Eigen::Vector3d& b = t[(k + 1) % 3];
    if ((b - a).cross(p - a).dot(n.normalized()) < -tol) return false;
  }
  return true;
}
}  // namespace

TEST(LinkSurface, ACylinderIsFacetsOnItsRadiusFacingOut) {
  kin::Link link;
  kin::Geometry g;
  g.type = kin::GeometryType::kCylinder;
  g.size = Eigen::Vector3d(0.03, 0.03, 0.12);
  g.X_LG = someOrigin();
  link.collisions.push_back(g);
  const core::pps::SurfaceMesh s = linkSurface(link, false);
  ASSERT_EQ(s.normals.size(), s.vertices.size());
  ASSERT_FALSE(s.indices.empty());
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const Eigen::Vector3d p = g.X_LG.inverse() * s.vertices[i];
    EXPECT_LE(std::abs(p.z()), 0.06 + 1e-12);
    const bool cap = std::abs(std::abs(p.z()) - 0.06) < 1e-12;
    if (!cap) {
      EXPECT_NEAR(p.head<2>().norm(), 0.03, 1e-12);
    }
  }
  for (std::size_t t = 0; t < s.indices.size(); t += 3) {  // each facet faces away from the axis
    const Eigen::Vector3d c =
        g.X_LG.inverse() *
        ((s.vertices[s.indices[t]] + s.vertices[s.indices[t + 1]] + s.vertices[s.indices[t + 2]]) /
         3.0);
    const Eigen::Vector3d n = g.X_LG.linear().transpose() * s.normals[s.indices[t]];
    const Eigen::Vector3d out =
        std::abs(n.z()) > 0.5 ? Eigen::Vector3d(0, 0, c.z()) : Eigen::Vector3d(c.x(), c.y(), 0);
    EXPECT_GT(n.dot(out), 0.0);
  }
  EXPECT_TRUE(linkSurface(link, true).vertices.empty());  // no <visual>
}

TEST(LinkSurface, TaxelsSpreadOnAMeshLieOnItsTrianglesAndFaceOut) {
  kin::Link link;
  kin::Geometry g;
  g.type = kin::GeometryType::kMesh;
  g.mesh_path = std::string(PPSBED_SOURCE_DIR) + "/models/icub/meshes/l_hand.obj";
  g.mesh_scale = Eigen::Vector3d(2.0, 1.0, 1.5);
  g.X_LG = someOrigin();
  link.visuals.push_back(g);
  const auto triangles = objTriangles(g.mesh_path, g.mesh_scale, g.X_LG);
  ASSERT_GE(triangles.size(), 12u);
  core::pps::SpreadRequest r;
  r.density_per_m2 = 3000;
  const auto taxels = core::pps::spreadTaxels(linkSurface(link, true), r);
  ASSERT_GE(taxels.size(), 20u);
  for (const auto& t : taxels) {
    int on = -1;
    for (std::size_t k = 0; k < triangles.size() && on < 0; ++k)
      if (onTriangle(t.p_LT, triangles[k].p, 1e-7)) on = static_cast<int>(k);
    ASSERT_GE(on, 0) << t.p_LT.transpose();  // 0.1 µm: assimp reads the file in float
    const auto& tri = triangles[static_cast<std::size_t>(on)];
    const Eigen::Vector3d n = (tri.p[1] - tri.p[0]).cross(tri.p[2] - tri.p[0]).normalized();
    EXPECT_GT(std::abs(t.n_L.dot(n)), 1.0 - 1e-6);
    EXPECT_GT(t.n_L.dot(tri.n_file), 0.0) << t.p_LT.transpose();  // the file's outward side
  }
}

}  // namespace ppsbed::sim::world
