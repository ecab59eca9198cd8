// Taxels spread on a surface (core/pps/surface_taxels.hpp) against the closed form of the
// surface they must lie on: an axis-aligned box of half extents h, whose surface is the set
// max_i |p_i| / h_i = 1 and whose outward normal there is ±e_i of the face.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/pps/surface_taxels.hpp"

namespace pps = ppsbed::core::pps;

namespace {
const Eigen::Vector3d kHalf(0.10, 0.05, 0.025);  // a 0.2 × 0.1 × 0.05 m box: 0.07 m²

// The box as 12 triangles, written corner by corner (counter-clockwise seen from outside);
// `flip` reverses the winding, `normals` adds the outward vertex normals.
pps::SurfaceMesh box(bool flip, bool normals) {
  pps::SurfaceMesh m;
  auto quad = [&](Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c, Eigen::Vector3d d,
                  Eigen::Vector3d n) {
    for (const auto& tri : {std::array{a, b, c}, std::array{a, c, d}}) {
      for (int k = 0; k < 3; ++k) {
        m.indices.push_back(static_cast<int>(m.vertices.size()));
        m.vertices.push_back(tri[flip ? 2 - k : k].cwiseProduct(kHalf));
        if (normals) m.normals.push_back(n);
      }
    }
  };
  using V = Eigen::Vector3d;
  quad(V(1, -1, -1), V(1, 1, -1), V(1, 1, 1), V(1, -1, 1), V(1, 0, 0));
  quad(V(-1, -1, -1), V(-1, -1, 1), V(-1, 1, 1), V(-1, 1, -1), V(-1, 0, 0));
  quad(V(-1, 1, -1), V(-1, 1, 1), V(1, 1, 1), V(1, 1, -1), V(0, 1, 0));
  quad(V(-1, -1, -1), V(1, -1, -1), V(1, -1, 1), V(-1, -1, 1), V(0, -1, 0));
  quad(V(-1, -1, 1), V(1, -1, 1), V(1, 1, 1), V(-1, 1, 1), V(0, 0, 1));
  quad(V(-1, -1, -1), V(-1, 1, -1), V(1, 1, -1), V(1, -1, -1), V(0, 0, -1));
  return m;
}

// The face a point of the box surface lies on (its axis, the sign) and how far it is from it.
int faceAxis(const Eigen::Vector3d& p) {
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(p[i]) / kHalf[i] > std::abs(p[axis]) / kHalf[axis]) axis = i;
  return axis;
}

void expectOnTheBox(const std::vector<pps::Taxel>& taxels, double normal_sign) {
  for (const pps::Taxel& t : taxels) {
    const int axis = faceAxis(t.p_LT);
    EXPECT_NEAR(std::abs(t.p_LT[axis]), kHalf[axis], 1e-12) << t.p_LT.transpose();
    EXPECT_LE((t.p_LT.cwiseAbs() - kHalf).maxCoeff(), 1e-12);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = normal_sign * (t.p_LT[axis] > 0 ? 1.0 : -1.0);
    EXPECT_LT((t.n_L - n).norm(), 1e-9) << t.p_LT.transpose() << " | " << t.n_L.transpose();
  }
}
}  // namespace

TEST(SurfaceTaxels, CountIsDensityTimesAreaAndEveryTaxelLiesOnTheSurfaceFacingOut) {
  pps::SpreadRequest r;
  r.density_per_m2 = 2000;
  const auto taxels = pps::spreadTaxels(box(false, false), r);
  EXPECT_EQ(taxels.size(), 140u);  // 2000 / m² × 0.07 m²
  expectOnTheBox(taxels, 1.0);
  for (std::size_t i = 0; i < taxels.size(); ++i) EXPECT_EQ(taxels[i].id, static_cast<int>(i));
}

// Even: no two taxels closer than half the spacing 1/√density, and no point of the surface
// (drawn here, independently) farther than 1.5 spacings from its nearest taxel.
TEST(SurfaceTaxels, TheSpreadIsEven) {
  pps::SpreadRequest r;
  r.density_per_m2 = 2000;
  const auto taxels = pps::spreadTaxels(box(false, false), r);
  const double spacing = 1.0 / std::sqrt(r.density_per_m2);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < taxels.size(); ++i)
    for (std::size_t j = i + 1; j < taxels.size(); ++j)
      closest = std::min(closest, (taxels[i].p_LT - taxels[j].p_LT).norm());
  EXPECT_GT(closest, 0.5 * spacing);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double farthest = 0.0;
  for (int k = 0; k < 3000; ++k) {
    Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const int axis = k % 3;  // a point on a face of each axis in turn
    p[axis] = p[axis] > 0 ? 1.0 : -1.0;
    p = p.cwiseProduct(kHalf);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : taxels) nearest = std::min(nearest, (t.p_LT - p).norm());
    farthest = std::max(farthest, nearest);
  }
  EXPECT_LT(farthest, 1.5 * spacing);
}

TEST(SurfaceTaxels, OnlyInsideTheRegionAndCountedOnItsArea) {
  pps::SpreadRequest r;
  r.density_per_m2 = 2000;
  r.region = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0.02), Eigen::Vector3d(1, 1, 1));
  const auto taxels = pps::spreadTaxels(box(false, false), r);
  // Inside: the top face (0.2 × 0.1) and a 5 mm band of the sides (perimeter 0.6 m): 0.023 m².
  EXPECT_NEAR(static_cast<double>(taxels.size()), 46.0, 3.0);
  for (const auto& t : taxels) EXPECT_TRUE(r.region->contains(t.p_LT)) << t.p_LT.transpose();
  expectOnTheBox(taxels, 1.0);
}

TEST(SurfaceTaxels, VertexNormalsTurnAReversedWindingOutwardWithoutThemWindingDecides) {
  pps::SpreadRequest r;
  r.density_per_m2 = 500;
  expectOnTheBox(pps::spreadTaxels(box(true, true), r), 1.0);
  expectOnTheBox(pps::spreadTaxels(box(true, false), r), -1.0);
}

TEST(SurfaceTaxels, CappedAtMaxAndTheSameOnEveryCall) {
  pps::SpreadRequest r;
  r.density_per_m2 = 1e5;
  r.max_taxels = 30;
  const auto a = pps::spreadTaxels(box(false, false), r),
             b = pps::spreadTaxels(box(false, false), r);
  ASSERT_EQ(a.size(), 30u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].p_LT, b[i].p_LT);
    EXPECT_EQ(a[i].n_L, b[i].n_L);
  }
}

TEST(SurfaceTaxelsBadInput, NoAreaOrNoSurfaceInTheRegionThrows) {
  pps::SpreadRequest r;
  EXPECT_THROW(pps::spreadTaxels(pps::SurfaceMesh{}, r), std::invalid_argument);
  r.region = Eigen::AlignedBox3d(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2));
  EXPECT_THROW(pps::spreadTaxels(box(false, false), r), std::invalid_argument);
}
