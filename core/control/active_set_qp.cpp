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

  VecN x = -(Hinv * p.g);
  // Active set: constraint ids, multipliers, H⁻¹N columns.
  std::array<int, kMaxVars> act{};
  VecN u = VecN::Zero(n);  // multipliers of the active constraints (first q entries)
  MatNN HinvN(n, n);
  int q = 0;
  std::array<bool, kMaxConstraints> is_active{};

  VecN np(n), w(n), z(n), Ntw(n), r(n);
  MatNN M(n, n);
  Eigen::LLT<MatNN> mllt(n);

  const double tol = options_.feasibility_tol;
  int it = 0;
  for (;;) {
    // Step 1: most violated constraint.
    int pk = -1;
    double smin = -tol;
    for (int k = 0; k < con.count(); ++k) {
      if (is_active[k]) continue;
      const double s = con.slack(k, x);
      if (s < smin) {
        smin = s;
        pk = k;
      }
    }
    if (pk < 0) break;  // primal feasible: optimal
    con.normal(pk, np);
    double u_plus = 0.0;  // multiplier of the constraint being added

    // Step 2: add pk, dropping constraints as needed.
    for (;;) {
      if (++it > options_.max_iterations) {
        sol.x = x;
        sol.iterations = it;
        sol.cost = p.cost(x);
        return sol.status = QpStatus::kMaxIterations;
      }
      w.noalias() = Hinv * np;
      if (q > 0) {
        Ntw.head(q).noalias() = HinvN.leftCols(q).transpose() * np;  // NᵀH⁻¹n⁺
        mllt.compute(M.topLeftCorner(q, q));
        if (mllt.info() != Eigen::Success) return sol.status = QpStatus::kNumerical;
        r.head(q) = Ntw.head(q);
        mllt.solveInPlace(r.head(q));
        z.noalias() = w - HinvN.leftCols(q) * r.head(q);
      } else {
        z = w;
      }
      // Partial (dual) step: the first active constraint whose multiplier reaches zero.
      double t1 = kInf;
      int drop = -1;
      for (int j = 0; j < q; ++j) {
        if (r[j] > 1e-14 && u[j] / r[j] < t1) {
          t1 = u[j] / r[j];
          drop = j;
        }
      }
      // Full (primal) step: makes pk active. z ≈ 0 means n⁺ ∈ span(N).
      const double curv = z.dot(np);
      const double curv_ref = w.dot(np);
      double t2 = kInf;
      const double s_p = con.slack(pk, x);
      if (q < n && curv > 1e-12 * curv_ref) t2 = -s_p / curv;

      const double t = std::min(t1, t2);
      if (!std::isfinite(t)) {
        sol.x = x;
        sol.iterations = it;
        sol.cost = p.cost(x);
        return sol.status = QpStatus::kInfeasible;
      }
      if (std::isfinite(t2)) x.noalias() += t * z;
      for (int j = 0; j < q; ++j) u[j] -= t * r[j];
      u_plus += t;

      if (t2 <= t1) {
        // Add pk: extend H⁻¹N and M = NᵀH⁻¹N.
        HinvN.col(q) = w;
        for (int j = 0; j < q; ++j) {
          const double v = HinvN.col(j).dot(np);
          M(j, q) = v;
          M(q, j) = v;
        }
        M(q, q) = w.dot(np);
        act[q] = pk;
        u[q] = u_plus;
        is_active[pk] = true;
        ++q;
        break;
      }
      // Drop constraint `drop` and try again with the same pk.
      is_active[act[drop]] = false;
      for (int j = drop; j + 1 < q; ++j) {
        act[j] = act[j + 1];
        u[j] = u[j + 1];
        HinvN.col(j) = HinvN.col(j + 1);
      }
      for (int a = drop; a + 1 < q; ++a)
        for (int b = 0; b < q; ++b) M(a, b) = M(a + 1, b);
      for (int b = drop; b + 1 < q; ++b)
        for (int a = 0; a < q - 1; ++a) M(a, b) = M(a, b + 1);
      --q;
    }
  }

  sol.x = x;
  sol.iterations = it;
  sol.cost = p.cost(x);
  for (int j = 0; j < q; ++j) {
    const int k = act[j];
    const Side side = (k % 2 == 0) ? Side::kLower : Side::kUpper;
    const double y = (side == Side::kLower ? -1.0 : 1.0) * u[j];
    if (k < 2 * n) {
      sol.active_box[k / 2] = side;
      sol.y_box[k / 2] = y;
    } else {
      const int row = (k - 2 * n) / 2;
      sol.active_rows[row] = side;
      sol.y_rows[row] = y * con.row_scale[row];
    }
  }
  return sol.status = QpStatus::kOptimal;
}

}  // namespace ppsbed::core::control
