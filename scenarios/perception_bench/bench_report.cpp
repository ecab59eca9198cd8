#include "scenarios/perception_bench/bench_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/config/schema.hpp"
#include "core/perception/stereo/perception_error.hpp"
#include "scenarios/atomic_file.hpp"

namespace ppsbed::scenarios::bench {
namespace {

using core::kNumKeypoints;
using core::stereo::computeStats;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The samples of one row: a keypoint (or all) in a range bin, over some approaches.
struct Cell {
  int frames = 0, passed = 0;
  std::vector<double> e2d, e3d, centre, tip;
  void add(const KeypointSample& s) {
    ++frames;
    if (s.error2d_px >= 0) e2d.push_back(s.error2d_px);
    if (s.error3d_m < 0) return;
    ++passed;
    e3d.push_back(s.error3d_m);
    if (s.to_centre_m >= 0) centre.push_back(s.to_centre_m);
    if (s.to_tip_m >= 0) tip.push_back(s.to_tip_m);
  }
};

std::vector<double> binEdges(const BenchSetup& b) {
  std::vector<double> e{0.0};
  e.insert(e.end(), b.ranges.begin(), b.ranges.end());
  e.push_back(kInf);
  return e;
}

// Bins are [lo, hi), but the last edge belongs to the bin below it (the approach starts
// exactly there).
int binOf(const std::vector<double>& edges, double r) {
  const std::size_t last = edges.size() - 2;  // the bin beyond the last edge
  if (r >= edges[last] && r <= edges[last] + 1e-9) return static_cast<int>(last) - 1;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (r >= edges[i] && r < edges[i + 1]) return static_cast<int>(i);
  return static_cast<int>(last);
}

std::string num(double x) { return fmt::format("{:.6f}", x); }
std::string edge(double x) { return std::isinf(x) ? "inf" : fmt::format("{:g}", x); }

std::string row(const std::string& approach, const std::string& keypoint, double lo, double hi,
                const Cell& c) {
  const auto e3 = computeStats(c.e3d);
  const double dropout = c.frames ? 1.0 - static_cast<double>(c.passed) / c.frames : 0.0;
  const auto med = [](const std::vector<double>& v) {
    return v.empty() ? std::string() : num(computeStats(v).median);
  };
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", approach, keypoint, edge(lo),
                     edge(hi), c.frames, c.passed, num(dropout), med(c.e2d),
                     c.e3d.empty() ? "" : num(e3.median), c.e3d.empty() ? "" : num(e3.p95),
                     c.e3d.empty() ? "" : num(e3.p99), med(c.centre), med(c.tip));
}

// The keypoint an approach brings at the cameras.
int approachKeypoint(const ApproachSpec& a) {
  using K = core::Keypoint;
  const K k = a.part == ApproachPart::kHead       ? K::kHead
              : a.part == ApproachPart::kLeftHand ? K::kLeftHand
                                                  : K::kRightHand;
  return static_cast<int>(k);
}

void writeByRange(const BenchSetup& b, const BenchResult& r, const std::string& dir) {
  const std::vector<double> edges = binEdges(b);
  const int bins = static_cast<int>(edges.size()) - 1;
  std::vector<std::vector<Cell>> pooled(kNumKeypoints + 1, std::vector<Cell>(bins + 1));
  std::vector<std::vector<Cell>> own(b.approaches.size(), std::vector<Cell>(bins + 1));
  for (const FrameRecord& f : r.frames)
    for (int k = 0; k < kNumKeypoints; ++k) {
      const KeypointSample& s = f.keypoints[k];
      if (!s.visible) continue;
      const int bin = binOf(edges, s.range_m);
      for (int i : {bin, bins}) {  // the bin and the whole span
        pooled[k][i].add(s);
        pooled[kNumKeypoints][i].add(s);
        if (k == approachKeypoint(b.approaches[f.approach])) own[f.approach][i].add(s);
      }
    }
  std::string csv =
      "approach,keypoint,range_lo_m,range_hi_m,frames,passed,dropout,error2d_median_px,"
      "error3d_median_m,error3d_p95_m,error3d_p99_m,to_hand_centre_median_m,"
      "to_hand_tip_median_m\n";
  const auto rows = [&](const std::string& approach, const std::string& name,
                        const std::vector<Cell>& cells) {
    for (int i = 0; i <= bins; ++i) {
      if (cells[i].frames == 0) continue;
      const bool whole = i == bins;
      csv += row(approach, name, whole ? 0.0 : edges[i], whole ? kInf : edges[i + 1], cells[i]);
    }
  };
  for (int k = 0; k <= kNumKeypoints; ++k)
    rows("all", k < kNumKeypoints ? std::string(core::kKeypointNames[k]) : "all", pooled[k]);
  for (std::size_t a = 0; a < b.approaches.size(); ++a)
    rows(b.approaches[a].name, std::string(core::kKeypointNames[approachKeypoint(b.approaches[a])]),
         own[a]);
  writeFileAtomically(dir + "/perception_by_range.csv", csv);
}

void writeFrames(const BenchSetup& b, const BenchResult& r, const std::string& dir) {
  std::string csv =
      "approach,frame,t,part_range_m,keypoint,range_m,error2d_px,error3d_m,depth_error_m,"
      "status,dropped\n";
  for (const FrameRecord& f : r.frames)
    for (int k = 0; k < kNumKeypoints; ++k) {
      const KeypointSample& s = f.keypoints[k];
      if (!s.visible) continue;
      static constexpr const char* kStatus[] = {"measured", "held", "lost"};
      csv += fmt::format("{},{},{:.4f},{:.4f},{},{:.4f},{},{},{},{},{}\n",
                         b.approaches[f.approach].name, f.frame, f.t, f.part_range_m,
                         core::kKeypointNames[k], s.range_m,
                         s.error2d_px >= 0 ? fmt::format("{:.2f}", s.error2d_px) : "",
                         s.error3d_m >= 0 ? fmt::format("{:.4f}", s.error3d_m) : "",
                         s.error3d_m >= 0 ? fmt::format("{:.4f}", s.depth_error_m) : "",
                         kStatus[static_cast<int>(s.status)],
                         s.dropped >= 0 ? core::stereo::kImplausibleNames[s.dropped] : "");
    }
  writeFileAtomically(dir + "/frames.csv", csv);
}

core::stereo::PlausibilityCounts totalDropped(const BenchResult& r) {
  core::stereo::PlausibilityCounts c;
  for (const FrameRecord& f : r.frames) c.add(f.rejected);
  return c;
}

void writePlausibility(const core::stereo::PlausibilityCounts& c, const std::string& dir) {
  std::string csv = "keypoint";
  for (auto n : core::stereo::kImplausibleNames) csv += fmt::format(",{}", n);
  csv += "\n";
  for (int k = 0; k < kNumKeypoints; ++k) {
    csv += std::string(core::kKeypointNames[k]);
    for (int reason = 0; reason < core::stereo::kNumImplausible; ++reason)
      csv += fmt::format(",{}", c.dropped[reason][k]);
    csv += "\n";
  }
  writeFileAtomically(dir + "/plausibility.csv", csv);
}

void writeTiming(const BenchSetup& b, const BenchResult& r, const std::string& dir) {
  const std::vector<double> edges = binEdges(b);
  const int bins = static_cast<int>(edges.size()) - 1;
  std::vector<std::vector<const FrameRecord*>> in(bins + 1);
  for (const FrameRecord& f : r.frames) {
    in[binOf(edges, f.part_range_m)].push_back(&f);
    in[bins].push_back(&f);
  }
  std::string csv =
      "range_lo_m,range_hi_m,frames,render_ms,keypoints_ms,stereo_ms,total_ms,render_cpu_ms,"
      "keypoints_cpu_ms,stereo_cpu_ms,total_cpu_ms\n";
  for (int i = 0; i <= bins; ++i) {
    if (in[i].empty()) continue;
    const auto med = [&](auto field) {
      std::vector<double> v;
      for (const FrameRecord* f : in[i]) v.push_back(1e3 * field(*f));
      return fmt::format("{:.2f}", computeStats(v).median);
    };
    const bool whole = i == bins;
    csv += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{}\n", edge(whole ? 0.0 : edges[i]),
        edge(whole ? kInf : edges[i + 1]), in[i].size(),
        med([](const FrameRecord& f) { return f.render_s; }),
        med([](const FrameRecord& f) { return f.keypoints_s; }),
        med([](const FrameRecord& f) { return f.stereo_s; }),
        med([](const FrameRecord& f) { return f.render_s + f.keypoints_s + f.stereo_s; }),
        med([](const FrameRecord& f) { return f.render_cpu_s; }),
        med([](const FrameRecord& f) { return f.keypoints_cpu_s; }),
        med([](const FrameRecord& f) { return f.stereo_cpu_s; }), med([](const FrameRecord& f) {
          return f.render_cpu_s + f.keypoints_cpu_s + f.stereo_cpu_s;
        }));
  }
  writeFileAtomically(dir + "/timing.csv", csv);
}

