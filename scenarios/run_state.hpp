#pragma once
// A run as the stage functions see it (run_stages.hpp), split as MuJoCo splits mjModel and
// mjData: RunModel is what the set-up fixed (the robot, the PPS model, rates, indices),
// RunState everything the stages change (the worlds, the controller, perception, the log).
//
// RunState owns objects that refer to each other (the bookkeeping to the log and the probe,
// frame perception to its network and stereo stages), so it is built once in place by
// setupRun() and never moved; its members are declared in the order they are built, which
// makes the worker threads join before what they work on is destroyed.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/kinematics/robot_model.hpp"
#include "core/perception/keypoints/delay_line.hpp"
#include "core/perception/keypoints/estimator.hpp"
#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/perception/stereo/stereo_pipeline.hpp"
#include "core/pps/pps.hpp"
#include "scenarios/atomic_file.hpp"
#include "scenarios/bookkeeping.hpp"
#include "scenarios/frame_perception.hpp"
#include "scenarios/perception_log.hpp"
#include "scenarios/run_log.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/stage_timer.hpp"
#include "sim/clearance/clearance.hpp"
#include "sim/clearance/human_colliders.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"
#include "sim/render/stereo_renderer.hpp"
#include "sim/world/robot_world.hpp"

namespace ppsbed::scenarios {

// One perception result as it is released to the PPS (after the latency).
struct Perceived {
  double t = 0.0;
  core::Obstacles obstacles;
  core::Skeleton3D skeleton;
};

// What the runner keeps of a camera frame while its perception runs: the truth to score it
// against, and for the video the images and the PPS bars at the frame's time.
struct FrameTruth {
  double t = 0.0;
  core::Skeleton3D truth;
  core::Keypoints2D truth2d;
  cv::Mat left, depth, outside;  // outside: the video's outside view (video_frame.hpp)
  std::array<std::pair<double, bool>, core::kNumSkinParts> pps_bars{};
  std::optional<Eigen::Vector3d> p_R_camera;        // camera perception: the left eye, for ranges
  std::array<bool, core::kNumKeypoints> in_view{};  // camera perception: whollyInView()
};

struct RunModel {
  const Scenario* scenario = nullptr;
  RunOptions options;
  core::kinematics::RobotModel robot;
  Eigen::VectorXd q0;            // initial configuration, every movable joint (rad)
  std::vector<bool> controlled;  // per movable joint: moved by the controller
  core::pps::PpsModel pps;
  std::array<int, core::kNumSkinParts> skin_link{};  // link index of each skin frame
  int hand_link = -1, forearm_link = -1;             // the controlled arm's skin links
  int l_cam = -1, r_cam = -1;                        // eye camera links
  Eigen::Isometry3d X_RW = Eigen::Isometry3d::Identity();
  core::stereo::StereoParams stereo;  // with the scenario's valences, radius and hold time
  core::keypoints::HandPoint hand_point = core::keypoints::HandPoint::kWrist;  // scored hand
  bool camera = false;  // frames are rendered (camera perception or video)
  bool video = false;
  Eigen::Isometry3d X_RO = Eigen::Isometry3d::Identity();  // the video's outside camera in R
  long steps = 0;                                          // physics steps of the run
  double control_dt = 0.0;
};

// The oracle backend's state: the last kept position of every keypoint and when it was seen.
struct OracleState {
  std::mt19937_64 rng;
  std::array<Eigen::Vector3d, core::kNumKeypoints> last{};
  std::array<double, core::kNumKeypoints> last_t{};
};

struct RunState {
  explicit RunState(double latency_s) : released(latency_s) {}
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;

  StageTimes times;
  Clock::time_point wall_start;

  // The robot (set-up: robot stage).
  std::unique_ptr<core::control::ReachingController> controller;
  std::unique_ptr<sim::world::RobotWorld> world;
  Eigen::VectorXd q_target, q_chain, q_now;   // all joints / chain order / all joints (rad)
  std::vector<Eigen::Isometry3d> X_WL, X_RL;  // link poses, refreshed by sense()
  std::array<Eigen::Isometry3d, core::kNumSkinParts> X_R_skin;
  const core::control::ControlStep* step = nullptr;  // the last control period's

  // The PPS and the human (set-up: human stage).
  core::pps::PpsState pps_state;
  core::PpsReading pps_reading;
  std::unique_ptr<sim::human::Mannequin> mannequin;
  std::unique_ptr<sim::human::Motion> motion;
  sim::human::HumanPose pose;
  std::array<Eigen::Vector3d, core::kNumKeypoints> true_R{};  // true keypoints, root frame
  std::unique_ptr<sim::clearance::ClearanceProbe> probe;
  std::unique_ptr<sim::clearance::HumanColliders> colliders;
  std::vector<sim::clearance::HumanContact> contacts;

  // Perception (set-up: perception stage).
  std::unique_ptr<sim::render::StereoRenderer> renderer;
  std::unique_ptr<core::keypoints::Keypoints2DEstimator> estimator;
  std::unique_ptr<core::stereo::StereoPipeline> stereo;
  std::unique_ptr<FramePerception> perception;  // after the stages it refers to
  sim::render::StereoRender render_out;
  sim::render::StereoRender outside_out;  // the video's outside view (left image only)
  FrameTruth in_flight;                   // the truth of the frame being perceived
  core::keypoints::DelayLine<Perceived> released;
  Perceived current;  // the perception result the PPS uses
  bool have_current = false;
  double current_released_at = -1e9;
  OracleState oracle;
  bool person_lost = false;  // the network's last frame found nobody
  double frame_render = 0, frame_keypoints = 0, frame_stereo = 0;  // the last frame's (s)

  // Outputs (set-up: outputs stage).
  std::unique_ptr<RunLog> log;
  std::optional<cv::VideoWriter> writer;
  std::string video_partial;
  cv::Mat video_frame;
  std::unique_ptr<AtomicFile> timing;
  std::unique_ptr<PerceptionLog> perception_log;  // camera perception only
  std::unique_ptr<Bookkeeping> bookkeeping;       // last: its worker uses the log and the probe
  std::optional<Eigen::Vector3d> last_hand_p, last_forearm_p;
  core::Skeleton3D no_skeleton;
  int progress_next = 1;
};

}  // namespace ppsbed::scenarios
