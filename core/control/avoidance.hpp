#pragma once
// Avoidance by reshaping the joint-velocity bounds (the paper's rule: Nguyen et al., "Compact
// Real-time avoidance on a Humanoid Robot for Human-robot Interaction", HRI 2018, eq. 3).
//
// For a control point C on a link (point p_RC, unit normal n_RC pointing from the skin
// towards the threat, activation a > threshold) with positional Jacobian J_RC (3 × n, root
// frame, m/rad; only the joints proximal to C's link), let v = J_RCᵀ n_RC (m/rad):
//
//     paper:       s = − v · V_C · a                      (V_C in rad/s per m/rad)
//     normalized:  s = − v · V_C · a / (‖v‖² + ρ²)        (V_C in m/s)       (default)
//
// The normalized law keeps the paper's direction −J_Cᵀn_C and makes the units consistent:
// for ρ = 0, moving all affected joints at s moves C along −n_C at exactly V_C·a (s is the
// minimum-norm joint velocity doing so); ρ (m/rad) bounds s where C can hardly be moved.
// s_j is clipped to the nominal bounds so a single point never produces an empty interval.
//
// The paper switches the reshaped bounds on at the threshold:
//     q̇_L,j = max{ q̇_L,j , s_j }   if s_j ≥ 0,      q̇_U,j = min{ q̇_U,j , s_j }   if s_j < 0.
// With a ramp factor r ∈ [0, 1] (controller.hpp: 0 at the threshold, 1 a ramp width above
// it) the bound moves continuously from the nominal one to s_j:
//     q̇_L,j = max{ q̇_L,j , L_j + r (s_j − L_j) }  (s_j > 0; L_j the nominal lower bound)
//     q̇_U,j = min{ q̇_U,j , U_j + r (s_j − U_j) }  (s_j < 0)
// r = 1 is the paper's rule. Under the paper's rule a joint whose s_j changes sign (the
// point's motion along n_C turns over as the arm moves) has its interval jump from [L, s_j]
// to [s_j, U]; with s_ramp > 0 the factor is r·min(1, |s_j| / s_ramp) instead, so such a
// joint is left free as s_j passes through 0 (it hardly moves C away anyway). s_j = 0 exactly (the
// joint does not move C along n_C, or V_C = 0) leaves the bounds alone. Joints not affected (distal
// to C's link, or not controlled) keep their bounds.
//
// The paper's V_C has no unit stated, and the authors' released react-control code used
// avoidingSpeed 50 × visual gain 0.5 with m/rad against deg/s (fixed by them only in 2021);
// here the normalized law's V_C is 1.0 m/s per unit activation by default (params.hpp).
#include <Eigen/Core>
#include <array>

#include "core/control/params.hpp"
#include "core/control/qp.hpp"

namespace ppsbed::core::control {

using Matrix3Xn = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxVars>;

struct AvoidanceTerms {
  AvoidanceLaw law = AvoidanceLaw::kNormalized;
  double V_C = 0.1;     // the law's gain
  double rho = 0.02;    // m/rad, normalized law only
  double s_ramp = 0.0;  // rad/s: below this |s_j| the bound is reshaped in proportion (0: off)
};

// A hold on the sign of each joint's s_j, per control point (a ramp-switch option): when s_j
// turns over, the joint keeps its old direction's bound, fading over `down` per period, and
// takes the new direction only once that one has faded (then rising by `up` per period), so a
// sign change that lasts a few periods does not flip the joint's interval.
struct SignHold {
  std::array<signed char, kMaxVars> dir{};  // 0: not engaged yet
  std::array<double, kMaxVars> factor{};
  std::array<double, kMaxVars> s_kept{};
  double up = 1.0, down = 1.0;
  void reset() { dir.fill(0); }
};

// Computes s (n entries, 0 for unaffected joints) and reshapes [lo, hi] in place with ramp
// factor r. `nominal_lo/hi` are the bounds without avoidance (used to clip s and to ramp).
void reshapeVelocityBounds(const Matrix3Xn& J_RC, const Eigen::Vector3d& n_RC, double a_pps,
                           double ramp, const AvoidanceTerms& terms,
                           const std::array<bool, kMaxVars>& affected, const VecN& nominal_lo,
                           const VecN& nominal_hi, VecN& lo, VecN& hi, VecN& s,
                           SignHold* hold = nullptr);

}  // namespace ppsbed::core::control