double round9(double x) { return std::round(x * 1e9) / 1e9; }

void writeSummary(const BenchSetup& b, const BenchResult& r,
                  const core::stereo::PlausibilityCounts& dropped, const std::string& dir) {
  nlohmann::ordered_json j;
  // The scenario as a path inside the source tree when it is one (the same bytes in every
  // checkout).
  const std::string root = std::string(PPSBED_SOURCE_DIR) + "/";
  const std::string& file = b.scenario.file;
  j["scenario"] = file.rfind(root, 0) == 0 ? file.substr(root.size()) : file;
  j["perception"] = b.keypoints.backend;
  nlohmann::ordered_json approaches = nlohmann::ordered_json::array();
  for (const ApproachSpec& a : b.approaches) approaches.push_back(a.name);
  j["approaches"] = approaches;
  j["range_edges_m"] = b.ranges;
  j["schedule"] = {
      {"tau_s", b.schedule.tau_s},
      {"still_frames", b.schedule.still_frames},
      {"frame_dt_s", round9(b.schedule.frame_dt)},
      {"frames_per_approach", scheduledFrames(b.schedule, b.ranges.front(), b.ranges.back())}};
  j["frames"] = r.frames.size();
  std::vector<double> all, hidden;
  int visible = 0;
  for (const FrameRecord& f : r.frames)
    for (const KeypointSample& s : f.keypoints) {
      visible += s.visible;
      if (s.error3d_m >= 0) all.push_back(s.error3d_m);
      if (s.hidden_error3d_m >= 0) hidden.push_back(s.hidden_error3d_m);
    }
  const auto st = computeStats(all);
  const auto hid = computeStats(hidden);
  all.insert(all.end(), hidden.begin(), hidden.end());
  const auto every = computeStats(all);
  j["passed_keypoints"] = {
      {"visible", visible},
      {"passed", st.n},
      {"error3d_median_m", round9(st.median)},
      {"error3d_p95_m", round9(st.p95)},
      {"error3d_p99_m", round9(st.p99)},
      {"error3d_max_m", round9(st.max)},
      // Passed on while the truth was not visible (outside the image, hidden): the network's
      // guesses, and the p99 over everything passed, seen or not.
      {"hidden_passed", hid.n},
      {"hidden_error3d_p99_m", round9(hid.p99)},
      {"hidden_error3d_max_m", round9(hid.max)},
      {"hidden_ge_0_25_m", static_cast<int>(std::count_if(
                               hidden.begin(), hidden.end(),
                               [](double e) { return e >= core::stereo::kPassedErrorBound_m; }))},
      {"every_passed_error3d_p99_m", round9(every.p99)}};
  nlohmann::ordered_json reasons;
  for (int reason = 0; reason < core::stereo::kNumImplausible; ++reason)
    reasons[std::string(core::stereo::kImplausibleNames[reason])] =
        dropped.of(static_cast<core::stereo::Implausible>(reason));
  j["plausibility_dropped"] = reasons;
  writeFileAtomically(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace

void writeBenchReport(const BenchSetup& b, const BenchResult& r, const std::string& dir) {
  writeFileAtomically(dir + "/config.yaml", core::config::toYaml(b.scenario.resolved));
  writeByRange(b, r, dir);
  writeFrames(b, r, dir);
  const core::stereo::PlausibilityCounts dropped = totalDropped(r);
  writePlausibility(dropped, dir);
  writeSummary(b, r, dropped, dir);
  writeTiming(b, r, dir);
}

}  // namespace ppsbed::scenarios::bench
