#pragma once
// The pinhole camera of one eye as OpenGL sees it.
//
// Camera frame C follows OpenCV: +z optical axis, +x image right, +y image down. A point
// p_C projects to pixel (u, v) = (fx x/z + cx, fy y/z + cy), where pixel (0, 0) is the
// centre of the top-left pixel (OpenCV's convention).
//
// The clip matrix maps p_C straight to clip space, with w_clip = z_C and window
// coordinates x_w = u + 0.5, y_w = v + 0.5: framebuffer row r holds image row v = r, so
// glReadPixels returns the rows top-first and no flip is needed. The y axis is thereby
// mirrored with respect to OpenGL's habit, so the winding of front faces flips: the
// renderer uses glFrontFace(GL_CW).
// Depth: window depth d ∈ [0, 1] maps to z_C ∈ [near, far]; linearDepth() inverts it.
#include <Eigen/Core>

#include "core/msg/messages.hpp"

namespace ppsbed::sim::render {

// Throws std::invalid_argument naming the field if the intrinsics are not usable
// (size ≤ 0 or > 8192, fx or fy ≤ 0, non-finite values).
void checkIntrinsics(const core::CameraIntrinsics& k);

// Clip-space matrix of an OpenCV camera: clip = M · [p_C; 1]. near, far in m (0 < near < far).
Eigen::Matrix4f clipFromCamera(const core::CameraIntrinsics& k, double near, double far);

// Metric z_C (m) from window depth d; d ≥ 1 (cleared, nothing drawn) gives 0.
inline float linearDepth(float d, double near, double far) {
  if (d >= 1.0f) return 0.0f;
  // z_ndc = 2d − 1 = (A z + B)/z  with  A = (f+n)/(f−n), B = −2fn/(f−n); in double because
  // the denominator cancels at long range.
  const double z_ndc = 2.0 * static_cast<double>(d) - 1.0;
  return static_cast<float>((2.0 * far * near) / (far + near - z_ndc * (far - near)));
}

// Pixel of a point in C (no check of z > 0).
inline Eigen::Vector2d projectPixel(const core::CameraIntrinsics& k, const Eigen::Vector3d& p_C) {
  return {k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy};
}

// Point in C at pixel (u, v) and depth z along +z.
inline Eigen::Vector3d backProject(const core::CameraIntrinsics& k, double u, double v, double z) {
  return {(u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z};
}

}  // namespace ppsbed::sim::render
