#include "core/control/ipopt_qp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <cstdlib>

namespace ppsbed::core::control {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e19;  // Ipopt's default nlp_lower/upper_bound_inf magnitude

double toIpopt(double b) {
  if (b >= kIpoptInf) return 2e19;
  if (b <= -kIpoptInf) return -2e19;
  return b;
}

// The QP as an Ipopt TNLP. Holds references to the problem and the output.
class QpTnlp final : public Ipopt::TNLP {
 public:
  QpTnlp(const QpProblem& p, const VecN& x0, QpSolution& sol) : p_(&p), x0_(&x0), sol_(&sol) {}
  void set(const QpProblem& p, const VecN& x0, QpSolution& sol) {
    p_ = &p;
    x0_ = &x0;
    sol_ = &sol;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_->numVars();
    m = p_->numRows();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = toIpopt(p_->lb[i]);
      x_u[i] = toIpopt(p_->ub[i]);
    }
    for (Index r = 0; r < m; ++r) {
      g_l[r] = toIpopt(p_->lb_a[r]);
      g_u[r] = toIpopt(p_->ub_a[r]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x)
      for (Index i = 0; i < n; ++i) {
        const double v = (x0_->size() == n && std::isfinite((*x0_)[i])) ? (*x0_)[i] : 0.0;
        x[i] = std::min(std::max(v, p_->lb[i]), p_->ub[i]);
      }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = p_->cost(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = p_->H * Eigen::Map<const Eigen::VectorXd>(x, n) + p_->g;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m > 0) Eigen::Map<Eigen::VectorXd>(g, m) = p_->A * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    Index k = 0;
    for (Index r = 0; r < m; ++r)
      for (Index c = 0; c < n; ++c, ++k) {
        if (values == nullptr) {
          i_row[k] = r;
          j_col[k] = c;
        } else {
          values[k] = p_->A(r, c);
        }
      }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* i_row, Index* j_col, Number* values) override {
    Index k = 0;
    for (Index r = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++k) {
        if (values == nullptr) {
          i_row[k] = r;
          j_col[k] = c;
        } else {
          values[k] = obj_factor * p_->H(r, c);
        }
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    sol_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    sol_->cost = p_->cost(sol_->x);
    for (Index i = 0; i < n; ++i) {
      const double dl = sol_->x[i] - p_->lb[i];
      const double du = p_->ub[i] - sol_->x[i];
      Side s = Side::kInactive;
      if (z_L[i] > dl && z_L[i] >= z_U[i])
        s = Side::kLower;
      else if (z_U[i] > du)
        s = Side::kUpper;
      if (p_->lb[i] == p_->ub[i]) s = (z_L[i] >= z_U[i]) ? Side::kLower : Side::kUpper;
      sol_->active_box[i] = s;
      sol_->y_box[i] = z_U[i] - z_L[i];
    }
    for (Index r = 0; r < m; ++r) {
      const double ax = p_->A.row(r).dot(sol_->x);
      const double scale = p_->A.row(r).norm();
      const double dl = (ax - p_->lb_a[r]) / scale;
      const double du = (p_->ub_a[r] - ax) / scale;
      const double y = lambda[r] * scale;  // multiplier per unit-normal row
      Side s = Side::kInactive;
      if (-y > dl)
        s = Side::kLower;
      else if (y > du)
        s = Side::kUpper;
      sol_->active_rows[r] = s;
      sol_->y_rows[r] = lambda[r];
    }
  }

 private:
  const QpProblem* p_;
  const VecN* x0_;
  QpSolution* sol_;
};

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> tnlp;  // reused (ReOptimizeTNLP) while the sizes stay the same
  int n = -1, m = -1;
};

static Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication(const IpoptOptions& o) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& opt = *app->Options();
  opt.SetIntegerValue("print_level", 0);
  opt.SetStringValue("sb", "yes");
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("constr_viol_tol", o.constr_viol_tol);
  opt.SetIntegerValue("acceptable_iter", o.acceptable_iter);
  opt.SetStringValue("mu_strategy", o.mu_strategy);
  opt.SetNumericValue("max_cpu_time", o.max_cpu_time);
  opt.SetStringValue("nlp_scaling_method", o.nlp_scaling_method);
  opt.SetStringValue("hessian_approximation", o.hessian_approximation);
  opt.SetIntegerValue("max_iter", o.max_iter);
  if (o.hessian_approximation == "exact") {
    opt.SetStringValue("hessian_constant", "yes");
    opt.SetStringValue("jac_c_constant", "yes");
    opt.SetStringValue("jac_d_constant", "yes");
  }
  if (o.mehrotra) opt.SetStringValue("mehrotra_algorithm", "yes");
  for (const auto& [name, value] : o.extra) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0') {
      if (value.find_first_of(".eE") == std::string::npos)
        opt.SetIntegerValue(name, static_cast<Ipopt::Index>(v));
      else
        opt.SetNumericValue(name, v);
    } else {
      opt.SetStringValue(name, value);
    }
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) return nullptr;
  return app;
}

