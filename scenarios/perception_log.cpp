#include "scenarios/perception_log.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ppsbed::scenarios {
namespace {

std::string vec3(const Eigen::Vector3d& p, bool valid) {
  if (!valid || !p.allFinite()) return ",,";
  return fmt::format("{:.4f},{:.4f},{:.4f}", p.x(), p.y(), p.z());
}

}  // namespace

std::string perceptionDecision(const core::stereo::FrameReport& report, bool usable2d,
                               bool measured, int k) {
  for (int r = 0; r < core::stereo::kNumImplausible; ++r)
    if (report.plausibility.dropped[r][k] > 0)
      return std::string(core::stereo::kImplausibleNames[r]);
  if (!usable2d) return "none";
  return measured ? "passed" : "unmeasured";
}

PerceptionLog::PerceptionLog(const std::string& path) : file_(path) {
  file_.write(
      "t,keypoint,visible,in_view,range_m,true_x,true_y,true_z,true_u,true_v,conf,u,v,samples,"
      "meas_x,meas_y,meas_z,meas_range_m,decision,status,out_x,out_y,out_z,error_m,self_m\n");
}

void PerceptionLog::add(const PerceptionLogFrame& f) {
  static constexpr const char* kStatus[] = {"measured", "held", "lost"};
  buf_.clear();
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    const core::Keypoint3D& tr = f.truth->points[k];
    const core::Keypoint2D& kp = f.keypoints->points[k];
    const core::Keypoint3D& me = f.report->measured.points[k];
    const core::Keypoint3D& out = f.output->points[k];
    const bool usable = kp.valid && kp.uv_px.allFinite();
    const bool in_view = f.in_view ? (*f.in_view)[k] : tr.valid;
    const auto range = [&](const Eigen::Vector3d& p, bool valid) {
      return f.p_R_camera && valid ? fmt::format("{:.4f}", (p - *f.p_R_camera).norm()) : "";
    };
    const Eigen::Vector2d& true_uv = f.truth2d->points[k].uv_px;
    const std::string uv =
        usable ? fmt::format("{:.3f},{:.2f},{:.2f}", kp.confidence, kp.uv_px.x(), kp.uv_px.y())
               : ",,";
    const bool err = tr.valid && out.valid && out.p_R.allFinite();
    const double self = f.report->self_m[k];
    fmt::format_to(std::back_inserter(buf_),
                   "{:.4f},{},{},{},{},{},{:.2f},{:.2f},{},{},{},{},{},{},{},{},{}\n", f.t,
                   core::kKeypointNames[k], tr.valid ? 1 : 0, in_view ? 1 : 0, range(tr.p_R, true),
                   vec3(tr.p_R, true), true_uv.x(), true_uv.y(), uv,
                   f.report->measure.valid_samples[k], vec3(me.p_R, me.valid),
                   range(me.p_R, me.valid), perceptionDecision(*f.report, usable, me.valid, k),
                   kStatus[static_cast<int>(f.report->keypoint_status[k])],
                   vec3(out.p_R, out.valid),
                   err ? fmt::format("{:.4f}", (out.p_R - tr.p_R).norm()) : "",
                   me.valid && std::isfinite(self) ? fmt::format("{:.4f}", self) : "");
  }
  file_.write(buf_);
}

}  // namespace ppsbed::scenarios
