#pragma once
// The paper's solver: Ipopt (interior point, MUMPS) on the controller's QpProblem, posed as
// a TNLP with n variables (box = lb, ub) and m linear constraints g(x) = A x ∈ [lb_a, ub_a].
//
// IpoptOptions::Released() are the options of the authors' released code (tol 1e-3,
// constr_viol_tol 1e-6, acceptable_iter 0, mu_strategy adaptive, max_cpu_time 0.75·T_S,
// nlp_scaling_method gradient-based, hessian_approximation limited-memory, a new
// IpoptApplication every solve). IpoptOptions::Exact() solves to tol 1e-10 with the exact
// (constant) Hessian; the solver-comparison test uses it. The banner is suppressed
// (print_level 0, sb yes). Ipopt allocates: it is the reference, not the default solver.
//
// The active set is read from the solution: a side is active when its multiplier exceeds
// its primal distance to the bound (strict complementarity separates the two).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/control/qp.hpp"

namespace ppsbed::core::control {

struct IpoptOptions {
  double tol = 1e-3;
  double constr_viol_tol = 1e-6;
  int acceptable_iter = 0;
  std::string mu_strategy = "adaptive";
  double max_cpu_time = 0.75 * 0.020;  // s
  std::string nlp_scaling_method = "gradient-based";
  std::string hessian_approximation = "limited-memory";  // or "exact"
  int max_iter = 3000;
  bool new_application_per_solve = true;
  bool mehrotra = false;  // Mehrotra predictor-corrector (convex QPs: fewer iterations)
  // Further options passed as they are ("name", "value"; numbers are parsed as numbers).
  std::vector<std::pair<std::string, std::string>> extra;

  static IpoptOptions Released(double T_S = 0.020) {
    IpoptOptions o;
    o.max_cpu_time = 0.75 * T_S;
    return o;
  }
  static IpoptOptions Exact() {
    IpoptOptions o;
    o.tol = 1e-10;
    o.constr_viol_tol = 1e-10;
    o.acceptable_iter = 15;
    o.max_cpu_time = 1e6;  // Ipopt 3.11 counts CPU time from the application's creation
    o.nlp_scaling_method = "none";
    o.hessian_approximation = "exact";
    o.new_application_per_solve = false;
    o.mehrotra = true;
    o.max_iter = 100;
    return o;
  }
};

class IpoptQpSolver final : public QpSolver {
 public:
  explicit IpoptQpSolver(IpoptOptions options = IpoptOptions::Released());
  ~IpoptQpSolver() override;
  std::string_view name() const override { return "ipopt"; }
  // x0 (clipped to the box) is Ipopt's start point, as in the released code.
  QpStatus solve(const QpProblem& p, const VecN& x0, QpSolution& sol) override;

 private:
  struct Impl;
  IpoptOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ppsbed::core::control
