#pragma once
// Small scenes shared by the stereo tests (header only).
#include "synthetic_scene.hpp"

namespace ppsbed::test {

// The head looks along −x of R; "in front at distance z" = x = −0.0564 − z.
inline double xAtDistance(double z) { return -0.0564 - z; }
inline Eigen::Vector3d inFront(double z, double y = 0.0, double up = 0.3468) {
  return {xAtDistance(z), y, up};
}

// A wall facing the robot at distance z.
inline ScenePlane wallAt(double z) { return {inFront(z), Eigen::Vector3d::UnitX()}; }

// A box whose front face is at distance z_front, centred on the line of sight.
inline SceneBox boxAt(double z_front, const Eigen::Vector3d& half, double y = 0.0,
                      double up = 0.3468) {
  SceneBox b;
  b.X_RB.translation() = inFront(z_front + half.x(), y, up);
  b.half_extent = half;
  return b;
}

}  // namespace ppsbed::test
