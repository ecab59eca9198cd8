#pragma once
// The plausibility stage: between skeleton3D's per-frame measurement and everything after
// it (limb rules, temporal filter, obstacles), a measured 3D keypoint that this person's
// body cannot have produced is dropped, with its reason counted. A dropped keypoint is
// then held by the filter like a missed one (hold_time_s), never passed on as measured.
//
// Reasons, checked in this order (the first that applies drops the keypoint):
//   outside_image  the 2D keypoint lies within `image_margin_px` of the left image's border
//                  (its window is cut, the network extrapolates there), or its match would
//                  fall outside the right image (u' − d < 0) at the depth measured or, if
//                  that is farther, at the body's (the trunk points' median): no disparity
//                  can be right, and what SGBM finds instead there lies farther.
//   self           it lies on the robot's own body (within self_margin_m of its collision
//                  primitives, self_model.hpp): the robot's arm or hand in front of the
//                  person, or the network's keypoint put on it. The margin (8 cm) covers
//                  what the primitives leave out (the iCub's wrists and elbows have none)
//                  and the strip beside a near arm that the right eye cannot see, where SGBM
//                  gives the arm's disparity to pixels 20–30 px off its outline (2.5–4 cm at
//                  0.3 m). A human part that near the robot goes too: by then the PPS, whose
//                  threshold is reached at about 0.3 m, is deep in avoidance, and the filter
//                  holds the part's last position.
//   background     its depth is the background's, not the body's: farther along the optical
//                  axis than the body (the median depth of the head, shoulders and hips
//                  measured this frame) by more than `background_m`. Nothing of a person
//                  facing the robot is that far behind its own trunk; the room is.
//   occluded       a shoulder or hip nearer than the body's depth by more than `occluder_m`:
//                  an arm or hand in front of it gave it its depth.
//   body_jump      it lies where the person cannot have got to since the body was last
//                  accepted (the accepted trunk points' median depth z_b, at time t_b): a
//                  trunk point farther than z_b by more than
//                  body_speed_mps · (t − t_b) + body_margin_m, a limb farther behind z_b
//                  than that plus background_m. The checks above are relative to this
//                  frame's body; with the robot's arm in front of both eyes the detector
//                  finds a "person" in the room's wallpaper, 3 m away, whose parts agree
//                  with each other and pass them all. 1.6 m/s is ISO 13855's walking speed.
//                  Farther only: a body nearer than it can be goes on to the other checks
//                  (dropping a person near the robot is the unsafe mistake, and a wrong
//                  reference must not hold the person off).
//   limb_length    a limb to an already accepted neighbour is not this person's: its length
//                  differs from the learned one by more than max(limb_tolerance_m,
//                  limb_tolerance · length) (trunk limbs: trunk_tolerance[_m]) plus twice
//                  the stereo's depth noise at the limb's farther end, z² σ_d / (f' b). Checked
//                  from the trunk outwards: of the trunk points (head, shoulders, hips; limbs
//                  shoulder width, shoulder–hip, hip width, nose–shoulder) the largest subset whose
//                  limbs all pass is kept (among equals, the one that deviates least from these
//                  lengths and whose points moved least from their last accepted positions, in
//                  units of trunk_tolerance_m: a shoulder that jumped by the depth of an arm
//                  crossing in front of it loses to the head it disagrees with; when no two
//                  agree, none; a trunk point so outvoted keeps its reference), then upper
//                  arm, forearm, thigh, shin against the accepted parent — or, when the parent
//                  is missing, no farther from the grandparent (or, without it, the twin
//                  shoulder or hip) than the limbs between stretched out. An elbow (knee)
//                  its shoulder (hip) does not hold and a hand (ankle) that disagree with it:
//                  the one that moved more since it was last accepted goes.
//   speed          it moved from its last accepted position faster than a human part can:
//                  |Δp| > max_speed · Δt + speed_margin_m. The reference expires after
//                  `reacquire_s` without an accepted measurement, or after
//                  `reacquire_frames` rejections in a row (so a wrong reference cannot hold
//                  a keypoint off its true track) — but where the keypoint was rejected,
//                  only once a neighbour holds it at this person's length (anchored): a
//                  lone keypoint that jumped onto another body part stays out.
//   duplicate      an elbow or hand its own arm does not hold that lies within duplicate_m
//                  of the other arm (its keypoints or the segments between them), or of an
//                  elbow or hand of the other arm held better (by its parent's length): the
//                  network labelled one part twice.
//   unconfirmed    the network is unsure of it (its 2D confidence below confirm_confidence)
//                  and no accepted neighbour holds it at this person's length (`anchored`:
//                  a trunk point in the largest consistent trunk subset, a limb's end at
//                  its parent's length). A keypoint the network guesses where it sees no
//                  limb — a hand hanging below the image put on the person's chest — goes;
//                  a weakly seen hand at its elbow's forearm length stays. Its own track
//                  does not vouch for it: the guesses follow where the hand was last seen.
//   new_track      nothing anchors it and it has no track (no accepted position within
//                  reacquire_s): it starts a track only when the next frame measures it again
//                  within reach (max_speed · Δt + speed_margin_m). With the hand below the
//                  image the network puts it in the room at the image's border, where one
//                  measurement, held for hold_time_s, passes every check; its guesses jump
//                  from frame to frame. A part within `new_track_near_m` of the robot's body
//                  (the PPS's reach) starts at once: delaying a hand there is the unsafe
//                  mistake. (Checked last; `new_track_confirm` off: never.)
// Limb lengths of this person are learned online from the accepted measurements whose
// length lies in the anthropometric range of that limb (kLimbPriors) and agrees with its
// left/right twin within `symmetry` (the widths: when the two trunk sides agree): the median
// of the last kLimbHistory samples, used once `learn_samples` have come; before that, the
// range itself (widened by the tolerance) is the check.
//
// Frames: positions in R (m); depths along +z of the rectified left camera Cl'. State
// only: no allocation after construction. Deterministic.
#include <array>
#include <initializer_list>
#include <opencv2/core.hpp>
#include <string_view>

