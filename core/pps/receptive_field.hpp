#pragma once
// Where a spherical obstacle falls in one taxel's receptive field, and the field input d.
//
// The field is a spherical sector around the taxel's outward normal n: its apex lies
// o = skin_half_width / tan(half_angle) behind the taxel (so the field is skin_half_width
// in radius at the skin), half-angle α, cut to z ∈ [d_min, d_max] along n and to the ball
// of radius d_max + o around the apex.
//
// As in the authors' code, the obstacle (centre c, radius r) is reduced to its surface
// point nearest the skin along the normal: with v = c − p_T, z = v·n, ρ = |v − z n|,
//   z' = z − r,      d = sign(z') · sqrt(ρ² + z'²)      (m; sign(0) = +)
// and the stimulus is inside the field iff
//   d_min ≤ z' ≤ d_max,   ρ ≤ tan(α) · (o + z'),   ρ² + (o + z')² ≤ (d_max + o)².
// On the normal axis d = z − r, the distance from the taxel to the obstacle's surface;
// d < 0 means the obstacle reaches behind the skin.
// All vectors in one common frame (the root frame R in updatePps), metres; n unit length.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/pps/profile.hpp"

namespace ppsbed::core::pps {

struct FieldInput {
  bool inside = false;
  double d = 0.0;  // m, the input of the activation profile (meaningful when inside)
};

// tan_half_angle and apex_offset are the shape's precomputed tan(α) and o.
inline FieldInput fieldInput(const ReceptiveFieldShape& shape, double tan_half_angle,
                             double apex_offset, const Eigen::Vector3d& p_T,
                             const Eigen::Vector3d& n_T, const Eigen::Vector3d& p_obstacle,
                             double radius) {
  const Eigen::Vector3d v = p_obstacle - p_T;
  const double z = v.dot(n_T);
  const double rho2 = std::max(v.squaredNorm() - z * z, 0.0);
  const double zr = z - radius;
  FieldInput out;
  if (zr < shape.d_min || zr > shape.d_max) return out;
  const double cone = tan_half_angle * (apex_offset + zr);
  if (rho2 > cone * cone) return out;
  const double reach = shape.d_max + apex_offset;
  if (rho2 + (apex_offset + zr) * (apex_offset + zr) > reach * reach) return out;
  out.inside = true;
  const double dist = std::sqrt(rho2 + zr * zr);
  out.d = zr >= 0.0 ? dist : -dist;
  return out;
}

inline FieldInput fieldInput(const ReceptiveFieldShape& shape, const Eigen::Vector3d& p_T,
                             const Eigen::Vector3d& n_T, const Eigen::Vector3d& p_obstacle,
                             double radius) {
  return fieldInput(shape, std::tan(shape.half_angle), shape.apexOffset(), p_T, n_T, p_obstacle,
                    radius);
}

}  // namespace ppsbed::core::pps
