#include "sim/human/bvh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

#include "core/config/schema.hpp"
#include "core/input/files.hpp"
#include "sim/human/bvh_check.hpp"

namespace ppsbed::sim::human {
namespace {

namespace cfg = core::config;

Eigen::Vector3d toH(const aiVector3D& v) { return {v.z, v.x, v.y}; }
Eigen::Quaterniond toH(const aiQuaternion& q) {
  // The rotation in H axes: P R Pᵀ with P the axis permutation; for a quaternion the
  // vector part is permuted like a vector.
  return Eigen::Quaterniond(q.w, q.z, q.x, q.y).normalized();
}

struct Node {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // rest offset, H axes, clip units
  const aiNodeAnim* channel = nullptr;
};

// The BVH file read by assimp, after the checks of bvh_check.hpp (nesting, numbers, frames,
// frame time) on its text; `imp` owns the scene.
const aiScene* readBvhScene(Assimp::Importer& imp, const std::string& path) {
  if (!ppsbed::core::input::pathExists(path))
    throw cfg::ConfigError("BVH file '" + path + "' does not exist");
  const std::string text =
      core::input::readInputFileAs<cfg::ConfigError>(path, "BVH file", kMaxBvhBytes);
  checkBvhText(text, path);
  const aiScene* scene = imp.ReadFileFromMemory(text.data(), text.size(), 0, "bvh");
  if (!scene || !scene->mRootNode)
    throw cfg::ConfigError("BVH file '" + path + "': cannot read it (" + imp.GetErrorString() +
                           ")");
  if (scene->mNumAnimations == 0 || scene->mAnimations[0]->mNumChannels == 0)
    throw cfg::ConfigError("BVH file '" + path + "': no motion frames");
  return scene;
}

// The node tree, parents first, with each node's rest offset.
std::vector<Node> nodeTree(const aiNode* root) {
  std::vector<Node> nodes;
  std::function<void(const aiNode*, int)> walk = [&](const aiNode* n, int parent) {
    Node nd;
    nd.name = n->mName.C_Str();
    nd.parent = parent;
    nd.offset =
        toH(aiVector3D(n->mTransformation.a4, n->mTransformation.b4, n->mTransformation.c4));
    nodes.push_back(nd);
    const int me = static_cast<int>(nodes.size()) - 1;
    for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i], me);
  };
  walk(root, -1);
  return nodes;
}

// C_j for the limbs: neutral bone direction → clip rest bone direction (`restPos`: the rest
// position of each skeleton joint's node, clip units); wrists and ankles follow their limb.
std::array<Eigen::Matrix3d, kNumJoints> restCorrections(
    const SkeletonModel& sk, const std::function<Eigen::Vector3d(Joint)>& restPos) {
  std::array<Eigen::Matrix3d, kNumJoints> C;
  for (auto& c : C) c.setIdentity();
  const std::array<std::pair<Joint, Joint>, 8> limbs = {
      {{Joint::kLeftShoulder, Joint::kLeftElbow},
       {Joint::kLeftElbow, Joint::kLeftWrist},
       {Joint::kRightShoulder, Joint::kRightElbow},
       {Joint::kRightElbow, Joint::kRightWrist},
       {Joint::kLeftHip, Joint::kLeftKnee},
       {Joint::kLeftKnee, Joint::kLeftAnkle},
       {Joint::kRightHip, Joint::kRightKnee},
       {Joint::kRightKnee, Joint::kRightAnkle}}};
  for (const auto& [j, c] : limbs) {
    const Eigen::Vector3d ours = sk.R_bind_to_neutral[idx(j)] * (sk.bind[idx(c)] - sk.bind[idx(j)]);
    const Eigen::Vector3d theirs = restPos(c) - restPos(j);
    if (ours.norm() > 1e-9 && theirs.norm() > 1e-9)
      C[idx(j)] = Eigen::Quaterniond::FromTwoVectors(ours, theirs).toRotationMatrix();
  }
  C[idx(Joint::kLeftWrist)] = C[idx(Joint::kLeftElbow)];
  C[idx(Joint::kRightWrist)] = C[idx(Joint::kRightElbow)];
  C[idx(Joint::kLeftAnkle)] = C[idx(Joint::kLeftKnee)];
  C[idx(Joint::kRightAnkle)] = C[idx(Joint::kRightKnee)];
  return C;
}

// Every frame's joint rotations (relative to the parent joint) and pelvis offset (from the
// first frame's, scaled).
void sampleFrames(const std::vector<Node>& nodes, const std::array<int, kNumJoints>& node_of,
                  const std::array<Eigen::Matrix3d, kNumJoints>& C, BvhClip& clip) {
  const int nn = static_cast<int>(nodes.size());
  clip.q.resize(clip.frames);
  clip.pelvis_offset_H.resize(clip.frames);
  std::vector<Eigen::Quaterniond> G(nn);
  Eigen::Vector3d root0 = Eigen::Vector3d::Zero();
  for (int f = 0; f < clip.frames; ++f) {
    Eigen::Vector3d root = Eigen::Vector3d::Zero();
    for (int i = 0; i < nn; ++i) {
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      if (const aiNodeAnim* ch = nodes[i].channel) {
        if (ch->mNumRotationKeys > 0)
          local = toH(ch->mRotationKeys[std::min<int>(f, ch->mNumRotationKeys - 1)].mValue);
        if (i == node_of[0] && ch->mNumPositionKeys > 0)
          root = toH(ch->mPositionKeys[std::min<int>(f, ch->mNumPositionKeys - 1)].mValue);
      }
      G[i] = nodes[i].parent >= 0 ? G[nodes[i].parent] * local : local;
    }
    if (f == 0) root0 = root;
    std::array<Eigen::Matrix3d, kNumJoints> R;
    for (int j = 0; j < kNumJoints; ++j) {
      R[j] = G[node_of[j]].toRotationMatrix() * C[j];
      const int p = kJointParent[j];
      clip.q[f][j] =
          Eigen::Quaterniond(p >= 0 ? Eigen::Matrix3d(R[p].transpose() * R[j]) : R[j]).normalized();
    }
    clip.pelvis_offset_H[f] = clip.scale * (root - root0);
  }
}

