// Per-step solve time of the controller's QP: the dense active-set solver against Ipopt
// with the released code's options (a new IpoptApplication per solve), for 7 and 10 joints.
// Problems are taken from the controller itself at random configurations, targets and
// control points (fixed seed), and cycled. Counters: median and p99 per solve (µs), and
// in BM_Compare the Ipopt/active-set ratio and the largest relative cost difference.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/control/active_set_qp.hpp"
#include "core/control/controller.hpp"
#include "core/control/ipopt_qp.hpp"
#include "core/control/problem_samples.hpp"

namespace ppsbed::core::control {
namespace {

const kinematics::RobotModel& robot() {
  static const kinematics::RobotModel r =
      kinematics::loadUrdfFile(PPSBED_SOURCE_DIR "/models/icub/icub_upper_body.urdf");
  return r;
}

// 200 feasible controller problems with `n` joints.
const std::vector<QpProblem>& problems(int n) {
  static const std::vector<QpProblem> sets[2] = {sampleControllerProblems(robot(), 7, 200, 7),
                                                 sampleControllerProblems(robot(), 10, 200, 10)};
  return sets[n == 10 ? 1 : 0];
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

double timeSolve(QpSolver& s, const QpProblem& p, QpSolution& sol) {
  const auto t0 = std::chrono::steady_clock::now();
  s.solve(p, VecN::Zero(p.numVars()), sol);
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

void report(benchmark::State& state, const std::vector<double>& us, const char* prefix) {
  state.counters[std::string(prefix) + "median_us"] = percentile(us, 0.5);
  state.counters[std::string(prefix) + "p99_us"] = percentile(us, 0.99);
}

void BM_ActiveSet(benchmark::State& state) {
  const auto& set = problems(static_cast<int>(state.range(0)));
  ActiveSetQpSolver s;
  QpSolution sol;
  std::vector<double> us;
  us.reserve(1 << 20);
  size_t i = 0;
  for (auto _ : state) {
    us.push_back(timeSolve(s, set[i++ % set.size()], sol));
    benchmark::DoNotOptimize(sol.x.data());
  }
  report(state, us, "");
}
BENCHMARK(BM_ActiveSet)->Arg(7)->Arg(10);

void BM_IpoptReleased(benchmark::State& state) {
  const auto& set = problems(static_cast<int>(state.range(0)));
  IpoptQpSolver s(IpoptOptions::Released());
  QpSolution sol;
  std::vector<double> us;
  size_t i = 0;
  for (auto _ : state) {
    us.push_back(timeSolve(s, set[i++ % set.size()], sol));
    benchmark::DoNotOptimize(sol.x.data());
  }
  report(state, us, "");
}
BENCHMARK(BM_IpoptReleased)->Arg(7)->Arg(10)->Unit(benchmark::kMillisecond);

// Both solvers on the same problems; the ratio is Ipopt (released options) over active set.
void BM_Compare(benchmark::State& state) {
  const auto& set = problems(static_cast<int>(state.range(0)));
  ActiveSetQpSolver as;
  IpoptQpSolver ip(IpoptOptions::Released());
  QpSolution a, b;
  std::vector<double> ta, tb;
  double worst_rel = 0.0;
  size_t i = 0;
  for (auto _ : state) {
    const QpProblem& p = set[i++ % set.size()];
    ta.push_back(timeSolve(as, p, a));
    tb.push_back(timeSolve(ip, p, b));
    worst_rel = std::max(worst_rel, std::abs(a.cost - b.cost) / std::max(a.cost, 1e-12));
  }
  report(state, ta, "as_");
  report(state, tb, "ipopt_");
  state.counters["ratio_median"] = percentile(tb, 0.5) / percentile(ta, 0.5);
  state.counters["ratio_p99"] = percentile(tb, 0.99) / percentile(ta, 0.99);
  state.counters["max_rel_cost_diff"] = worst_rel;  // released tol 1e-3: not the exact optimum
}
BENCHMARK(BM_Compare)->Arg(7)->Arg(10)->Iterations(400)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ppsbed::core::control
