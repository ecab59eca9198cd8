// The PPS on the real robot model (models/icub/icub_upper_body.urdf): the taxels sit on
// the links' visual meshes with outward normals, and the taxel frames move with the arm
// (chain root_link → l_forearm_skin / l_palm from ppsbed::kinematics, cross-checked against
// the whole-tree link poses).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/kinematics/chain.hpp"
#include "core/kinematics/robot_model.hpp"
#include "core/pps/pps.hpp"

namespace pps = ppsbed::core::pps;
namespace kin = ppsbed::core::kinematics;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using ppsbed::core::kNumSkinParts;
using ppsbed::core::kSkinPartFrames;

namespace {

const std::string kUrdf = std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf";

const kin::RobotModel& robot() {
  static const kin::RobotModel r = kin::loadUrdfFile(kUrdf);
  return r;
}

struct Triangle {
  Vector3d a, b, c;
};

// Vertices and faces of an OBJ file ("v x y z", "f i[/..] j[/..] k[/..]"), in the link
// frame through X_LG and the scale.
std::vector<Triangle> loadObj(const kin::Geometry& g) {
  std::ifstream in(g.mesh_path);
  EXPECT_TRUE(in.good()) << g.mesh_path;
  std::vector<Vector3d> v;
  std::vector<Triangle> tris;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      v.push_back(g.X_LG * p.cwiseProduct(g.mesh_scale));
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string tok;
      while (s >> tok) idx.push_back(std::stoi(tok.substr(0, tok.find('/'))) - 1);
      for (std::size_t k = 2; k < idx.size(); ++k)
        tris.push_back({v[idx[0]], v[idx[k - 1]], v[idx[k]]});
    }
  }
  return tris;
}

