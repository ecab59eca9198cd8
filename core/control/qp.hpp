#pragma once
// The small dense convex QP that the reaching controller solves every control period:
//
//   minimise   f(x) = ½ xᵀ H x + gᵀ x + c
//   subject to lb   ≤ x   ≤ ub        (n box constraints: velocity bounds ∩ one-step limits)
//              lb_a ≤ A x ≤ ub_a      (m general rows: the shoulder cable constraints)
//
// H is n × n symmetric positive definite (the controller adds a small damping term, see
// controller.hpp), A is m × n. Sizes are bounded (n ≤ kMaxVars, m ≤ kMaxRows) and every
// vector/matrix here has a fixed maximum size, so nothing is allocated on the heap when a
// problem is filled or solved. An equality is written lb = ub. ±infinity marks a missing side.
//
// Every solver behind QpSolver returns the same QpSolution: x, f(x), a status, the number of
// iterations, and the active set (which side of which constraint holds at the optimum).
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace ppsbed::core::control {

inline constexpr int kMaxVars = 10;  // 7 arm joints + 3 torso joints
inline constexpr int kMaxRows = 6;   // general linear rows (3 cable rows used)

using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1>;
using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxVars>;
using VecM = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using MatMN =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxRows, kMaxVars>;

struct QpProblem {
  VecN lb, ub;      // n
  MatNN H;          // n × n, symmetric positive definite
  VecN g;           // n
  double c = 0.0;   // constant part of the cost (so that f is the controller's true cost)
  MatMN A;          // m × n (m may be 0)
  VecM lb_a, ub_a;  // m

  int numVars() const { return static_cast<int>(g.size()); }
  int numRows() const { return static_cast<int>(A.rows()); }
  // Sizes every member for n variables and m rows (no allocation: fixed maximum sizes).
  void resize(int n, int m);
  double cost(const VecN& x) const { return 0.5 * x.dot(H * x) + g.dot(x) + c; }
};

enum class QpStatus : int {
  kOptimal = 0,
  kInfeasible,     // no x satisfies the constraints (detected, never papered over)
  kMaxIterations,  // the iteration limit was hit
  kNumerical,      // factorisation failed, H not positive definite, or non-finite data
  kInvalid,        // sizes out of range
  kTimeLimit,      // solver's own time budget (Ipopt max_cpu_time)
};
std::string_view qpStatusName(QpStatus s);

// Which side of a constraint is active at the solution.
enum class Side : signed char { kInactive = 0, kLower = -1, kUpper = 1 };

struct QpSolution {
  VecN x;             // n
  double cost = 0.0;  // f(x)
  QpStatus status = QpStatus::kNumerical;
  int iterations = 0;
  std::array<Side, kMaxVars> active_box{};   // per variable
  std::array<Side, kMaxRows> active_rows{};  // per general row
  // Lagrange multipliers (≥ 0) of the box and of the rows, signed like Side (lower < 0).
  VecN y_box;
  VecM y_rows;
};

// One interface for both solvers (the dense active-set QP and Ipopt).
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual std::string_view name() const = 0;
  // Solves `p`; `x0` is a start point hint (may be ignored). Fills `sol` completely.
  // Returns sol.status. Never throws for numerical trouble.
  virtual QpStatus solve(const QpProblem& p, const VecN& x0, QpSolution& sol) = 0;
};

// Largest violation of the constraints of `p` at x (0 when feasible).
double maxViolation(const QpProblem& p, const VecN& x);
// Checks the box for lb > ub + tol, rows for lb_a > ub_a + tol and non-finite data.
// Returns kOptimal when consistent, kInfeasible or kNumerical otherwise.
QpStatus checkProblem(const QpProblem& p, double tol);

}  // namespace ppsbed::core::control
