// ppsbed human FILE.yaml --at T [--bvh CLIP.bvh [--face-robot]] [--bone-map MAP.yaml]
// [--procedural]
//   prints the 13 true keypoints of the scenario's human at sim time T, in the robot's root
//   frame R (m), as JSON: the keypoints `ppsbed run` logs as true_* at T (the robot placed
//   at the scenario's robot.position). --bone-map: the clip's bone map with --bvh, else the
//   rigged model's (human.bone_map).
// ppsbed human --fit-rig OUT.yaml
//   fits the rig of the MakeHuman mesh and writes it (models/human/makehuman_rig.yaml).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/config/schema.hpp"
#include "core/kinematics/robot_model.hpp"
#include "scenarios/robot_frames.hpp"
#include "scenarios/scenario.hpp"
#include "sim/human/makehuman.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"
#include "tools/ppsbed/command.hpp"

namespace {

namespace human = ppsbed::sim::human;
namespace cfg = ppsbed::core::config;

struct Options {
  std::string file, bvh, fit_rig, bone_map;
  double at = 0.0;
  bool procedural = false, face_robot = false;
};

// The scenario as `ppsbed run` reads it: its human, where its robot stands (robot.position,
// X_WR; targets given in the root frame are placed through X_WR) and the robot's link frames
// at its initial joints (targets may name a link, as in `run`). Without a file: the human
// section's defaults.
struct Setting {
  YAML::Node resolved;
  std::string base_dir;
  Eigen::Isometry3d X_WR = human::defaultX_WR();
  human::RobotFrames frames;
};

Setting settingOf(const Options& o) {
  Setting st;
  if (!o.file.empty()) {
    const ppsbed::scenarios::Scenario s = ppsbed::scenarios::loadScenario(o.file);
    st.resolved = ppsbed::scenarios::section(s, "human");
    st.base_dir = s.base_dir;
    st.X_WR = s.X_WR;
    const auto robot = ppsbed::scenarios::loadRobot(s);  // the URDF through its profile
    st.frames =
        ppsbed::scenarios::robotFrames(robot, ppsbed::scenarios::initialConfiguration(robot, s));
  } else {
    static const cfg::NodePtr schema = cfg::Map({{"human", human::humanSchema()}});
    YAML::Node wrapped;
    wrapped["human"] = YAML::Node(YAML::NodeType::Map);
    st.resolved = cfg::resolve(*schema, wrapped, "<defaults>")["human"];
  }
  return st;
}

human::Mannequin loadBody(const human::MannequinSpec& spec) {
  try {
    return human::Mannequin::load(spec);
  } catch (const cfg::ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {  // a missing or unreadable body file is bad input
    throw ppsbed::cli::UsageError(std::string("human: ") + e.what());
  }
}

// The --bvh clip, placed at the human section's position and heading.
std::unique_ptr<human::Motion> clipMotion(const Options& o, const Setting& st,
                                          const human::Mannequin& body) {
  Eigen::Isometry3d X_WH0 = Eigen::Isometry3d::Identity();
  const auto p = st.resolved["position"];
  X_WH0.translation() = Eigen::Vector3d(p[0].as<double>(), p[1].as<double>(), p[2].as<double>());
  X_WH0.linear() = Eigen::AngleAxisd(st.resolved["heading_deg"].as<double>() * M_PI / 180,
                                     Eigen::Vector3d::UnitZ())
                       .toRotationMatrix();
  try {
    return human::makeBvhMotion(o.bvh, body.skeleton(), X_WH0, 0.0, 0.0, 1.0, false, o.bone_map,
                                o.face_robot ? &st.X_WR : nullptr);
  } catch (const cfg::ConfigError& e) {
    throw ppsbed::cli::UsageError(std::string("human --bvh: ") + e.what());
  }
}

void run(const Options& o) {
  if (!o.fit_rig.empty()) {
    const human::RawMesh mesh = human::loadMakeHumanMesh(human::findMakeHumanMesh());
    human::writeRig(human::fitMakeHumanRig(mesh), o.fit_rig, "Collada/human.zae");
    std::cout << "wrote " << o.fit_rig << "\n";
    return;
  }
  ppsbed::core::input::check<ppsbed::cli::UsageError>(
      std::isfinite(o.at), "human --at", "a finite sim time (s)",
      [&] { return ppsbed::core::input::number(o.at); });
  if (o.file.empty() && o.bvh.empty())
    throw ppsbed::cli::UsageError(
        "human: give a scenario FILE.yaml (with a human: section) or --bvh CLIP.bvh");
  const Setting st = settingOf(o);
  human::MannequinSpec spec = human::mannequinSpec(st.resolved, o.file, st.base_dir);
  if (!o.bone_map.empty() && !std::filesystem::is_regular_file(o.bone_map))
    throw ppsbed::cli::UsageError("human --bone-map: expected a bone map file, got no file '" +
                                  o.bone_map + "'");
  if (o.face_robot && o.bvh.empty())
    throw ppsbed::cli::UsageError("human --face-robot: expected --bvh CLIP.bvh with it");
  if (!o.bone_map.empty() && o.bvh.empty()) spec.bone_map_path = o.bone_map;
  if (o.procedural) spec.kind = human::ModelKind::kProcedural;
  human::Mannequin body = loadBody(spec);
  const std::unique_ptr<human::Motion> motion =
      !o.bvh.empty() ? clipMotion(o, st, body)
                     : human::makeMotion(st.resolved, body.skeleton(), o.file, st.base_dir, st.X_WR,
                                         st.frames);
  human::HumanPose pose;
  human::MotionStatus status;
  motion->poseAt(o.at, pose, &status);
  body.setPose(pose);
  nlohmann::ordered_json out;
  out["t"] = o.at;
  out["frame"] = "root";
  out["model"] = spec.kind == human::ModelKind::kProcedural ? "procedural" : body.source();
  nlohmann::ordered_json kp;
  const Eigen::Isometry3d X_RW = st.X_WR.inverse();
  for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k) {
    const Eigen::Vector3d p = X_RW * body.keypoints_W()[k];
    kp[std::string(ppsbed::core::kKeypointNames[k])] = {p.x(), p.y(), p.z()};
  }
  out["keypoints"] = kp;
  out["unreachable_targets"] = status.unreachable_targets;
  out["worst_miss"] = status.worst_miss;
  std::cout << out.dump(2) << "\n";
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "scenario file with a human: section");
  app.add_option("--at", o->at, "sim time (s)");
  app.add_option("--bvh", o->bvh, "play this BVH clip instead of the scripted motion");
  app.add_option("--bone-map", o->bone_map,
                 "bone map (YAML, bones: {FILE_BONE: joint}) of the --bvh clip, else of the "
                 "rigged model (human.model: file)");
  app.add_flag("--face-robot", o->face_robot,
               "turn the --bvh clip so that its pelvis faces the robot at the first frame");
  app.add_flag("--procedural", o->procedural, "use the procedural mannequin");
  app.add_option("--fit-rig", o->fit_rig, "fit the MakeHuman rig and write it to this file");
  app.callback([o] { run(*o); });
}

const ppsbed::cli::Registration reg{
    "human", "the human mannequin: true keypoints at a time, rig fitting", setup};

}  // namespace
