#include "sim/human/rigged_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <functional>
#include <map>

#include "core/config/schema.hpp"
#include "core/input/files.hpp"
#include "sim/human/body_geometry.hpp"
#include "sim/human/bone_map.hpp"
#include "sim/import/checked_import.hpp"

namespace ppsbed::sim::human {
namespace {

namespace cfg = core::config;

// glTF convention: Y up, the model faces +Z; H: x forward, y left, z up.
Eigen::Vector3d toH(const aiVector3D& v) { return {v.z, v.x, v.y}; }

const aiNode* findNode(const aiNode* n, const std::string& name) {
  if (name == n->mName.C_Str()) return n;
  for (unsigned i = 0; i < n->mNumChildren; ++i)
    if (const aiNode* f = findNode(n->mChildren[i], name)) return f;
  return nullptr;
}

aiMatrix4x4 globalTransform(const aiNode* n) {
  aiMatrix4x4 T = n->mTransformation;
  for (const aiNode* p = n->mParent; p; p = p->mParent) T = p->mTransformation * T;
  return T;
}

// The node that holds mesh i (its global transform places the mesh).
const aiNode* meshNode(const aiNode* n, unsigned mesh) {
  for (unsigned i = 0; i < n->mNumMeshes; ++i)
    if (n->mMeshes[i] == mesh) return n;
  for (unsigned i = 0; i < n->mNumChildren; ++i)
    if (const aiNode* f = meshNode(n->mChildren[i], mesh)) return f;
  return nullptr;
}

// The bones of all meshes: name → bind pose (global, file frame), names in file order.
struct Bones {
  std::map<std::string, aiMatrix4x4> bind;
  std::vector<std::string> names;
};
Bones bonesOf(const aiScene* scene, const std::string& path) {
  Bones bones;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    const aiNode* node = meshNode(scene->mRootNode, i);
    const aiMatrix4x4 T = node ? globalTransform(node) : aiMatrix4x4();
    for (unsigned b = 0; b < m->mNumBones; ++b) {
      const std::string name = m->mBones[b]->mName.C_Str();
      if (bones.bind.count(name)) continue;
      aiMatrix4x4 inv = m->mBones[b]->mOffsetMatrix;
      inv.Inverse();
      bones.bind[name] = T * inv;
      bones.names.push_back(name);
    }
  }
  if (bones.names.empty())
    throw cfg::ConfigError("rigged model '" + path + "' has no bones (a skinned mesh is needed)");
  return bones;
}

// All meshes in frame H (unscaled) with each vertex's weight per skeleton joint.
struct WeightedMesh {
  std::vector<Eigen::Vector3f> pos, nrm;
  std::vector<std::uint32_t> tri;
  std::vector<std::array<float, kNumJoints>> w;
};
WeightedMesh weightedMesh(const aiScene* scene,
                          const std::function<int(const std::string&)>& jointFor) {
  WeightedMesh s;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    const aiNode* node = meshNode(scene->mRootNode, i);
    const aiMatrix4x4 T = node ? globalTransform(node) : aiMatrix4x4();
    aiMatrix3x3 N(T);
    N.Inverse();
    N.Transpose();
    const auto base = static_cast<std::uint32_t>(s.pos.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      s.pos.push_back(toH(T * m->mVertices[v]).cast<float>());
      aiVector3D n = m->HasNormals() ? N * m->mNormals[v] : aiVector3D(0, 1, 0);
      n.Normalize();
      s.nrm.push_back(toH(n).cast<float>());
      s.w.emplace_back();
      s.w.back().fill(0.0f);
    }
    for (unsigned b = 0; b < m->mNumBones; ++b) {
      const int j = jointFor(m->mBones[b]->mName.C_Str());
      for (unsigned k = 0; k < m->mBones[b]->mNumWeights; ++k) {
        const auto& vw = m->mBones[b]->mWeights[k];
        s.w[base + vw.mVertexId][j] += vw.mWeight;
      }
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f)
      if (m->mFaces[f].mNumIndices == 3)
        for (int k = 0; k < 3; ++k) s.tri.push_back(base + m->mFaces[f].mIndices[k]);
  }
  return s;
}

// Influences: the 4 largest per vertex, normalised (vertices without weights: pelvis).
std::vector<VertexInfluences> largestInfluences(
    const std::vector<std::array<float, kNumJoints>>& w) {
  std::vector<VertexInfluences> inf(w.size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    std::array<int, kNumJoints> order;
    for (int j = 0; j < kNumJoints; ++j) order[j] = j;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[v][a] > w[v][b]; });
    float sum = 0;
    for (int q = 0; q < 4; ++q) sum += w[v][order[q]];
    for (int q = 0; q < 4; ++q) {
      inf[v].joint[q] = static_cast<std::uint8_t>(order[q]);
      inf[v].weight[q] = sum > 0 ? w[v][order[q]] / sum : (q == 0 ? 1.0f : 0.0f);
    }
    if (sum <= 0) inf[v].joint[0] = static_cast<std::uint8_t>(idx(Joint::kPelvis));
  }
  return inf;
}

