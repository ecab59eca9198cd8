// The per-tick stages of a run (run_stages.hpp).
#include "scenarios/run_stages.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <iostream>

#include "scenarios/anatomical_truth.hpp"
#include "scenarios/oracle_perception.hpp"
#include "scenarios/stop_request.hpp"
#include "scenarios/video_frame.hpp"
#include "sim/render/ground_truth.hpp"

namespace ppsbed::scenarios {

TickPlan planTick(const RunModel& m, long k) {
  const Scenario& sc = *m.scenario;
  TickPlan p;
  p.t = k * sc.physics_dt;
  p.camera = k % sc.camera_every == 0;
  p.control = k % sc.control_every == 0;
  p.contacts = (k + 1) % sc.control_every == 0;
  return p;
}

void stepHuman(const RunModel& m, RunState& s, double t, bool skin) {
  Timed timed{s.times.human};
  sim::human::MotionStatus ms;
  s.motion->poseAt(t, s.pose, &ms);
  if (skin)
    s.mannequin->setPose(s.pose);
  else
    s.mannequin->setSkeletonPose(s.pose);
  for (int k = 0; k < core::kNumKeypoints; ++k)
    s.true_R[k] = m.X_RW * s.mannequin->keypoints_W()[k];
  s.colliders->update(s.mannequin->capsules_W());
}

void sense(const RunModel& m, RunState& s) {
  Timed timed{s.times.sense};
  s.world->linkPoses(s.X_WL);
  for (std::size_t i = 0; i < s.X_WL.size(); ++i) s.X_RL[i] = m.X_RW * s.X_WL[i];
}

namespace {

// A perceived frame is scored, drawn into the video and queued for release.
void finishFrame(const RunModel& m, RunState& s, const FrameTruth& ft, Perceived out,
                 const core::Keypoints2D& kp2d) {
  s.log->perceptionErrors().add(
      out.skeleton, ft.truth, kp2d, ft.truth2d, ft.p_R_camera ? &*ft.p_R_camera : nullptr,
      ft.p_R_camera ? &ft.in_view : nullptr,
      ft.p_R_camera ? core::stereo::HiddenTruth::kScored : core::stereo::HiddenTruth::kAbsent);
  if (m.video) {
    drawVideoFrame(ft, kp2d, s.stereo ? &s.stereo->disparity() : nullptr, m.pps.threshold,
                   s.video_frame);
    s.writer->write(s.video_frame);
  }
  s.released.push(ft.t, std::move(out));
}

}  // namespace

void landFrame(const RunModel& m, RunState& s) {
  FrameResult r = s.perception->collect();
  s.times.keypoints += r.keypoints_s;
  s.times.stereo += r.stereo_s;
  s.frame_keypoints = r.keypoints_s;
  s.frame_stereo = r.stereo_s;
  s.log->addPlausibility(r.report.plausibility);
  const bool lost = r.keypoints.status != core::keypoints::KeypointsStatus::kOk;
  if (lost != s.person_lost) {
    s.log->event(r.t, lost ? "person_lost" : "person_found",
                 lost ? "no person in view" : "keypoints found");
    s.person_lost = lost;
  }
  if (r.report.status != core::stereo::FrameStatus::kOk &&
      r.report.status != core::stereo::FrameStatus::kNoKeypoints)
    s.log->event(r.t, "no_3d", core::stereo::frameStatusName(r.report.status));
  if (s.perception_log) {
    const FrameTruth& ft = s.in_flight;
    s.perception_log->add({r.t, &ft.truth, &ft.truth2d, &r.keypoints.keypoints, &r.report,
                           &r.skeleton, &ft.in_view, ft.p_R_camera});
  }
  Perceived out;
  out.t = r.t;
  out.obstacles = std::move(r.obstacles);
  out.obstacles.t = r.t;
  out.skeleton = std::move(r.skeleton);
  out.skeleton.t = r.t;
  finishFrame(m, s, s.in_flight, std::move(out), r.keypoints.keypoints);
}

namespace {

void renderFrame(const RunModel& m, RunState& s, double t) {
  Timed timed{s.times.render};
  const auto t0 = Clock::now();
  const sim::render::HumanMeshView view = sim::render::humanMeshView(s.mannequin->mesh());
  sim::render::SceneState scene;
  scene.t = t;
  scene.X_WR = m.scenario->X_WR;
  scene.X_RL = s.X_RL;
  scene.human = &view;
  scene.X_RCl = s.X_RL[m.l_cam];
  scene.X_RCr = s.X_RL[m.r_cam];
  s.renderer->render(scene, s.render_out);
  if (m.video) {  // the video's outside view: the same scene from a third camera
    scene.X_RCl = scene.X_RCr = m.X_RO;
    s.renderer->render(scene, s.outside_out);
  }
  s.frame_render = seconds(t0, Clock::now());
}

// The frame's truth: 3D keypoints (visible where the camera sees them) and their pixels.
FrameTruth frameTruth(const RunModel& m, const RunState& s, double t) {
  FrameTruth ft;
  ft.t = t;
  ft.truth.t = t;
  if (m.camera) {
    // Camera perception is scored against the rig's anatomy (anatomical_truth.hpp); the
    // oracle against the keypoints it perceives.
    std::array<Eigen::Vector3d, core::kNumKeypoints> truth_R = s.true_R;
    std::optional<AnatomicalTruth> anatomy;
    if (m.scenario->perception != PerceptionMode::kOracle) {
      anatomy = anatomicalTruth(s.mannequin->skeleton(), s.mannequin->state());
      const auto p_W = anatomy->scored(m.hand_point);
      for (int i = 0; i < core::kNumKeypoints; ++i) truth_R[i] = m.X_RW * p_W[i];
      ft.p_R_camera = s.X_RL[m.l_cam].translation();
    }
    ft.truth2d = sim::render::trueKeypoints2D(truth_R, s.X_RL[m.l_cam], m.scenario->camera,
                                              s.render_out.frame.depth_left, t);
    if (anatomy)
      ft.in_view = whollyInView(*anatomy, m.X_RW.inverse() * s.X_RL[m.l_cam], m.scenario->camera,
                                ft.truth2d);
    for (int i = 0; i < core::kNumKeypoints; ++i)
      ft.truth.points[i] = {truth_R[i], ft.truth2d.points[i].valid};
  } else {
    for (int i = 0; i < core::kNumKeypoints; ++i) ft.truth.points[i] = {s.true_R[i], true};
  }
  if (m.video) {
    ft.left = s.render_out.frame.left.clone();
    ft.depth = s.render_out.frame.depth_left.clone();
    ft.outside = s.outside_out.frame.left.clone();
    for (int p = 0; p < core::kNumSkinParts; ++p)
      ft.pps_bars[p] = {s.pps_reading.parts[p].a_pps, s.pps_reading.parts[p].active};
  }
  return ft;
}

// Hands this frame's colour images to the network and stereo workers; the frame in flight
// is collected first.
void submitFrame(const RunModel& m, RunState& s, FrameTruth ft, double t) {
  (void)m;
  FrameJob job;
  job.frame = s.render_out.frame;
  job.frame.left = s.render_out.frame.left.clone();
  job.frame.right = s.render_out.frame.right.clone();
  job.frame.depth_left = cv::Mat();  // perception sees only the colour images
  job.frame.labels_left = cv::Mat();
  job.keypoints.t = t;
  job.keypoints.left_bgr = job.frame.left;
  core::keypoints::TrueKeypoints2D tk;
  for (int i = 0; i < core::kNumKeypoints; ++i)
    tk.points[i] = {ft.truth2d.points[i].uv_px, ft.truth2d.points[i].valid};
  job.keypoints.truth = tk;
  job.X_RL = s.X_RL;
  if (s.perception->pending()) landFrame(m, s);
  s.perception->submit(std::move(job));
  s.in_flight = std::move(ft);
}

}  // namespace

void perceive(const RunModel& m, RunState& s, double t) {
  const Scenario& sc = *m.scenario;
  if (m.camera) renderFrame(m, s, t);
  FrameTruth ft = frameTruth(m, s, t);
  if (sc.perception == PerceptionMode::kOracle) {
    Perceived out = oraclePerception(sc, m.stereo.skeleton.obstacle_part, s.true_R, t, s.oracle);
    finishFrame(m, s, ft, std::move(out), core::Keypoints2D{});
  } else {
    submitFrame(m, s, std::move(ft), t);
  }
}

void landDueFrame(const RunModel& m, RunState& s, double t) {
  if (s.perception && s.perception->pending() &&
      s.perception->pendingTime() + m.scenario->latency_s <= t + 1e-9)
    landFrame(m, s);
}

void predict(const RunModel& m, RunState& s, double t) {
  const Scenario& sc = *m.scenario;
  if (auto r = s.released.popReady(t)) {
    s.current = std::move(*r);
    s.have_current = true;
    s.current_released_at = t;
  }
  if (s.have_current && t - s.current_released_at > sc.obstacle_hold_s) {
    s.log->event(t, "obstacles_dropped",
                 fmt::format("no perception result for {:.3f} s", t - s.current_released_at));
    s.current = Perceived{};
    s.have_current = false;
  }
  for (int p = 0; p < core::kNumSkinParts; ++p) s.X_R_skin[p] = s.X_RL[m.skin_link[p]];
  Timed timed{s.times.pps};
  s.current.obstacles.t = t;
  core::pps::updatePps(m.pps, s.pps_state, s.X_R_skin, s.current.obstacles, s.pps_reading);
}

void control(const RunModel& m, RunState& s, double t) {
  const Scenario& sc = *m.scenario;
  const core::kinematics::ChainModel& chain = s.controller->chain();
  s.world->jointPositions(s.q_now);
  for (int j = 0; j < chain.size(); ++j) s.q_chain[j] = s.q_now[chain.robot_position_index[j]];
  {
    Timed timed{s.times.control};
    s.step = sc.avoidance
                 ? &s.controller->step(t, s.q_chain, s.pps_reading)
                 : &s.controller->step(t, s.q_chain, std::span<const core::PpsPartReading>());
  }
  for (int j = 0; j < chain.size(); ++j)
    if (m.controlled[chain.robot_position_index[j]])
      s.q_target[chain.robot_position_index[j]] = s.step->q_cmd[j];
  s.world->setPositionTargets(s.q_target);
}

void logPeriod(const RunModel& m, RunState& s, double t) {
  Timed timed{s.times.log};
  // The robot's speed: the faster of its hand and forearm skin frames over the period.
  const Eigen::Vector3d hand_p = s.X_RL[m.hand_link].translation();
  const Eigen::Vector3d forearm_p = s.X_RL[m.forearm_link].translation();
  double speed = 0.0;
  if (s.last_hand_p)
    speed = std::max((hand_p - *s.last_hand_p).norm(), (forearm_p - *s.last_forearm_p).norm()) /
            m.control_dt;
  s.last_hand_p = hand_p;
  s.last_forearm_p = forearm_p;
  // The period's inputs, copied into the bookkeeping's preallocated slot.
  TickInputs& in = s.bookkeeping->next();
  in.t = t;
  in.step = *s.step;
  in.pps = s.pps_reading;
  in.X_WL = s.X_WL;
  in.capsules = s.mannequin->capsules_W();
  in.true_keypoints_R = s.true_R;
  in.perceived = s.have_current ? s.current.skeleton : s.no_skeleton;
  in.obstacles = static_cast<int>(s.current.obstacles.items.size());
  in.robot_speed = speed;
  in.frame_render_s = s.frame_render;
  in.frame_keypoints_s = s.frame_keypoints;
  in.frame_stereo_s = s.frame_stereo;
  // Contacts found by the physics world's collision detection in the last step.
  s.colliders->collectContacts(s.world->collisionWorld(), s.contacts);
  in.touches.clear();
  std::array<bool, core::kNumHumanParts> seen{};
  for (const auto& c : s.contacts) {
    if (!(c.depth > 0.0) || seen[static_cast<int>(c.human)]) continue;
    seen[static_cast<int>(c.human)] = true;  // the bookkeeping assesses a part's first contact
    TouchReport& r = in.touches.emplace_back();
    r.human = c.human;
    r.link = s.world->linkOf(c.other);
    r.depth = c.depth;
    r.p_W = c.p_W_other;
    r.n_W = c.n_W;  // robot → human
    // The robot's effective mass and speed at the contact, for ISO/TS 15066 PFL.
    const sim::world::ContactInertia ci = s.world->contactInertia(c.other, r.p_W, r.n_W);
    r.robot_mass = ci.effective_mass;
    r.robot_normal_speed = ci.normal_speed;
  }
  s.bookkeeping->submit();
}

void stepPhysics(RunState& s) {
  Timed timed{s.times.physics};
  s.world->step();
}

namespace {
void reportProgress(const RunModel& m, RunState& s, double t) {
  if (m.options.quiet || t < s.progress_next || !isatty(2)) return;
  const Scenario& sc = *m.scenario;
  const double wall = seconds(s.wall_start, Clock::now());
  std::cerr << fmt::format("\r{}: t = {:.1f} / {:.1f} s, {:.1f}x real time   ", sc.name, t,
                           sc.duration_s, t / std::max(wall, 1e-9))
            << std::flush;
  ++s.progress_next;
}
}  // namespace

void tick(const RunModel& m, RunState& s, long k) {
  const TickPlan p = planTick(m, k);
  // The human is posed where its pose is read: at camera and control ticks, and in the step
  // before a control tick, whose collision detection gives that tick's contacts. Its
  // capsules have no contact response, so in the steps between nothing depends on them.
  if (p.camera || p.control || p.contacts) stepHuman(m, s, p.t, m.camera && p.camera);
  if (p.camera || p.control) sense(m, s);
  if (p.camera) perceive(m, s, p.t);
  if (p.control) {
    throwIfStopRequested(p.t);  // SIGINT/SIGTERM: stop here (stop_request.hpp)
    landDueFrame(m, s, p.t);
    predict(m, s, p.t);
    control(m, s, p.t);
    logPeriod(m, s, p.t);
    reportProgress(m, s, p.t);
  }
  if (k < m.steps) stepPhysics(s);
}

}  // namespace ppsbed::scenarios
