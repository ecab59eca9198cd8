#pragma once
// Platform-independent random variates from std::mt19937_64 (whose output sequence the C++
// standard fixes). std::uniform_real_distribution and std::normal_distribution are
// implementation-defined, so they are written out here:
//   uniform01:  (x >> 11) · 2⁻⁵³ ∈ [0, 1), from one engine output;
//   Box–Muller: from two engine outputs u1, u2: r = √(−2 ln(1 − u1)), z0 = r cos 2πu2,
//               z1 = r sin 2πu2 — two independent standard normals.
// (The last bits of log/cos/sin depend on the C library; glibc's are used here.)
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>

namespace ppsbed::core::keypoints {

inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

inline std::pair<double, double> boxMuller(std::mt19937_64& rng) {
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  const double r = std::sqrt(-2.0 * std::log(1.0 - u1));  // 1 − u1 ∈ (0, 1]
  const double a = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(a), r * std::sin(a)};
}

}  // namespace ppsbed::core::keypoints
