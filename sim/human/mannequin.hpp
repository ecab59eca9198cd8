#pragma once
// The human mannequin: a rigged body surface (SkinnedMesh), its skeleton, the 13 true
// keypoints and the capsules of its true geometry, all posed together by setPose().
//
// Three sources of a body:
//  - kMakeHuman: the MakeHuman mesh Collada/human.zae of Debian's assimp-testmodels, rigged
//    by the project (models/human/makehuman_rig.yaml holds the fitted joints and capsules;
//    skinning weights are computed at load time, deterministically).
//  - kProcedural: capsules/ellipsoids with anthropometric proportions; no file needed.
//  - kRiggedFile: any model assimp loads with bones and weights, plus a YAML bone map.
// Every body is scaled uniformly to `height` (floor to head top) and stands on the floor of
// its frame H (see skeleton.hpp). The pose places H in the world W.
//
// setPose() allocates nothing: it runs forward kinematics, linear blend skinning of every
// vertex (≤ 4 influences), and updates keypoints and capsules in place.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/human/skeleton.hpp"
#include "sim/human/skinned_mesh.hpp"

namespace ppsbed::sim::human {

enum class ModelKind { kMakeHuman, kProcedural, kRiggedFile };

struct MannequinSpec {
  ModelKind kind = ModelKind::kMakeHuman;
  double height = 1.75;  // m
  std::string
      mesh_path;  // kMakeHuman: empty = search /usr/share/assimp/models; kRiggedFile: the file
  std::string rig_path;       // kMakeHuman: empty = models/human/makehuman_rig.yaml
  std::string bone_map_path;  // kRiggedFile: YAML map from the file's bone names to joints
};

// Up to 4 bone influences per vertex: weights sum to 1, sorted by decreasing weight, unused
// slots have weight 0 and come last.
struct VertexInfluences {
  std::array<std::uint8_t, 4> joint{};
  std::array<float, 4> weight{};
};

class Mannequin {
 public:
  // Loads a body. Missing files, a bad rig or bone map: std::runtime_error subclasses
  // (core::config::ConfigError for YAML files) naming the file and what is expected.
  static Mannequin load(const MannequinSpec& spec);
  static Mannequin procedural(double height);

  // Poses the body; mesh(), keypoints_W(), capsules_W() and state() follow.
  void setPose(const HumanPose& pose);
  // Poses the skeleton, keypoints and capsules only: mesh() keeps its last skinning (for
  // runs that render nothing, where skinning every vertex is wasted work).
  void setSkeletonPose(const HumanPose& pose);

  const SkinnedMesh& mesh() const { return mesh_; }
  const SkeletonModel& skeleton() const { return model_; }
  const SkeletonState& state() const { return state_; }
  const HumanPose& pose() const { return pose_; }
  // The 13 true keypoints (core::Keypoint order), p_W in metres.
  const std::array<Eigen::Vector3d, core::kNumKeypoints>& keypoints_W() const { return keypoints_; }
  // The 13 capsules (core::HumanPart order), in W.
  const std::array<Capsule, core::kNumHumanParts>& capsules_W() const { return capsules_; }

  // Bind-pose geometry in H (the mesh as loaded, scaled), and the skinning weights.
  const std::vector<Eigen::Vector3f>& bindPositions() const { return bind_positions_; }
  const std::vector<Eigen::Vector3f>& bindNormals() const { return bind_normals_; }
  const std::vector<VertexInfluences>& influences() const { return influences_; }
  ModelKind kind() const { return kind_; }
  const std::string& source() const { return source_; }

  // Assembles a mannequin from its parts (used by the loaders; public for tests/tools).
  Mannequin(ModelKind kind, std::string source, SkeletonModel model,
            std::vector<Eigen::Vector3f> bind_positions, std::vector<Eigen::Vector3f> bind_normals,
            std::vector<std::uint32_t> indices, std::vector<VertexInfluences> influences,
            std::vector<Eigen::Vector3f> colors);

 private:
  ModelKind kind_;
  std::string source_;
  SkeletonModel model_;
  std::vector<Eigen::Vector3f> bind_positions_, bind_normals_;
  std::vector<VertexInfluences> influences_;
  SkinnedMesh mesh_;
  HumanPose pose_;
  SkeletonState state_;
  std::array<Eigen::Vector3d, core::kNumKeypoints> keypoints_{};
  std::array<Capsule, core::kNumHumanParts> capsules_{};
};

// Where the MakeHuman mesh is: $PPSBED_HUMAN_MESH if set, else
// /usr/share/assimp/models/Collada/human.zae. Throws a runtime_error saying to install the
// Debian package assimp-testmodels if it is absent.
std::string findMakeHumanMesh();

}  // namespace ppsbed::sim::human
