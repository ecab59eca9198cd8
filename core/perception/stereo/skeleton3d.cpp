#include "core/perception/stereo/skeleton3d.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/perception/stereo/disparity.hpp"

namespace ppsbed::core::stereo {
namespace {

double median(std::array<double, kMaxMedianWindow>& v, int n) {
  auto mid = v.begin() + n / 2;
  std::nth_element(v.begin(), mid, v.begin() + n);
  if (n % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

// The 3D point of a window's samples (Cl', n ≥ 1) by params.sampling (skeleton3d.hpp).
Eigen::Vector3d windowPoint(Eigen::Vector3d* p, int n, const Skeleton3DParams& params) {
  double lo = -1e300, hi = 1e300;  // the depth band kept
  if (params.sampling == WindowSampling::kFront) {
    lo = p[0].z();
    for (int i = 1; i < n; ++i) lo = std::min(lo, p[i].z());
    hi = lo + params.band_m;
  } else if (params.sampling == WindowSampling::kMedian) {
    std::array<double, kMaxWindow * kMaxWindow> z;
    for (int i = 0; i < n; ++i) z[i] = p[i].z();
    std::nth_element(z.begin(), z.begin() + n / 2, z.begin() + n);
    lo = z[n / 2] - params.band_m;
    hi = z[n / 2] + params.band_m;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (p[i].z() >= lo && p[i].z() <= hi) {
      sum += p[i];
      ++m;
    }
  return sum / m;  // m ≥ 1: the band holds its own nearest / median sample
}

}  // namespace

const std::array<double, kNumKeypoints> kSurfaceDepth = {0.0,            // head (nose)
                                                         0.038, 0.038,   // shoulders: r 4.9 cm
                                                         0.032, 0.032,   // elbows: r 4.1 cm
                                                         0.030, 0.030,   // hands
                                                         0.072, 0.072,   // hips: r 9.2 cm
                                                         0.047, 0.047,   // knees: r 6.0 cm
                                                         0.029, 0.029};  // ankles: r 3.7 cm

void checkSkeleton3DParams(const Skeleton3DParams& p) {
  std::ostringstream msg;
  if (p.window < 1 || p.window % 2 == 0 || p.window > kMaxWindow)
    msg << "window must be odd and in [1, " << kMaxWindow << "], got " << p.window;
  else if (!(p.band_m > 0.0))
    msg << "band_m must be > 0, got " << p.band_m;
  else if (!(p.hand_slide >= 0.0 && p.hand_slide <= 1.0))
    msg << "hand_slide must be in [0, 1], got " << p.hand_slide;
  else if (p.step < 1)
    msg << "step must be ≥ 1, got " << p.step;
  else if (!(p.max_depth_m > 0.0))
    msg << "max_depth_m must be > 0, got " << p.max_depth_m;
  else if (p.min_valid_samples < 1)
    msg << "min_valid_samples must be ≥ 1, got " << p.min_valid_samples;
  else if (p.median_window < 1 || p.median_window > kMaxMedianWindow)
    msg << "median_window must be in [1, " << kMaxMedianWindow << "], got " << p.median_window;
  else if (!(p.hold_time_s >= 0.0))
    msg << "hold_time_s must be ≥ 0, got " << p.hold_time_s;
  else if (!(p.obstacle_radius_m >= 0.0))
    msg << "obstacle_radius_m must be ≥ 0, got " << p.obstacle_radius_m;
  else if (!std::isfinite(p.limbs.hand_beyond_wrist_m))
    msg << "hand_beyond_wrist_m must be finite";
  else
    for (int k = 0; k < kNumKeypoints; ++k)
      if (!(p.valence[k] >= -1.0 && p.valence[k] <= 1.0)) {
        msg << "valence of " << kKeypointNames[k] << " must be in [-1, 1], got " << p.valence[k];
        break;
      }
  if (!msg.str().empty()) throw StereoInputError("stereo: skeleton " + msg.str());
}

namespace {

// The valid 3D samples (Cl') of the window around rectified pixel uv; a sample whose match
// would lie left of the right image (x − d < 0: in the padding) is no measurement.
int sampleWindow(const Rectifier& rectifier, const cv::Mat& disparity, const Eigen::Vector2d& uv,
                 const Skeleton3DParams& params, Eigen::Vector3d* samples) {
  if (!uv.allFinite()) return 0;
  const long uc = std::lround(uv.x()), vc = std::lround(uv.y());
  if (uc < 0 || vc < 0 || uc >= disparity.cols || vc >= disparity.rows) return 0;
  const int half = params.window / 2;
  int n = 0;
  for (int dy = -half; dy <= half; dy += params.step) {
    const long y = vc + dy;
    if (y < 0 || y >= disparity.rows) continue;
    const float* row = disparity.ptr<float>(static_cast<int>(y));
    for (int dx = -half; dx <= half; dx += params.step) {
      const long x = uc + dx;
      if (x < 0 || x >= disparity.cols) continue;
      const float d = row[x];
      if (!validDisparity(d) || x - d < 0) continue;
      const Eigen::Vector3d p =
          rectifier.reprojectToRectified(static_cast<double>(x), static_cast<double>(y), d);
      if (!p.allFinite() || !(p.z() > 0.0) || p.z() > params.max_depth_m) continue;
      samples[n++] = p;
    }
  }
  return n;
}

// The elbow of a hand keypoint, or −1.
int elbowOf(int k) {
  if (k == static_cast<int>(Keypoint::kLeftHand)) return static_cast<int>(Keypoint::kLeftElbow);
  if (k == static_cast<int>(Keypoint::kRightHand)) return static_cast<int>(Keypoint::kRightElbow);
  return -1;
}

}  // namespace

void measureSkeleton(const Rectifier& rectifier, const cv::Mat& disparity,
                     const Keypoints2D& keypoints, const Skeleton3DParams& params, Skeleton3D& raw,
                     MeasureInfo& info) {
  raw.t = keypoints.t;
  info = MeasureInfo{};
  for (auto& p : raw.points) p = Keypoint3D{};
  if (!rectifier.valid() || disparity.empty()) return;
  if (disparity.type() != CV_32FC1)
    throw StereoInputError("stereo: disparity must be CV_32FC1 (px)");
  std::array<Eigen::Vector3d, kMaxWindow * kMaxWindow> samples;
  for (int k = 0; k < kNumKeypoints; ++k) {
    const Keypoint2D& kp = keypoints.points[k];
    info.uv_px[k] = kp.uv_px;
    if (!usableKeypoint(kp, params)) continue;
    ++info.inputs;
    int n = sampleWindow(rectifier, disparity, rectifier.rectifyLeftPixel(kp.uv_px), params,
                         samples.data());
    // A hand the right eye cannot see there slides towards its elbow (in 4 px steps, up to
    // hand_slide of the way) to the first place it can: the nearest part of the hand or
    // wrist that both eyes see.
    const int elbow = elbowOf(k);
    if (n < params.min_valid_samples && elbow >= 0 && params.hand_slide > 0.0 &&
        keypoints.points[elbow].uv_px.allFinite()) {
      const Eigen::Vector2d to_elbow = keypoints.points[elbow].uv_px - kp.uv_px;
      const int steps = static_cast<int>(params.hand_slide * to_elbow.norm() / 4.0);
      for (int i = 1; i <= steps && n < params.min_valid_samples; ++i) {
        const Eigen::Vector2d uv = kp.uv_px + (4.0 * i / to_elbow.norm()) * to_elbow;
        n = sampleWindow(rectifier, disparity, rectifier.rectifyLeftPixel(uv), params,
                         samples.data());
        if (n >= params.min_valid_samples) {
          info.uv_px[k] = uv;
          info.slid[k] = true;
        }
      }
    }
    info.valid_samples[k] = n;
    if (n < params.min_valid_samples) continue;
    Eigen::Vector3d p_Cl = windowPoint(samples.data(), n, params);
    if (params.surface_to_centre) p_Cl += kSurfaceDepth[k] * p_Cl.normalized();
    raw.points[k].p_R = rectifier.X_RClRect() * p_Cl;
    raw.points[k].valid = true;
    ++info.measured;
  }
}

SkeletonFilter::SkeletonFilter(const Skeleton3DParams& params)
    : window_(params.median_window), hold_(params.hold_time_s), temporal_(params.temporal) {
  checkSkeleton3DParams(params);
}

void SkeletonFilter::reset() {
  started_ = false;
  for (auto& tr : tracks_) {
    tr.count = tr.next = 0;
    tr.has_output = false;
  }
}

void SkeletonFilter::release(int k) {
  Track& tr = tracks_[k];
  tr.has_output = false;
  tr.count = tr.next = 0;
}

// The track's output at time t from its window (skeleton3d.hpp: Temporal).
void SkeletonFilter::filterTrack(Track& tr, double t) const {
  std::array<double, kMaxMedianWindow> buf;
  std::array<double, kMaxMedianWindow*(kMaxMedianWindow - 1) / 2> slopes;
  for (int c = 0; c < 3; ++c) {
    double v = 0.0;
    if (temporal_ == Skeleton3DParams::Temporal::kTheilSen) {
      int n = 0;
      for (int i = 0; i < tr.count; ++i)
        for (int j = i + 1; j < tr.count; ++j)
          if (const double dt = tr.times[j] - tr.times[i]; std::abs(dt) > 1e-9)
            slopes[n++] = (tr.history[j][c] - tr.history[i][c]) / dt;
      if (n > 0) {
        std::nth_element(slopes.begin(), slopes.begin() + n / 2, slopes.begin() + n);
        v = slopes[n / 2];
      }
    }
    for (int i = 0; i < tr.count; ++i) buf[i] = tr.history[i][c] + v * (t - tr.times[i]);
    tr.output[c] = median(buf, tr.count);
  }
}

void SkeletonFilter::update(const Skeleton3D& raw, Skeleton3D& filtered,
                            std::array<KeypointStatus, kNumKeypoints>& status) {
  const double t = raw.t;
  if (started_ && t < last_t_) reset();
  started_ = true;
  last_t_ = t;
  filtered.t = t;
  for (int k = 0; k < kNumKeypoints; ++k) {
    Track& tr = tracks_[k];
    const Keypoint3D& m = raw.points[k];
    if (m.valid && m.p_R.allFinite()) {
      if (tr.has_output && t - tr.last_measured_t > hold_) tr.count = tr.next = 0;
      tr.history[tr.next] = m.p_R;
      tr.times[tr.next] = t;
      tr.next = (tr.next + 1) % window_;
      tr.count = std::min(tr.count + 1, window_);
      filterTrack(tr, t);
      tr.has_output = true;
      tr.last_measured_t = t;
      status[k] = KeypointStatus::kMeasured;
    } else if (tr.has_output && t - tr.last_measured_t <= hold_) {
      status[k] = KeypointStatus::kHeld;
    } else {
      tr.has_output = false;
      tr.count = tr.next = 0;
      status[k] = KeypointStatus::kLost;
    }
    filtered.points[k].valid = status[k] != KeypointStatus::kLost;
    filtered.points[k].p_R = filtered.points[k].valid ? tr.output : Eigen::Vector3d::Zero();
  }
}

void SkeletonFilter::updateEmpty(double t, Skeleton3D& filtered,
                                 std::array<KeypointStatus, kNumKeypoints>& status) {
  Skeleton3D none;
  none.t = t;
  update(none, filtered, status);
}

void makeObstacles(const Skeleton3D& skeleton, const Skeleton3DParams& params,
                   Obstacles& obstacles) {
  obstacles.t = skeleton.t;
  obstacles.items.clear();
  for (int k = 0; k < kNumKeypoints; ++k) {
    const Keypoint3D& p = skeleton.points[k];
    if (!params.obstacle_part[k] || !p.valid || !p.p_R.allFinite()) continue;
    Obstacle o;
    o.part = static_cast<Keypoint>(k);
    o.p_R = p.p_R;
    o.radius = params.obstacle_radius_m;
    o.valence = params.valence[k];
    obstacles.items.push_back(o);
  }
}

}  // namespace ppsbed::core::stereo
