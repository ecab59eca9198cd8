#include "sim/human/motion.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "sim/human/bvh.hpp"
#include "sim/human/dofs.hpp"
#include "sim/human/ik.hpp"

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

enum class Profile { kMinimumJerk, kCubic };
double profile(Profile p, double s) {
  s = std::clamp(s, 0.0, 1.0);
  if (p == Profile::kCubic) return s * s * (3 - 2 * s);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

struct Target {
  IkChain chain;
  Eigen::Vector3d p_W;
  double t_start, t_arrive, t_hold_end, t_back_end;
  bool back;
};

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
    // Head targets first (they move the shoulders), then the hands.
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& tg : targets) {
        if ((tg.chain == IkChain::kHead) != (pass == 0)) continue;
        if (t < tg.t_start || (tg.back && t >= tg.t_back_end)) continue;
        forwardKinematics(sk_, pose, state_);
        const Eigen::Vector3d here = ikEndPoint(sk_, tg.chain, state_);
        Eigen::Vector3d goal;
        if (t < tg.t_arrive)
          goal =
              here + profile(Profile::kMinimumJerk, (t - tg.t_start) / (tg.t_arrive - tg.t_start)) *
                         (tg.p_W - here);
        else if (!tg.back || t < tg.t_hold_end)
          goal = tg.p_W;
        else
          goal = tg.p_W + profile(Profile::kMinimumJerk,
                                  (t - tg.t_hold_end) / (tg.t_back_end - tg.t_hold_end)) *
                              (here - tg.p_W);
        const IkResult r = solveIk(sk_, tg.chain, goal, pose, state_);
        if (!r.reached) {
          ++st.unreachable_targets;
          st.worst_miss = std::max(st.worst_miss, r.miss);
        }
      }
    if (status) *status = st;
  }

  double duration() const override {
    if (clip && clip_loop) return std::numeric_limits<double>::infinity();
    double d = 0;
    if (!key_t.empty()) d = std::max(d, key_t.back());
    if (!path_t.empty()) d = std::max(d, path_t.back());
    for (const auto& tg : targets) d = std::max(d, tg.back ? tg.t_back_end : tg.t_arrive);
    if (clip) d = std::max(d, clip_shift + clip->duration() / clip_rate);
    return d;
  }

  // Fills in target start/return times from the distances and speeds.
  void timeTarget(Target& tg, double speed) {
    HumanPose pose;
    basePose(tg.t_arrive, pose);
    forwardKinematics(sk_, pose, state_);
    const double d_in = (ikEndPoint(sk_, tg.chain, state_) - tg.p_W).norm();
    tg.t_start = tg.t_arrive - d_in / speed;
    basePose(tg.t_hold_end, pose);
    forwardKinematics(sk_, pose, state_);
    const double d_out = (ikEndPoint(sk_, tg.chain, state_) - tg.p_W).norm();
    tg.t_back_end = tg.t_hold_end + std::max(d_out / speed, 1e-3);
    if (tg.t_arrive - tg.t_start < 1e-3) tg.t_start = tg.t_arrive - 1e-3;
  }

  mutable std::vector<double> scratch_ = std::vector<double>(dofTable().size(), 0.0);

 private:
  const SkeletonModel sk_;
  Eigen::Isometry3d X_WH0_;
  Profile profile_;
  mutable SkeletonState state_;
};

}  // namespace

Eigen::Isometry3d defaultX_WR() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.60);
  return X;
}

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
       {"targets",
        List(Map({{"part", RequiredString("which keypoint moves", {"l_hand", "r_hand", "head"})},
                  {"frame", String("root", "frame of p: root (robot root R) or world (W)",
                                   {"root", "world"})},
                  {"p", RequiredVector("target point (m)", 3)},
                  {"t_arrive", RequiredDouble("time the keypoint reaches p (s)", 0)},
                  {"hold", Double(0.0, "time it stays at p (s)", 0)},
                  {"back", Bool(true, "return to the base pose after the hold")},
                  {"speed",
                   Double(0.5, "mean speed of the approach and the return (m/s)", 0.01, 5.0)}}),
             "Cartesian targets for the hands and the head (analytic IK)")},
       {"bvh",
        Map({{"file", String("", "BVH clip to play instead of the keyframes (empty: none)")},
             {"bone_map", String("", "bone map of the clip (empty: the CMU skeleton)")},
             {"scale", Double(0.0, "clip units to m (0: from the leg lengths)", 0)},
             {"time_shift", Double(0.0, "sim time at which the clip starts (s)")},
             {"rate", Double(1.0, "playback rate (1 = real time)", 0.01, 100)},
             {"loop", Bool(false, "repeat the clip")},
             {"heading_deg", Double(0.0, "clip heading in the placement frame (deg)", -360, 360)}},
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
    if (!p.empty() && !std::filesystem::exists(p))
      throw cfg::ConfigError(file + ": key 'human." + key + "': file '" + p + "' does not exist");
  return spec;
}

std::unique_ptr<Motion> makeMotion(const YAML::Node& h, const SkeletonModel& sk,
                                   const std::string& file, const std::string& base_dir,
                                   const Eigen::Isometry3d& X_WR) {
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
    m->X_H0C = placement(Eigen::Vector3d::Zero(), bvh["heading_deg"].as<double>() * kDeg);
  }
  k = 0;
  for (const auto& tn : h["targets"]) {
    Target tg;
    const std::string part = tn["part"].as<std::string>();
    tg.chain = part == "l_hand"   ? IkChain::kLeftArm
               : part == "r_hand" ? IkChain::kRightArm
                                  : IkChain::kHead;
    const std::string frame = tn["frame"].as<std::string>();
    const Eigen::Vector3d p = vec3(tn["p"]);
    tg.p_W = frame == "root" ? Eigen::Vector3d(X_WR * p) : p;
    tg.t_arrive = tn["t_arrive"].as<double>();
    tg.t_hold_end = tg.t_arrive + tn["hold"].as<double>();
    tg.back = tn["back"].as<bool>();
    m->timeTarget(tg, tn["speed"].as<double>());
    m->targets.push_back(tg);
    ++k;
  }
  return m;
}

std::unique_ptr<Motion> makeBvhMotion(const std::string& bvh_path, const SkeletonModel& sk,
                                      const Eigen::Isometry3d& X_WH0, double scale,
                                      double time_shift, double rate, bool loop) {
  auto m = std::make_unique<ScriptedMotion>(sk, X_WH0, Profile::kMinimumJerk);
  m->clip = std::make_unique<BvhClip>(loadBvh(bvh_path, sk, "", scale));
  m->clip_shift = time_shift;
  m->clip_rate = rate;
  m->clip_loop = loop;
  return m;
}

}  // namespace ppsbed::sim::human
