#include "scenarios/run_log.hpp"

#include "scenarios/power_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppsbed::scenarios {
using core::HumanPart;
using core::Keypoint;
using sim::clearance::RobotPart;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

void appendNumber(fmt::memory_buffer& b, double x) {
  // Fixed significant digits: deterministic text for the same doubles.
  fmt::format_to(std::back_inserter(b), ",{:.7g}", x);
}
void appendVec(fmt::memory_buffer& b, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) appendNumber(b, v[i]);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (idx - lo) * (v[hi] - v[lo]);
}

nlohmann::ordered_json stats(const std::vector<double>& v) {
  nlohmann::ordered_json j;
  double sum = 0, mx = 0;
  for (double x : v) {
    sum += x;
    mx = std::max(mx, x);
  }
  j["mean"] = v.empty() ? 0.0 : sum / v.size();
  j["median"] = percentile(v, 0.5);
  j["p95"] = percentile(v, 0.95);
  j["max"] = mx;
  j["samples"] = v.size();
  return j;
}

double round9(double x) { return std::round(x * 1e9) / 1e9; }
}  // namespace

std::vector<HumanPart> humanPartsOfKeypoint(Keypoint k) {
  switch (k) {
    case Keypoint::kHead:
      return {HumanPart::kHead};
    case Keypoint::kLeftShoulder:
      return {HumanPart::kLeftUpperArm, HumanPart::kTorso};
    case Keypoint::kRightShoulder:
      return {HumanPart::kRightUpperArm, HumanPart::kTorso};
    case Keypoint::kLeftElbow:
      return {HumanPart::kLeftUpperArm, HumanPart::kLeftForearm};
    case Keypoint::kRightElbow:
      return {HumanPart::kRightUpperArm, HumanPart::kRightForearm};
    case Keypoint::kLeftHand:
      return {HumanPart::kLeftHand};
    case Keypoint::kRightHand:
      return {HumanPart::kRightHand};
    case Keypoint::kLeftHip:
      return {HumanPart::kTorso, HumanPart::kLeftThigh};
    case Keypoint::kRightHip:
      return {HumanPart::kTorso, HumanPart::kRightThigh};
    case Keypoint::kLeftKnee:
      return {HumanPart::kLeftThigh, HumanPart::kLeftShank};
    case Keypoint::kRightKnee:
      return {HumanPart::kRightThigh, HumanPart::kRightShank};
    case Keypoint::kLeftAnkle:
      return {HumanPart::kLeftShank};
    case Keypoint::kRightAnkle:
      return {HumanPart::kRightShank};
  }
  return {};
}

RobotPart robotPartOfSkin(core::SkinPart s) {
  switch (s) {
    case core::SkinPart::kLeftForearm:
      return RobotPart::kLeftForearm;
    case core::SkinPart::kLeftHand:
      return RobotPart::kLeftHand;
    case core::SkinPart::kRightForearm:
      return RobotPart::kRightForearm;
    case core::SkinPart::kRightHand:
      return RobotPart::kRightHand;
  }
  return RobotPart::kLeftHand;
}

double skinKeypointClearance(const std::vector<sim::clearance::ClearanceSample>& samples,
                             core::SkinPart s, Keypoint k) {
  const int rp = static_cast<int>(robotPartOfSkin(s));
  double d = kInf;
  for (HumanPart hp : humanPartsOfKeypoint(k)) {
    const auto& c = samples[rp * core::kNumHumanParts + static_cast<int>(hp)];
    if (c.valid) d = std::min(d, c.distance);
  }
  return d;
}

RunLog::RunLog(const std::string& dir, bool avoidance, double threshold, double control_dt,
               std::vector<core::SkinPart> arm_parts)
    : timeseries_(dir + "/timeseries.csv"),
      events_(dir + "/events.csv"),
      avoidance_(avoidance),
      threshold_(threshold),
      control_dt_(control_dt),
      // A keypoint out of every field for 0.2 s (the obstacles' hold time) has left.
      episodes_(std::move(arm_parts), threshold, 0.2) {
  min_d_.fill(kInf);
  min_t_.fill(0.0);
  min_margin_.fill(kInf);
  min_margin_measured_.fill(kInf);
  events_.write("t,kind,detail\n");
  row_.reserve(1 << 14);
}

