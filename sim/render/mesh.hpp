#pragma once
// Indexed triangle meshes on the CPU side, and the primitives the scene is built from.
//
// A TriangleMesh is expressed in its own frame M (metres); positions, normals and uvs are
// per vertex, `indices` holds 3 per triangle, counter-clockwise seen from outside
// (right-hand rule gives the outward normal).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace ppsbed::sim::render {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // unit
  std::vector<Eigen::Vector2f> uvs;      // texture coordinates (m along the surface / tile)
  std::vector<std::uint32_t> indices;

  std::size_t numTriangles() const { return indices.size() / 3; }
  // Appends `other` (indices shifted).
  void append(const TriangleMesh& other);
};

// A box of full extents `size`, centred at the origin, faces with their own uv (in m).
TriangleMesh makeBox(const Eigen::Vector3f& size);
// A cylinder along z (length `length`, centred), radius r, `segments` around, with caps.
TriangleMesh makeCylinder(float radius, float length, int segments = 24);
// A UV sphere of radius r.
TriangleMesh makeSphere(float radius, int segments = 24, int rings = 12);
// A rectangle in the xy plane of M, centred, normal +z, uv = (x, y) in m.
TriangleMesh makeQuad(float size_x, float size_y);

// Loads every mesh of a file with assimp (triangulated, normals generated where missing),
// scaled by `scale` per axis. Throws std::runtime_error naming the file on failure.
TriangleMesh loadMeshFile(const std::string& path, const Eigen::Vector3f& scale);

}  // namespace ppsbed::sim::render
