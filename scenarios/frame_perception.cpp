#include "scenarios/frame_perception.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <stdexcept>

#include "scenarios/stage_timer.hpp"

namespace ppsbed::scenarios {
FramePerception::FramePerception(core::keypoints::Keypoints2DEstimator& estimator,
                                 core::stereo::StereoPipeline& stereo, bool parallel)
    : estimator_(estimator), stereo_(stereo), parallel_(parallel) {}

FramePerception::~FramePerception() {
  if (job_.valid()) job_.wait();
}

FrameResult FramePerception::run(FrameJob& job) {
  FrameResult r;
  r.t = job.frame.t;
  if (parallel_) {
    // The disparity needs no keypoints: it runs on a second thread beside the network.
    auto disparity = std::async(std::launch::async, [&] {
      // The network is the critical path (each frame's ROI comes from the last frame's
      // landmarks); the disparity has until the frame's release to finish. On two cores the
      // two compete, so the disparity yields (nice +10): ~3 % more real-time factor in the
      // full-perception runs, same bytes. A refusal only costs that speed.
      setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
      const auto t0 = Clock::now();
      stereo_.prepare(job.frame);
      return seconds(t0, Clock::now());
    });
    const auto t0 = Clock::now();
    try {
      r.keypoints = estimator_.estimate(job.keypoints);
    } catch (...) {
      disparity.wait();
      throw;
    }
    r.keypoints_s = seconds(t0, Clock::now());
    r.stereo_s = disparity.get();
    const auto t1 = Clock::now();
    r.report = stereo_.finish(r.keypoints.keypoints, r.skeleton, r.obstacles);
    r.stereo_s += seconds(t1, Clock::now());
  } else {
    const auto t0 = Clock::now();
    r.keypoints = estimator_.estimate(job.keypoints);
    r.keypoints_s = seconds(t0, Clock::now());
    const auto t1 = Clock::now();
    r.report = stereo_.process(job.frame, r.keypoints.keypoints, r.skeleton, r.obstacles);
    r.stereo_s = seconds(t1, Clock::now());
  }
  return r;
}

void FramePerception::submit(FrameJob job) {
  if (pending_) throw std::logic_error("FramePerception::submit: the previous frame is pending");
  pending_ = true;
  pending_t_ = job.frame.t;
  if (!parallel_) {
    serial_result_ = run(job);
    return;
  }
  job_ = std::async(std::launch::async, [this, j = std::move(job)]() mutable { return run(j); });
}

FrameResult FramePerception::collect() {
  if (!pending_) throw std::logic_error("FramePerception::collect: no frame submitted");
  pending_ = false;
  if (!parallel_) return std::move(serial_result_);
  return job_.get();
}

}  // namespace ppsbed::scenarios
