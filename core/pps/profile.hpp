#pragma once
// The activation profile of a PPS receptive field: how likely a collision is (activation,
// dimensionless, ≈ [0, 1]) as a function of the field input d (m; see receptive_field.hpp).
//
// A table of kNumBins = 20 bin values v_i over the field's extent [d_min, d_max]
// (bin width w = (d_max − d_min) / 20, lower edges c_i = d_min + i·w) is interpolated with a
// Parzen window of Gaussian kernels (σ = parzen_sigma, default w = 0.025 m):
//
//   f(d) = Σ_i v_i · exp(−(d − c_i)² / (2σ²)),     a(d) = f(d) / max_k f(g_k)
//
// where g_k are `normalisation_points` (200) equally spaced points on [d_min, d_max],
// both ends included — so the curve's maximum is 1. Outside [d_min, d_max] the activation
// is 0 (the stimulus is outside the field).
//
// Profiles are data files in models/pps/profiles/<name>.yaml (hri2018: the default, fitted
// to the paper's crossings by tools/fit_pps_profile.py; released-2017: the histogram of
// the authors' code). Modulation by the stimulus' valence θ ∈ [−1, 1]: a_m = a · (1 + θ).
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ppsbed::core::pps {

inline constexpr int kNumBins = 20;
inline constexpr double kDefaultThreshold = 0.2;  // the paper's avoidance threshold

// Shape of the receptive field: a spherical sector along the taxel normal.
struct ReceptiveFieldShape {
  double half_angle = 50.0 * 3.14159265358979323846 / 180.0;  // rad
  double skin_half_width = 0.07;  // m: radius of the field's cross-section at the skin
  double d_min = -0.05;           // m: the field starts this far behind the skin
  double d_max = 0.45;            // m: and reaches this far out along the normal
  // Distance of the sector's apex behind the skin: skin_half_width / tan(half_angle).
  double apexOffset() const;
};

struct ActivationProfile {
  std::string name;
  std::string source;  // file it was read from ("" if built in code)
  ReceptiveFieldShape field;
  std::array<double, kNumBins> bins{};  // v_i ∈ [0, 1]
  double parzen_sigma = 0.025;          // m
  int normalisation_points = 200;
  // Filled by makeProfile():
  double scale = 1.0;         // 1 / max_k f(g_k)
  double table_step = 0.0;    // m, spacing of `table`
  std::vector<double> table;  // a(d) at d_min + j·table_step (for activation())
};

// Validates the parameters (std::invalid_argument naming the offending one) and fills
// scale and the lookup table (step kTableStep).
inline constexpr double kTableStep = 0.25e-3;  // m; linear interpolation error < 1e-5
ActivationProfile makeProfile(std::string name, const ReceptiveFieldShape& field,
                              const std::array<double, kNumBins>& bins, double parzen_sigma = 0.025,
                              int normalisation_points = 200);

// a(d) by the formula above (20 exponentials). Defined for every finite d (no extent cut).
double parzenActivation(const ActivationProfile& profile, double d);

// a(d) from the table (linear interpolation), 0 outside [d_min, d_max]. Allocates nothing;
// this is what updatePps() uses.
double activation(const ActivationProfile& profile, double d);

// a · (1 + θ). Throws std::invalid_argument if θ is not in [−1, 1] (or not finite).
double modulate(double a, double valence);

// The smallest d ≥ 0 where the modulated activation a(d)·(1 + θ) falls below `threshold`
// (to 1e-9 m, by a 0.1 mm scan and bisection on parzenActivation). nullopt if it is already
// below at d = 0 or never falls below it within the extent.
std::optional<double> crossingDistance(const ActivationProfile& profile, double valence,
                                       double threshold = kDefaultThreshold);

// Loads a profile file (see models/pps/README.md for the keys). Bad input (unknown key,
// not exactly 20 bins, a value outside [0, 1], counts that sum to 0, non-finite numbers):
// config::ConfigError naming the file and key.
ActivationProfile loadProfile(const std::string& path);

// Loads <model_dir>/profiles/<name>.yaml; an unknown name is a ConfigError listing the
// profiles there (with a "did you mean").
ActivationProfile loadNamedProfile(const std::string& model_dir, const std::string& name);
std::vector<std::string> profileNames(const std::string& model_dir);

}  // namespace ppsbed::core::pps
