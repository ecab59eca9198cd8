// ppsbed render [SCENARIO.yaml --at T] --out DIR: renders one stereo frame from the iCub's
// eyes and writes left.png, right.png, depth_left.png (visualised), depth_left.tiff (raw,
// m), depth_left_mm.png, labels_left.png (visualised), labels_left_raw.png (codes) and
// depth_right.tiff. `--robot-only` renders the robot in its room at the joint values given
// on the command line, without a scenario (and without a human).
#ifdef PPSBED_HAVE_RENDER
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/kinematics/robot_model.hpp"
#include "sim/render/head_kinematics.hpp"
#include "sim/render/image_io.hpp"
#include "sim/render/stereo_renderer.hpp"
#include "tools/ppsbed/command.hpp"

namespace {

namespace render = ppsbed::sim::render;
namespace kin = ppsbed::core::kinematics;

struct Options {
  std::string scenario;
  double at = 0.0;
  std::string out;
  bool robot_only = false;
  std::string urdf = std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf";
  ppsbed::core::CameraIntrinsics k;
  double neck_pitch_deg = 0, neck_roll_deg = 0, neck_yaw_deg = 0;
  double eyes_tilt_deg = 0, version_deg = 0, vergence_deg = 0;
  std::vector<std::string> joints;  // NAME=DEG
  bool no_room = false;
  std::string platform = "auto";
};

constexpr double kDeg = M_PI / 180.0;

void run(const Options& o) {
  if (o.out.empty()) throw ppsbed::cli::UsageError("render: --out DIR is required");
  if (!o.robot_only) {
    if (o.scenario.empty()) {
      throw ppsbed::cli::UsageError("render: give SCENARIO.yaml --at T, or --robot-only");
    }
    throw ppsbed::cli::UsageError("render: '" + o.scenario +
                                  "': the scenario loader (scenarios/) is not part of this "
                                  "build yet; use --robot-only");
  }
  const kin::RobotModel robot = kin::loadUrdfFile(o.urdf);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.numPositions());
  for (const std::string& j : o.joints) {
    const auto eq = j.find('=');
    if (eq == std::string::npos) {
      throw ppsbed::cli::UsageError("render: --joint '" + j + "': expected NAME=DEGREES");
    }
    const std::string name = j.substr(0, eq);
    double deg = 0;
    try {
      std::size_t used = 0;
      deg = std::stod(j.substr(eq + 1), &used);
      if (used != j.size() - eq - 1) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      throw ppsbed::cli::UsageError("render: --joint '" + j + "': '" + j.substr(eq + 1) +
                                    "' is not a number of degrees");
    }
    const kin::Joint* joint = nullptr;
    for (const kin::Joint& candidate : robot.joints) {
      if (candidate.name == name && candidate.movable_index >= 0) joint = &candidate;
    }
    if (joint == nullptr) {
      std::string names;
      for (const std::string& n : robot.positionNames()) names += " " + n;
      throw ppsbed::cli::UsageError("render: --joint '" + name +
                                    "': no revolute joint of that name in " + o.urdf +
                                    " (joints:" + names + ")");
    }
    q[joint->movable_index] = deg * kDeg;
  }
  render::HeadAngles head;
  head.neck_pitch = o.neck_pitch_deg * kDeg;
  head.neck_roll = o.neck_roll_deg * kDeg;
  head.neck_yaw = o.neck_yaw_deg * kDeg;
  head.eyes_tilt = o.eyes_tilt_deg * kDeg;
  head.version = o.version_deg * kDeg;
  head.vergence = o.vergence_deg * kDeg;
  render::setHeadJoints(robot, head, q);

  render::RenderParams params;
  params.intrinsics = o.k;
  params.platform = render::platformFromName(o.platform);
  render::EnvironmentParams room;
  room.enabled = !o.no_room;
  render::StereoRenderer renderer(params, room, &robot);
  const render::EyeChains eyes(robot);
  render::RobotPoses poses;
  render::robotPoses(robot, eyes, q, poses);
  render::SceneState scene;
  scene.t = o.at;
  scene.X_RL = poses.X_RL;
  scene.X_RCl = poses.X_RCl;
  scene.X_RCr = poses.X_RCr;
  const render::StereoRender frame = renderer.render(scene);
  render::writeRender(frame, o.out);
  std::cout << "rendered " << o.k.width << "x" << o.k.height << " stereo pair ("
            << renderer.lastTriangleCount() << " triangles per eye) with "
            << renderer.context().glRenderer() << " via EGL " << renderer.context().platformName()
            << " into " << o.out << "\n";
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("scenario", o->scenario, "scenario file (YAML)");
  app.add_option("--at", o->at, "sim time of the frame (s)")->capture_default_str();
  app.add_option("--out", o->out, "output folder")->required();
  app.add_flag("--robot-only", o->robot_only,
               "no scenario: the robot in its room at the given joints");
  app.add_option("--urdf", o->urdf, "robot model")->capture_default_str();
  app.add_option("--width", o->k.width, "image width (px)")->capture_default_str();
  app.add_option("--height", o->k.height, "image height (px)")->capture_default_str();
  app.add_option("--fx", o->k.fx, "focal length x (px)")->capture_default_str();
  app.add_option("--fy", o->k.fy, "focal length y (px)")->capture_default_str();
  app.add_option("--cx", o->k.cx, "principal point x (px)")->capture_default_str();
  app.add_option("--cy", o->k.cy, "principal point y (px)")->capture_default_str();
  app.add_option("--neck-pitch-deg", o->neck_pitch_deg, "neck pitch (deg)");
  app.add_option("--neck-roll-deg", o->neck_roll_deg, "neck roll (deg)");
  app.add_option("--neck-yaw-deg", o->neck_yaw_deg, "neck yaw (deg)");
  app.add_option("--eyes-tilt-deg", o->eyes_tilt_deg, "eyes tilt (deg)");
  app.add_option("--version-deg", o->version_deg, "eye version (deg)");
  app.add_option("--vergence-deg", o->vergence_deg, "eye vergence (deg)");
  app.add_option("--joint", o->joints, "any joint: NAME=DEG (repeatable)");
  app.add_flag("--no-room", o->no_room, "leave out floor, walls, table");
  app.add_option("--platform", o->platform, "EGL platform: auto, device, surfaceless, default")
      ->capture_default_str();
  app.callback([o] { run(*o); });
}

const ppsbed::cli::Registration reg{
    "render", "render one stereo frame from the iCub's eyes (colour, depth, labels)", setup};

}  // namespace
#endif
