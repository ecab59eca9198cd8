#include "scenarios/episodes.hpp"

#include <algorithm>
#include <cmath>

namespace ppsbed::scenarios {

namespace {
constexpr double kOnFraction = 0.10, kOffFraction = 0.02;
double round9(double x) { return std::round(x * 1e9) / 1e9; }
}  // namespace

EpisodeTracker::EpisodeTracker(std::vector<core::SkinPart> parts, double threshold,
                               double leave_after_s)
    : parts_(std::move(parts)),
      threshold_(threshold),
      leave_after_s_(leave_after_s),
      open_(parts_.size()),
      prev_cause_(parts_.size(), -1),
      reshaped_(parts_.size()),
      flipped_(parts_.size()) {}

std::array<bool, 2 * core::control::kMaxVars> EpisodeTracker::boundFlips(
    std::size_t p, const core::control::ControlStep& control) {
  int slot = -1;
  for (int c = 0; c < control.num_control_points; ++c)
    if (control.control_point_part[c] == parts_[p]) slot = c;
  std::array<bool, 2 * core::control::kMaxVars> flipped{};
  for (int j = 0; j < control.num_vars; ++j) {
    for (int side = 0; side < 2; ++side) {
      const double nominal = side == 0 ? control.vel_nominal_lo[j] : control.vel_nominal_hi[j];
      const double own = slot < 0    ? nominal
                         : side == 0 ? control.point_lo[slot][j]
                                     : control.point_hi[slot][j];
      const double moved = std::abs(own - nominal) / std::max(std::abs(nominal), 1e-12);
      const int b = 2 * j + side;
      // On past 10 % of the nominal value, off again below 2 %: a bound that the ramp moves
      // continuously and that wobbles around one level is not switched on and off.
      const bool now = reshaped_[p][b] ? moved > kOffFraction : moved > kOnFraction;
      flipped[b] = !first_ && now != reshaped_[p][b];
      reshaped_[p][b] = now;
    }
  }
  return flipped;
}

void EpisodeTracker::update(double t, const core::PpsReading& pps,
                            const core::control::ControlStep& control,
                            const std::function<double(core::SkinPart, core::Keypoint)>& clearance,
                            const std::function<void(const Episode&)>& on_onset) {
  // Which of each followed part's own bounds (its control point's) changed between nominal
  // and reshaped since the last period.
  for (std::size_t p = 0; p < parts_.size(); ++p) flipped_[p] = boundFlips(p, control);
  first_ = false;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const core::SkinPart part = parts_[p];
    const core::PpsPartReading& r = pps.parts[static_cast<int>(part)];
    for (int k = 0; k < core::kNumKeypoints; ++k) {
      Open& o = open_[p][k];
      const bool seen = std::isfinite(r.d_keypoint[k]);
      if (o.open && !seen && t - o.last_seen > leave_after_s_) o.open = false;
      if (!seen && !o.open) continue;
      if (!o.open) {
        Episode e;
        e.human = static_cast<core::Keypoint>(k);
        e.robot = part;
        e.t_enter = t;
        episodes_.push_back(e);
        o = Open{};
        o.open = true;
        o.index = episodes_.size() - 1;
      }
      Episode& e = episodes_[o.index];
      // A bound's flip belongs to this episode when its keypoint drives the part (now or in
      // the period before), not when another keypoint's approach does.
      if (r.cause == k || prev_cause_[p] == k)
        for (std::size_t b = 0; b < flipped_[p].size(); ++b) o.switches[b] += flipped_[p][b];
      e.switches = *std::max_element(o.switches.begin(), o.switches.end());
      const double c = clearance(part, e.human);
      if (c < e.min_clearance) {
        e.min_clearance = c;
        e.min_clearance_time = t;
      }
      if (!seen) continue;
      o.last_seen = t;
      e.t_leave = t;
      e.min_pps_d = std::min(e.min_pps_d, r.d_keypoint[k]);
      if (!e.onset && r.a_keypoint[k] > threshold_) {
        e.onset = true;
        e.onset_time = t;
        e.onset_pps_d = r.d_keypoint[k];
        e.onset_clearance = c;
        on_onset(e);
      }
    }
    prev_cause_[p] = r.cause;
  }
}

std::vector<Episode> EpisodeTracker::finish() {
  std::vector<Episode> out = episodes_;
  std::stable_sort(out.begin(), out.end(), [](const Episode& a, const Episode& b) {
    if (a.t_enter != b.t_enter) return a.t_enter < b.t_enter;
    if (a.human != b.human) return a.human < b.human;
    return a.robot < b.robot;
  });
  return out;
}

nlohmann::ordered_json episodesJson(const std::vector<Episode>& episodes) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Episode& e : episodes) {
    nlohmann::ordered_json j;
    j["human_part"] = core::keypointName(e.human);
    j["robot_part"] = core::skinPartName(e.robot);
    j["t_enter_s"] = round9(e.t_enter);
    j["t_leave_s"] = round9(e.t_leave);
    j["onset_time_s"] = e.onset ? nlohmann::ordered_json(round9(e.onset_time)) : nullptr;
    j["onset_pps_d_m"] = e.onset ? nlohmann::ordered_json(round9(e.onset_pps_d)) : nullptr;
    j["onset_clearance_m"] = e.onset ? nlohmann::ordered_json(round9(e.onset_clearance)) : nullptr;
    j["min_pps_d_m"] = round9(e.min_pps_d);
    j["min_clearance_m"] = round9(e.min_clearance);
    j["min_clearance_time_s"] = round9(e.min_clearance_time);
    j["switches"] = e.switches;
    list.push_back(j);
  }
  return list;
}

}  // namespace ppsbed::scenarios
