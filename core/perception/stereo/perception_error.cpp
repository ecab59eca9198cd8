#include "core/perception/stereo/perception_error.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "core/perception/stereo/skeleton_distance.hpp"

namespace ppsbed::core::stereo {

ErrorStats computeStats(std::vector<double> v) {
  ErrorStats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0, sq = 0.0;
  for (double x : v) {
    sum += x;
    sq += x * x;
  }
  s.mean = sum / s.n;
  s.rms = std::sqrt(sq / s.n);
  s.median = s.n % 2 ? v[s.n / 2] : 0.5 * (v[s.n / 2 - 1] + v[s.n / 2]);
  // Nearest-rank percentile.
  const auto percentile = [&](double q) {
    const int rank = static_cast<int>(std::ceil(q * s.n));
    return v[std::clamp(rank - 1, 0, s.n - 1)];
  };
  s.p95 = percentile(0.95);
  s.p99 = percentile(0.99);
  s.max = v.back();
  return s;
}

PerceptionErrorLog::PerceptionErrorLog(int expected_frames) {
  for (int k = 0; k < kNumKeypoints; ++k) {
    e3d_[k].reserve(std::max(expected_frames, 0));
    e2d_[k].reserve(std::max(expected_frames, 0));
    e3d_hidden_[k].reserve(std::max(expected_frames, 0));
  }
  hidden_off_skeleton_.reserve(std::max(expected_frames, 0));
}

PerceptionErrorFrame PerceptionErrorLog::add(const Skeleton3D& estimate, const Skeleton3D& truth,
                                             const Keypoints2D& estimate2d,
                                             const Keypoints2D& truth2d,
                                             const Eigen::Vector3d* p_R_camera,
                                             const std::array<bool, kNumKeypoints>* wholly_in_view,
                                             HiddenTruth hidden) {
  PerceptionErrorFrame f;
  f.t = estimate.t;
  ++frames_;
  // The true skeleton, every keypoint seen or not, for the hidden ones' distance to it.
  std::array<Eigen::Vector3d, kNumKeypoints> skeleton;
  bool whole = hidden == HiddenTruth::kScored;
  for (int i = 0; whole && i < kNumKeypoints; ++i) {
    skeleton[i] = truth.points[i].p_R;
    whole = skeleton[i].allFinite();
  }
  for (int k = 0; k < kNumKeypoints; ++k) {
    const Keypoint3D& tr = truth.points[k];
    const Keypoint3D& es = estimate.points[k];
    if (tr.valid && tr.p_R.allFinite()) {
      ++true3d_[k];
      RangeBin* bin = nullptr;
      if (p_R_camera) {
        const double r = (tr.p_R - *p_R_camera).norm();
        bin = &by_range_[k][r < kRangeEdges[0] ? 0 : r < kRangeEdges[1] ? 1 : 2];
        ++bin->true3d;
      }
      const bool in_view = bin && wholly_in_view && (*wholly_in_view)[k];
      if (in_view) ++bin->in_view;
      if (es.valid && es.p_R.allFinite()) {
        ++est3d_[k];
        f.error3d_m[k] = (es.p_R - tr.p_R).norm();
        e3d_[k].push_back(f.error3d_m[k]);
        if (bin) {
          ++bin->est3d;
          bin->e3d.push_back(f.error3d_m[k]);
        }
        if (in_view) ++bin->est_in_view;
      }
    } else if (hidden == HiddenTruth::kScored && tr.p_R.allFinite() && es.valid &&
               es.p_R.allFinite()) {
      e3d_hidden_[k].push_back((es.p_R - tr.p_R).norm());
      if (whole) hidden_off_skeleton_.push_back(distanceToSkeleton(skeleton, es.p_R));
    }
    const Keypoint2D& t2 = truth2d.points[k];
    const Keypoint2D& e2 = estimate2d.points[k];
    if (t2.valid && t2.uv_px.allFinite()) {
      ++true2d_[k];
      if (e2.valid && e2.uv_px.allFinite()) {
        ++est2d_[k];
        f.error2d_px[k] = (e2.uv_px - t2.uv_px).norm();
        e2d_[k].push_back(f.error2d_px[k]);
      }
    }
  }
  return f;
}

KeypointErrorSummary PerceptionErrorLog::summary(Keypoint key) const {
  const int k = static_cast<int>(key);
  KeypointErrorSummary s;
  s.frames_true = true3d_[k];
  s.frames_estimated = est3d_[k];
  s.dropout_rate = true3d_[k] ? 1.0 - static_cast<double>(est3d_[k]) / true3d_[k] : 0.0;
  s.frames_true2d = true2d_[k];
  s.frames_estimated2d = est2d_[k];
  s.dropout_rate2d = true2d_[k] ? 1.0 - static_cast<double>(est2d_[k]) / true2d_[k] : 0.0;
  s.error3d_m = computeStats(e3d_[k]);
  s.error2d_px = computeStats(e2d_[k]);
  for (int b = 0; b < kNumRangeBins; ++b) {
    const RangeBin& in = by_range_[k][b];
    RangeErrorSummary& out = s.by_range[b];
    out.frames_true = in.true3d;
    out.frames_estimated = in.est3d;
    out.dropout_rate = in.true3d ? 1.0 - static_cast<double>(in.est3d) / in.true3d : 0.0;
    out.frames_in_view = in.in_view;
    out.estimated_in_view = in.est_in_view;
    out.dropout_in_view = in.in_view ? 1.0 - static_cast<double>(in.est_in_view) / in.in_view : 0.0;
    out.error3d_m = computeStats(in.e3d);
  }
  return s;
}

namespace {
std::vector<double> joined(
    std::initializer_list<const std::array<std::vector<double>, kNumKeypoints>*> sets) {
  std::vector<double> all;
  for (const auto* set : sets)
    for (const auto& v : *set) all.insert(all.end(), v.begin(), v.end());
  return all;
}
}  // namespace

ErrorStats PerceptionErrorLog::pooled3d() const { return computeStats(joined({&e3d_})); }

ErrorStats PerceptionErrorLog::hidden3d(Keypoint k) const {
  return computeStats(e3d_hidden_[static_cast<int>(k)]);
}

int PerceptionErrorLog::hiddenAtLeast(Keypoint k, double error_m) const {
  const auto& v = e3d_hidden_[static_cast<int>(k)];
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [&](double e) { return e >= error_m; }));
}

int PerceptionErrorLog::hiddenAtLeast(double error_m) const {
  int n = 0;
  for (int k = 0; k < kNumKeypoints; ++k) n += hiddenAtLeast(static_cast<Keypoint>(k), error_m);
  return n;
}

ErrorStats PerceptionErrorLog::pooledHidden3d() const {
  return computeStats(joined({&e3d_hidden_}));
}

ErrorStats PerceptionErrorLog::pooledPassed3d() const {
  return computeStats(joined({&e3d_, &e3d_hidden_}));
}

ErrorStats PerceptionErrorLog::hiddenOffSkeleton() const {
  return computeStats(hidden_off_skeleton_);
}

int PerceptionErrorLog::hiddenOffSkeletonAtLeast(double distance_m) const {
  return static_cast<int>(std::count_if(hidden_off_skeleton_.begin(), hidden_off_skeleton_.end(),
                                        [&](double d) { return d >= distance_m; }));
}

}  // namespace ppsbed::core::stereo
