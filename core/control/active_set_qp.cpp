#include "core/control/active_set_qp.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace ppsbed::core::control {
namespace {

constexpr int kMaxConstraints = 2 * (kMaxVars + kMaxRows);
constexpr double kInf = std::numeric_limits<double>::infinity();

// Constraint k (all written as nᵀx ≥ d): k = 2i lower bound of x_i, 2i+1 upper bound of
// x_i, 2n+2r lower side of row r, 2n+2r+1 upper side. Rows are scaled to unit normals.
struct Constraints {
  int n = 0, m = 0;
  const QpProblem* p = nullptr;
  std::array<double, kMaxRows> row_scale{};  // 1/‖a_r‖

  int count() const { return 2 * (n + m); }
  double rhs(int k) const {
    if (k < 2 * n) {
      const int i = k / 2;
      return (k % 2 == 0) ? p->lb[i] : -p->ub[i];
    }
    const int r = (k - 2 * n) / 2;
    return ((k % 2 == 0) ? p->lb_a[r] : -p->ub_a[r]) * row_scale[r];
  }
  // Slack nᵀx − d (negative: violated).
  double slack(int k, const VecN& x) const {
    const double d = rhs(k);
    if (!std::isfinite(d)) return kInf;  // missing side (d = −∞)
    if (k < 2 * n) {
      const int i = k / 2;
      return ((k % 2 == 0) ? x[i] : -x[i]) - d;
    }
    const int r = (k - 2 * n) / 2;
    const double ax = p->A.row(r).dot(x) * row_scale[r];
    return ((k % 2 == 0) ? ax : -ax) - d;
  }
  void normal(int k, VecN& v) const {
    if (k < 2 * n) {
      v.setZero(n);
      v[k / 2] = (k % 2 == 0) ? 1.0 : -1.0;
      return;
    }
    const int r = (k - 2 * n) / 2;
    const double s = ((k % 2 == 0) ? 1.0 : -1.0) * row_scale[r];
    v = p->A.row(r).transpose() * s;
  }
};

// The working set of the dual method: the active constraints' ids and multipliers, the
// columns H⁻¹N of their normals and M = NᵀH⁻¹N.
struct WorkingSet {
  std::array<int, kMaxVars> act{};
  VecN u;  // multipliers of the active constraints (first q entries)
  MatNN HinvN, M;
  int q = 0;
  std::array<bool, kMaxConstraints> is_active{};

  explicit WorkingSet(int n) : u(VecN::Zero(n)), HinvN(n, n), M(n, n) {}

  // Adds constraint k with normal n⁺ (w = H⁻¹n⁺) and multiplier u_plus: extends H⁻¹N and M.
  void add(int k, const VecN& w, const VecN& np, double u_plus) {
    HinvN.col(q) = w;
    for (int j = 0; j < q; ++j) {
      const double v = HinvN.col(j).dot(np);
      M(j, q) = v;
      M(q, j) = v;
    }
    M(q, q) = w.dot(np);
    act[q] = k;
    u[q] = u_plus;
    is_active[k] = true;
    ++q;
  }

  // Drops the j-th active constraint, shifting the later ones down.
  void drop(int first) {
    is_active[act[first]] = false;
    for (int j = first; j + 1 < q; ++j) {
      act[j] = act[j + 1];
      u[j] = u[j + 1];
      HinvN.col(j) = HinvN.col(j + 1);
    }
    for (int a = first; a + 1 < q; ++a)
      for (int b = 0; b < q; ++b) M(a, b) = M(a + 1, b);
    for (int b = first; b + 1 < q; ++b)
      for (int a = 0; a < q - 1; ++a) M(a, b) = M(a, b + 1);
    --q;
  }
};

// The step directions for adding n⁺: w = H⁻¹n⁺, r = M⁻¹NᵀH⁻¹n⁺ (the active multipliers'
// change) and z = w − H⁻¹N r (the primal direction, n⁺ projected off the active normals).
struct Directions {
  VecN w, z, r, Ntw;
  Eigen::LLT<MatNN> mllt;

  explicit Directions(int n) : w(n), z(n), r(n), Ntw(n), mllt(n) {}

