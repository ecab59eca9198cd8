// The taxels a run's skin parts get from the robot profile (scenarios/skin_taxels.hpp): the
// shipped profile keeps the PPS folder's taxels.csv; a taxel file gives its part's rows; taxels
// generated on a link's mesh lie on that mesh (its OBJ triangles, read here) — and a run
// with them sees the human near that link: the part's P_C, a weighted mean of its active
// taxels, stays inside the link's mesh box while the skin is far from where the default
// taxels are.
#include "scenarios/skin_taxels.hpp"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/kinematics/robot_model.hpp"
#include "core/pps/layout.hpp"
#include "scenarios/runner.hpp"
#include "tests/scenarios/icub_models_package.hpp"

namespace sc = ppsbed::scenarios;
namespace pps = ppsbed::core::pps;
namespace kin = ppsbed::core::kinematics;
using ppsbed::core::SkinPart;

namespace {
std::string staticReach() {
  return std::string(PPSBED_SOURCE_DIR) + "/scenarios/static_reach.yaml";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A copy of a shipped profile with one skin line replaced, in the test temp dir.
std::string profileWith(const std::string& shipped, const std::string& line,
                        const std::string& replacement, const std::string& name) {
  std::string text = slurp(std::string(PPSBED_SOURCE_DIR) + "/models/robots/" + shipped);
  text = std::regex_replace(text, std::regex("urdf: \\.\\./icub/"),
                            "urdf: " + std::string(PPSBED_SOURCE_DIR) + "/models/icub/");
  const std::string out = std::regex_replace(text, std::regex(line), replacement);
  EXPECT_NE(out, text) << line;
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << out;
  return path;
}

pps::TaxelLayout layoutOf(const std::vector<std::string>& sets) {
  const sc::Scenario s = sc::loadScenario(staticReach(), sets);
  return sc::runPpsModel(s, sc::loadRobot(s)).layout;
}

// The vertices of an OBJ file ("v x y z" lines) and its triangles ("f a/.. b/.. c/..").
struct Obj {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
};
Obj readObj(const std::string& path) {
  Obj o;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag, w;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      o.v.push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> t{};
      for (int& c : t) {
        s >> w;
        c = std::stoi(w.substr(0, w.find('/'))) - 1;
      }
      o.f.push_back(t);
    }
  }
  return o;
}

// Distance from p to the plane of the nearest triangle that contains its projection.
double distanceToMesh(const Obj& o, const Eigen::Vector3d& p) {
  double best = 1e9;
  for (const auto& t : o.f) {
    const Eigen::Vector3d a = o.v[t[0]], b = o.v[t[1]], c = o.v[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d q = p - (p - a).dot(n) * n;
    const bool inside = (b - a).cross(q - a).dot(n) > -1e-6 &&
                        (c - b).cross(q - b).dot(n) > -1e-6 && (a - c).cross(q - c).dot(n) > -1e-6;
    if (inside) best = std::min(best, std::abs((p - a).dot(n)));
  }
  return best;
}
}  // namespace

TEST(SkinTaxels, TheShippedProfileKeepsTheFolderTaxels) {
  const pps::TaxelLayout folder = pps::loadTaxelLayout(pps::defaultPpsModelDir() + "/taxels.csv");
  const pps::TaxelLayout run = layoutOf({});
  EXPECT_EQ(pps::layoutCsv(run), pps::layoutCsv(folder));
  EXPECT_EQ(run.source, folder.source);
  EXPECT_EQ(pps::layoutCsv(layoutOf(ppsbed::test::icubModelsSets())), pps::layoutCsv(folder));
}