IpoptQpSolver::IpoptQpSolver(IpoptOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {}
IpoptQpSolver::~IpoptQpSolver() = default;

QpStatus IpoptQpSolver::solve(const QpProblem& p, const VecN& x0, QpSolution& sol) {
  const int n = p.numVars();
  sol.iterations = 0;
  sol.cost = 0.0;
  sol.active_box.fill(Side::kInactive);
  sol.active_rows.fill(Side::kInactive);
  const QpStatus check = checkProblem(p, 0.0);
  sol.x.setZero((n >= 1 && n <= kMaxVars) ? n : 0);
  sol.y_box.setZero(sol.x.size());
  sol.y_rows.setZero((p.numRows() >= 0 && p.numRows() <= kMaxRows) ? p.numRows() : 0);
  if (check != QpStatus::kOptimal) return sol.status = check;

  Ipopt::ApplicationReturnStatus st;
  try {
    if (options_.new_application_per_solve) {
      // As the released code: a new application and problem every control period.
      impl_->app = makeApplication(options_);
      if (Ipopt::IsNull(impl_->app)) return sol.status = QpStatus::kNumerical;
      Ipopt::SmartPtr<Ipopt::TNLP> nlp = new QpTnlp(p, x0, sol);
      st = impl_->app->OptimizeTNLP(nlp);
    } else {
      if (Ipopt::IsNull(impl_->app)) impl_->app = makeApplication(options_);
      if (Ipopt::IsNull(impl_->app)) return sol.status = QpStatus::kNumerical;
      const bool same = Ipopt::IsValid(impl_->tnlp) && impl_->n == n && impl_->m == p.numRows();
      if (same) {
        impl_->tnlp->set(p, x0, sol);
      } else {
        impl_->tnlp = new QpTnlp(p, x0, sol);
        impl_->n = n;
        impl_->m = p.numRows();
      }
      Ipopt::SmartPtr<Ipopt::TNLP> nlp = Ipopt::GetRawPtr(impl_->tnlp);
      st = same ? impl_->app->ReOptimizeTNLP(nlp) : impl_->app->OptimizeTNLP(nlp);
    }
  } catch (...) {  // Ipopt reports some failures (bad options, warm starts) by exceptions
    impl_->app = nullptr;
    impl_->tnlp = nullptr;
    sol.x.setZero(n);
    return sol.status = QpStatus::kNumerical;
  }
  if (Ipopt::IsValid(impl_->app->Statistics()))
    sol.iterations = impl_->app->Statistics()->IterationCount();
  switch (st) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      sol.status = QpStatus::kOptimal;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      sol.status = QpStatus::kInfeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      sol.status = QpStatus::kMaxIterations;
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      sol.status = QpStatus::kTimeLimit;
      break;
    default:
      sol.status = QpStatus::kNumerical;
      break;
  }
  if (sol.status != QpStatus::kOptimal && sol.x.size() != n) sol.x.setZero(n);
  if (!sol.x.allFinite()) {
    sol.x.setZero(n);
    sol.status = QpStatus::kNumerical;
  }
  return sol.status;
}

}  // namespace ppsbed::core::control