  // False when M is not positive definite.
  bool compute(const MatNN& Hinv, const VecN& np, const WorkingSet& ws) {
    const int q = ws.q;
    w.noalias() = Hinv * np;
    if (q == 0) {
      z = w;
      return true;
    }
    Ntw.head(q).noalias() = ws.HinvN.leftCols(q).transpose() * np;  // NᵀH⁻¹n⁺
    mllt.compute(ws.M.topLeftCorner(q, q));
    if (mllt.info() != Eigen::Success) return false;
    r.head(q) = Ntw.head(q);
    mllt.solveInPlace(r.head(q));
    z.noalias() = w - ws.HinvN.leftCols(q) * r.head(q);
    return true;
  }
};

// The most violated inactive constraint (slack below −tol), or −1: x is primal feasible.
int mostViolated(const Constraints& con, const WorkingSet& ws, const VecN& x, double tol) {
  int pk = -1;
  double smin = -tol;
  for (int k = 0; k < con.count(); ++k) {
    if (ws.is_active[k]) continue;
    const double s = con.slack(k, x);
    if (s < smin) {
      smin = s;
      pk = k;
    }
  }
  return pk;
}

// Partial (dual) step: the first active constraint whose multiplier reaches zero along r, and
// the step length t1 to it (∞ and −1 if none).
int firstToDrop(const WorkingSet& ws, const VecN& r, double& t1) {
  t1 = kInf;
  int drop = -1;
  for (int j = 0; j < ws.q; ++j) {
    if (r[j] > 1e-14 && ws.u[j] / r[j] < t1) {
      t1 = ws.u[j] / r[j];
      drop = j;
    }
  }
  return drop;
}

QpStatus stopAt(const QpProblem& p, const VecN& x, int it, QpStatus status, QpSolution& sol) {
  sol.x = x;
  sol.iterations = it;
  sol.cost = p.cost(x);
  return sol.status = status;
}

// The active sides and multipliers (in the problem's own row scaling) of an optimal solution.
void writeActiveSet(const Constraints& con, const WorkingSet& ws, QpSolution& sol) {
  const int n = con.n;
  for (int j = 0; j < ws.q; ++j) {
    const int k = ws.act[j];
    const Side side = (k % 2 == 0) ? Side::kLower : Side::kUpper;
    const double y = (side == Side::kLower ? -1.0 : 1.0) * ws.u[j];
    if (k < 2 * n) {
      sol.active_box[k / 2] = side;
      sol.y_box[k / 2] = y;
    } else {
      const int row = (k - 2 * n) / 2;
      sol.active_rows[row] = side;
      sol.y_rows[row] = y * con.row_scale[row];
    }
  }
}

}  // namespace

QpStatus ActiveSetQpSolver::solve(const QpProblem& p, const VecN& /*x0*/, QpSolution& sol) {
  const int n = p.numVars();
  const int m = p.numRows();
  sol.iterations = 0;
  sol.active_box.fill(Side::kInactive);
  sol.active_rows.fill(Side::kInactive);
  const QpStatus check = checkProblem(p, 0.0);
  const int n_safe = (n >= 1 && n <= kMaxVars) ? n : 0;
  sol.x.setZero(n_safe);
  sol.y_box.setZero(n_safe);
  sol.y_rows.setZero((m >= 0 && m <= kMaxRows) ? m : 0);
  sol.cost = 0.0;
  if (check != QpStatus::kOptimal) return sol.status = check;

  Constraints con;
  con.n = n;
  con.m = m;
  con.p = &p;
  for (int r = 0; r < m; ++r) {
    const double norm = p.A.row(r).norm();
    if (!(norm > 0.0)) return sol.status = QpStatus::kInvalid;
    con.row_scale[r] = 1.0 / norm;
  }

  // H⁻¹ explicitly (n ≤ 10): every later product is a small mat-vec.
  Eigen::LLT<MatNN> llt(p.H);
  if (llt.info() != Eigen::Success) return sol.status = QpStatus::kNumerical;
  MatNN Hinv = MatNN::Identity(n, n);
  llt.solveInPlace(Hinv);

  VecN x = -(Hinv * p.g);  // the unconstrained minimum
  WorkingSet ws(n);
  Directions d(n);
  VecN np(n);
  int it = 0;
  // Step 1: the most violated constraint pk; none left: optimal.
  for (int pk; (pk = mostViolated(con, ws, x, options_.feasibility_tol)) >= 0;) {
    con.normal(pk, np);
    double u_plus = 0.0;  // multiplier of the constraint being added
    // Step 2: add pk, dropping constraints as needed.
    for (;;) {
      if (++it > options_.max_iterations) return stopAt(p, x, it, QpStatus::kMaxIterations, sol);
      if (!d.compute(Hinv, np, ws)) return sol.status = QpStatus::kNumerical;
      double t1;
      const int drop = firstToDrop(ws, d.r, t1);
      // Full (primal) step: makes pk active. z ≈ 0 means n⁺ ∈ span(N).
      const double curv = d.z.dot(np);
      const double curv_ref = d.w.dot(np);
      double t2 = kInf;
      const double s_p = con.slack(pk, x);
      if (ws.q < n && curv > 1e-12 * curv_ref) t2 = -s_p / curv;

      const double t = std::min(t1, t2);
      if (!std::isfinite(t)) return stopAt(p, x, it, QpStatus::kInfeasible, sol);
      if (std::isfinite(t2)) x.noalias() += t * d.z;
      for (int j = 0; j < ws.q; ++j) ws.u[j] -= t * d.r[j];
      u_plus += t;

      if (t2 <= t1) {
        ws.add(pk, d.w, np, u_plus);
        break;
      }
      ws.drop(drop);  // and try again with the same pk
    }
  }

  stopAt(p, x, it, QpStatus::kOptimal, sol);
  writeActiveSet(con, ws, sol);
  return sol.status;
}

}  // namespace ppsbed::core::control
