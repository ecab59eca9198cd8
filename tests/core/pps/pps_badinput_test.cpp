// Bad input to the PPS: obstacles no perception stage may produce, profile files with the
// wrong shape, broken taxel layouts, unknown profile names. Each must give one clear
// error naming the file / key / element and the offending value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "core/config/schema.hpp"
#include "core/pps/pps.hpp"

namespace pps = ppsbed::core::pps;
namespace cfg = ppsbed::core::config;
using ppsbed::core::Keypoint;
using ppsbed::core::Obstacle;
using ppsbed::core::Obstacles;
using ppsbed::core::PpsReading;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

template <class E, class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<no error>";
}

const char* kFieldKeys =
    "name: bad\nreceptive_field: {half_angle_deg: 50, skin_half_width_m: 0.07, extent_m: [-0.05, "
    "0.45]}\n";

std::string updateError(const Obstacle& o) {
  static const auto model = pps::loadPpsModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  obs.items = {Obstacle{}, o};
  std::array<Eigen::Isometry3d, ppsbed::core::kNumSkinParts> X;
  X.fill(Eigen::Isometry3d::Identity());
  return errorOf<pps::PpsInputError>([&] { pps::updatePps(model, state, X, obs, out); });
}

void expectHas(const std::string& e, std::initializer_list<const char*> parts) {
  for (const char* p : parts)
    EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' not in: " << e;
}

}  // namespace

TEST(PpsBadInput, ValenceOutsideRange) {
  Obstacle o;
  o.part = Keypoint::kRightHand;
  o.valence = 1.5;
  expectHas(updateError(o), {"obstacle 1", "r_hand", "valence", "[-1, 1]", "1.5"});
  o.valence = -1.01;
  expectHas(updateError(o), {"valence", "-1.01"});
  o.valence = std::numeric_limits<double>::quiet_NaN();
  expectHas(updateError(o), {"valence", "nan"});
  expectHas(errorOf<std::invalid_argument>([] { pps::modulate(0.5, 2.0); }), {"valence", "2.0"});
  const auto p = pps::loadNamedProfile(pps::defaultPpsModelDir(), "hri2018");
  expectHas(errorOf<std::invalid_argument>([&] { pps::crossingDistance(p, -3.0); }), {"valence"});
}

TEST(PpsBadInput, NonFiniteObstacle) {
  Obstacle o;
  o.part = Keypoint::kHead;
  o.p_R = Eigen::Vector3d(0.1, std::numeric_limits<double>::infinity(), 0.0);
  expectHas(updateError(o), {"obstacle 1", "head", "position", "not finite", "inf"});
  o.p_R = Eigen::Vector3d(std::nan(""), 0, 0);
  expectHas(updateError(o), {"position", "nan"});
  o.p_R.setZero();
  o.radius = std::numeric_limits<double>::infinity();
  expectHas(updateError(o), {"radius"});
  o.radius = -0.01;
  expectHas(updateError(o), {"radius", "-0.01"});
  o.radius = 0.035;
  o.part = static_cast<Keypoint>(42);
  expectHas(updateError(o), {"obstacle 1", "keypoint 42"});
}

TEST(PpsBadInput, NonFinitePoseOrWrongState) {
  const auto model = pps::loadPpsModel();
  pps::PpsState state(model);
  PpsReading out;
  Obstacles obs;
  std::array<Eigen::Isometry3d, ppsbed::core::kNumSkinParts> X;
  X.fill(Eigen::Isometry3d::Identity());
  X[2].translation().x() = std::nan("");
  expectHas(errorOf<pps::PpsInputError>([&] { pps::updatePps(model, state, X, obs, out); }),
            {"r_forearm_skin", "not finite"});
  X[2] = Eigen::Isometry3d::Identity();
  pps::PpsState wrong;
  expectHas(errorOf<std::invalid_argument>([&] { pps::updatePps(model, wrong, X, obs, out); }),
            {"state sized for 0", "58"});
}

TEST(PpsBadInput, ProfileWithWrongNumberOfBins) {
  const std::string path = write("pps_19_bins.yaml", std::string(kFieldKeys) +
                                                         "bins: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, "
                                                         "1, 1, 1, 1, 1, 1, 1, 1]\n");
  expectHas(errorOf<cfg::ConfigError>([&] { pps::loadProfile(path); }),
            {"pps_19_bins.yaml", "bins", "20 numbers", "got 19"});
  const std::string counts =
      write("pps_21_counts.yaml", std::string(kFieldKeys) + "positive_counts: [" +
                                      std::string(20 * 3, ' ') +
                                      "1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,"
                                      "1,1,1]\nnegative_counts: [1]\n");
  expectHas(errorOf<cfg::ConfigError>([&] { pps::loadProfile(counts); }),
            {"pps_21_counts.yaml", "positive_counts", "got 21"});
}