TEST(SkinTaxels, ATaxelFileGivesItsPartsRowsTheOthersStay) {
  const std::string csv = testing::TempDir() + "/palm_taxels.csv";
  std::ofstream(csv) << "# three taxels on the left palm\npart,id,x,y,z,nx,ny,nz\n"
                        "l_hand,7,0.01,0.0,0.0,0,0,-1\nl_hand,8,-0.01,0.0,0.0,0,0,-1\n"
                        "r_hand,1,0,0,0,0,0,1\nl_hand,9,0.0,0.01,0.0,0,0.6,-0.8\n";
  const std::string profile =
      profileWith("icub.yaml", "l_hand: \\{link: l_palm\\}",
                  "l_hand: {link: l_palm, taxels: " + csv + "}", "palm_file.yaml");
  const pps::TaxelLayout run = layoutOf({"robot.profile=" + profile});
  const pps::TaxelLayout folder = pps::loadTaxelLayout(pps::defaultPpsModelDir() + "/taxels.csv");
  const auto& palm = run.parts[static_cast<int>(SkinPart::kLeftHand)];
  ASSERT_EQ(palm.size(), 3u);
  EXPECT_EQ(palm[2].id, 9);
  EXPECT_EQ(palm[2].p_LT, Eigen::Vector3d(0.0, 0.01, 0.0));
  EXPECT_NEAR((palm[2].n_L - Eigen::Vector3d(0, 0.6, -0.8)).norm(), 0.0, 1e-12);
  for (SkinPart p : {SkinPart::kLeftForearm, SkinPart::kRightForearm, SkinPart::kRightHand})
    EXPECT_EQ(run.parts[static_cast<int>(p)].size(), folder.parts[static_cast<int>(p)].size());
}

// The left forearm's skin generated on the upper arm's visual mesh (icub-models package):
// every taxel on the mesh; in static_reach the part becomes active and its P_C, expressed in
// the upper arm's frame at the logged joints, lies inside the mesh's box — where the
// forearm's own taxels could not put it.
TEST(SkinTaxels, TaxelsGeneratedOnAMeshLieOnItAndARunSeesTheHumanThroughThem) {
  const std::string profile = profileWith(
      "icub_models.yaml", "l_forearm: \\{link: l_forearm_dh_frame\\}",
      "l_forearm: {link: l_upper_arm, generate: {density_per_m2: 1500, geometry: visual}}",
      "upper_arm_skin.yaml");
  std::vector<std::string> sets = ppsbed::test::icubModelsSets(profile);
  const pps::TaxelLayout layout = layoutOf(sets);
  const Obj mesh = readObj(ppsbed::test::icubModelsPackage() + "/iCub/meshes/l_upper_arm.obj");
  const auto& taxels = layout.parts[static_cast<int>(SkinPart::kLeftForearm)];
  ASSERT_GE(taxels.size(), 20u);
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.v) box.extend(v);
  for (const auto& t : taxels) EXPECT_LT(distanceToMesh(mesh, t.p_LT), 1e-7) << t.p_LT.transpose();

  for (const char* o : {"perception.keypoints=oracle", "duration_s=10"}) sets.push_back(o);
  const sc::Scenario s = sc::loadScenario(staticReach(), sets);
  sc::RunOptions opt;
  opt.out_dir = testing::TempDir() + "/skin_upper_arm";
  opt.force = opt.quiet = true;
  sc::runScenario(s, opt);
  const kin::RobotModel robot = sc::loadRobot(s);
  const Eigen::VectorXd q0 = sc::initialConfiguration(robot, s);
  const auto q = ppsbed::test::timeseriesColumns(opt.out_dir, "q_");
  const auto active = ppsbed::test::timeseriesColumns(opt.out_dir, "active_l_forearm");
  const auto pc = ppsbed::test::timeseriesColumns(opt.out_dir, "P_C_l_forearm_");
  const int link = robot.linkIndex("l_upper_arm");
  int seen = 0;
  for (std::size_t row = 0; row < active.at("active_l_forearm").size(); ++row) {
    if (active.at("active_l_forearm")[row] != 1.0) continue;
    Eigen::VectorXd qr = q0;
    for (const auto& [name, values] : q)
      qr[robot.joints[robot.jointIndex(name.substr(2))].movable_index] = values[row];
    std::vector<Eigen::Isometry3d> X_RL;
    kin::linkPoses(robot, qr, X_RL);
    const Eigen::Vector3d p_R(pc.at("P_C_l_forearm_x")[row], pc.at("P_C_l_forearm_y")[row],
                              pc.at("P_C_l_forearm_z")[row]);
    const Eigen::Vector3d p_L = X_RL[link].inverse() * p_R;
    EXPECT_LT(box.exteriorDistance(p_L), 2e-3) << "row " << row << ": " << p_L.transpose();
    ++seen;
  }
  EXPECT_GE(seen, 5) << "the upper arm's skin never saw the human";
}
