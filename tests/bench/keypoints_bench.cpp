// Per-frame time of BlazePose through OpenCV DNN: landmark model lite/full/heavy, tracking
// only (the ROI comes from the previous frame) and with detection (detector + landmarks),
// with 1 and 2 OpenCV threads. The paper's figure to beat: 30 ms a frame (DeeperCut, GPU).
// The frame is a real photo (Debian's python3-matplotlib sample grace_hopper.jpg) resized to
// 320 x 240 letterbox-free; each iteration checks that a person was found.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "core/perception/keypoints/blazepose.hpp"
#include "core/perception/keypoints/image_file.hpp"

namespace {

using namespace ppsbed::core::keypoints;

const char* kPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

cv::Mat frame() {
  static const cv::Mat f = [] {
    const cv::Mat photo = readImageBgr(kPhoto);
    // Put the 512 x 600 portrait into a 320 x 240 frame (scaled to 240 rows, centred).
    cv::Mat scaled;
    cv::resize(photo, scaled, cv::Size(), 240.0 / photo.rows, 240.0 / photo.rows, cv::INTER_AREA);
    cv::Mat out(240, 320, CV_8UC3, cv::Scalar(90, 110, 120));
    scaled.copyTo(out(cv::Rect((320 - scaled.cols) / 2, 0, scaled.cols, scaled.rows)));
    return out;
  }();
  return f;
}

void run(benchmark::State& state, LandmarkModel model, bool detect) {
  BlazePoseParams p;
  p.model = model;
  p.threads = static_cast<int>(state.range(0));
  BlazePose pose(p);
  KeypointsInput in;
  in.left_bgr = frame();
  for (int i = 0; i < 3; ++i) pose.estimate(in);  // warm-up (OpenCV allocates on first runs)
  for (auto _ : state) {
    if (detect) pose.reset();
    const KeypointsOutput out = pose.estimate(in);
    if (out.status != KeypointsStatus::kOk || out.detector_ran != detect) {
      state.SkipWithError("no person found, or tracking did not behave as asked");
      break;
    }
    benchmark::DoNotOptimize(out.keypoints.points[0].uv_px);
  }
  state.counters["threads"] = static_cast<double>(p.threads);
}

void BM_Lite_Tracking(benchmark::State& s) { run(s, LandmarkModel::kLite, false); }
void BM_Lite_WithDetection(benchmark::State& s) { run(s, LandmarkModel::kLite, true); }
void BM_Full_Tracking(benchmark::State& s) { run(s, LandmarkModel::kFull, false); }
void BM_Full_WithDetection(benchmark::State& s) { run(s, LandmarkModel::kFull, true); }
void BM_Heavy_Tracking(benchmark::State& s) { run(s, LandmarkModel::kHeavy, false); }
void BM_Heavy_WithDetection(benchmark::State& s) { run(s, LandmarkModel::kHeavy, true); }

#define KP_BENCH(fn) BENCHMARK(fn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()
KP_BENCH(BM_Lite_Tracking);
KP_BENCH(BM_Lite_WithDetection);
KP_BENCH(BM_Full_Tracking);
KP_BENCH(BM_Full_WithDetection);
KP_BENCH(BM_Heavy_Tracking);
KP_BENCH(BM_Heavy_WithDetection);

}  // namespace
