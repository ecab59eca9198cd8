#include "sim/human/mannequin.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/input/files.hpp"

namespace ppsbed::sim::human {

Mannequin::Mannequin(ModelKind kind, std::string source, SkeletonModel model,
                     std::vector<Eigen::Vector3f> bind_positions,
                     std::vector<Eigen::Vector3f> bind_normals, std::vector<std::uint32_t> indices,
                     std::vector<VertexInfluences> influences, std::vector<Eigen::Vector3f> colors)
    : kind_(kind),
      source_(std::move(source)),
      model_(std::move(model)),
      bind_positions_(std::move(bind_positions)),
      bind_normals_(std::move(bind_normals)),
      influences_(std::move(influences)) {
  const std::size_t n = bind_positions_.size();
  if (bind_normals_.size() != n || influences_.size() != n || colors.size() != n)
    throw std::invalid_argument("Mannequin: per-vertex arrays of different sizes in " + source_);
  for (auto i : indices)
    if (i >= n) throw std::invalid_argument("Mannequin: triangle index out of range in " + source_);
  mesh_.positions = bind_positions_;
  mesh_.normals = bind_normals_;
  mesh_.colors = std::move(colors);
  mesh_.indices = std::move(indices);
  mesh_.part.resize(n);
  // The label of a vertex is the part of its strongest bone.
  for (std::size_t v = 0; v < n; ++v) {
    const auto& inf = influences_[v];
    int best = 0;
    for (int k = 1; k < 4; ++k)
      if (inf.weight[k] > inf.weight[best]) best = k;
    mesh_.part[v] = static_cast<std::uint8_t>(partOfJoint(static_cast<Joint>(inf.joint[best])));
  }
  setPose(HumanPose{});
}

void Mannequin::setPose(const HumanPose& pose) {
  pose_ = pose;
  forwardKinematics(model_, pose_, state_);
  // Apply each influence and sum (most vertices have 1–2 influences, so this beats
  // blending the matrices first; measured).
  std::array<Eigen::Matrix3f, kNumJoints> R;
  std::array<Eigen::Vector3f, kNumJoints> p;
  for (int j = 0; j < kNumJoints; ++j) {
    R[j] = state_.skin[j].linear().cast<float>();
    p[j] = state_.skin[j].translation().cast<float>();
  }
  const std::size_t n = bind_positions_.size();
  for (std::size_t v = 0; v < n; ++v) {
    const auto& inf = influences_[v];
    const Eigen::Vector3f& b = bind_positions_[v];
    const Eigen::Vector3f& nb = bind_normals_[v];
    Eigen::Vector3f x = Eigen::Vector3f::Zero(), nn = Eigen::Vector3f::Zero();
    for (int k = 0; k < 4 && inf.weight[k] != 0.0f; ++k) {
      const float w = inf.weight[k];
      const int j = inf.joint[k];
      x += w * (R[j] * b + p[j]);
      nn += w * (R[j] * nb);
    }
    mesh_.positions[v] = x;
    const float len = nn.norm();
    mesh_.normals[v] = len > 1e-12f ? Eigen::Vector3f(nn / len) : nb;
  }
  keypoints(model_, state_, keypoints_);
  capsules(model_, state_, capsules_);
}

void Mannequin::setSkeletonPose(const HumanPose& pose) {
  pose_ = pose;
  forwardKinematics(model_, pose_, state_);
  keypoints(model_, state_, keypoints_);
  capsules(model_, state_, capsules_);
}

std::string findMakeHumanMesh() {
  if (const char* env = std::getenv("PPSBED_HUMAN_MESH"); env && *env) {
    if (!ppsbed::core::input::pathExists(env))
      throw std::runtime_error(std::string("PPSBED_HUMAN_MESH names '") + env +
                               "', which does not exist");
    return env;
  }
  const std::string path = "/usr/share/assimp/models/Collada/human.zae";
  if (!ppsbed::core::input::pathExists(path))
    throw std::runtime_error(
        "the MakeHuman mesh " + path +
        " is missing: install the Debian package assimp-testmodels (sudo apt-get install "
        "assimp-testmodels, or run tools/setup), or use human.model: procedural");
  return path;
}

}  // namespace ppsbed::sim::human
