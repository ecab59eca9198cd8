#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ppsbed::test {
namespace {

double hashUnit(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t seed) {
  std::uint64_t h = seed ^ 0x9E3779B97F4A7C15ull;
  for (std::int64_t v : {x, y, z}) {
    h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

double valueNoise(const Eigen::Vector3d& p, std::uint64_t seed) {
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const auto x0 = static_cast<std::int64_t>(fx), y0 = static_cast<std::int64_t>(fy),
             z0 = static_cast<std::int64_t>(fz);
  const double tx = smooth(p.x() - fx), ty = smooth(p.y() - fy), tz = smooth(p.z() - fz);
  double acc = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
        acc += w * hashUnit(x0 + dx, y0 + dy, z0 + dz, seed);
      }
  return acc;
}

bool rayBox(const SceneBox& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t) {
  const Eigen::Isometry3d X_BR = b.X_RB.inverse();
  const Eigen::Vector3d ob = X_BR * o, db = X_BR.linear() * d;
  double t0 = -std::numeric_limits<double>::infinity(),
         t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(db[i]) < 1e-15) {
      if (std::abs(ob[i]) > b.half_extent[i]) return false;
      continue;
    }
    double a = (-b.half_extent[i] - ob[i]) / db[i], c = (b.half_extent[i] - ob[i]) / db[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  if (t0 > t1 || t1 <= 0.0) return false;
  t = t0 > 0.0 ? t0 : t1;
  return true;
}

}  // namespace

RayHit castRay(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  RayHit best;
  int id = 0;
  for (const auto& p : s.planes) {
    const double den = p.n_R.dot(d);
    if (std::abs(den) > 1e-12) {
      const double t = p.n_R.dot(p.p_R - o) / den;
      if (t > 0.0 && t < best.distance) best = {t, id};
    }
    ++id;
  }
  for (const auto& b : s.boxes) {
    double t;
    if (rayBox(b, o, d, t) && t < best.distance) best = {t, id};
    ++id;
  }
  for (const auto& sp : s.spheres) {
    const Eigen::Vector3d oc = o - sp.c_R;
    const double bq = oc.dot(d), cq = oc.squaredNorm() - sp.radius * sp.radius;
    const double disc = bq * bq - cq;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      double t = -bq - sq;
      if (t <= 0.0) t = -bq + sq;
      if (t > 0.0 && t < best.distance) best = {t, id};
    }
    ++id;
  }
  return best;
}

double textureAt(const Scene& s, const Eigen::Vector3d& p_R) {
  const double c = s.texture_cell_m;
  const double n = 0.5 * valueNoise(p_R / (4.0 * c), 1) + 0.3 * valueNoise(p_R / (2.0 * c), 2) +
                   0.2 * valueNoise(p_R / c, 3);
  return std::clamp(255.0 * (n - 0.2) / 0.6, 0.0, 255.0);
}

Eigen::Vector3d pixelRay(const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_RC, double u,
                         double v) {
  const Eigen::Vector3d d_C((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  return (X_RC.linear() * d_C).normalized();
}

Eigen::Vector2d project(const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_RC,
                        const Eigen::Vector3d& p_R) {
  const Eigen::Vector3d p_C = X_RC.inverse() * p_R;
  if (p_C.z() <= 0.0) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return {k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy};
}

void renderView(const Scene& s, const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_RC,
                int ss, cv::Mat& bgr, cv::Mat& depth, cv::Mat& labels) {
  bgr.create(k.height, k.width, CV_8UC3);
  depth.create(k.height, k.width, CV_32FC1);
  labels.create(k.height, k.width, CV_16UC1);
  const Eigen::Vector3d o = X_RC.translation();
  const Eigen::Vector3d z_R = X_RC.linear().col(2);
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      double acc = 0.0;
      for (int sy = 0; sy < ss; ++sy)
        for (int sx = 0; sx < ss; ++sx) {
          const double u = x - 0.5 + (sx + 0.5) / ss, v = y - 0.5 + (sy + 0.5) / ss;
          const Eigen::Vector3d d = pixelRay(k, X_RC, u, v);
          const RayHit h = castRay(s, o, d);
          acc += h.id >= 0 ? textureAt(s, o + h.distance * d) : 0.0;
        }
      const auto g = static_cast<unsigned char>(std::lround(acc / (ss * ss)));
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(g, g, g);
      const Eigen::Vector3d d = pixelRay(k, X_RC, x, y);
      const RayHit h = castRay(s, o, d);
      depth.at<float>(y, x) = h.id >= 0 ? static_cast<float>(h.distance * d.dot(z_R)) : 0.0f;
      labels.at<unsigned short>(y, x) = static_cast<unsigned short>(h.id + 1);
    }
}

core::StereoFrame renderStereo(const Scene& s, const core::CameraIntrinsics& k,
                               const Eigen::Isometry3d& X_RCl, const Eigen::Isometry3d& X_RCr,
                               int ss, double t) {
  core::StereoFrame f;
  f.t = t;
  f.intrinsics = k;
  f.X_RCl = X_RCl;
  f.X_RCr = X_RCr;
  cv::Mat depth_r, labels_r;
  renderView(s, k, X_RCl, ss, f.left, f.depth_left, f.labels_left);
  renderView(s, k, X_RCr, ss, f.right, depth_r, labels_r);
  return f;
}

void icubEyePoses(double version, double vergence, double tilt, Eigen::Isometry3d& X_RCl,
                  Eigen::Isometry3d& X_RCr, const Eigen::Isometry3d& X_RH_motion) {
  // Camera axes at q = 0: x_C = +y_R (image right), y_C = −z_R (down), z_C = −x_R (forward).
  Eigen::Matrix3d R0;
  R0.col(0) = Eigen::Vector3d::UnitY();
  R0.col(1) = -Eigen::Vector3d::UnitZ();
  R0.col(2) = -Eigen::Vector3d::UnitX();
  auto eye = [&](double y, double pan) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(-0.0564, y, 0.3468);
    X.linear() = R0 * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                 Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return X_RH_motion * X;
  };
  X_RCl = eye(-0.034, version + 0.5 * vergence);
  X_RCr = eye(+0.034, version - 0.5 * vergence);
}

}  // namespace ppsbed::test
