#include "core/pps/surface_taxels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace ppsbed::core::pps {
namespace {

struct Candidate {
  Eigen::Vector3d p;
  int triangle = 0;
};

// A uniform double in [0, 1) from the generator's bits (std::uniform_real_distribution's
// result is implementation-defined; this is not).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::Vector3d corner(const SurfaceMesh& m, int t, int k) {
  return m.vertices[static_cast<std::size_t>(m.indices[3 * t + k])];
}

// Draws `count` points uniformly by area; keeps those inside the region.
std::vector<Candidate> drawCandidates(const SurfaceMesh& m, const std::vector<double>& cumulative,
                                      int count, const SpreadRequest& r) {
  std::mt19937_64 rng(0x70707362656420ull);  // fixed: the same taxels on every run
  std::vector<Candidate> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double at = unit(rng) * cumulative.back();
    const int t = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), at) -
                                   cumulative.begin());
    const int tri = std::min(t, static_cast<int>(cumulative.size()) - 1);
    const double s = std::sqrt(unit(rng)), u = unit(rng);  // uniform in the triangle
    const Eigen::Vector3d p =
        (1 - s) * corner(m, tri, 0) + s * (1 - u) * corner(m, tri, 1) + s * u * corner(m, tri, 2);
    if (!r.region || r.region->contains(p)) out.push_back({p, tri});
  }
  return out;
}

// Farthest-point sampling: `n` candidates, evenly spread.
std::vector<int> farthestPoints(const std::vector<Candidate>& c, int n) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Candidate& k : c) centre += k.p;
  centre /= static_cast<double>(c.size());
  std::vector<double> gap(c.size(), std::numeric_limits<double>::infinity());
  std::vector<int> chosen;
  int next = 0;
  for (std::size_t i = 1; i < c.size(); ++i)
    if ((c[i].p - centre).squaredNorm() < (c[next].p - centre).squaredNorm())
      next = static_cast<int>(i);
  while (static_cast<int>(chosen.size()) < n) {
    chosen.push_back(next);
    int far = next;
    for (std::size_t i = 0; i < c.size(); ++i) {
      gap[i] = std::min(gap[i], (c[i].p - c[next].p).squaredNorm());
      if (gap[i] > gap[far]) far = static_cast<int>(i);
    }
    if (gap[far] == 0.0) break;  // fewer distinct points than asked
    next = far;
  }
  return chosen;
}

Eigen::Vector3d outwardNormal(const SurfaceMesh& m, int t) {
  const Eigen::Vector3d a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
  Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  if (!m.normals.empty()) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) v += m.normals[static_cast<std::size_t>(m.indices[3 * t + k])];
    if (v.dot(n) < 0) n = -n;
  }
  return n;
}

}  // namespace

std::vector<Taxel> spreadTaxels(const SurfaceMesh& m, const SpreadRequest& r) {
  std::vector<double> cumulative;
  double area = 0.0;
  for (std::size_t t = 0; 3 * t + 2 < m.indices.size(); ++t) {
    const int i = static_cast<int>(t);
    area +=
        0.5 * (corner(m, i, 1) - corner(m, i, 0)).cross(corner(m, i, 2) - corner(m, i, 0)).norm();
    cumulative.push_back(area);
  }
  if (!(area > 0.0)) throw std::invalid_argument("the surface has no area");
  // Enough candidates that the spread is even (≥ 20 per taxel), bounded in time.
  const int wanted =
      std::clamp(static_cast<int>(std::lround(r.density_per_m2 * area)), 1, r.max_taxels);
  const int draws = std::clamp(40 * wanted, 4000, 200000);
  const std::vector<Candidate> c = drawCandidates(m, cumulative, draws, r);
  if (c.empty()) throw std::invalid_argument("no part of the surface lies inside the region");
  const double inside = area * static_cast<double>(c.size()) / draws;
  const int n =
      std::clamp(static_cast<int>(std::lround(r.density_per_m2 * inside)), 1, r.max_taxels);
  std::vector<Taxel> out;
  for (int i : farthestPoints(c, n)) {
    Taxel t;
    t.id = static_cast<int>(out.size());
    t.p_LT = c[static_cast<std::size_t>(i)].p;
    t.n_L = outwardNormal(m, c[static_cast<std::size_t>(i)].triangle);
    out.push_back(t);
  }
  return out;
}

}  // namespace ppsbed::core::pps
