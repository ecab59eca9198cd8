#pragma once
// A link's surface as triangles in its own frame L, for taxels spread on it
// (core/pps/surface_taxels.hpp): every <collision> or every <visual> of the link, meshes
// through assimp (loadTriangleMesh), primitives tessellated (boxes exactly; cylinders with 64
// sides and spheres with 64 × 32 facets, whose flat facets lie at most 0.12 % (cylinder)
// and 0.25 % (sphere) of the radius inside the true surface). Normals per vertex where
// every geometry has them (primitives do; meshes where the file has them), else none.
#include "core/kinematics/robot_model.hpp"
#include "core/pps/surface_taxels.hpp"

namespace ppsbed::sim::world {

// Throws core::kinematics::ModelError naming the file if a mesh cannot be read. A link
// without geometry of that kind gives an empty surface.
core::pps::SurfaceMesh linkSurface(const core::kinematics::Link& link, bool visual);

}  // namespace ppsbed::sim::world
