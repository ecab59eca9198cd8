#include "core/control/avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace ppsbed::core::control {

void reshapeVelocityBounds(const Matrix3Xn& J_RC, const Eigen::Vector3d& n_RC, double a_pps,
                           double ramp, const AvoidanceTerms& terms,
                           const std::array<bool, kMaxVars>& affected, const VecN& nominal_lo,
                           const VecN& nominal_hi, VecN& lo, VecN& hi, VecN& s, SignHold* hold) {
  const int n = static_cast<int>(J_RC.cols());
  s.setZero(n);
  double v2 = 0.0;
  for (int j = 0; j < n; ++j)
    if (affected[j]) v2 += std::pow(J_RC.col(j).dot(n_RC), 2);
  const double scale = terms.law == AvoidanceLaw::kPaper
                           ? terms.V_C * a_pps
                           : terms.V_C * a_pps / (v2 + terms.rho * terms.rho);
  for (int j = 0; j < n; ++j) {
    if (!affected[j]) continue;
    double sj = std::clamp(-J_RC.col(j).dot(n_RC) * scale, nominal_lo[j], nominal_hi[j]);
    s[j] = sj;
    double hold_factor = 1.0;
    if (hold && sj != 0.0) {
      const signed char sign = sj > 0.0 ? 1 : -1;
      double& f = hold->factor[j];
      if (hold->dir[j] == 0) hold->dir[j] = sign, f = 1.0;
      if (sign == hold->dir[j]) {
        f = std::min(1.0, f + hold->up);
        hold->s_kept[j] = sj;
      } else {
        f = std::max(0.0, f - hold->down);
        if (f <= 0.0) hold->dir[j] = sign, hold->s_kept[j] = sj;
        sj = hold->s_kept[j];
      }
      hold_factor = f;
    }
    // The ramp factor, and for a joint that hardly moves C along n_C (|s_j| < s_ramp) a second
    // one, so that the bound does not jump between the two sides when s_j changes sign.
    const double r = std::clamp(ramp, 0.0, 1.0) * hold_factor *
                     (terms.s_ramp > 0.0 ? std::min(1.0, std::abs(sj) / terms.s_ramp) : 1.0);
    // r = 1 gives s_j exactly (the paper's rule), not up to rounding.
    if (sj > 0.0)
      lo[j] = std::max(lo[j], r >= 1.0 ? sj : nominal_lo[j] + r * (sj - nominal_lo[j]));
    else if (sj < 0.0)
      hi[j] = std::min(hi[j], r >= 1.0 ? sj : nominal_hi[j] + r * (sj - nominal_hi[j]));
  }
}

}  // namespace ppsbed::core::control