TEST(PpsBadInput, ProfileValuesAndKeys) {
  const std::string twenty =
      "[0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, "
      "0.5, 0.5, 0.5, 0.5, 0.5, 0.5, ";
  const auto err = [&](const std::string& name, const std::string& text) {
    const std::string path = write(name, text);
    return errorOf<cfg::ConfigError>([&] { pps::loadProfile(path); });
  };
  expectHas(err("pps_bin_big.yaml", std::string(kFieldKeys) + "bins: " + twenty + "1.5]\n"),
            {"pps_bin_big.yaml", "bins.19", "maximum"});
  expectHas(err("pps_bin_nan.yaml", std::string(kFieldKeys) + "bins: " + twenty + ".nan]\n"),
            {"bins.19", "finite"});
  expectHas(err("pps_no_bins.yaml", kFieldKeys), {"either 'bins'", "positive_counts"});
  expectHas(err("pps_both.yaml", std::string(kFieldKeys) + "bins: " + twenty +
                                     "0.5]\npositive_counts: " + twenty + "0.5]\n"),
            {"either 'bins'"});
  expectHas(err("pps_half_counts.yaml",
                std::string(kFieldKeys) + "positive_counts: " + twenty + "0.5]\n"),
            {"negative_counts", "required"});
  expectHas(err("pps_zero.yaml", std::string(kFieldKeys) + "bins: [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,"
                                                           "0,0,0,0,0]\n"),
            {"pps_zero.yaml", "every bin is 0"});
  expectHas(err("pps_typo.yaml",
                std::string(kFieldKeys) + "parzen_sigma: 0.02\nbins: " + twenty + "0.5]\n"),
            {"parzen_sigma", "did you mean 'parzen_sigma_m'"});
  expectHas(err("pps_angle.yaml",
                "name: x\nreceptive_field: {half_angle_deg: 95}\nbins: " + twenty + "0.5]\n"),
            {"receptive_field.half_angle_deg", "maximum"});
  expectHas(err("pps_extent.yaml",
                "name: x\nreceptive_field: {extent_m: [0.4, 0.1]}\nbins: " + twenty + "0.5]\n"),
            {"pps_extent.yaml", "d_min < d_max"});
}

TEST(PpsBadInput, UnknownProfileName) {
  const std::string e = errorOf<cfg::ConfigError>(
      [] { pps::loadNamedProfile(pps::defaultPpsModelDir(), "hri2019"); });
  expectHas(e, {"unknown PPS profile 'hri2019'", "did you mean 'hri2018'", "released-2017"});
}

TEST(PpsBadInput, BrokenLayouts) {
  const std::string header = "part,id,x,y,z,nx,ny,nz\n";
  const std::string good_rest =
      "l_hand,0,0,0,0,0,0,-1\nr_forearm,0,0,0,0,0,0,1\nr_hand,0,0,0,0,0,0,1\n";
  const auto err = [&](const std::string& name, const std::string& text) {
    const std::string path = write(name, text);
    return errorOf<cfg::ConfigError>([&] { pps::loadTaxelLayout(path); });
  };
  expectHas(err("pps_l1.csv", header + "l_forarm,0,0,0,0,0,0,1\n" + good_rest),
            {"pps_l1.csv:2", "unknown skin part 'l_forarm'", "did you mean 'l_forearm'"});
  expectHas(err("pps_l2.csv", header + "l_forearm,0,0,0,0,0,1\n" + good_rest),
            {"pps_l2.csv:2", "8 columns", "got 7"});
  expectHas(err("pps_l3.csv", header + "l_forearm,0,0,abc,0,0,0,1\n" + good_rest),
            {"pps_l3.csv:2", "column 'y'", "'abc'"});
  expectHas(err("pps_l4.csv", header + "l_forearm,0,0,0,0,0,0,2\n" + good_rest),
            {"pps_l4.csv:2", "unit length", "2.0"});
  expectHas(
      err("pps_l5.csv", header + "l_forearm,0,0,0,0,0,0,1\nl_forearm,0,1,0,0,0,0,1\n" + good_rest),
      {"pps_l5.csv:3", "duplicate id 0"});
  expectHas(err("pps_l6.csv", header + good_rest), {"pps_l6.csv", "'l_forearm' has no taxel"});
  expectHas(err("pps_l7.csv", "part,id,x,y,z\n"), {"pps_l7.csv:1", "header"});
  expectHas(err("pps_l8.csv", header + "l_forearm,0,0,0,inf,0,0,1\n" + good_rest),
            {"column 'z'", "finite"});
  expectHas(err("pps_empty.csv", "# only a comment\n"), {"pps_empty.csv", "empty"});
  expectHas(errorOf<cfg::ConfigError>([] { pps::loadTaxelLayout("/nonexistent/taxels.csv"); }),
            {"/nonexistent/taxels.csv", "cannot open"});
}

TEST(PpsBadInput, Threshold) {
  const auto model = pps::loadPpsModel();
  expectHas(
      errorOf<std::invalid_argument>([&] { pps::makePpsModel(model.layout, model.profile, 0.0); }),
      {"threshold", "(0, 2]"});
}
