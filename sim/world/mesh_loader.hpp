#pragma once
// Loads the vertices and triangles of a mesh file (OBJ, STL, DAE, glTF, ...) with assimp,
// all meshes of the file merged, in the file's frame scaled by `scale`.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace ppsbed::sim::world {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> normals;  // per vertex (may be empty if the file has none)
  std::vector<std::uint32_t> indices;    // 3 per triangle
};

// Throws core::kinematics::ModelError naming the file if assimp cannot read it or it has
// no triangles.
TriangleMesh loadTriangleMesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace ppsbed::sim::world
