// A rigged model a user brings: the procedural mannequin exported by assimp as glTF 2 with a
// skin (17 bones, rigid weights), loaded back through a bone map, must pose like the
// original: same joints, every vertex on the surface of its part's capsule.
#include "sim/human/rigged_file.hpp"

#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <filesystem>
#include <fstream>
#include <random>

#include "sim/human/body_geometry.hpp"
#include "sim/human/dofs.hpp"

namespace ppsbed::sim::human {
namespace {

// H (x forward, y left, z up) → glTF (Y up, facing +Z): (x_f, y_f, z_f) = (y, z, x).
aiVector3D toFile(const Eigen::Vector3f& p) { return {p.y(), p.z(), p.x()}; }

std::string exportProcedural(const Mannequin& m, const std::string& file) {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1];
  aiMesh* mesh = scene->mMeshes[0] = new aiMesh();
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(m.bindPositions().size());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  mesh->mNormals = new aiVector3D[mesh->mNumVertices];
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    mesh->mVertices[v] = toFile(m.bindPositions()[v]);
    mesh->mNormals[v] = toFile(m.bindNormals()[v]);
  }
  const auto& idx_in = m.mesh().indices;
  mesh->mNumFaces = static_cast<unsigned>(idx_in.size() / 3);
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    mesh->mFaces[f].mNumIndices = 3;
    mesh->mFaces[f].mIndices = new unsigned[3]{idx_in[3 * f], idx_in[3 * f + 1], idx_in[3 * f + 2]};
  }
  // Bones: one per joint, bind pose = translation to the joint; rigid weights.
  mesh->mNumBones = kNumJoints;
  mesh->mBones = new aiBone*[kNumJoints];
  std::vector<std::vector<aiVertexWeight>> weights(kNumJoints);
  for (unsigned v = 0; v < mesh->mNumVertices; ++v)
    weights[m.influences()[v].joint[0]].push_back(aiVertexWeight(v, 1.0f));
  std::vector<aiNode*> nodes(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    aiBone* b = mesh->mBones[j] = new aiBone();
    b->mName = aiString("B_" + std::string(kJointNames[j]));
    const aiVector3D p = toFile(m.skeleton().bind[j].cast<float>());
    aiMatrix4x4::Translation(-p, b->mOffsetMatrix);
    b->mNumWeights = static_cast<unsigned>(weights[j].size());
    b->mWeights = new aiVertexWeight[std::max(1u, b->mNumWeights)];
    std::copy(weights[j].begin(), weights[j].end(), b->mWeights);
    nodes[j] = new aiNode("B_" + std::string(kJointNames[j]));
    const int parent = kJointParent[j];
    const aiVector3D pp =
        parent >= 0 ? toFile(m.skeleton().bind[parent].cast<float>()) : aiVector3D();
    aiMatrix4x4::Translation(p - pp, nodes[j]->mTransformation);
  }
  scene->mRootNode = new aiNode("root");
  aiNode* body = new aiNode("body");
  body->mNumMeshes = 1;
  body->mMeshes = new unsigned[1]{0};
  std::vector<std::vector<aiNode*>> children(kNumJoints + 1);
  for (int j = 0; j < kNumJoints; ++j) children[kJointParent[j] + 1].push_back(nodes[j]);
  children[0].push_back(body);
  scene->mRootNode->addChildren(static_cast<unsigned>(children[0].size()), children[0].data());
  for (int j = 0; j < kNumJoints; ++j)
    if (!children[j + 1].empty())
      nodes[j]->addChildren(static_cast<unsigned>(children[j + 1].size()), children[j + 1].data());
  Assimp::Exporter ex;
  const std::string path = (std::filesystem::path(testing::TempDir()) / file).string();
  EXPECT_EQ(ex.Export(scene.get(), "gltf2", path), aiReturn_SUCCESS) << ex.GetErrorString();
  return path;
}

TEST(RiggedFile, ExportedProceduralBodyPosesLikeTheOriginal) {
  const Mannequin original = Mannequin::procedural(1.6);
  const std::string model = exportProcedural(original, "ppsbed_rigged_test.gltf");
  const std::string map =
      (std::filesystem::path(testing::TempDir()) / "ppsbed_rigged_map.yaml").string();
  {
    std::ofstream f(map);
    f << "bones:\n";
    for (int j = 0; j < kNumJoints; ++j)
      f << "  B_" << kJointNames[j] << ": " << kJointNames[j] << "\n";
  }
  // The exported body's lowest point is the bottom of the feet; its height is the head top.
  Mannequin loaded = loadRiggedFile(model, map, 1.6);
  EXPECT_EQ(loaded.kind(), ModelKind::kRiggedFile);
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_LT((loaded.skeleton().bind[j] - original.skeleton().bind[j]).norm(), 2e-3)
        << kJointNames[j];
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  Mannequin posed = original;
  for (int i = 0; i < 5; ++i) {
    std::vector<double> a(dofTable().size());
    for (auto& x : a) x = u(rng);
    HumanPose pose;
    dofsToRotations(a, pose.q);
    loaded.setPose(pose);
    posed.setPose(pose);
    for (int j = 0; j < kNumJoints; ++j)
      EXPECT_LT((loaded.state().p_WJ[j] - posed.state().p_WJ[j]).norm(), 4e-3) << kJointNames[j];
    // Every loaded vertex lies on the original's capsule of its part (or on a foot).
    int on = 0;
    for (std::size_t v = 0; v < loaded.mesh().positions.size(); ++v) {
      const auto& c = posed.capsules_W()[loaded.mesh().part[v]];
      if (std::abs(segmentDistance(loaded.mesh().positions[v].cast<double>(), c.p_Wa, c.p_Wb) -
                   c.radius) < 5e-3)
        ++on;
    }
    EXPECT_GT(on, 0.8 * loaded.mesh().positions.size());
  }
}

}  // namespace
}  // namespace ppsbed::sim::human
