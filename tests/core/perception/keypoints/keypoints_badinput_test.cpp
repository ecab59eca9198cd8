// Bad input to the keypoint stage: config values, model files (missing, empty, corrupt),
// images (unreadable, empty, wrong type), oracle without truth. Needs no real model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/perception/keypoints/blazepose.hpp"
#include "core/perception/keypoints/image_file.hpp"
#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/perception/keypoints/model_files.hpp"
#include "core/perception/keypoints/oracle2d.hpp"

namespace ppsbed::core::keypoints {
namespace {

namespace cfg = ppsbed::core::config;
namespace fs = std::filesystem;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::path(testing::TempDir()) / ("ppsbed_kp_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(KeypointsBadInput, UnknownBackendAndModelInConfig) {
  const auto s = keypointsSchema();
  const std::string m1 =
      messageOf([&] { cfg::resolve(*s, YAML::Load("backend: blazpose"), "s.yaml"); });
  EXPECT_NE(m1.find("s.yaml"), std::string::npos) << m1;
  EXPECT_NE(m1.find("backend"), std::string::npos) << m1;
  const std::string m2 =
      messageOf([&] { cfg::resolve(*s, YAML::Load("blazepose: {model: medium}"), "s.yaml"); });
  EXPECT_NE(m2.find("model"), std::string::npos) << m2;
  const std::string m3 =
      messageOf([&] { cfg::resolve(*s, YAML::Load("oracle2d: {dropout: 1.5}"), "s.yaml"); });
  EXPECT_NE(m3.find("dropout"), std::string::npos) << m3;
  const std::string m4 =
      messageOf([&] { cfg::resolve(*s, YAML::Load("blazepose: {treads: 2}"), "s.yaml"); });
  EXPECT_NE(m4.find("threads"), std::string::npos) << m4;  // did you mean
  EXPECT_THROW(landmarkModelFromName("medium"), std::invalid_argument);
}

TEST(KeypointsBadInput, MissingModelNamesTheFileAndTheFix) {
  const fs::path d = tempDir("missing");
  BlazePoseParams p;
  p.model_dir = d.string();
  const std::string m = messageOf([&] { BlazePose pose(p); });
  EXPECT_NE(m.find((d / "pose_detection.onnx").string()), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
  EXPECT_NE(m.find("tools/pose/fetch_models"), std::string::npos) << m;
  EXPECT_THROW(BlazePose{p}, ModelFileError);
  fs::remove_all(d);
}

TEST(KeypointsBadInput, EmptyAndCorruptModelFiles) {
  const fs::path d = tempDir("corrupt");
  { std::ofstream(d / "empty.onnx"); }
  {
    std::ofstream f(d / "garbage.onnx", std::ios::binary);
    for (int i = 0; i < 4096; ++i) f.put(static_cast<char>((i * 2654435761u) >> 24));
  }
  const std::string m1 = messageOf([&] { loadOnnxNet((d / "empty.onnx").string()); });
  EXPECT_NE(m1.find("empty"), std::string::npos) << m1;
  EXPECT_NE(m1.find("fetch_models"), std::string::npos) << m1;
  const std::string m2 = messageOf([&] { loadOnnxNet((d / "garbage.onnx").string()); });
  EXPECT_NE(m2.find("garbage.onnx"), std::string::npos) << m2;
  EXPECT_NE(m2.find("fetch_models"), std::string::npos) << m2;
  EXPECT_THROW(loadOnnxNet((d / "garbage.onnx").string()), ModelFileError);
  fs::remove_all(d);
}

TEST(KeypointsBadInput, UnreadableAndEmptyImageFiles) {
  const fs::path d = tempDir("images");
  EXPECT_NE(messageOf([&] { readImageBgr((d / "nope.png").string()); }).find("nope.png"),
            std::string::npos);
  { std::ofstream(d / "empty.png"); }
  { std::ofstream(d / "text.png") << "this is not a PNG file\n"; }
  for (const char* name : {"empty.png", "text.png"}) {
    const std::string m = messageOf([&] { readImageBgr((d / name).string()); });
    EXPECT_NE(m.find(name), std::string::npos) << m;
    EXPECT_NE(m.find("cannot read"), std::string::npos) << m;
  }
  EXPECT_THROW(readImageBgr(d.string()), std::invalid_argument);  // a directory
  fs::remove_all(d);
}

TEST(KeypointsBadInput, EmptyOrWrongTypeImage) {
  EXPECT_NE(messageOf([] { checkBgrImage(cv::Mat()); }).find("empty"), std::string::npos);
  EXPECT_THROW(checkBgrImage(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(checkBgrImage(cv::Mat(10, 10, CV_32FC3)), std::invalid_argument);
  EXPECT_NO_THROW(checkBgrImage(cv::Mat(10, 10, CV_8UC3)));
}

TEST(KeypointsBadInput, OracleNeedsTruthAndSaneParameters) {
  Oracle2D oracle({});
  KeypointsInput in;
  in.left_bgr = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0));
  EXPECT_NE(messageOf([&] { oracle.estimate(in); }).find("truth"), std::string::npos);
  EXPECT_THROW(Oracle2D({.noise_px = -1.0}), std::invalid_argument);
  EXPECT_THROW(Oracle2D({.noise_px = 1.0, .dropout = 1.5}), std::invalid_argument);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
