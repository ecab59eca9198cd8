// setupRun(): the run's model and state, built stage by stage (run_stages.hpp).
#include <filesystem>
#include <iostream>

#include "core/input/files.hpp"
#include "core/input/input_error.hpp"
#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/pps/config.hpp"
#include "core/robot/profile_apply.hpp"
#include "scenarios/perception_profile.hpp"
#include "scenarios/robot_frames.hpp"
#include "scenarios/run_stages.hpp"
#include "scenarios/skin_taxels.hpp"
#include "scenarios/video_frame.hpp"

namespace ppsbed::scenarios {
namespace kin = core::kinematics;
namespace fs = std::filesystem;

namespace {

void prepareFolder(const RunOptions& o) {
  // Bad input (exit status 2 on the command line): std::invalid_argument.
  if (o.out_dir.empty()) throw core::InputError("no output folder given (--out DIR)");
  if (ppsbed::core::input::pathExists(o.out_dir)) {
    if (!o.force)
      throw core::InputError(o.out_dir +
                             ": output folder exists (use --force to replace its files)");
    for (const char* f : {"timeseries.csv", "events.csv", "summary.json", "config.yaml",
                          "timing.csv", "video.mp4", "perception.csv"})
      fs::remove(fs::path(o.out_dir) / f);
  }
  fs::create_directories(o.out_dir);
}

// The robot, its controller and its physics world. Joints that the controller never moves
// are locked in Bullet (one rigid body less to simulate per joint); the controlled arm (and
// the torso if enabled) stays dynamic.
void setupRobot(const Scenario& sc, RunModel& m, RunState& s) {
  m.robot = loadRobot(sc);
  m.q0 = initialConfiguration(m.robot, sc);
  s.controller = std::make_unique<core::control::ReachingController>(
      m.robot, sc.control, core::robot::roleArmSpec(sc.profile, sc.control.arm));
  const kin::ChainModel& chain = s.controller->chain();
  sim::world::WorldParams wp;
  wp.time_step = sc.physics_dt;
  wp.X_WR = sc.X_WR;
  m.controlled.assign(m.robot.numPositions(), false);
  for (int j = 0; j < chain.size(); ++j) {
    const bool torso = j < 3;
    if (!torso || sc.control.use_torso) m.controlled[chain.robot_position_index[j]] = true;
  }
  for (int k = 0; k < m.robot.numPositions(); ++k)
    if (!m.controlled[k]) wp.locked_joints[m.robot.joints[m.robot.movable[k]].name] = m.q0[k];
  s.world = std::make_unique<sim::world::RobotWorld>(m.robot, wp);
  s.world->resetJointPositions(m.q0);
  s.q_target = m.q0;
  s.q_chain = kin::chainPositions(chain, m.q0);
  s.q_now = m.q0;
  s.controller->reset(0.0, s.q_chain);
  s.X_RL.resize(m.robot.links.size());
  m.X_RW = sc.X_WR.inverse();
  m.l_cam = m.robot.linkIndex("l_eye_camera");
  m.r_cam = m.robot.linkIndex("r_eye_camera");
}

// The PPS, the human and the true-geometry probe. The human's capsules are in the physics
// world too: kinematic, no contact response, moved before every physics step whose contacts
// are read; their contacts with the robot are recorded (events "physics_contact").
void setupHuman(const Scenario& sc, RunModel& m, RunState& s) {
  m.pps = runPpsModel(sc, m.robot);  // the profile's skin parts
  s.pps_state = core::pps::PpsState(m.pps);
  for (int p = 0; p < core::kNumSkinParts; ++p)
    m.skin_link[p] = m.robot.linkIndex(std::string(core::kSkinPartFrames[p]));
  const bool right = sc.control.arm == core::control::Arm::kRight;
  m.hand_link = m.skin_link[right ? 3 : 1];
  m.forearm_link = m.skin_link[right ? 2 : 0];

  const YAML::Node human_node = section(sc, "human");
  s.mannequin = std::make_unique<sim::human::Mannequin>(
      sim::human::Mannequin::load(sim::human::mannequinSpec(human_node, sc.file, sc.base_dir)));
  // Targets may be given in a robot link's frame, taken at the initial configuration.
  s.motion = sim::human::makeMotion(human_node, s.mannequin->skeleton(), sc.file, sc.base_dir,
                                    sc.X_WR, robotFrames(m.robot, m.q0));
  // The profile's `parts` (checked against kPartNames, the probe's part names, at load).
  sim::clearance::LinkParts link_parts;
  for (const auto& [part, links] : sc.profile.parts)
    for (const auto& link : links)
      link_parts[link] = sim::clearance::robotPartFromName(part).value();
  s.probe = std::make_unique<sim::clearance::ClearanceProbe>(m.robot, link_parts);
  s.colliders = std::make_unique<sim::clearance::HumanColliders>(s.mannequin->capsules_W());
  s.colliders->addTo(s.world->collisionWorld(), sim::world::kOtherCollisionGroup,
                     sim::world::kRobotCollisionGroup);
  s.contacts.reserve(64);
}

// Rendering (camera perception or video), the keypoint network and the stereo pipeline.
// perception.keypoints picks the backend; the runner applies the latency to the whole
// perception result, so the keypoint stage itself has none.
void setupPerception(const Scenario& sc, RunModel& m, RunState& s) {
  const PerceptionConfig pc = perceptionConfig(sc);  // perception.profile applied
  m.stereo = pc.stereo;
  m.hand_point = pc.keypoints.hand_point;
  m.video = sc.video || m.options.video;
  m.X_RO = outsideCamera(sc.control.arm == core::control::Arm::kRight);
  m.camera = sc.perception != PerceptionMode::kOracle || m.video;
  if (m.camera) {
    sim::render::RenderParams rp;
    rp.intrinsics = sc.camera;
    rp.read_right_depth = false;
    s.renderer = std::make_unique<sim::render::StereoRenderer>(rp, sc.environment, &m.robot);
  }
  if (sc.perception != PerceptionMode::kOracle) {
    s.estimator = core::keypoints::makeKeypointsEstimator(pc.keypoints);
    s.stereo = std::make_unique<core::stereo::StereoPipeline>(m.stereo);
    s.stereo->setSelfModel(core::stereo::SelfModel(m.robot));
    s.perception = std::make_unique<FramePerception>(*s.estimator, *s.stereo, sc.parallel);
  }
  s.oracle.rng.seed(sc.seed);
  s.oracle.last_t.fill(-1e9);
}

// config.yaml, the log files, the video writer, timing.csv and the bookkeeping worker, which
// from here until finishRun() owns the probe, the log's rows and timing.csv (events may come
// from both threads).
void setupOutputs(const Scenario& sc, RunModel& m, RunState& s) {
  const std::string& dir = m.options.out_dir;
  writeFileAtomically(dir + "/config.yaml", core::config::toYaml(sc.resolved));
  const bool right = sc.control.arm == core::control::Arm::kRight;
  s.log = std::make_unique<RunLog>(
      dir, sc.avoidance, m.pps.threshold, m.control_dt,
      right ? std::vector{core::SkinPart::kRightForearm, core::SkinPart::kRightHand}
            : std::vector{core::SkinPart::kLeftForearm, core::SkinPart::kLeftHand});
  for (const auto& w : s.motion->reachWarnings()) {  // the motion is scripted: say when it misses
    s.log->event(w.t, "target_unreachable", w.message);
    std::cerr << sc.file << ": warning: " << w.message << "\n";
  }
  s.video_partial = dir + "/video.partial.mp4";
  if (m.video) {
    // H.264 (OpenCV's FFmpeg backend with Debian's libx264, yuv420p): plays in a browser.
    s.writer.emplace(s.video_partial, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                     1.0 / (sc.camera_every * sc.physics_dt),
                     videoFrameSize(sc.camera.width, sc.camera.height));
    if (!s.writer->isOpened())
      throw std::runtime_error(s.video_partial +
                               ": cannot open the video writer (OpenCV videoio/ffmpeg)");
  }
  s.timing = std::make_unique<AtomicFile>(dir + "/timing.csv");
  s.timing->write("t,control_solve_s,frame_render_s,frame_keypoints_s,frame_stereo_s\n");
  if (s.perception) s.perception_log = std::make_unique<PerceptionLog>(dir + "/perception.csv");
  s.bookkeeping = std::make_unique<Bookkeeping>(
      *s.probe, *s.log, *s.timing, s.controller->chain().joint_names, sc.safety,
      static_cast<int>(m.robot.links.size()), sc.parallel, s.times.clearance, s.times.log_worker);
}

}  // namespace

std::unique_ptr<Run> setupRun(const Scenario& sc, const RunOptions& options) {
  auto run = std::make_unique<Run>(sc.latency_s);
  RunModel& m = run->model;
  RunState& s = run->state;
  s.wall_start = Clock::now();
  prepareFolder(options);
  m.scenario = &sc;
  m.options = options;
  m.steps = static_cast<long>(std::llround(sc.duration_s / sc.physics_dt));
  m.control_dt = sc.control_every * sc.physics_dt;
  setupRobot(sc, m, s);
  setupHuman(sc, m, s);
  setupPerception(sc, m, s);
  setupOutputs(sc, m, s);
  return run;
}

}  // namespace ppsbed::scenarios
