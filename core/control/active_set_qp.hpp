#pragma once
// A dense dual active-set QP solver (Goldfarb & Idnani 1983, "A numerically stable dual
// method for solving strictly convex quadratic programs", Math. Programming 27) for the
// controller's QpProblem: strictly convex H, box bounds and a few general rows.
//
// The method starts at the unconstrained minimum −H⁻¹g and adds the most violated
// constraint one at a time, dropping constraints whose multipliers would turn negative;
// every iterate is dual feasible and the cost rises monotonically. Infeasibility is
// detected exactly: a violated constraint that cannot be added without an unbounded dual
// step proves that no feasible point exists (status kInfeasible).
//
// Sizes are bounded by kMaxVars/kMaxRows and all workspace is fixed-size, so solve()
// never allocates. Written by hand because Debian 12 packages no small dense QP library
// (see README.md).
#include "core/control/qp.hpp"

namespace ppsbed::core::control {

struct ActiveSetOptions {
  double feasibility_tol = 1e-10;  // a constraint counts as violated below −tol (x units)
  int max_iterations = 200;
};

class ActiveSetQpSolver final : public QpSolver {
 public:
  explicit ActiveSetQpSolver(ActiveSetOptions options = {}) : options_(options) {}
  std::string_view name() const override { return "active_set"; }
  // x0 is ignored: the dual method needs no feasible start.
  QpStatus solve(const QpProblem& p, const VecN& x0, QpSolution& sol) override;

 private:
  ActiveSetOptions options_;
};

}  // namespace ppsbed::core::control
