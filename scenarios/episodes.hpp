#pragma once
// Approach episodes: for each human keypoint and each skin part of the controlled arm, the
// stretches of time during which the keypoint is inside the part's receptive fields, with
// the avoidance's onset in each.
//
// An episode of (keypoint k, skin part s) starts at the first control period in which a
// field of s sees k (the paper's distance d_k of PpsPartReading is finite) and ends when no
// field has seen it for `leave_after_s` (so that a keypoint flickering at a field's edge is
// one episode, not many). Its onset is the first period in it with k's own activation on s
// above the threshold; it records the paper's distance and the true clearance (robot part of
// s to the body parts of k, sim/clearance) there, the smallest true clearance and paper
// distance over the episode, and how often the avoidance switched the velocity bounds on or
// off during it: for every controlled joint's lower and upper bound as s's own control point
// reshapes it (ControlStep::point_lo/hi; the other part's point is the other part's
// episodes'), the number of periods in which it went from its nominal value to a reshaped one
// (moved by more than 10 % of the nominal value) or back (to within 2 % of it: a bound the
// ramp moves continuously and that wobbles around one level is not counted as switching),
// counted while k drives s (is the cause of its activation, now or in the period before) — a
// flip caused by another keypoint's approach is that episode's; `switches` is the largest
// count over the bounds (2 = on once, off once).
#include <array>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/control/controller.hpp"
#include "core/msg/messages.hpp"

namespace ppsbed::scenarios {

struct Episode {
  core::Keypoint human = core::Keypoint::kHead;
  core::SkinPart robot = core::SkinPart::kLeftHand;
  double t_enter = 0.0, t_leave = 0.0;  // s; t_leave: the last period a field saw it
  bool onset = false;
  double onset_time = 0.0, onset_pps_d = 0.0, onset_clearance = 0.0;  // s, m, m
  double min_clearance = std::numeric_limits<double>::infinity(), min_clearance_time = 0.0;
  double min_pps_d = std::numeric_limits<double>::infinity();
  int switches = 0;
};

class EpisodeTracker {
 public:
  // `parts`: the skin parts followed (the controlled arm's forearm and hand).
  EpisodeTracker(std::vector<core::SkinPart> parts, double threshold, double leave_after_s);

  // One control period. clearance(s, k): the true clearance between skin part s's robot part
  // and keypoint k's body parts (m). `on_onset` is called for every onset found.
  void update(double t, const core::PpsReading& pps, const core::control::ControlStep& control,
              const std::function<double(core::SkinPart, core::Keypoint)>& clearance,
              const std::function<void(const Episode&)>& on_onset);
  // Closes the open episodes and returns every episode in the order they started (ties by
  // keypoint, then part).
  std::vector<Episode> finish();

 private:
  std::array<bool, 2 * core::control::kMaxVars> boundFlips(std::size_t p,
                                                           const core::control::ControlStep& c);
  struct Open {
    bool open = false;
    std::size_t index = 0;  // into episodes_
    double last_seen = 0.0;
    std::array<int, 2 * core::control::kMaxVars> switches{};
  };
  std::vector<core::SkinPart> parts_;
  double threshold_, leave_after_s_;
  std::vector<std::array<Open, core::kNumKeypoints>> open_;  // per followed part
  std::vector<int> prev_cause_;  // per followed part: its cause in the last period
  // Per followed part: which of its control point's bounds are reshaped.
  std::vector<std::array<bool, 2 * core::control::kMaxVars>> reshaped_;
  // Per followed part: which of them flipped this period (kept: no allocation per period).
  std::vector<std::array<bool, 2 * core::control::kMaxVars>> flipped_;
  bool first_ = true;
  std::vector<Episode> episodes_;
};

// The summary.json form of the episodes (issue-facing key names, m and s, 9 decimals).
nlohmann::ordered_json episodesJson(const std::vector<Episode>& episodes);

}  // namespace ppsbed::scenarios