void RunLog::header(const TickRecord& r) {
  fmt::memory_buffer h;
  auto col = [&](const std::string& name) { fmt::format_to(std::back_inserter(h), ",{}", name); };
  fmt::format_to(std::back_inserter(h), "t");
  const auto& names = *r.joint_names;
  for (const char* what :
       {"q", "qdot_cmd", "vel_nominal_lo", "vel_nominal_hi", "vel_adapted_lo", "vel_adapted_hi"})
    for (const auto& n : names) col(std::string(what) + "_" + n);
  for (const char* v : {"x_d", "x_t", "x_n"})
    for (const char* a : {"x", "y", "z"}) col(std::string(v) + "_" + a);
  col("ee_error");
  col("ee_error_ref");
  col("orientation_error");
  for (int s = 0; s < core::kNumSkinParts; ++s) {
    const std::string p(core::kSkinPartNames[s]);
    col("a_pps_" + p);
    col("active_" + p);
    for (const char* a : {"x", "y", "z"}) col("P_C_" + p + "_" + a);
    for (const char* a : {"x", "y", "z"}) col("n_C_" + p + "_" + a);
    col("cause_" + p);
  }
  // The paper's distance per skin part × keypoint (empty where no field sees it).
  for (int s = 0; s < core::kNumSkinParts; ++s)
    for (int k = 0; k < core::kNumKeypoints; ++k)
      col("pps_d_" + std::string(core::kSkinPartNames[s]) + "__" +
          std::string(core::kKeypointNames[k]));
  for (int rp = 0; rp < sim::clearance::kNumRobotParts; ++rp)
    for (int hp = 0; hp < core::kNumHumanParts; ++hp)
      col("d_" + std::string(sim::clearance::kRobotPartNames[rp]) + "__" +
          std::string(core::kHumanPartNames[hp]));
  for (int k = 0; k < core::kNumKeypoints; ++k)
    for (const char* a : {"x", "y", "z"})
      col("true_" + std::string(core::kKeypointNames[k]) + "_" + a);
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    for (const char* a : {"x", "y", "z"})
      col("perc_" + std::string(core::kKeypointNames[k]) + "_" + a);
  }
  col("obstacles");
  col("robot_speed");
  col("iso_sp");
  for (int hp = 0; hp < core::kNumHumanParts; ++hp)
    col("iso_margin_" + std::string(core::kHumanPartNames[hp]));
  for (int hp = 0; hp < core::kNumHumanParts; ++hp)
    col("iso_v_h_" + std::string(core::kHumanPartNames[hp]));
  for (int hp = 0; hp < core::kNumHumanParts; ++hp)
    col("iso_margin_measured_" + std::string(core::kHumanPartNames[hp]));
  col("solver_status");
  col("solver_iterations");
  col("control_event");
  h.push_back('\n');
  timeseries_.write(std::string_view(h.data(), h.size()));
  header_written_ = true;
}

void RunLog::appendControl(const TickRecord& r) {
  const core::control::ControlStep& c = *r.control;
  const int n = core::control::kChainJoints;
  // Controlled variables map to chain joints; the others have no velocity (bounds 0).
  std::array<int, core::control::kChainJoints> var_of;
  var_of.fill(-1);
  for (int v = 0; v < c.num_vars; ++v) var_of[c.chain_index[v]] = v;
  for (int j = 0; j < n; ++j) appendNumber(row_, c.q_cmd[j]);
  auto perVar = [&](const core::control::VecN& v) {
    for (int j = 0; j < n; ++j) appendNumber(row_, var_of[j] >= 0 ? v[var_of[j]] : 0.0);
  };
  perVar(c.qdot_cmd);
  perVar(c.vel_nominal_lo);
  perVar(c.vel_nominal_hi);
  perVar(c.vel_adapted_lo);
  perVar(c.vel_adapted_hi);
  appendVec(row_, r.x_d);
  appendVec(row_, c.x_t);
  appendVec(row_, c.x_n);
  const double ee_ref = (r.x_d - c.x_n).norm();
  appendNumber(row_, c.position_error);
  appendNumber(row_, ee_ref);
  appendNumber(row_, c.orientation_error);
  ee_error_.push_back(c.position_error);
  ee_error_ref_.push_back(ee_ref);
}

