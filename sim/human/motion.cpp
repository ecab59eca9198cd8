#include "sim/human/motion.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/input/files.hpp"
#include "sim/human/bvh.hpp"
#include "sim/human/dofs.hpp"
#include "sim/human/ik.hpp"
#include "sim/human/target_path.hpp"

namespace ppsbed::sim::human {
namespace {

namespace cfg = core::config;
constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d vec3(const YAML::Node& n) {
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

std::string resolvePath(const std::string& p, const std::string& base_dir) {
  if (p.empty() || std::filesystem::path(p).is_absolute() || base_dir.empty()) return p;
  return (std::filesystem::path(base_dir) / p).string();
}

Eigen::Isometry3d placement(const Eigen::Vector3d& p, double heading) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  X.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

double clipHeading(const BvhClip& clip) {
  if (clip.q.empty()) return 0.0;
  const Eigen::Vector3d f = clip.q[0][0] * Eigen::Vector3d::UnitX();  // the pelvis's forward
  return std::atan2(f.y(), f.x());
}

double faceRobotTurn(const BvhClip& clip, const Eigen::Isometry3d& X_WH0,
                     const Eigen::Isometry3d& X_WR) {
  const Eigen::Vector3d p_H0R = X_WH0.inverse() * X_WR.translation();
  return std::atan2(p_H0R.y(), p_H0R.x()) - clipHeading(clip);
}

namespace {

enum class Profile { kMinimumJerk, kCubic };
double profile(Profile p, double s) {
  s = std::clamp(s, 0.0, 1.0);
  if (p == Profile::kCubic) return s * s * (3 - 2 * s);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

struct Target {
  IkChain chain;
  TargetPath path;
};

// Solve order: the head first (it moves the shoulders), then elbows (they move the body),
// then the hands.
int solvePass(IkChain c) {
  if (c == IkChain::kHead) return 0;
  if (c == IkChain::kLeftElbow || c == IkChain::kRightElbow) return 1;
  return 2;
}

class ScriptedMotion final : public Motion {
 public:
  ScriptedMotion(const SkeletonModel& sk, Eigen::Isometry3d X_WH0, Profile prof)
      : sk_(sk), X_WH0_(X_WH0), profile_(prof) {}

  // Joint-angle keyframes: DOF vectors (rad, dofTable() order).
  std::vector<double> key_t;
  std::vector<std::vector<double>> key_angles;
  // Pelvis path: offsets in H0 and headings.
  std::vector<double> path_t;
  std::vector<Eigen::Vector3d> path_offset;
  std::vector<double> path_heading;
  std::vector<Target> targets;
  std::unique_ptr<BvhClip> clip;
  double clip_shift = 0, clip_rate = 1;
  bool clip_loop = false;
  Eigen::Isometry3d X_H0C = Eigen::Isometry3d::Identity();  // clip placement in H0

  // Base pose: pelvis path + keyframes (or the clip), no targets.
  void basePose(double t, HumanPose& pose) const {
    pose = HumanPose{};
    Eigen::Isometry3d X_H0H = Eigen::Isometry3d::Identity();
    if (!path_t.empty()) {
      std::size_t i = 0;
      while (i + 1 < path_t.size() && t >= path_t[i + 1]) ++i;
      double s = 0;
      std::size_t k = i;
      if (i + 1 < path_t.size() && t > path_t[i]) {
        s = profile(profile_, (t - path_t[i]) / (path_t[i + 1] - path_t[i]));
        k = i + 1;
      }
      const Eigen::Vector3d off = (1 - s) * path_offset[i] + s * path_offset[k];
      const double head = (1 - s) * path_heading[i] + s * path_heading[k];
      X_H0H = placement(off, head);
    }
    pose.X_WH = X_WH0_ * X_H0H;
    if (clip) {
      pose.X_WH = pose.X_WH * X_H0C;
      bvhPose(*clip, (t - clip_shift) * clip_rate, clip_loop, pose);
      return;
    }
    if (key_t.empty()) return;
    std::size_t i = 0;
    while (i + 1 < key_t.size() && t >= key_t[i + 1]) ++i;
    const auto& a0 = key_angles[i];
    if (i + 1 >= key_t.size() || t <= key_t[i]) {
      dofsToRotations(t < key_t[0] ? key_angles[0] : a0, pose.q);
      return;
    }
    const double s = profile(profile_, (t - key_t[i]) / (key_t[i + 1] - key_t[i]));
    const auto& a1 = key_angles[i + 1];
    for (std::size_t d = 0; d < a0.size(); ++d) scratch_[d] = (1 - s) * a0[d] + s * a1[d];
    dofsToRotations(scratch_, pose.q);
  }

  void poseAt(double t, HumanPose& pose, MotionStatus* status) const override {
    basePose(t, pose);
    MotionStatus st;
    for (int pass = 0; pass < 3; ++pass)
      for (const auto& tg : targets) {
        if (solvePass(tg.chain) != pass) continue;
        if (t < tg.path.t_start || (tg.path.back && t >= tg.path.t_back_end)) continue;
        forwardKinematics(sk_, pose, state_);
        const auto goal = targetGoal(tg.path, t, ikEndPoint(sk_, tg.chain, state_));
        const IkResult r = pass == 1 ? solveElbowLead(sk_, tg.chain == IkChain::kLeftElbow,
                                                      goal->p_W, goal->engage, pose, state_)
                                     : solveIk(sk_, tg.chain, goal->p_W, pose, state_);
        if (!r.reached) {
          ++st.unreachable_targets;
          st.worst_miss = std::max(st.worst_miss, r.miss);
        }
      }
    if (status) *status = st;
  }

  const std::vector<ReachWarning>& reachWarnings() const override { return warnings; }
  std::vector<ReachWarning> warnings;

  double duration() const override {
    if (clip && clip_loop) return std::numeric_limits<double>::infinity();
    double d = 0;
    if (!key_t.empty()) d = std::max(d, key_t.back());
    if (!path_t.empty()) d = std::max(d, path_t.back());
    for (const auto& tg : targets)
      d = std::max(d, tg.path.back ? tg.path.t_back_end : tg.path.t_arrive);
    if (clip) d = std::max(d, clip_shift + clip->duration() / clip_rate);
    return d;
  }

  // Where the base pose has the target's keypoint at t.
  Eigen::Vector3d baseEndPoint(IkChain chain, double t) const {
    HumanPose pose;
    basePose(t, pose);
    forwardKinematics(sk_, pose, state_);
    return ikEndPoint(sk_, chain, state_);
  }

  // Fills in the legs' times from the distances and speeds (target_path.hpp).
  void timeTarget(Target& tg, double speed, double start_speed) const {
    TargetPath& g = tg.path;
    if (!g.from_W) {
      const double d_in = (baseEndPoint(tg.chain, g.t_arrive) - g.p_W).norm();
      g.t_start = g.t_arrive - d_in / speed;
      const double d_out = (baseEndPoint(tg.chain, g.t_hold_end) - g.p_W).norm();
      g.t_back_end = g.t_hold_end + std::max(d_out / speed, 1e-3);
      if (g.t_arrive - g.t_start < 1e-3) g.t_start = g.t_arrive - 1e-3;
      return;
    }
    const double d_line = std::max((g.p_W - *g.from_W).norm() / speed, 1e-3);
    g.t_from = g.t_arrive - d_line;
    g.t_start = g.t_from -
                std::max((baseEndPoint(tg.chain, g.t_from) - *g.from_W).norm() / start_speed, 1e-3);
    g.t_back_from = g.t_hold_end + d_line;
    g.t_back_end =
        g.t_back_from +
        std::max((baseEndPoint(tg.chain, g.t_back_from) - *g.from_W).norm() / start_speed, 1e-3);
  }

  // How far the keypoint of target k is from `goal` in the whole pose at t.
  double missAt(std::size_t k, double t, const Eigen::Vector3d& goal) const {
    HumanPose pose;
    poseAt(t, pose, nullptr);
    forwardKinematics(sk_, pose, state_);
    return (ikEndPoint(sk_, targets[k].chain, state_) - goal).norm();
  }

  mutable std::vector<double> scratch_ = std::vector<double>(dofTable().size(), 0.0);

 private:
  const SkeletonModel sk_;
  Eigen::Isometry3d X_WH0_;
  Profile profile_;
  mutable SkeletonState state_;
};

IkChain chainOfPart(const std::string& part) {
  if (part == "l_hand") return IkChain::kLeftArm;
  if (part == "r_hand") return IkChain::kRightArm;
  if (part == "l_elbow") return IkChain::kLeftElbow;
  if (part == "r_elbow") return IkChain::kRightElbow;
  return IkChain::kHead;
}

// X_WF of a target's frame: root, world, or a robot link at the initial configuration.
Eigen::Isometry3d frameInWorld(const std::string& frame, const Eigen::Isometry3d& X_WR,
                               const RobotFrames& frames, const std::string& file,
                               const std::string& key) {
  if (frame == "world") return Eigen::Isometry3d::Identity();
  if (frame == "root") return X_WR;
  if (frames.X_RF)
    if (const auto X_RF = frames.X_RF(frame)) return X_WR * *X_RF;
  std::vector<std::string> valid = {"root", "world"};
  valid.insert(valid.end(), frames.names.begin(), frames.names.end());
  std::string list;
  for (const auto& n : valid) list += (list.empty() ? "" : ", ") + n;
  const auto near = cfg::closestMatch(frame, valid);
  throw cfg::ConfigError(
      file + ": key '" + key + ".frame': unknown frame '" + frame + "'" +
      (near ? " (did you mean '" + *near + "'?)" : std::string()) + "; expected one of: " + list +
      (frames.X_RF ? "" : " (robot links are known where the robot is loaded: run, render)"));
}

Target parseTarget(const YAML::Node& tn, const ScriptedMotion& m, const std::string& file,
                   const std::string& key, const Eigen::Isometry3d& X_WR,
                   const RobotFrames& frames) {
  Target tg;
  tg.chain = chainOfPart(tn["part"].as<std::string>());
  const Eigen::Isometry3d X_WF =
      frameInWorld(tn["frame"].as<std::string>(), X_WR, frames, file, key);
  const bool has_p = tn["p"].IsDefined(), has_approach = tn["approach"].IsDefined();
  if (has_p == has_approach)
    throw cfg::ConfigError(file + ": key '" + key +
                           "': give either p (with an optional from) or "
                           "approach, got " +
                           (has_p ? "both" : "neither"));
  if (has_approach && tn["from"].IsDefined())
    throw cfg::ConfigError(file + ": key '" + key +
                           ".from': approach sets the start point itself; "
                           "give from only with p");
  if (has_p) {
    tg.path.p_W = X_WF * vec3(tn["p"]);
    if (tn["from"].IsDefined()) tg.path.from_W = X_WF * vec3(tn["from"]);
  } else {
    const YAML::Node a = tn["approach"];
    const Eigen::Vector3d u = approachDirection(a["azimuth_deg"].as<double>() * kDeg,
                                                a["elevation_deg"].as<double>() * kDeg);
    const Eigen::Vector3d aim = vec3(a["aim"]);
    tg.path.from_W = X_WF * Eigen::Vector3d(aim + a["start_distance"].as<double>() * u);
    tg.path.p_W = X_WF * Eigen::Vector3d(aim - a["overshoot"].as<double>() * u);
  }
  tg.path.t_arrive = tn["t_arrive"].as<double>();
  tg.path.t_hold_end = tg.path.t_arrive + tn["hold"].as<double>();
  tg.path.back = tn["back"].as<bool>();
  const double speed = tn["speed"].as<double>();
  m.timeTarget(tg, speed, tn["start_speed"].IsDefined() ? tn["start_speed"].as<double>() : speed);
  return tg;
}

// A warning for each goal of target i (from, p) that the whole pose misses by > 1 cm.
void warnIfUnreachable(ScriptedMotion& m, const YAML::Node& h, std::size_t i) {
  const Target& tg = m.targets[i];
  const std::string part = h["targets"][i]["part"].as<std::string>();
  std::vector<std::pair<const char*, double>> checks;
  if (tg.path.from_W) checks.push_back({"from", tg.path.t_from});
  checks.push_back({"p", tg.path.t_arrive});
  for (const auto& [what, t] : checks) {
    const Eigen::Vector3d goal = std::string(what) == "p" ? tg.path.p_W : *tg.path.from_W;
    const double miss = m.missAt(i, t, goal);
    if (miss <= kReachWarningMiss) continue;
    char text[200];
    std::snprintf(text, sizeof text,
                  "human.targets.%zu (%s): %s is out of the mannequin's reach: missed by %.3f m "
                  "at t = %.3f s",
                  i, part.c_str(), what, miss, t);
    m.warnings.push_back({static_cast<int>(i), t, miss, text});
  }
}

}  // namespace

Eigen::Isometry3d defaultX_WR() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.60);
  return X;
}

namespace {
// One `human.targets` entry. The optional keys are absent from config.yaml unless given.
cfg::NodePtr targetSchema() {
  using namespace cfg;
  return Map(
      {{"part", RequiredString("which keypoint moves (elbows: elbow-led, the body steps in)",
                               {"l_hand", "r_hand", "head", "l_elbow", "r_elbow"})},
       {"frame", String("root",
                        "frame of p, from and approach: root (robot root R), world (W), or a "
                        "robot link (l_palm, l_hand_ee, l_forearm_skin, l_upper_arm, ...) at the "
                        "robot's initial configuration")},
       {"p", Optional(Vector({}, "target point (m); or give approach", 3))},
       {"t_arrive", RequiredDouble("time the keypoint reaches p (s)", 0)},
       {"hold", Double(0.0, "time it stays at p (s)", 0)},
       {"back", Bool(true, "return to the base pose after the hold")},
       {"speed", Double(0.5, "mean speed of the approach and the return (m/s)", 0.01, 5.0)},
       {"from",
        Optional(Vector({}, "start of the straight approach to p (m; base pose → from → p)", 3))},
       {"start_speed",
        Optional(Double(0.5, "mean speed of the legs base pose ↔ from (m/s; default: speed)", 0.01,
                        5.0))},
       {"approach",
        OptionalMap(
            {{"azimuth_deg",
              RequiredDouble("approach direction u: azimuth in frame (deg)", -360, 360)},
             {"elevation_deg", Double(0.0, "approach direction u: elevation (deg)", -90, 90)},
             {"start_distance", RequiredDouble("from = aim + start_distance·u (m)", 0.0)},
             {"overshoot", Double(0.0, "p = aim − overshoot·u: how far past the aim (m)", 0.0)},
             {"aim", Vector({0, 0, 0}, "the point aimed at, in frame (m)", 3)}},
            "instead of p and from: u = (cos el cos az, cos el sin az, sin el)")}});
}
}  // namespace

cfg::NodePtr humanSchema() {
  using namespace cfg;
  return Map(
      {{"model", String("makehuman",
                        "body: makehuman (the rigged MakeHuman mesh), procedural (capsules), or "
                        "file (a rigged model + bone_map)",
                        {"makehuman", "procedural", "file"})},
       {"file", String("",
                       "model: file — the rigged model (glTF/FBX/DAE/X); model: makehuman — "
                       "another copy of human.zae (empty: the installed one)")},
       {"bone_map",
        String("", "model: file — YAML map from the file's bone names to the skeleton's joints")},
       {"rig", String("", "model: makehuman — rig file (empty: models/human/makehuman_rig.yaml)")},
       {"height", Double(1.75, "body height, floor to head top (m)", 1.0, 2.3)},
       {"position",
        Vector({-0.75, 0.0, 0.0},
               "X_WH0: where the body frame (floor below the pelvis) stands in the world (m)", 3)},
       {"heading_deg",
        Double(0.0, "X_WH0: heading about z (deg); 0 faces +x (the robot)", -360, 360)},
       {"interpolation",
        String("minimum_jerk", "time profile between keyframes", {"minimum_jerk", "cubic"})},
       {"keyframes",
        List(Map({{"t", RequiredDouble("time (s); increasing")},
                  {"joints_deg", OpenMap(Double(0, "angle (deg)"),
                                         "anatomical joint angles (sim/human/dofs.hpp); unnamed "
                                         "ones keep the previous keyframe's value")}}),
             "joint-angle keyframes")},
       {"pelvis",
        List(
            Map({{"t", RequiredDouble("time (s); increasing")},
                 {"offset",
                  Vector({0, 0, 0},
                         "body frame offset from the placement, in the placement's frame (m)", 3)},
                 {"heading_deg", Double(0, "heading relative to the placement (deg)", -360, 360)}}),
            "pelvis translation and heading keyframes")},
       {"targets", List(targetSchema(), "Cartesian targets for the hands, elbows and the head")},
       {"bvh",
        Map({{"file", String("", "BVH clip to play instead of the keyframes (empty: none)")},
             {"bone_map", String("", "bone map of the clip (empty: the CMU skeleton)")},
             {"scale", Double(0.0, "clip units to m (0: from the leg lengths)", 0)},
             {"time_shift", Double(0.0, "sim time at which the clip starts (s)")},
             {"rate", Double(1.0, "playback rate (1 = real time)", 0.01, 100)},
             {"loop", Bool(false, "repeat the clip")},
             {"heading_deg", Double(0.0, "clip heading in the placement frame (deg)", -360, 360)},
             {"face_robot",
              cfg::Optional(Bool(false,
                                 "turn the clip so that its pelvis faces the robot's root "
                                 "at the clip's first frame (heading_deg then turns on "
                                 "from there)"))}},
            "recorded motion")}},
      "the human: body, placement and motion");
}

MannequinSpec mannequinSpec(const YAML::Node& h, const std::string& file,
                            const std::string& base_dir) {
  MannequinSpec spec;
  const std::string model = h["model"].as<std::string>();
  spec.height = h["height"].as<double>();
  spec.mesh_path = resolvePath(h["file"].as<std::string>(), base_dir);
  spec.rig_path = resolvePath(h["rig"].as<std::string>(), base_dir);
  spec.bone_map_path = resolvePath(h["bone_map"].as<std::string>(), base_dir);
  if (model == "procedural")
    spec.kind = ModelKind::kProcedural;
  else if (model == "file") {
    spec.kind = ModelKind::kRiggedFile;
    if (spec.mesh_path.empty())
      throw cfg::ConfigError(file + ": key 'human.file': model 'file' needs a rigged model file");
    if (spec.bone_map_path.empty())
      throw cfg::ConfigError(file + ": key 'human.bone_map': model 'file' needs a bone map");
  } else
    spec.kind = ModelKind::kMakeHuman;
  for (const auto& [key, p] : {std::pair{"file", spec.mesh_path},
                               {"rig", spec.rig_path},
                               {"bone_map", spec.bone_map_path}})
    if (!p.empty() && !ppsbed::core::input::pathExists(p))
      throw cfg::ConfigError(file + ": key 'human." + key + "': file '" + p + "' does not exist");
  return spec;
}

std::unique_ptr<Motion> makeMotion(const YAML::Node& h, const SkeletonModel& sk,
                                   const std::string& file, const std::string& base_dir,
                                   const Eigen::Isometry3d& X_WR, const RobotFrames& frames) {
  const Eigen::Isometry3d X_WH0 =
      placement(vec3(h["position"]), h["heading_deg"].as<double>() * kDeg);
  const Profile prof =
      h["interpolation"].as<std::string>() == "cubic" ? Profile::kCubic : Profile::kMinimumJerk;
  auto m = std::make_unique<ScriptedMotion>(sk, X_WH0, prof);
  const auto& table = dofTable();
  std::vector<std::string> names;
  for (const auto& d : table) names.push_back(d.name);
  std::vector<double> current(table.size(), 0.0);
  int k = 0;
  for (const auto& kf : h["keyframes"]) {
    const std::string key = "human.keyframes." + std::to_string(k);
    const double t = kf["t"].as<double>();
    if (!m->key_t.empty() && t <= m->key_t.back())
      throw cfg::ConfigError(file + ": key '" + key + ".t': time " + std::to_string(t) +
                             " s goes backwards (must be after " + std::to_string(m->key_t.back()) +
                             " s)");
    for (const auto& kv : kf["joints_deg"]) {
      const std::string name = kv.first.as<std::string>();
      const int d = dofIndex(name);
      if (d < 0) {
        const auto near = cfg::closestMatch(name, names);
        throw cfg::ConfigError(file + ": key '" + key + ".joints_deg." + name +
                               "': unknown joint angle" +
                               (near ? " (did you mean '" + *near + "'?)" : std::string()));
      }
      current[d] = kv.second.as<double>() * kDeg;
    }
    m->key_t.push_back(t);
    m->key_angles.push_back(current);
    ++k;
  }
  k = 0;
  for (const auto& pk : h["pelvis"]) {
    const double t = pk["t"].as<double>();
    if (!m->path_t.empty() && t <= m->path_t.back())
      throw cfg::ConfigError(file + ": key 'human.pelvis." + std::to_string(k) + ".t': time " +
                             std::to_string(t) + " s goes backwards (must be after " +
                             std::to_string(m->path_t.back()) + " s)");
    m->path_t.push_back(t);
    m->path_offset.push_back(vec3(pk["offset"]));
    m->path_heading.push_back(pk["heading_deg"].as<double>() * kDeg);
    ++k;
  }
  const YAML::Node bvh = h["bvh"];
  if (!bvh["file"].as<std::string>().empty()) {
    const std::string path = resolvePath(bvh["file"].as<std::string>(), base_dir);
    try {
      m->clip = std::make_unique<BvhClip>(
          loadBvh(path, sk, resolvePath(bvh["bone_map"].as<std::string>(), base_dir),
                  bvh["scale"].as<double>()));
    } catch (const cfg::ConfigError& e) {
      throw cfg::ConfigError(file + ": key 'human.bvh.file': " + e.what());
    }
    m->clip_shift = bvh["time_shift"].as<double>();
    m->clip_rate = bvh["rate"].as<double>();
    m->clip_loop = bvh["loop"].as<bool>();
    const double turn =
        bvh["face_robot"].as<bool>(false) ? faceRobotTurn(*m->clip, X_WH0, X_WR) : 0;
    m->X_H0C = placement(Eigen::Vector3d::Zero(), turn + bvh["heading_deg"].as<double>() * kDeg);
  }
  k = 0;
  for (const auto& tn : h["targets"]) {
    const std::string key = "human.targets." + std::to_string(k++);
    m->targets.push_back(parseTarget(tn, *m, file, key, X_WR, frames));
  }
  for (std::size_t i = 0; i < m->targets.size(); ++i) warnIfUnreachable(*m, h, i);
  return m;
}

std::unique_ptr<Motion> makeBvhMotion(const std::string& bvh_path, const SkeletonModel& sk,
                                      const Eigen::Isometry3d& X_WH0, double scale,
                                      double time_shift, double rate, bool loop,
                                      const std::string& bone_map_path,
                                      const Eigen::Isometry3d* face_X_WR) {
  auto m = std::make_unique<ScriptedMotion>(sk, X_WH0, Profile::kMinimumJerk);
  m->clip = std::make_unique<BvhClip>(loadBvh(bvh_path, sk, bone_map_path, scale));
  if (face_X_WR)
    m->X_H0C = placement(Eigen::Vector3d::Zero(), faceRobotTurn(*m->clip, X_WH0, *face_X_WR));
  m->clip_shift = time_shift;
  m->clip_rate = rate;
  m->clip_loop = loop;
  return m;
}

}  // namespace ppsbed::sim::human