#include "core/msg/messages.hpp"
#include "core/perception/stereo/rectify.hpp"
#include "core/perception/stereo/self_model.hpp"

namespace ppsbed::core::stereo {

enum class Implausible : int {
  kOutsideImage = 0,
  kSelf,
  kBackground,
  kOccluded,
  kLimbLength,
  kDuplicate,
  kSpeed,
  kUnconfirmed,
  kBodyJump,
  kNewTrack
};
inline constexpr int kNumImplausible = 10;
inline constexpr std::array<std::string_view, kNumImplausible> kImplausibleNames = {
    "outside_image", "self",  "background",  "occluded",  "limb_length",
    "duplicate",     "speed", "unconfirmed", "body_jump", "new_track"};

struct PlausibilityParams {
  bool enabled = true;
  int image_margin_px = 3;
  double self_margin_m = 0.08;
  double background_m = 0.35;
  double occluder_m = 0.25;
  double duplicate_m = 0.06;
  double limb_tolerance = 0.2;     // fraction of the learned length (arms, legs)
  double limb_tolerance_m = 0.05;  // at least this (m)
  double trunk_tolerance = 0.12;   // the same for the trunk's limbs, which hardly stretch
  double trunk_tolerance_m = 0.04;
  double symmetry = 0.15;            // left and right twins agree within this fraction
  double disparity_noise_px = 0.25;  // σ of the disparity, for the depth noise of lengths
  int learn_samples = 10;
  double max_speed_mps = 2.5;  // hands reach 1.5–2 m/s at their fastest (ISO 13855: 2 m/s)
  double speed_margin_m = 0.06;
  double reacquire_s = 0.5;
  int reacquire_frames = 4;
  // Below this 2D confidence a keypoint needs an accepted neighbour (unconfirmed).
  double confirm_confidence = 0.5;
  // How fast a whole person can move (body_jump): ISO 13855's walking speed, 1.6 m/s.
  double body_speed_mps = 1.6;
  double body_margin_m = 0.3;  // the trunk points' own spread in depth (a leaning head)
  // A new track nothing anchors needs the next frame's measurement (new_track), except
  // within this distance of the robot's body (the PPS's activation is reached at about 0.3 m).
  bool new_track_confirm = true;
  double new_track_near_m = 0.3;
  // An elbow or hand dropped as the other arm labelled twice (duplicate), lying where that
  // arm is passed this frame, ends its own hold: the network's label is on the other arm, so
  // the position kept from before is not the part's any more (the PPS keeps an obstacle at
  // that place under the other arm's name).
  bool duplicate_ends_hold = true;
};

// Throws StereoInputError naming the field if a parameter is out of range.
void checkPlausibilityParams(const PlausibilityParams& p);

// The limbs whose lengths are learned, and their anthropometric ranges (m, between the
// points stereo measures: joint surfaces, BlazePose's shoulder and hip points, the nose).
enum class Limb : int {
  kShoulderWidth = 0,
  kLeftTrunk,  // shoulder – hip
  kRightTrunk,
  kHipWidth,
  kLeftNeck,  // nose – shoulder
  kRightNeck,
  kLeftUpperArm,
  kRightUpperArm,
  kLeftForearm,
  kRightForearm,
  kLeftThigh,
  kRightThigh,
  kLeftShin,
  kRightShin,
};
inline constexpr int kNumLimbs = 14;
struct LimbDef {
  Keypoint a, b;  // a is the parent (the trunk side)
  double min_m, max_m;
};
extern const std::array<LimbDef, kNumLimbs> kLimbPriors;
inline constexpr int kLimbHistory = 31;

// Per keypoint and reason, how many measurements were dropped.
struct PlausibilityCounts {
  std::array<std::array<int, kNumKeypoints>, kNumImplausible> dropped{};
  int total() const;
  int of(Implausible r) const;
  void add(const PlausibilityCounts& other);
};

class PlausibilityGate {
 public:
  explicit PlausibilityGate(const PlausibilityParams& params);