// Height: the lower ankle stands at its bind height in the first frame (the clip's own
// floor level is not known, and its legs are not ours).
void standOnBindAnkles(const SkeletonModel& sk, BvhClip& clip) {
  HumanPose pose;
  pose.q = clip.q[0];
  SkeletonState state;
  forwardKinematics(sk, pose, state);
  const double ankle =
      std::min(state.p_WJ[idx(Joint::kLeftAnkle)].z(), state.p_WJ[idx(Joint::kRightAnkle)].z());
  const double lift =
      std::min(sk.bind[idx(Joint::kLeftAnkle)].z(), sk.bind[idx(Joint::kRightAnkle)].z()) - ankle;
  for (auto& off : clip.pelvis_offset_H) off.z() += lift;
}

}  // namespace

BvhClip loadBvh(const std::string& path, const SkeletonModel& sk, const std::string& bone_map_path,
                double scale) {
  Assimp::Importer imp;
  const aiScene* scene = readBvhScene(imp, path);
  const aiAnimation* anim = scene->mAnimations[0];
  std::vector<Node> nodes = nodeTree(scene->mRootNode);
  std::map<std::string, int> by_name;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) by_name[nodes[i].name] = i;
  int frames = 0;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    auto it = by_name.find(ch->mNodeName.C_Str());
    if (it != by_name.end()) nodes[it->second].channel = ch;
    frames = std::max(frames, static_cast<int>(ch->mNumRotationKeys));
  }
  if (frames < 1) throw cfg::ConfigError("BVH file '" + path + "': no motion frames");
  std::vector<std::string> bone_names;
  for (const auto& n : nodes) bone_names.push_back(n.name);
  const BoneMap map = bone_map_path.empty()
                          ? checkBoneMap(cmuBoneMap(), bone_names, "the built-in CMU bone map",
                                         "BVH file '" + path + "'")
                          : readBoneMap(bone_map_path, bone_names, "BVH file '" + path + "'");
  std::array<int, kNumJoints> node_of{};
  for (int j = 0; j < kNumJoints; ++j) node_of[j] = by_name.at(map[j]);

  BvhClip clip;
  clip.source = path;
  clip.frames = frames;
  const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 1.0;
  const aiNodeAnim* root_ch = nodes[node_of[0]].channel;
  clip.frame_time = (root_ch && root_ch->mNumRotationKeys > 1)
                        ? (root_ch->mRotationKeys[1].mTime - root_ch->mRotationKeys[0].mTime) / tps
                        : 1.0 / tps;
  // Rest positions (global, clip units) of every node.
  const int nn = static_cast<int>(nodes.size());
  std::vector<Eigen::Vector3d> rest(nn);
  for (int i = 0; i < nn; ++i)
    rest[i] =
        (nodes[i].parent >= 0 ? rest[nodes[i].parent] : Eigen::Vector3d::Zero()) + nodes[i].offset;
  const std::function<Eigen::Vector3d(Joint)> restPos = [&](Joint j) {
    return rest[node_of[idx(j)]];
  };
  // Scale from the leg lengths.
  const double leg_clip = (restPos(Joint::kLeftKnee) - restPos(Joint::kLeftHip)).norm() +
                          (restPos(Joint::kLeftAnkle) - restPos(Joint::kLeftKnee)).norm();
  const double leg_ours = (sk.bind[idx(Joint::kLeftKnee)] - sk.bind[idx(Joint::kLeftHip)]).norm() +
                          (sk.bind[idx(Joint::kLeftAnkle)] - sk.bind[idx(Joint::kLeftKnee)]).norm();
  clip.scale = scale > 0 ? scale : (leg_clip > 1e-9 ? leg_ours / leg_clip : 1.0);
  sampleFrames(nodes, node_of, restCorrections(sk, restPos), clip);
  standOnBindAnkles(sk, clip);
  return clip;
}

void bvhPose(const BvhClip& clip, double tc, bool loop, HumanPose& pose) {
  const double dur = clip.duration();
  if (loop && dur > 0) tc = std::fmod(std::fmod(tc, dur) + dur, dur);
  tc = std::clamp(tc, 0.0, dur);
  const double x = clip.frame_time > 0 ? tc / clip.frame_time : 0.0;
  const int f0 = std::clamp(static_cast<int>(std::floor(x)), 0, clip.frames - 1);
  const int f1 = std::min(f0 + 1, clip.frames - 1);
  const double a = std::clamp(x - f0, 0.0, 1.0);
  for (int j = 0; j < kNumJoints; ++j) pose.q[j] = clip.q[f0][j].slerp(a, clip.q[f1][j]);
  pose.pelvis_offset_H = (1 - a) * clip.pelvis_offset_H[f0] + a * clip.pelvis_offset_H[f1];
}

}  // namespace ppsbed::sim::human