// Distance from p to a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Vector3d& p, const Triangle& t) {
  const Vector3d ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - t.a).norm();
  const Vector3d bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - t.b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (t.a + d1 / (d1 - d3) * ab)).norm();
  const Vector3d cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - t.c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (t.a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (t.a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

// The link that carries a skin frame (its parent through fixed joints).
int carrierLink(const std::string& frame) {
  const auto& r = robot();
  int link = r.linkIndex(frame);
  while (r.links[link].visuals.empty()) link = r.joints[r.links[link].parent_joint].parent_link;
  return link;
}

}  // namespace

TEST(PpsOnRobot, TaxelsSitOnTheVisualSurfaceWithOutwardNormals) {
  const auto model = pps::loadPpsModel();
  std::vector<Isometry3d> X_RL;
  kin::linkPoses(robot(), Eigen::VectorXd::Zero(robot().numPositions()), X_RL);
  for (int s = 0; s < kNumSkinParts; ++s) {
    const std::string frame(kSkinPartFrames[s]);
    const int link = carrierLink(frame);
    const Isometry3d X_LS = X_RL[link].inverse() * X_RL[robot().linkIndex(frame)];
    std::vector<Triangle> tris;
    Vector3d centroid = Vector3d::Zero();
    int n_vertices = 0;
    for (const auto& g : robot().links[link].visuals) {
      const auto t = loadObj(g);
      tris.insert(tris.end(), t.begin(), t.end());
      for (const auto& tri : t) centroid += tri.a + tri.b + tri.c, n_vertices += 3;
    }
    ASSERT_FALSE(tris.empty()) << frame;
    centroid /= n_vertices;
    for (const auto& taxel : model.layout.parts[s]) {
      const Vector3d p_L = X_LS * taxel.p_LT;
      const Vector3d n_L = X_LS.linear() * taxel.n_L;
      double d = std::numeric_limits<double>::infinity();
      for (const auto& t : tris) d = std::min(d, pointTriangleDistance(p_L, t));
      EXPECT_LT(d, 0.5e-3) << frame << " taxel " << taxel.id;  // facet sag of the mesh ≈ 0.2 mm
      EXPECT_GT((p_L - centroid).dot(n_L), 0.01)
          << frame << " taxel " << taxel.id << " points inward";
    }
  }
}

TEST(PpsOnRobot, TaxelFramesMoveWithTheArm) {
  const auto model = pps::loadPpsModel();
  pps::PpsState state(model);
  ppsbed::core::PpsReading out;
  std::array<kin::ChainModel, kNumSkinParts> chains;
  std::array<kin::ChainState, kNumSkinParts> cstate;
  for (int s = 0; s < kNumSkinParts; ++s) {
    chains[s] = kin::makeChain(robot(), "root_link", std::string(kSkinPartFrames[s]));
    cstate[s] = kin::ChainState(chains[s]);
  }
  const int lf = static_cast<int>(ppsbed::core::SkinPart::kLeftForearm);
  std::mt19937 rng(3);
  std::vector<Isometry3d> X_RL;
  Vector3d p_first = Vector3d::Zero();
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd q(robot().numPositions());
    for (int i = 0; i < q.size(); ++i) {
      const auto& j = robot().joints[robot().movable[i]];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    std::array<Isometry3d, kNumSkinParts> X_R_skin;
    for (int s = 0; s < kNumSkinParts; ++s) {
      kin::forwardKinematics(chains[s], cstate[s], kin::chainPositions(chains[s], q));
      X_R_skin[s] = cstate[s].X_BT;
    }
    // An obstacle 0.10 m out along the normal of left-forearm taxel 5, placed through the
    // whole-tree link poses (an independent path to the skin frame's pose).
    kin::linkPoses(robot(), q, X_RL);
    const Isometry3d& X_RS = X_RL[robot().linkIndex("l_forearm_skin")];
    const auto& t5 = model.layout.parts[lf][5];
    ppsbed::core::Obstacles obs;
    ppsbed::core::Obstacle o;
    o.p_R = X_RS * (t5.p_LT + (0.10 + o.radius) * t5.n_L);
    obs.items = {o};
    pps::updatePps(model, state, X_R_skin, obs, out);
    for (int s = 0; s < kNumSkinParts; ++s) {
      const Isometry3d& X_ref = X_RL[robot().linkIndex(std::string(kSkinPartFrames[s]))];
      for (std::size_t j = 0; j < model.layout.parts[s].size(); ++j) {
        const int t = model.offset[s] + static_cast<int>(j);
        EXPECT_LT((state.p_RT[t] - X_ref * model.layout.parts[s][j].p_LT).norm(), 1e-9);
        EXPECT_LT((state.n_RT[t] - X_ref.linear() * model.layout.parts[s][j].n_L).norm(), 1e-9);
      }
    }
    // The obstacle rides with the taxel: the same activation in every configuration.
    EXPECT_NEAR(state.activation[model.offset[lf] + 5], pps::parzenActivation(model.profile, 0.10),
                2e-5);
    EXPECT_TRUE(out.parts[lf].active);
    EXPECT_NEAR(state.distance[model.offset[lf] + 5], 0.10, 1e-9);
    if (trial == 0)
      p_first = state.p_RT[model.offset[lf] + 5];
    else
      EXPECT_GT((state.p_RT[model.offset[lf] + 5] - p_first).norm(), 1e-3);  // it did move
  }
}

TEST(PpsOnRobot, AnObstacleFixedInTheRootFrameIsLeftBehindByTheArm) {
  const auto model = pps::loadPpsModel();
  pps::PpsState state(model);
  ppsbed::core::PpsReading out;
  const auto chain = kin::makeChain(robot(), "root_link", "l_forearm_skin");
  kin::ChainState cs(chain);
  const int lf = static_cast<int>(ppsbed::core::SkinPart::kLeftForearm);
  std::array<Isometry3d, kNumSkinParts> X_R_skin;
  X_R_skin.fill(Isometry3d(Eigen::Translation3d(10, 10, 10)));  // other parts out of reach
  Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.size());
  kin::forwardKinematics(chain, cs, q);
  X_R_skin[lf] = cs.X_BT;
  const auto& t5 = model.layout.parts[lf][5];
  ppsbed::core::Obstacles obs;
  ppsbed::core::Obstacle o;
  o.p_R = cs.X_BT * (t5.p_LT + (0.05 + o.radius) * t5.n_L);
  obs.items = {o};
  pps::updatePps(model, state, X_R_skin, obs, out);
  EXPECT_TRUE(out.parts[lf].active);
  const double a_before = state.activation[model.offset[lf] + 5];
  EXPECT_NEAR(a_before, pps::parzenActivation(model.profile, 0.05), 2e-5);
  // Raise the arm forward (shoulder pitch −90°, −x is forward): the forearm leaves the obstacle.
  for (int j = 0; j < chain.size(); ++j)
    if (chain.joint_names[j] == "l_shoulder_pitch") q[j] = -1.5;
  kin::forwardKinematics(chain, cs, q);
  X_R_skin[lf] = cs.X_BT;
  pps::updatePps(model, state, X_R_skin, obs, out);
  // Taxel 5 no longer sees it; other taxels of the raised forearm may, from farther away.
  EXPECT_EQ(state.activation[model.offset[lf] + 5], 0.0);
  EXPECT_LT(out.parts[lf].a_pps, a_before - 0.3);
  EXPECT_GT((state.p_RT[model.offset[lf] + 5] - o.p_R).norm(), 0.2);
}
