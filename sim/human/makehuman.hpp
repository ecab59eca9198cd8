#pragma once
// The MakeHuman mesh (Collada/human.zae of assimp-testmodels) and its rig.
//
// Axes: the mesh is Y-up and faces +Z; in the body frame H, x_H = z_mesh, y_H = x_mesh,
// z_H = y_mesh, then the rig's `offset` puts H's origin on the floor below the pelvis.
// The rig file (models/human/makehuman_rig.yaml) holds the fitted joint positions, sites
// and capsules in that frame, unscaled (the mesh's own height). fitMakeHumanRig() produces
// it from the mesh alone (`ppsbed human --fit-rig FILE` writes it), so it is reproducible.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/human/mannequin.hpp"
#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

struct RawMesh {
  std::vector<Eigen::Vector3f> positions, normals;  // H axes (before the rig offset), m
  std::vector<std::uint32_t> indices;
  std::vector<std::uint8_t> submesh;  // per vertex: which assimp mesh (0 = body, 1 = eyes)
};

// Loads the mesh with assimp and converts its axes; throws runtime_error naming the file.
RawMesh loadMakeHumanMesh(const std::string& path);

struct Rig {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // added to the mesh vertices (H axes)
  SkeletonModel model;                               // unscaled, R_bind_to_neutral filled
  int vertices = 0;                                  // vertex count of the mesh it fits
};

// Fits joints, sites and capsules to the mesh (heuristics from anthropometric proportions
// refined by cross-section centroids; see README.md).
Rig fitMakeHumanRig(const RawMesh& mesh);
void writeRig(const Rig& rig, const std::string& path, const std::string& mesh_name);
// Reads a rig file; a missing or malformed file is a ConfigError naming the file and key.
Rig readRig(const std::string& path);

// Arm radius used to assign vertices to the arms when computing weights (m per m height).
inline constexpr double kArmRadiusPerHeight = 0.045;
inline constexpr int kSmoothingIterations = 24;

// The default rig path: models/human/makehuman_rig.yaml in the source tree.
std::string defaultRigPath();

// Loads mesh + rig, scales to `height`, computes weights and colours.
Mannequin loadMakeHuman(const std::string& mesh_path, const std::string& rig_path, double height);

}  // namespace ppsbed::sim::human