  // Drops (valid = false) the implausible keypoints of one frame's measurement `raw`
  // (time raw.t), adding to `counts`. `keypoints` are the 2D keypoints it was measured
  // from (left original image), `disparity` the rectified left disparity (px) and
  // `rectifier` the rectification it was computed with. A time earlier than the last one
  // resets the gate.
  // `self` (may be null) is the robot's own body, posed for this frame.
  void apply(const Keypoints2D& keypoints, const Rectifier& rectifier, const cv::Mat& disparity,
             Skeleton3D& raw, PlausibilityCounts& counts, const SelfModel* self = nullptr);
  void reset();

  // The learned length of a limb (m), or a negative value while still learning.
  double learnedLength(Limb limb) const;
  // Whether keypoint k's hold ends this frame (PlausibilityParams::duplicate_ends_hold).
  bool endsHold(int k) const { return ends_hold_[k]; }

 private:
  struct LimbState {
    std::array<double, kLimbHistory> samples{};
    int count = 0, next = 0;
    double length = -1.0;  // median of the samples once count ≥ learn_samples
  };
  struct Track {
    bool has_ref = false;
    Eigen::Vector3d p_R = Eigen::Vector3d::Zero();
    double t = 0.0;
    int rejections = 0;
  };
  // Whether a–b has this person's length of `limb`; `deviation` (if given) gets
  // |length − learned| / tolerance (0 while still learning).
  bool limbOk(Limb limb, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              double* deviation = nullptr) const;
  bool reachOk(std::initializer_list<Limb> limbs, const Eigen::Vector3d& a,
               const Eigen::Vector3d& c) const;
  // How far keypoint k moved from its last accepted position (0 without a reference).
  double moved(const Skeleton3D& raw, int k) const;
  void checkDepth(const Skeleton3D& raw, const std::array<double, kNumKeypoints>& z,
                  std::array<int, kNumKeypoints>& reason) const;
  void checkBodyJump(const Skeleton3D& raw, const std::array<double, kNumKeypoints>& z,
                     std::array<int, kNumKeypoints>& reason) const;
  void checkTrunk(Skeleton3D& raw, std::array<int, kNumKeypoints>& reason,
                  std::array<bool, kNumKeypoints>& anchored) const;
  // weak: held by no parent; hold: the parent limb's deviation (|L − learned| / tolerance),
  // +inf where no parent holds it.
  void checkLimbs(Skeleton3D& raw, std::array<int, kNumKeypoints>& reason,
                  std::array<bool, kNumKeypoints>& weak,
                  std::array<double, kNumKeypoints>& hold) const;
  void checkDuplicates(const Skeleton3D& raw, const std::array<bool, kNumKeypoints>& weak,
                       const std::array<double, kNumKeypoints>& hold,
                       std::array<int, kNumKeypoints>& reason) const;
  void checkSpeed(const Skeleton3D& raw, const std::array<bool, kNumKeypoints>& anchored,
                  std::array<int, kNumKeypoints>& reason);
  void checkConfirmed(const Keypoints2D& keypoints, const Skeleton3D& raw,
                      const std::array<bool, kNumKeypoints>& anchored,
                      std::array<int, kNumKeypoints>& reason) const;
  void checkNewTrack(const Skeleton3D& raw, const std::array<bool, kNumKeypoints>& anchored,
                     const SelfModel* self, std::array<int, kNumKeypoints>& reason);
  void learn(const Skeleton3D& accepted);
  void markEndsHold(const Skeleton3D& raw, const std::array<int, kNumKeypoints>& reason);

  PlausibilityParams params_;
  Eigen::Isometry3d X_ClrR_ = Eigen::Isometry3d::Identity();  // this frame's R → Cl'
  double fb_ = 1.0;                                           // f' · baseline (px m)
  bool started_ = false;
  double last_t_ = 0.0;
  std::array<LimbState, kNumLimbs> limbs_{};
  std::array<Track, kNumKeypoints> tracks_{};
  // A new track's first measurement (new_track), of frame `frame` (only the next frame
  // confirms it; −2 is no frame's predecessor).
  struct Candidate {
    Eigen::Vector3d p_R = Eigen::Vector3d::Zero();
    double t = 0.0;
    long frame = -2;
  };
  std::array<Candidate, kNumKeypoints> candidates_{};
  std::array<bool, kNumKeypoints> ends_hold_{};  // this frame's, see endsHold
  long frame_ = 0;                               // frames applied since the last reset
  // Where the body was last accepted: its depth (the accepted trunk points' median) and when.
  bool has_body_ = false;
  double body_z_ = 0.0, body_t_ = 0.0;
};

}  // namespace ppsbed::core::stereo
