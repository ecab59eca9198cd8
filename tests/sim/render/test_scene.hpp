#pragma once
// Helpers shared by the render tests: camera poses and a small human-like mesh.
#include <Eigen/Geometry>
#include <cstdlib>
#include <vector>

#include "core/msg/body.hpp"
#include "sim/human/skinned_mesh.hpp"
#include "sim/render/mesh.hpp"

namespace ppsbed::sim::render::testing {

// The renderer needs no display: every test process runs without DISPLAY/WAYLAND_DISPLAY.
inline const bool kNoDisplay = [] {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  return true;
}();

// A camera at p_W looking along `forward` with image-down ≈ −z_W (OpenCV frame in W).
inline Eigen::Isometry3d lookAlong(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // right
  const Eigen::Vector3d y = z.cross(x);                                      // down
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, y, z;
  X.translation() = p_W;
  return X;
}

// Appends a primitive mesh posed at X, all of one body part and colour, to a SkinnedMesh.
inline void appendPart(human::SkinnedMesh& h, const TriangleMesh& m, const Eigen::Isometry3f& X,
                       core::HumanPart part, const Eigen::Vector3f& rgb) {
  const auto base = static_cast<std::uint32_t>(h.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    h.positions.push_back(X * m.positions[i]);
    h.normals.push_back(X.linear() * m.normals[i]);
    h.colors.push_back(rgb);
    h.part.push_back(static_cast<std::uint8_t>(part));
  }
  for (std::uint32_t i : m.indices) h.indices.push_back(base + i);
}

// A block person facing +x with the front of its torso at x = x_front, standing on z = 0:
// head sphere (r 0.10, centre z 1.60), torso box (0.20 deep, 0.40 wide, 0.60 high, centre z 1.15),
// and two forearm cylinders to the sides.
inline human::SkinnedMesh blockPerson(double x_front) {
  human::SkinnedMesh h;
  const float xf = static_cast<float>(x_front);
  const auto at = [](float x, float y, float z) {
    return Eigen::Isometry3f(Eigen::Translation3f(x, y, z));
  };
  appendPart(h, makeBox({0.20f, 0.40f, 0.60f}), at(xf - 0.10f, 0, 1.15f), core::HumanPart::kTorso,
             {0.2f, 0.3f, 0.7f});
  appendPart(h, makeSphere(0.10f, 32, 16), at(xf - 0.10f, 0, 1.60f), core::HumanPart::kHead,
             {0.85f, 0.65f, 0.5f});
  appendPart(h, makeCylinder(0.04f, 0.5f), at(xf - 0.10f, -0.26f, 1.10f),
             core::HumanPart::kLeftForearm, {0.85f, 0.65f, 0.5f});
  appendPart(h, makeCylinder(0.04f, 0.5f), at(xf - 0.10f, 0.26f, 1.10f),
             core::HumanPart::kRightForearm, {0.85f, 0.65f, 0.5f});
  return h;
}

}  // namespace ppsbed::sim::render::testing
