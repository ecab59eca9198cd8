#pragma once
// Taxels spread evenly on a surface: a robot profile's skin part that asks for taxels on a
// link's geometry instead of a taxel file (core/robot/profile.hpp, `skin.<part>.generate`).
//
// The surface is a triangle soup in the skin part's frame F (the caller brings the link's
// meshes and primitives into F). The count is N = round(density · A) clamped to [1, max],
// with A the area inside the optional region box (F's axes). Candidates are drawn uniformly
// by area from a fixed-seed generator (so a profile gives the same taxels on every run and
// machine), those outside the region dropped, and N of them picked by farthest-point
// sampling (the first the closest to the candidates' centroid): an even spread whose
// spacing is about 1/√density. Each taxel's normal is its triangle's, turned outward: to
// agree with the triangle's vertex normals where the mesh has them, else counter-clockwise
// winding seen from outside (the OBJ/STL/glTF convention).
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/pps/layout.hpp"

namespace ppsbed::core::pps {

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;  // in F (m)
  std::vector<Eigen::Vector3d> normals;   // per vertex, in F, or empty
  std::vector<int> indices;               // 3 per triangle
};

struct SpreadRequest {
  double density_per_m2 = 1000.0;
  int max_taxels = 500;
  std::optional<Eigen::AlignedBox3d> region;  // in F; absent: the whole surface
};

// The taxels (ids 0..N−1). Throws std::invalid_argument when the surface has no area inside
// the region (the caller names the profile key).
std::vector<Taxel> spreadTaxels(const SurfaceMesh& surface, const SpreadRequest& request);

}  // namespace ppsbed::core::pps