void RunLog::appendPps(const TickRecord& r) {
  for (int s = 0; s < core::kNumSkinParts; ++s) {
    const core::PpsPartReading& p = r.pps->parts[s];
    appendNumber(row_, p.a_pps);
    fmt::format_to(std::back_inserter(row_), ",{}", p.active ? 1 : 0);
    appendVec(row_, p.p_RC);
    appendVec(row_, p.n_RC);
    fmt::format_to(std::back_inserter(row_), ",{}",
                   p.cause >= 0 ? core::kKeypointNames[p.cause] : std::string_view(""));
    if (p.active) ++active_ticks_[s];
  }
  for (int s = 0; s < core::kNumSkinParts; ++s)
    for (int k = 0; k < core::kNumKeypoints; ++k) {
      const double d = r.pps->parts[s].d_keypoint[k];
      if (std::isfinite(d))
        appendNumber(row_, d);
      else
        row_.push_back(',');
    }
}

void RunLog::appendClearances(const TickRecord& r) {
  const auto& cl = *r.clearance;
  for (int i = 0; i < kNumPairs; ++i) {
    const double d = cl[i].valid ? cl[i].distance : kInf;
    appendNumber(row_, cl[i].valid ? d : -1.0);
    if (!cl[i].valid) continue;
    if (d < min_d_[i]) {
      min_d_[i] = d;
      min_t_[i] = r.t;
    }
    const bool contact = d < 0.0;
    if (contact && !in_contact_[i]) {
      ++contacts_;
      event(r.t, "contact_start",
            fmt::format("{}/{} penetration {:.4f} m", sim::clearance::robotPartName(cl[i].robot),
                        core::kHumanPartNames[static_cast<int>(cl[i].human)], -d));
    } else if (!contact && in_contact_[i]) {
      event(r.t, "contact_end",
            fmt::format("{}/{}", sim::clearance::robotPartName(cl[i].robot),
                        core::kHumanPartNames[static_cast<int>(cl[i].human)]));
    }
    in_contact_[i] = contact;
  }
  if (std::any_of(in_contact_.begin(), in_contact_.end(), [](bool b) { return b; }))
    contact_time_ += control_dt_;
}

void RunLog::appendKeypointsAndSafety(const TickRecord& r) {
  for (int k = 0; k < core::kNumKeypoints; ++k) appendVec(row_, r.true_keypoints_R[k]);
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    const auto& p = r.perceived->points[k];
    if (p.valid)
      appendVec(row_, p.p_R);
    else
      row_.append(std::string_view(",,,"));
  }
  fmt::format_to(std::back_inserter(row_), ",{}", r.obstacles);
  appendNumber(row_, r.robot_speed);
  appendNumber(row_, r.protective_separation_m);
  // Time below S_p: each period after the first sample counts once (the first sample opens
  // the run, it ends no period), so the total is at most the run's duration.
  const bool ends_period = ticks_ > 0;
  for (int hp = 0; hp < core::kNumHumanParts; ++hp) {
    appendNumber(row_, r.margin_m[hp]);
    if (ends_period && r.margin_m[hp] < 0) time_below_sp_[hp] += control_dt_;
    min_margin_[hp] = std::min(min_margin_[hp], r.margin_m[hp]);
  }
  for (int hp = 0; hp < core::kNumHumanParts; ++hp) {
    appendNumber(row_, r.human_speed[hp]);
    max_human_speed_[hp] = std::max(max_human_speed_[hp], r.human_speed[hp]);
  }
  for (int hp = 0; hp < core::kNumHumanParts; ++hp) {
    appendNumber(row_, r.margin_measured_m[hp]);
    if (ends_period && r.margin_measured_m[hp] < 0) time_below_sp_measured_[hp] += control_dt_;
    min_margin_measured_[hp] = std::min(min_margin_measured_[hp], r.margin_measured_m[hp]);
  }
}

