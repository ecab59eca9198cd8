#include "core/control/min_jerk.hpp"

namespace ppsbed::core::control {

MinJerkFilter::MinJerkFilter(int size, double dt, double T) : dt_(dt), T_(T) {
  p_.setZero(size);
  v_.setZero(size);
  a_.setZero(size);
  // Quintic from (p, v, a) to (u, 0, 0) in time T, with h = u − p:
  //   c0 = p, c1 = v, c2 = a/2,
  //   c3 = (20h − 12vT − 3aT²)/(2T³), c4 = (−30h + 16vT + 3aT²)/(2T⁴),
  //   c5 = (12h − 6vT − aT²)/(2T⁵).
  // Each c_k is linear in (p, v, a, u); write them as rows over (p, v, a, u).
  using Row = Eigen::Matrix<double, 1, 4>;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const Row c0(1, 0, 0, 0), c1(0, 1, 0, 0), c2(0, 0, 0.5, 0);
  const Row c3 = Row(-20, -12 * T, -3 * T2, 20) / (2 * T3);
  const Row c4 = Row(30, 16 * T, 3 * T2, -30) / (2 * T4);
  const Row c5 = Row(-12, -6 * T, -T2, 12) / (2 * T5);
  const double t = dt, t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  C_.row(0) = c0 + c1 * t + c2 * t2 + c3 * t3 + c4 * t4 + c5 * t5;
  C_.row(1) = c1 + 2 * c2 * t + 3 * c3 * t2 + 4 * c4 * t3 + 5 * c5 * t4;
  C_.row(2) = 2 * c2 + 6 * c3 * t + 12 * c4 * t2 + 20 * c5 * t3;
}

void MinJerkFilter::reset(const VecN& p) {
  p_ = p;
  v_.setZero(p.size());
  a_.setZero(p.size());
}

const VecN& MinJerkFilter::step(const VecN& u) {
  for (int i = 0; i < p_.size(); ++i) {
    const Eigen::Vector4d s(p_[i], v_[i], a_[i], u[i]);
    const Eigen::Vector3d n = C_ * s;
    p_[i] = n[0];
    v_[i] = n[1];
    a_[i] = n[2];
  }
  return p_;
}

}  // namespace ppsbed::core::control
