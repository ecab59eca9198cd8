// finishRun(): the end of a run — the last frame, the bookkeeping drained, the files
// committed — and summary.json.
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "git_revision.hpp"  // generated at build time: scenarios/git_revision.cmake
#include "scenarios/run_stages.hpp"

namespace ppsbed::scenarios {
namespace fs = std::filesystem;

namespace {

std::string_view perceptionName(PerceptionMode p) {
  return p == PerceptionMode::kBlazePose  ? "blazepose"
         : p == PerceptionMode::kOracle2D ? "oracle2d"
                                          : "oracle";
}

// summary.json: the scenario, the log's deterministic statistics, the build, the physics
// step counts, then the wall-clock figures (the only values that differ between two runs of
// the same inputs).
nlohmann::ordered_json summaryJson(const Scenario& sc, const RunState& s,
                                   nlohmann::ordered_json statistics, const RunResult& result) {
  nlohmann::ordered_json out;
  out["status"] = "ok";  // "interrupted" and "failed" are written by run_status.hpp
  out["scenario"] = sc.name;
  out["file"] = sc.file;
  out["seed"] = sc.seed;
  out["perception"] = perceptionName(sc.perception);
  for (auto& [key, value] : statistics.items()) out[key] = value;
  out["versions"] = {{"ppsbed", PPSBED_VERSION},
                     {"git_revision", PPSBED_GIT_REVISION},
                     {"opencv", CV_VERSION},
                     {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                                           EIGEN_MINOR_VERSION)}};
  // How the physics steps were taken (sim/world/README.md, the servo shortcut).
  const auto counts = s.world->stepCounts();
  out["physics"] = {{"steps", counts.shortcut + counts.solved},
                    {"servo_shortcut_steps", counts.shortcut}};
  const StageTimes& times = s.times;
  out["real_time_factor"] = result.real_time_factor;
  out["timing"] = {{"wall_time_s", result.wall_time_s},
                   {"setup_s", times.setup},
                   {"loop_s", times.loop},
                   {"stage_s",
                    {{"physics", times.physics},
                     {"human", times.human},
                     {"sense", times.sense},
                     {"render", times.render},
                     {"keypoints", times.keypoints},
                     {"stereo", times.stereo},
                     {"pps", times.pps},
                     {"control", times.control},
                     {"clearance", times.clearance},
                     {"log", times.log},
                     {"log_worker", times.log_worker}}}};
  return out;
}

}  // namespace

RunResult finishRun(const RunModel& m, RunState& s) {
  const Scenario& sc = *m.scenario;
  const std::string& dir = m.options.out_dir;
  // The last frame in flight is scored and logged like every other.
  if (s.perception && s.perception->pending()) landFrame(m, s);
  s.bookkeeping->drain();
  const auto loop_end = Clock::now();
  s.times.loop = seconds(s.wall_start, loop_end) - s.times.setup;
  if (!m.options.quiet && isatty(2)) std::cerr << "\n";

  nlohmann::ordered_json statistics = s.log->finish(sc.duration_s);
  s.timing->commit();
  if (s.perception_log) s.perception_log->commit();
  if (s.writer) {
    s.writer->release();
    fs::rename(s.video_partial, dir + "/video.mp4");
  }
  const double wall = seconds(s.wall_start, Clock::now());
  s.times.total = wall;
  RunResult result;
  result.out_dir = dir;
  result.sim_time_s = sc.duration_s;
  result.wall_time_s = wall;
  // The simulation's own speed: sim time over the loop's wall time (the one-off setup —
  // loading the robot, the mannequin, the networks — is reported apart).
  result.real_time_factor = sc.duration_s / std::max(s.times.loop, 1e-9);
  result.min_clearance_m = s.log->minClearance();
  result.contacts = s.log->contacts();
  result.stages = s.times;
  writeFileAtomically(dir + "/summary.json",
                      summaryJson(sc, s, std::move(statistics), result).dump(2) + "\n");
  return result;
}

}  // namespace ppsbed::scenarios