void RunLog::pflContact(double t, HumanPart human, const std::string& link, double robot_mass,
                        double closing_speed) {
  const BodyRegion& region = bodyRegion(human);
  const PflAssessment a = assessContact(region, robot_mass, closing_speed);
  const std::string part(core::kHumanPartNames[static_cast<int>(human)]);
  event(t, "pfl_contact",
        fmt::format("{} ({}) by {}: robot mass {:.3f} kg; reduced mass {:.3f} kg; closing "
                    "speed {:.4f} m/s; energy {:.5f} J of {:.5f} J; peak force {:.1f} N of "
                    "{:.0f} N; {}",
                    part, region.name, link, robot_mass, a.reduced_mass_kg, a.relative_speed_m_s,
                    a.energy_j, a.energy_limit_j, a.peak_force_n, a.force_limit_n,
                    a.within ? "within" : "OVER"));
  nlohmann::ordered_json j;
  j["t_s"] = round9(t);
  j["human_part"] = part;
  j["body_region"] = region.name;
  j["robot_link"] = link;
  j["robot_effective_mass_kg"] = std::isfinite(robot_mass) ? round9(robot_mass) : -1.0;
  j["human_effective_mass_kg"] = region.mass_kg;
  j["reduced_mass_kg"] = round9(a.reduced_mass_kg);
  j["closing_speed_m_s"] = round9(a.relative_speed_m_s);
  j["energy_j"] = round9(a.energy_j);
  j["energy_limit_j"] = round9(a.energy_limit_j);
  j["peak_force_n"] = round9(a.peak_force_n);
  j["force_limit_n"] = a.force_limit_n;
  j["speed_limit_m_s"] = round9(a.speed_limit_m_s);
  j["within"] = a.within;
  std::lock_guard<std::mutex> lock(events_mutex_);
  pfl_contacts_.push_back(std::move(j));
}

void RunLog::followEpisodes(const TickRecord& r) {
  // Every onset of every approach episode is an event (episodes.hpp).
  const auto& cl = *r.clearance;
  episodes_.update(
      r.t, *r.pps, *r.control,
      [&cl](core::SkinPart s, Keypoint k) { return skinKeypointClearance(cl, s, k); },
      [this, &r](const Episode& e) {
        event(r.t, "pps_onset",
              fmt::format("{} drove {} past the threshold at paper distance {:.4f} m, "
                          "clearance {:.4f} m",
                          core::keypointName(e.human), core::skinPartName(e.robot), e.onset_pps_d,
                          e.onset_clearance));
      });
}

void RunLog::tick(const TickRecord& r) {
  if (!header_written_) header(r);
  const core::control::ControlStep& c = *r.control;
  row_.clear();
  fmt::format_to(std::back_inserter(row_), "{:.6f}", r.t);
  appendControl(r);
  appendPps(r);
  appendClearances(r);
  appendKeypointsAndSafety(r);
  fmt::format_to(std::back_inserter(row_), ",{},{},{}\n", core::control::qpStatusName(c.status),
                 c.iterations, core::control::controlEventName(c.event));
  timeseries_.write(std::string_view(row_.data(), row_.size()));
  followEpisodes(r);
  if (c.event != core::control::ControlEvent::kNone) {
    ++solver_failures_;
    event(r.t, "control_fallback",
          fmt::format("{} ({})", core::control::controlEventName(c.event),
                      core::control::qpStatusName(c.status)));
  }
  ++ticks_;
}

void RunLog::event(double t, const std::string& kind, const std::string& detail) {
  std::string d = detail;
  std::replace(d.begin(), d.end(), ',', ';');
  // Kept until the end and written in time order: perception events of a frame are known
  // only when its (asynchronous) processing is collected, after later control events. Events
  // come from the main thread and the bookkeeping worker, hence the lock.
  std::string line = fmt::format("{:.6f},{},{}\n", t, kind, d);
  std::lock_guard<std::mutex> lock(events_mutex_);
  events_buffer_.emplace_back(t, std::move(line));
}

double RunLog::minClearance() const {
  double m = kInf;
  for (double d : min_d_) m = std::min(m, d);
  return m;
}

