#include "core/perception/stereo/plausibility.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/perception/stereo/skeleton_distance.hpp"

namespace ppsbed::core::stereo {
namespace {

using K = Keypoint;
constexpr int idx(Keypoint k) { return static_cast<int>(k); }
constexpr int kNone = -1;

// The arms from the trunk outwards, left then right.
constexpr std::array<std::array<Keypoint, 3>, 2> kArms = {
    {{K::kLeftShoulder, K::kLeftElbow, K::kLeftHand},
     {K::kRightShoulder, K::kRightElbow, K::kRightHand}}};

// Whether keypoint k is measured and no check has dropped it (so far) this frame.
bool accepted(const Skeleton3D& raw, const std::array<int, kNumKeypoints>& reason, Keypoint k) {
  return raw.points[idx(k)].valid && reason[idx(k)] == kNone;
}

// Distance (m) from p to an arm's accepted parts: to its upper arm or forearm where both ends
// are accepted, to a lone part otherwise; infinite when none is.
double distanceToArm(const Skeleton3D& raw, const std::array<int, kNumKeypoints>& reason,
                     const std::array<Keypoint, 3>& arm, const Eigen::Vector3d& p) {
  const auto at = [&](Keypoint k) -> const Eigen::Vector3d& { return raw.points[idx(k)].p_R; };
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 3; ++j) {
    if (!accepted(raw, reason, arm[j])) continue;
    const double d = j < 2 && accepted(raw, reason, arm[j + 1])
                         ? distanceToSegment(p, at(arm[j]), at(arm[j + 1]))
                         : (p - at(arm[j])).norm();
    best = std::min(best, d);
  }
  return best;
}

constexpr std::array<Keypoint, 5> kTrunk = {K::kHead, K::kLeftShoulder, K::kRightShoulder,
                                            K::kLeftHip, K::kRightHip};
bool isTrunk(int k) {
  return std::find(kTrunk.begin(), kTrunk.end(), static_cast<Keypoint>(k)) != kTrunk.end();
}

constexpr std::array<Limb, 6> kTrunkLimbs = {Limb::kShoulderWidth, Limb::kLeftTrunk,
                                             Limb::kRightTrunk,    Limb::kHipWidth,
                                             Limb::kLeftNeck,      Limb::kRightNeck};
// Left and right twins.
constexpr std::array<std::array<Limb, 2>, 6> kTwins = {{{Limb::kLeftTrunk, Limb::kRightTrunk},
                                                        {Limb::kLeftNeck, Limb::kRightNeck},
                                                        {Limb::kLeftUpperArm, Limb::kRightUpperArm},
                                                        {Limb::kLeftForearm, Limb::kRightForearm},
                                                        {Limb::kLeftThigh, Limb::kRightThigh},
                                                        {Limb::kLeftShin, Limb::kRightShin}}};
// (upper, lower) limb pairs of the arms and legs, from the trunk outwards.
constexpr std::array<std::array<Limb, 2>, 4> kChains = {
    {{Limb::kLeftUpperArm, Limb::kLeftForearm},
     {Limb::kRightUpperArm, Limb::kRightForearm},
     {Limb::kLeftThigh, Limb::kLeftShin},
     {Limb::kRightThigh, Limb::kRightShin}}};

template <std::size_t N>
double median(std::array<double, N> v, int n) {
  auto mid = v.begin() + n / 2;
  std::nth_element(v.begin(), mid, v.begin() + n);
  if (n % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

// The body's depth: the median of the trunk points measured and not dropped (robust to one
// or two wrong ones); +inf without any.
double bodyDepth(const Skeleton3D& raw, const std::array<double, kNumKeypoints>& z,
                 const std::array<int, kNumKeypoints>& reason) {
  std::array<double, kTrunk.size()> trunk_z{};
  int n = 0;
  for (Keypoint k : kTrunk)
    if (raw.points[idx(k)].valid && reason[idx(k)] == kNone) trunk_z[n++] = z[idx(k)];
  return n > 0 ? median(trunk_z, n) : std::numeric_limits<double>::infinity();
}

}  // namespace

// Ranges wide enough for adults of 1.5–1.95 m (joint-centre lengths of Winter's
// anthropometric table, 0.186 H upper arm, 0.146 H forearm — to the hand's centre 0.2 H —,
// 0.245 H thigh and shin, 0.259 H between the shoulder joints), stretched by a few cm for
// the stereo's surface points and BlazePose's shoulder and hip points. An upper arm longer
// than 0.38 m is no adult's: an "elbow" that far from its shoulder is the wrist.
const std::array<LimbDef, kNumLimbs> kLimbPriors = {{
    {K::kLeftShoulder, K::kRightShoulder, 0.22, 0.55},
    {K::kLeftShoulder, K::kLeftHip, 0.35, 0.70},
    {K::kRightShoulder, K::kRightHip, 0.35, 0.70},
    {K::kLeftHip, K::kRightHip, 0.12, 0.40},
    {K::kHead, K::kLeftShoulder, 0.12, 0.40},
    {K::kHead, K::kRightShoulder, 0.12, 0.40},
    {K::kLeftShoulder, K::kLeftElbow, 0.20, 0.38},
    {K::kRightShoulder, K::kRightElbow, 0.20, 0.38},
    {K::kLeftElbow, K::kLeftHand, 0.15, 0.42},
    {K::kRightElbow, K::kRightHand, 0.15, 0.42},
    {K::kLeftHip, K::kLeftKnee, 0.30, 0.60},
    {K::kRightHip, K::kRightKnee, 0.30, 0.60},
    {K::kLeftKnee, K::kLeftAnkle, 0.30, 0.60},
    {K::kRightKnee, K::kRightAnkle, 0.30, 0.60},
}};

void checkPlausibilityParams(const PlausibilityParams& p) {
  std::ostringstream msg;
  if (p.image_margin_px < 0)
    msg << "image_margin_px must be ≥ 0, got " << p.image_margin_px;
  else if (!(p.self_margin_m >= 0.0))
    msg << "self_margin_m must be ≥ 0, got " << p.self_margin_m;
  else if (!(p.background_m > 0.0))
    msg << "background_m must be > 0, got " << p.background_m;
  else if (!(p.limb_tolerance >= 0.0 && p.limb_tolerance <= 1.0))
    msg << "limb_tolerance must be in [0, 1], got " << p.limb_tolerance;
  else if (!(p.limb_tolerance_m >= 0.0))
    msg << "limb_tolerance_m must be ≥ 0, got " << p.limb_tolerance_m;
  else if (!(p.trunk_tolerance >= 0.0 && p.trunk_tolerance <= 1.0))
    msg << "trunk_tolerance must be in [0, 1], got " << p.trunk_tolerance;
  else if (!(p.trunk_tolerance_m >= 0.0))
    msg << "trunk_tolerance_m must be ≥ 0, got " << p.trunk_tolerance_m;
  else if (!(p.duplicate_m >= 0.0))
    msg << "duplicate_m must be ≥ 0, got " << p.duplicate_m;
  else if (!(p.occluder_m > 0.0))
    msg << "occluder_m must be > 0, got " << p.occluder_m;
  else if (!(p.symmetry >= 0.0 && p.symmetry <= 1.0))
    msg << "symmetry must be in [0, 1], got " << p.symmetry;
  else if (!(p.disparity_noise_px >= 0.0))
    msg << "disparity_noise_px must be ≥ 0, got " << p.disparity_noise_px;
  else if (p.learn_samples < 1 || p.learn_samples > kLimbHistory)
    msg << "learn_samples must be in [1, " << kLimbHistory << "], got " << p.learn_samples;
  else if (!(p.max_speed_mps > 0.0))
    msg << "max_speed_mps must be > 0, got " << p.max_speed_mps;
  else if (!(p.speed_margin_m >= 0.0))
    msg << "speed_margin_m must be ≥ 0, got " << p.speed_margin_m;
  else if (!(p.reacquire_s > 0.0))
    msg << "reacquire_s must be > 0, got " << p.reacquire_s;
  else if (p.reacquire_frames < 1)
    msg << "reacquire_frames must be ≥ 1, got " << p.reacquire_frames;
  else if (!(p.confirm_confidence >= 0.0 && p.confirm_confidence <= 1.0))
    msg << "confirm_confidence must be in [0, 1], got " << p.confirm_confidence;
  else if (!(p.new_track_near_m >= 0.0))
    msg << "new_track_near_m must be ≥ 0, got " << p.new_track_near_m;
  else if (!(p.body_speed_mps > 0.0))
    msg << "body_speed_mps must be > 0, got " << p.body_speed_mps;
  else if (!(p.body_margin_m >= 0.0))
    msg << "body_margin_m must be ≥ 0, got " << p.body_margin_m;
  if (!msg.str().empty()) throw StereoInputError("stereo: plausibility " + msg.str());
}

int PlausibilityCounts::of(Implausible r) const {
  int n = 0;
  for (int c : dropped[static_cast<int>(r)]) n += c;
  return n;
}

int PlausibilityCounts::total() const {
  int n = 0;
  for (int r = 0; r < kNumImplausible; ++r) n += of(static_cast<Implausible>(r));
  return n;
}

void PlausibilityCounts::add(const PlausibilityCounts& o) {
  for (int r = 0; r < kNumImplausible; ++r)
    for (int k = 0; k < kNumKeypoints; ++k) dropped[r][k] += o.dropped[r][k];
}

PlausibilityGate::PlausibilityGate(const PlausibilityParams& params) : params_(params) {
  checkPlausibilityParams(params);
}

void PlausibilityGate::reset() {
  started_ = false;
  has_body_ = false;
  limbs_ = {};
  tracks_ = {};
  candidates_ = {};
  frame_ = 0;
}

double PlausibilityGate::learnedLength(Limb limb) const {
  return limbs_[static_cast<int>(limb)].length;
}

bool PlausibilityGate::limbOk(Limb limb, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double* deviation) const {
  const double L = (a - b).norm();
  const LimbDef& prior = kLimbPriors[static_cast<int>(limb)];
  const double learned = limbs_[static_cast<int>(limb)].length;
  // The stereo's depth noise at the farther end: σ_z = z² σ_d / (f b), twice.
  const double z = std::max((X_ClrR_ * a).z(), (X_ClrR_ * b).z());
  const double noise = 2.0 * z * z * params_.disparity_noise_px / fb_;
  if (learned > 0.0) {
    const bool trunk = static_cast<int>(limb) <= static_cast<int>(Limb::kRightNeck);
    const double tolerance =
        noise + (trunk ? std::max(params_.trunk_tolerance_m, params_.trunk_tolerance * learned)
                       : std::max(params_.limb_tolerance_m, params_.limb_tolerance * learned));
    if (deviation) *deviation = std::abs(L - learned) / tolerance;
    return std::abs(L - learned) <= tolerance;
  }
  if (deviation) *deviation = 0.0;
  return L >= prior.min_m - noise && L <= prior.max_m + noise;  // the ranges are wide already
}

// a and c some limbs apart (the points between missing): no farther than those limbs
// stretched out.
bool PlausibilityGate::reachOk(std::initializer_list<Limb> limbs, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& c) const {
  double reach = 0.0;
  for (Limb l : limbs) {
    const double learned = limbs_[static_cast<int>(l)].length;
    reach += learned > 0.0 ? learned * (1.0 + params_.limb_tolerance)
                           : kLimbPriors[static_cast<int>(l)].max_m;
  }
  return (a - c).norm() <= reach + params_.limb_tolerance_m;
}

double PlausibilityGate::moved(const Skeleton3D& raw, int k) const {
  const Track& tr = tracks_[k];
  return tr.has_ref ? (raw.points[k].p_R - tr.p_R).norm() : 0.0;
}

// The largest subset of the trunk points whose limbs all pass (among equals, the one whose
// lengths deviate least and whose points moved least from where they were last accepted);
// the others go. When no two points agree, none is kept. The movement decides between a
// head and a shoulder that disagree: a trunk does not jump, and the point that did — by the
// depth of the person's own arm crossing in front of it — is the wrong one.
void PlausibilityGate::checkTrunk(Skeleton3D& raw, std::array<int, kNumKeypoints>& reason,
                                  std::array<bool, kNumKeypoints>& anchored) const {
  const auto bit = [](Keypoint k) {
    return 1 << static_cast<int>(std::find(kTrunk.begin(), kTrunk.end(), k) - kTrunk.begin());
  };
  int present = 0;
  for (Keypoint k : kTrunk)
    if (raw.points[idx(k)].valid && reason[idx(k)] == kNone) present |= bit(k);
  int best = 0, best_size = 0;
  double best_cost = 0.0;
  const double jump_scale = std::max(params_.trunk_tolerance_m, 1e-3);  // m per unit of cost
  for (int mask = present; mask > 0; mask = (mask - 1) & present) {
    const int size = std::popcount(static_cast<unsigned>(mask));
    if (size < best_size) continue;
    double cost = 0.0;
    bool ok = true;
    for (Limb l : kTrunkLimbs) {
      const LimbDef& d = kLimbPriors[static_cast<int>(l)];
      if (!(mask & bit(d.a)) || !(mask & bit(d.b))) continue;
      double deviation = 0.0;
      ok = limbOk(l, raw.points[idx(d.a)].p_R, raw.points[idx(d.b)].p_R, &deviation);
      if (!ok) break;
      cost += deviation;
    }
    if (!ok) continue;
    for (Keypoint k : kTrunk)
      if (mask & bit(k)) cost += moved(raw, idx(k)) / jump_scale;
    if (size > best_size || cost < best_cost) {
      best = mask;
      best_size = size;
      best_cost = cost;
    }
  }
  if (best_size == 1 && std::popcount(static_cast<unsigned>(present)) > 1) best = 0;
  for (Keypoint k : kTrunk) {
    anchored[idx(k)] = (best & bit(k)) && best_size >= 2;
    if ((present & bit(k)) && !(best & bit(k)))
      reason[idx(k)] = static_cast<int>(Implausible::kLimbLength);
  }
}

// Each arm and leg from the trunk outwards, against the nearest accepted point of its chain:
// the parent by its learned length; without it the grandparent, or the twin shoulder (hip),
// by the limbs between stretched out.
void PlausibilityGate::checkLimbs(Skeleton3D& raw, std::array<int, kNumKeypoints>& reason,
                                  std::array<bool, kNumKeypoints>& weak,
                                  std::array<double, kNumKeypoints>& hold) const {
  weak.fill(false);
  hold.fill(std::numeric_limits<double>::infinity());
  const auto present = [&](Keypoint k) {
    return raw.points[idx(k)].valid && reason[idx(k)] == kNone;
  };
  const auto p = [&](Keypoint k) -> const Eigen::Vector3d& { return raw.points[idx(k)].p_R; };
  for (const auto& [upper, lower] : kChains) {
    const Keypoint root = kLimbPriors[static_cast<int>(upper)].a;
    const Keypoint mid = kLimbPriors[static_cast<int>(upper)].b;
    const Keypoint end = kLimbPriors[static_cast<int>(lower)].b;
    const bool arm = upper == Limb::kLeftUpperArm || upper == Limb::kRightUpperArm;
    const Limb width = arm ? Limb::kShoulderWidth : Limb::kHipWidth;
    const LimbDef& w = kLimbPriors[static_cast<int>(width)];
    const Keypoint twin = w.a == root ? w.b : w.a;
    const auto fail = [&](Keypoint k) {
      reason[idx(k)] = static_cast<int>(Implausible::kLimbLength);
    };
    if (present(mid)) {
      weak[idx(mid)] = !present(root);
      const bool ok = present(root)   ? limbOk(upper, p(root), p(mid), &hold[idx(mid)])
                      : present(twin) ? reachOk({width, upper}, p(twin), p(mid))
                                      : true;
      if (!ok) fail(mid);
    }
    if (!present(end)) continue;
    // Without the parent: no farther from the grandparent (or the twin) than the limbs between.
    // (Init-captures: clang 14 does not let a lambda capture structured bindings.)
    const auto byReach = [&, up = upper, lo = lower] {
      return present(root)   ? reachOk({up, lo}, p(root), p(end))
             : present(twin) ? reachOk({width, up, lo}, p(twin), p(end))
                             : true;
    };
    weak[idx(end)] = !present(mid);
    bool ok = present(mid) ? limbOk(lower, p(mid), p(end), &hold[idx(end)]) : byReach();
    // An elbow its shoulder does not hold and a hand that disagree with it: the one that
    // moved more since it was last accepted goes (a weak elbow that took the depth of
    // something in front of it does not veto its hand).
    if (!ok && weak[idx(mid)] && moved(raw, idx(mid)) > moved(raw, idx(end))) {
      fail(mid);
      weak[idx(end)] = true;
      hold[idx(end)] = std::numeric_limits<double>::infinity();
      ok = byReach();
    }
    if (!ok) fail(end);
  }
}

// An elbow or hand that its own arm does not hold (its parent missing) and that lies on the
// other arm — within duplicate_m of its upper arm or forearm, both ends accepted — is that
// arm labelled twice (the network's left/right confusion at the body's edge).
void PlausibilityGate::checkDuplicates(const Skeleton3D& raw,
                                       const std::array<bool, kNumKeypoints>& weak,
                                       const std::array<double, kNumKeypoints>& hold,
                                       std::array<int, kNumKeypoints>& reason) const {
  const auto present = [&](Keypoint k) { return accepted(raw, reason, k); };
  const auto p = [&](Keypoint k) -> const Eigen::Vector3d& { return raw.points[idx(k)].p_R; };
  std::array<int, kNumKeypoints> found;
  found.fill(kNone);
  for (int side = 0; side < 2; ++side)
    for (Keypoint k : {kArms[side][1], kArms[side][2]})
      if (present(k) && weak[idx(k)] &&
          distanceToArm(raw, reason, kArms[1 - side], p(k)) <= params_.duplicate_m)
        found[idx(k)] = static_cast<int>(Implausible::kDuplicate);
  // An elbow or hand of each arm at the same place: the one its own arm holds worse goes
  // (both when neither is held by its parent).
  for (Keypoint a : {K::kLeftElbow, K::kLeftHand})
    for (Keypoint b : {K::kRightElbow, K::kRightHand}) {
      if (!present(a) || !present(b) || (p(a) - p(b)).norm() > params_.duplicate_m) continue;
      const double ha = hold[idx(a)], hb = hold[idx(b)];
      if (ha >= hb) found[idx(a)] = static_cast<int>(Implausible::kDuplicate);
      if (hb >= ha) found[idx(b)] = static_cast<int>(Implausible::kDuplicate);
    }
  for (int k = 0; k < kNumKeypoints; ++k)
    if (found[k] != kNone) reason[k] = found[k];
}

// A duplicate that lies on the other arm as passed this frame (after every check) ends its
// hold (PlausibilityParams::duplicate_ends_hold). Both hands dropped at one place end no hold:
// the PPS would lose the part there.
void PlausibilityGate::markEndsHold(const Skeleton3D& raw,
                                    const std::array<int, kNumKeypoints>& reason) {
  if (!params_.duplicate_ends_hold) return;
  for (int side = 0; side < 2; ++side)
    for (Keypoint k : {kArms[side][1], kArms[side][2]})
      if (raw.points[idx(k)].valid && reason[idx(k)] == static_cast<int>(Implausible::kDuplicate))
        ends_hold_[idx(k)] = distanceToArm(raw, reason, kArms[1 - side], raw.points[idx(k)].p_R) <=
                             params_.duplicate_m;
}

// A reference is given up — after reacquire_s, or after reacquire_frames speed rejections in
// a row — only where the keypoint is anchored this frame (held by an accepted neighbour at
// this person's length), or after reacquire_s when it was missing rather than rejected: a
// lone keypoint that jumped somewhere else does not become the new track.
void PlausibilityGate::checkSpeed(const Skeleton3D& raw,
                                  const std::array<bool, kNumKeypoints>& anchored,
                                  std::array<int, kNumKeypoints>& reason) {
  for (int k = 0; k < kNumKeypoints; ++k) {
    Track& tr = tracks_[k];
    if (tr.has_ref && raw.t - tr.t > params_.reacquire_s && (tr.rejections == 0 || anchored[k]))
      tr.has_ref = false;
    if (!raw.points[k].valid || reason[k] != kNone || !tr.has_ref) continue;
    const double reach = params_.max_speed_mps * (raw.t - tr.t) + params_.speed_margin_m;
    if ((raw.points[k].p_R - tr.p_R).norm() > reach) {
      reason[k] = static_cast<int>(Implausible::kSpeed);
      if (++tr.rejections >= params_.reacquire_frames && anchored[k]) tr.has_ref = false;
    }
  }
}

// Its own track does not vouch for an unsure keypoint: below the image the network goes on
// guessing a hand close to where it was last seen, and the guesses pass the speed check.
void PlausibilityGate::checkConfirmed(const Keypoints2D& keypoints, const Skeleton3D& raw,
                                      const std::array<bool, kNumKeypoints>& anchored,
                                      std::array<int, kNumKeypoints>& reason) const {
  for (int k = 0; k < kNumKeypoints; ++k) {
    if (!raw.points[k].valid || reason[k] != kNone) continue;
    if (keypoints.points[k].confidence < params_.confirm_confidence && !anchored[k])
      reason[k] = static_cast<int>(Implausible::kUnconfirmed);
  }
}

// One measurement of a part nothing anchors and no track follows is one guess; a second in
// the next frame within reach of it is a part (two-of-two track initiation).
void PlausibilityGate::checkNewTrack(const Skeleton3D& raw,
                                     const std::array<bool, kNumKeypoints>& anchored,
                                     const SelfModel* self,
                                     std::array<int, kNumKeypoints>& reason) {
  if (!params_.new_track_confirm) return;
  for (int k = 0; k < kNumKeypoints; ++k) {
    if (!raw.points[k].valid || reason[k] != kNone || anchored[k] || tracks_[k].has_ref) continue;
    const Eigen::Vector3d& p = raw.points[k].p_R;
    if (self && self->distance(p) <= params_.new_track_near_m) continue;
    Candidate& c = candidates_[k];
    const double reach = params_.max_speed_mps * (raw.t - c.t) + params_.speed_margin_m;
    if (c.frame == frame_ - 1 && (p - c.p_R).norm() <= reach) continue;  // confirmed
    c = {p, raw.t, frame_};
    reason[k] = static_cast<int>(Implausible::kNewTrack);
  }
}

// A limb is learned from frames where its left and right twins agree (a body is nearly
// symmetric; one side hidden behind or taking its depth from something else does not
// agree) — or alone where its twin is not seen at all (an arm behind the robot's) —, the
// widths when the two trunk sides agree.
void PlausibilityGate::learn(const Skeleton3D& accepted) {
  const auto length = [&](Limb l) {
    const LimbDef& d = kLimbPriors[static_cast<int>(l)];
    const Keypoint3D &a = accepted.points[idx(d.a)], &b = accepted.points[idx(d.b)];
    if (!a.valid || !b.valid) return -1.0;
    const double L = (a.p_R - b.p_R).norm();
    return L >= d.min_m && L <= d.max_m ? L : -1.0;
  };
  const auto push = [&](Limb l, double L) {
    LimbState& s = limbs_[static_cast<int>(l)];
    s.samples[s.next] = L;
    s.next = (s.next + 1) % kLimbHistory;
    s.count = std::min(s.count + 1, kLimbHistory);
    if (s.count >= params_.learn_samples) s.length = median(s.samples, s.count);
  };
  const auto seen = [&](Limb l) {
    const LimbDef& d = kLimbPriors[static_cast<int>(l)];
    return accepted.points[idx(d.a)].valid || accepted.points[idx(d.b)].valid;
  };
  for (const auto& [left, right] : kTwins) {
    const double a = length(left), b = length(right);
    // A side whose twin is not seen at all (hidden, out of view) is learned alone.
    if (a > 0 && b < 0 && !seen(right) && left != Limb::kLeftTrunk) push(left, a);
    if (b > 0 && a < 0 && !seen(left) && left != Limb::kLeftTrunk) push(right, b);
    if (a < 0 || b < 0 || std::abs(a - b) > params_.symmetry * 0.5 * (a + b)) continue;
    push(left, a);
    push(right, b);
    if (left != Limb::kLeftTrunk) continue;
    for (Limb width : {Limb::kShoulderWidth, Limb::kHipWidth})
      if (const double w = length(width); w > 0) push(width, w);
  }
}

// The whole body where the person cannot have got to since it was last accepted: with the
// robot's own arm in front of both eyes, the detector finds a "person" in the room's
// wallpaper, 3 m away, whose parts agree with each other and so pass every check relative
// to the body.
void PlausibilityGate::checkBodyJump(const Skeleton3D& raw,
                                     const std::array<double, kNumKeypoints>& z,
                                     std::array<int, kNumKeypoints>& reason) const {
  if (!has_body_) return;
  const double reach = params_.body_speed_mps * (raw.t - body_t_) + params_.body_margin_m;
  for (int k = 0; k < kNumKeypoints; ++k) {
    if (!raw.points[k].valid || reason[k] != kNone) continue;
    // Only farther: a body that comes nearer than it can is let through to the other checks
    // (dropping a person near the robot is the unsafe mistake; and a wrong reference, once
    // taken, must not hold the true person off). A trunk point is where the body is; a limb
    // reaches out in front of it, never behind it by more than the background check's margin.
    const double behind = z[k] - body_z_;
    const bool off = isTrunk(k) ? behind > reach : behind > reach + params_.background_m;
    if (off) reason[k] = static_cast<int>(Implausible::kBodyJump);
  }
}

// Depth against the body's (plausibility.hpp: background, occluded).
void PlausibilityGate::checkDepth(const Skeleton3D& raw, const std::array<double, kNumKeypoints>& z,
                                  std::array<int, kNumKeypoints>& reason) const {
  if (const double body_z = bodyDepth(raw, z, reason); std::isfinite(body_z)) {
    for (int k = 0; k < kNumKeypoints; ++k)
      if (raw.points[k].valid && reason[k] == kNone && z[k] > body_z + params_.background_m)
        reason[k] = static_cast<int>(Implausible::kBackground);
  }
  // An occluded shoulder or hip, against the body's depth without it: with the hips out of
  // view the median of three is the shoulder itself or a head leaning in.
  for (Keypoint k : {K::kLeftShoulder, K::kRightShoulder, K::kLeftHip, K::kRightHip}) {
    if (!raw.points[idx(k)].valid || reason[idx(k)] != kNone) continue;
    std::array<double, kTrunk.size()> trunk_z{};
    int m_others = 0;
    for (Keypoint o : kTrunk)
      if (o != k && raw.points[idx(o)].valid && reason[idx(o)] == kNone)
        trunk_z[m_others++] = z[idx(o)];
    if (m_others > 0 && z[idx(k)] < median(trunk_z, m_others) - params_.occluder_m)
      reason[idx(k)] = static_cast<int>(Implausible::kOccluded);
  }
}

void PlausibilityGate::apply(const Keypoints2D& keypoints, const Rectifier& rectifier,
                             const cv::Mat& disparity, Skeleton3D& raw, PlausibilityCounts& counts,
                             const SelfModel* self) {
  if (started_ && raw.t < last_t_) reset();
  started_ = true;
  last_t_ = raw.t;
  ++frame_;
  ends_hold_.fill(false);
  if (!params_.enabled || !rectifier.valid()) return;
  std::array<int, kNumKeypoints> reason;
  reason.fill(kNone);
  const CameraIntrinsics& intrinsics = rectifier.intrinsics();
  X_ClrR_ = rectifier.X_RClRect().inverse();
  fb_ = rectifier.focalRect() * rectifier.baseline();
  const Eigen::Isometry3d& X_ClrR = X_ClrR_;
  const double m = params_.image_margin_px, fb = fb_;
  std::array<double, kNumKeypoints> z{};
  for (int k = 0; k < kNumKeypoints; ++k)
    if (raw.points[k].valid) z[k] = (X_ClrR * raw.points[k].p_R).z();
  // The match must lie in the right image at the depth measured or, when that is farther,
  // at the body's: near the left border a part's true match leaves the right image, and
  // what SGBM finds there instead is farther (the padding or the room), so the measured
  // depth alone would let it pass.
  const double body_z = bodyDepth(raw, z, reason);
  for (int k = 0; k < kNumKeypoints; ++k) {
    if (!raw.points[k].valid) continue;
    const Eigen::Vector2d& uv = keypoints.points[k].uv_px;
    const Eigen::Vector2d r = rectifier.rectifyLeftPixel(uv);
    const double z_match = body_z > 0.0 ? std::min(z[k], body_z) : z[k];
    const bool inside = uv.x() >= m && uv.y() >= m && uv.x() <= intrinsics.width - 1 - m &&
                        uv.y() <= intrinsics.height - 1 - m && z[k] > 0.0 &&
                        r.x() - fb / z_match >= m && r.x() < disparity.cols;
    if (!inside)
      reason[k] = static_cast<int>(Implausible::kOutsideImage);
    else if (self && self->distance(raw.points[k].p_R) <= params_.self_margin_m)
      reason[k] = static_cast<int>(Implausible::kSelf);
  }
  checkDepth(raw, z, reason);
  checkBodyJump(raw, z, reason);
  std::array<bool, kNumKeypoints> anchored{}, weak;
  checkTrunk(raw, reason, anchored);
  std::array<double, kNumKeypoints> hold;
  checkLimbs(raw, reason, weak, hold);
  checkDuplicates(raw, weak, hold, reason);
  for (int k = 0; k < kNumKeypoints; ++k)
    if (!isTrunk(k)) anchored[k] = raw.points[k].valid && reason[k] == kNone && !weak[k];
  checkSpeed(raw, anchored, reason);
  checkConfirmed(keypoints, raw, anchored, reason);
  checkNewTrack(raw, anchored, self, reason);
  markEndsHold(raw, reason);
  for (int k = 0; k < kNumKeypoints; ++k) {
    if (!raw.points[k].valid) continue;
    if (reason[k] != kNone) {
      ++counts.dropped[reason[k]][k];
      raw.points[k].valid = false;
      // A trunk point outvoted by the others is rejected, not missing: its reference stays
      // until it is anchored again (checkSpeed), so the jump keeps counting against it.
      if (reason[k] == static_cast<int>(Implausible::kLimbLength) && tracks_[k].has_ref &&
          isTrunk(k))
        ++tracks_[k].rejections;
      continue;
    }
    Track& tr = tracks_[k];
    tr = {true, raw.points[k].p_R, raw.t, 0};
  }
  if (const double body_z = bodyDepth(raw, z, reason); std::isfinite(body_z)) {
    has_body_ = true;
    body_z_ = body_z;
    body_t_ = raw.t;
  }
  learn(raw);
}

}  // namespace ppsbed::core::stereo