// Sites from the vertices of their bones: nose, head top, hand tips, toes.
void placeSitesFromBones(const std::vector<Eigen::Vector3f>& pos,
                         const std::vector<VertexInfluences>& inf, double height,
                         SkeletonModel& sk) {
  auto farthest = [&](Joint j, const Eigen::Vector3d& from, auto score) {
    Eigen::Vector3d best = from;
    double bs = -1e300;
    for (std::size_t v = 0; v < pos.size(); ++v) {
      if (inf[v].joint[0] != idx(j)) continue;
      const double s = score(pos[v].cast<double>());
      if (s > bs) bs = s, best = pos[v].cast<double>();
    }
    return best;
  };
  const Eigen::Vector3d head = sk.bind[idx(Joint::kHead)];
  sk.sites[static_cast<int>(Site::kNose)] =
      farthest(Joint::kHead, head + Eigen::Vector3d(0.1 * height / 1.75, 0, 0.03 * height / 1.75),
               [&](const Eigen::Vector3d& p) { return p.x() - 4.0 * std::abs(p.y() - head.y()); });
  sk.sites[static_cast<int>(Site::kHeadTop)] = {head.x(), head.y(), height};
  for (const auto& [j, s] : {std::pair{Joint::kLeftWrist, Site::kLeftHandTip},
                             {Joint::kRightWrist, Site::kRightHandTip}}) {
    const Eigen::Vector3d o = sk.bind[idx(j)];
    sk.sites[static_cast<int>(s)] =
        farthest(j, o + Eigen::Vector3d(0, 0, -0.1 * height),
                 [&](const Eigen::Vector3d& p) { return (p - o).norm(); });
  }
  for (const auto& [j, s] :
       {std::pair{Joint::kLeftAnkle, Site::kLeftToe}, {Joint::kRightAnkle, Site::kRightToe}}) {
    const Eigen::Vector3d o = sk.bind[idx(j)];
    sk.sites[static_cast<int>(s)] = farthest(j, o + Eigen::Vector3d(0.1 * height, 0, 0),
                                             [&](const Eigen::Vector3d& p) { return p.x(); });
  }
}

}  // namespace

Mannequin loadRiggedFile(const std::string& path, const std::string& bone_map_path, double height) {
  if (!ppsbed::core::input::pathExists(path))
    throw cfg::ConfigError("rigged model '" + path + "' does not exist");
  Assimp::Importer imp;
  const aiScene* scene =
      import::importChecked(imp, path,
                            aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights,
                            import::riggedModelRules());
  if (scene->mNumMeshes == 0)
    throw cfg::ConfigError("rigged model '" + path + "': expected a mesh, got none");
  const Bones bones = bonesOf(scene, path);
  const BoneMap map = readBoneMap(bone_map_path, bones.names, "rigged model '" + path + "'");
  std::map<std::string, int> joint_of_bone;
  for (int j = 0; j < kNumJoints; ++j) joint_of_bone[map[j]] = j;
  // Unmapped bones follow their nearest mapped ancestor in the node tree (else the pelvis).
  auto jointFor = [&](const std::string& bone) {
    if (auto it = joint_of_bone.find(bone); it != joint_of_bone.end()) return it->second;
    for (const aiNode* n = findNode(scene->mRootNode, bone); n; n = n->mParent)
      if (auto it = joint_of_bone.find(n->mName.C_Str()); it != joint_of_bone.end())
        return it->second;
    return idx(Joint::kPelvis);
  };
  WeightedMesh s = weightedMesh(scene, jointFor);
  // Scale to the height, floor at z = 0, origin below the pelvis.
  double z_min = 1e300, z_max = -1e300;
  for (const auto& p : s.pos)
    z_min = std::min(z_min, double(p.z())), z_max = std::max(z_max, double(p.z()));
  if (!(z_max - z_min > 1e-9))
    throw cfg::ConfigError("rigged model '" + path + "' is flat (no height)");
  const double k = height / (z_max - z_min);
  auto origin = [&](int j) {
    const aiMatrix4x4& B = bones.bind.at(map[j]);
    return toH(aiVector3D(B.a4, B.b4, B.c4));
  };
  const Eigen::Vector3d pelvis = origin(idx(Joint::kPelvis));
  const Eigen::Vector3d shift(-pelvis.x(), -pelvis.y(), -z_min);
  for (auto& p : s.pos) p = ((p.cast<double>() + shift) * k).cast<float>();
  SkeletonModel sk;
  sk.height = height;
  for (int j = 0; j < kNumJoints; ++j) sk.bind[j] = (origin(j) + shift) * k;
  std::vector<VertexInfluences> inf = largestInfluences(s.w);
  placeSitesFromBones(s.pos, inf, height, sk);
  placeKeypointSites(sk);
  computeNeutralRotations(sk);
  fitBodyCapsules(sk, s.pos, inf);
  auto colors = bodyColors(s.pos, inf, sk);
  return Mannequin(ModelKind::kRiggedFile, path, std::move(sk), std::move(s.pos), std::move(s.nrm),
                   std::move(s.tri), std::move(inf), std::move(colors));
}

}  // namespace ppsbed::sim::human
