#include "sim/render/environment.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>

#include "sim/render/labels.hpp"
#include "sim/render/mesh.hpp"
#include "sim/render/texture.hpp"

namespace ppsbed::sim::render {
namespace {

// Outward normals of a closed primitive agree with the triangles' winding (CCW from outside).
void expectWindingMatchesNormals(const TriangleMesh& m) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3f a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                          c = m.positions[m.indices[t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    const Eigen::Vector3f avg =
        m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
    ASSERT_GT(n.dot(avg), 0.0f) << "triangle " << t / 3;
  }
}

TEST(Mesh, PrimitivesAreClosedWithOutwardWinding) {
  expectWindingMatchesNormals(makeBox({0.2f, 0.3f, 0.5f}));
  expectWindingMatchesNormals(makeCylinder(0.1f, 0.4f, 16));
  expectWindingMatchesNormals(makeSphere(0.3f, 16, 8));
  // A sphere's vertices lie on the sphere; a box's extents are its size.
  for (const auto& p : makeSphere(0.3f).positions) EXPECT_NEAR(p.norm(), 0.3f, 1e-6f);
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();
  for (const auto& p : makeBox({0.2f, 0.3f, 0.5f}).positions) hi = hi.cwiseMax(p);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(0.1f, 0.15f, 0.25f)));
}

TEST(Environment, RoomSurfacesFaceInwardsAndTheTableStandsOnTheFloor) {
  const EnvironmentParams p;
  const auto pieces = makeEnvironment(p);
  int floors = 0, walls = 0, tables = 0, ceilings = 0;
  const Eigen::Vector3f inside(-0.5f, 0.0f, 1.0f);
  for (const auto& piece : pieces) {
    if (piece.label == kLabelTable) {
      ++tables;
      float top = -1, bottom = 10;
      for (const auto& v : piece.mesh.positions) {
        top = std::max(top, v.z());
        bottom = std::min(bottom, v.z());
      }
      EXPECT_NEAR(top, p.table_height, 1e-6);
      EXPECT_NEAR(bottom, 0.0, 1e-6);
      continue;
    }
    floors += piece.label == kLabelFloor;
    walls += piece.label == kLabelWall;
    ceilings += piece.label == kLabelCeiling;
    for (std::size_t i = 0; i < piece.mesh.positions.size(); ++i) {
      EXPECT_GT(piece.mesh.normals[i].dot(inside - piece.mesh.positions[i]), 0.0f);
    }
    expectWindingMatchesNormals(piece.mesh);
  }
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(walls, 4);
  EXPECT_EQ(ceilings, 1);
  EXPECT_EQ(tables, 1);
}

TEST(Environment, ImpossibleRoomsAreRejectedByField) {
  EnvironmentParams p;
  p.x_back_wall = 0.0;
  EXPECT_THROW(makeEnvironment(p), std::invalid_argument);
  p = {};
  p.table_centre_xy = {-5.0, 0.0};
  try {
    makeEnvironment(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("table"), std::string::npos);
  }
}

TEST(Texture, DeterministicTiledAndFeatureRich) {
  for (TextureKind kind :
       {TextureKind::kFloorTiles, TextureKind::kWall, TextureKind::kWood, TextureKind::kCeiling}) {
    const cv::Mat a = generateTexture(kind, 64, 5), b = generateTexture(kind, 64, 5);
    ASSERT_EQ(std::memcmp(a.data, b.data, a.total() * a.elemSize()), 0);
    cv::Scalar mean, stddev;
    cv::meanStdDev(a, mean, stddev);
    EXPECT_GT(stddev[1], 4.0) << static_cast<int>(kind);
  }
  const cv::Mat a = generateTexture(TextureKind::kWall, 64, 5),
                c = generateTexture(TextureKind::kWall, 64, 6);
  EXPECT_NE(std::memcmp(a.data, c.data, a.total() * a.elemSize()), 0);
  // Cached copies equal fresh ones.
  const cv::Mat cached = makeTexture(TextureKind::kWood, 64, 5);
  const cv::Mat fresh = generateTexture(TextureKind::kWood, 64, 5);
  EXPECT_EQ(std::memcmp(cached.data, fresh.data, fresh.total() * fresh.elemSize()), 0);
  EXPECT_THROW(makeTexture(TextureKind::kWall, 100, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ppsbed::sim::render