nlohmann::ordered_json RunLog::finish(double sim_time) {
  timeseries_.commit();
  // By time, then by text: two threads may log events of one instant in either order.
  std::sort(events_buffer_.begin(), events_buffer_.end());
  for (const auto& e : events_buffer_) events_.write(e.second);
  events_.commit();
  nlohmann::ordered_json s;
  s["sim_time_s"] = round9(sim_time);
  s["control_periods"] = ticks_;
  s["avoidance"] = avoidance_;
  clearanceJson(s);
  const std::vector<Episode> episodes = episodes_.finish();
  const nlohmann::ordered_json onset = onsetJson(episodes);
  for (const auto& [key, value] : onset.items()) s[key] = value;
  s["pps_threshold"] = threshold_;
  nlohmann::ordered_json active;
  for (int p = 0; p < core::kNumSkinParts; ++p)
    active[std::string(core::kSkinPartNames[p])] = round9(active_ticks_[p] * control_dt_);
  s["pps_active_time_s"] = active;
  s["ee_error_m"] = stats(ee_error_);
  s["ee_error_ref_m"] = stats(ee_error_ref_);
  s["perception_error_m"] = perceptionJson();
  s["contacts"] = {{"count", contacts_}, {"time_s", round9(contact_time_)}};
  s["iso15066"] = iso15066Json();
  s["control"] = {{"fallbacks", solver_failures_}};
  s["events"] = static_cast<int>(events_buffer_.size());
  s["episodes"] = episodesJson(episodes);
  return s;
}

void RunLog::clearanceJson(nlohmann::ordered_json& s) const {
  nlohmann::ordered_json mc, mt;
  for (int rp = 0; rp < sim::clearance::kNumRobotParts; ++rp)
    for (int hp = 0; hp < core::kNumHumanParts; ++hp) {
      const int i = rp * core::kNumHumanParts + hp;
      if (!std::isfinite(min_d_[i])) continue;
      const std::string key = std::string(sim::clearance::kRobotPartNames[rp]) + "/" +
                              std::string(core::kHumanPartNames[hp]);
      mc[key] = round9(min_d_[i]);
      mt[key] = round9(min_t_[i]);
    }
  s["min_clearance_m"] = mc;
  s["min_clearance_time_s"] = mt;
}

namespace {
// A statistic of no sample is null, not 0: a hand never passed on is not a hand seen
// without error.
nlohmann::ordered_json statOf(const core::stereo::ErrorStats& e, double value) {
  return e.n > 0 ? nlohmann::ordered_json(round9(value)) : nlohmann::ordered_json(nullptr);
}
// The hidden-truth estimates at least kPassedErrorBound_m off are counted (scenarios/README.md).
constexpr const char* kFarOffKey = "samples_ge_0_25_m";
nlohmann::ordered_json pooledJson(const core::stereo::ErrorStats& e) {
  return {{"median", statOf(e, e.median)},
          {"p95", statOf(e, e.p95)},
          {"p99", statOf(e, e.p99)},
          {"max", statOf(e, e.max)},
          {"samples", e.n}};
}
nlohmann::ordered_json rateOf(int frames, double rate) {
  return frames > 0 ? nlohmann::ordered_json(round9(rate)) : nlohmann::ordered_json(nullptr);
}
}  // namespace

