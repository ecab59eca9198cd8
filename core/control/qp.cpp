#include "core/control/qp.hpp"

#include <cmath>

namespace ppsbed::core::control {

void QpProblem::resize(int n, int m) {
  lb.resize(n);
  ub.resize(n);
  H.resize(n, n);
  g.resize(n);
  A.resize(m, n);
  lb_a.resize(m);
  ub_a.resize(m);
}

std::string_view qpStatusName(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kMaxIterations:
      return "max_iterations";
    case QpStatus::kNumerical:
      return "numerical";
    case QpStatus::kInvalid:
      return "invalid";
    case QpStatus::kTimeLimit:
      return "time_limit";
  }
  return "unknown";
}

double maxViolation(const QpProblem& p, const VecN& x) {
  double v = 0.0;
  for (int i = 0; i < p.numVars(); ++i) {
    v = std::max(v, p.lb[i] - x[i]);
    v = std::max(v, x[i] - p.ub[i]);
  }
  for (int r = 0; r < p.numRows(); ++r) {
    const double ax = p.A.row(r).dot(x);
    v = std::max(v, p.lb_a[r] - ax);
    v = std::max(v, ax - p.ub_a[r]);
  }
  return v;
}

QpStatus checkProblem(const QpProblem& p, double tol) {
  const int n = p.numVars();
  const int m = p.numRows();
  if (n < 1 || n > kMaxVars || m < 0 || m > kMaxRows) return QpStatus::kInvalid;
  if (p.lb.size() != n || p.ub.size() != n || p.H.rows() != n || p.H.cols() != n ||
      p.A.cols() != n || p.lb_a.size() != m || p.ub_a.size() != m)
    return QpStatus::kInvalid;
  if (!p.H.allFinite() || !p.g.allFinite() || !std::isfinite(p.c) || !p.A.allFinite())
    return QpStatus::kNumerical;
  for (int i = 0; i < n; ++i) {
    if (std::isnan(p.lb[i]) || std::isnan(p.ub[i])) return QpStatus::kNumerical;
    if (p.lb[i] > p.ub[i] + tol) return QpStatus::kInfeasible;
  }
  for (int r = 0; r < m; ++r) {
    if (std::isnan(p.lb_a[r]) || std::isnan(p.ub_a[r])) return QpStatus::kNumerical;
    if (p.lb_a[r] > p.ub_a[r] + tol) return QpStatus::kInfeasible;
  }
  return QpStatus::kOptimal;
}

}  // namespace ppsbed::core::control