nlohmann::ordered_json RunLog::perceptionJson() const {
  nlohmann::ordered_json perception = nlohmann::ordered_json::object();
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    const auto e = perception_errors_.summary(static_cast<Keypoint>(k));
    if (e.frames_true == 0) continue;
    auto& entry = perception[std::string(core::kKeypointNames[k])] = {
        {"median", statOf(e.error3d_m, e.error3d_m.median)},
        {"p95", statOf(e.error3d_m, e.error3d_m.p95)},
        {"dropout", round9(e.dropout_rate)},
        {"frames", e.frames_true},
        {"median_2d_px", statOf(e.error2d_px, e.error2d_px.median)}};
    if (!camera_perception_) continue;
    entry["p99"] = statOf(e.error3d_m, e.error3d_m.p99);
    const auto h = perception_errors_.hidden3d(static_cast<Keypoint>(k));
    entry["hidden"] = {
        {"median", statOf(h, h.median)},
        {"p99", statOf(h, h.p99)},
        {"samples", h.n},
        {kFarOffKey, perception_errors_.hiddenAtLeast(static_cast<Keypoint>(k),
                                                      core::stereo::kPassedErrorBound_m)}};
    for (int r = 0; r < core::stereo::kNumImplausible; ++r)
      entry["dropped"][std::string(core::stereo::kImplausibleNames[r])] =
          plausibility_.dropped[r][k];
    for (int b = 0; b < core::stereo::kNumRangeBins; ++b) {
      const auto& r = e.by_range[b];
      if (r.frames_true == 0) continue;
      entry["by_range"][core::stereo::kRangeBinNames[b]] = {
          {"median", statOf(r.error3d_m, r.error3d_m.median)},
          {"p99", statOf(r.error3d_m, r.error3d_m.p99)},
          {"dropout", round9(r.dropout_rate)},
          {"frames", r.frames_true}};
      // A hand's dropout over the frames it is wholly in view (its fingers inside the image
      // too): a hand leaving the image apart from the network's misses.
      if (k == static_cast<int>(Keypoint::kLeftHand) ||
          k == static_cast<int>(Keypoint::kRightHand)) {
        auto& bin = entry["by_range"][core::stereo::kRangeBinNames[b]];
        bin["dropout_in_view"] = rateOf(r.frames_in_view, r.dropout_in_view);
        bin["frames_in_view"] = r.frames_in_view;
      }
    }
  }
  if (camera_perception_) {  // every keypoint passed on whose truth is visible, pooled
    perception["all"] = pooledJson(perception_errors_.pooled3d());
    // What the network guessed for parts it could not see, and how far from the person's
    // true skeleton it lay: on the person (another part, mislabelled: still an obstacle where
    // the person is) or off it. Then everything passed on together.
    auto& hidden = perception["hidden"] = pooledJson(perception_errors_.pooledHidden3d());
    hidden[kFarOffKey] = perception_errors_.hiddenAtLeast(core::stereo::kPassedErrorBound_m);
    const auto off = perception_errors_.hiddenOffSkeleton();
    hidden["off_skeleton_median"] = statOf(off, off.median);
    hidden["off_skeleton_p99"] = statOf(off, off.p99);
    hidden["off_skeleton_ge_0_25_m"] =
        perception_errors_.hiddenOffSkeletonAtLeast(core::stereo::kPassedErrorBound_m);
    perception["passed"] = pooledJson(perception_errors_.pooledPassed3d());
  }
  return perception;
}

nlohmann::ordered_json RunLog::iso15066Json() const {
  // Per human part: with the 1.6 m/s default and with the part's measured speed.
  auto margin = [](double m) { return std::isfinite(m) ? round9(m) : 0.0; };
  nlohmann::ordered_json below = nlohmann::ordered_json::object(),
                         min_margin = nlohmann::ordered_json::object(),
                         below_m = nlohmann::ordered_json::object(),
                         min_margin_m = nlohmann::ordered_json::object(),
                         speed = nlohmann::ordered_json::object();
  for (int hp = 0; hp < core::kNumHumanParts; ++hp) {
    const std::string name(core::kHumanPartNames[hp]);
    below[name] = round9(time_below_sp_[hp]);
    min_margin[name] = margin(min_margin_[hp]);
    below_m[name] = round9(time_below_sp_measured_[hp]);
    min_margin_m[name] = margin(min_margin_measured_[hp]);
    speed[name] = round9(max_human_speed_[hp]);
  }
  return {{"time_below_protective_separation_s", below},
          {"min_margin_m", min_margin},
          {"time_below_protective_separation_measured_s", below_m},
          {"min_margin_measured_m", min_margin_m},
          {"max_human_speed_m_s", speed},
          {"pfl_contacts", pfl_contacts_}};
}

nlohmann::ordered_json RunLog::onsetJson(const std::vector<Episode>& episodes) const {
  // Per keypoint, the onset of its closest episode (the smallest true clearance) among those
  // with an onset: the true clearance there, its paper distance and time.
  std::array<const Episode*, core::kNumKeypoints> closest{};
  for (const Episode& e : episodes) {
    const Episode*& c = closest[static_cast<int>(e.human)];
    if (e.onset && (!c || e.min_clearance < c->min_clearance)) c = &e;
  }
  nlohmann::ordered_json m = nlohmann::ordered_json::object(), d = nlohmann::ordered_json::object(),
                         t = nlohmann::ordered_json::object();
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    if (!closest[k]) continue;
    const std::string name(core::kKeypointNames[k]);
    m[name] = round9(closest[k]->onset_clearance);
    d[name] = round9(closest[k]->onset_pps_d);
    t[name] = round9(closest[k]->onset_time);
  }
  nlohmann::ordered_json out;
  out["avoidance_onset_m"] = m;
  out["avoidance_onset_pps_d_m"] = d;
  out["avoidance_onset_time_s"] = t;
  return out;
}

}  // namespace ppsbed::scenarios
