#include "core/input/files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/input/input_error.hpp"

namespace in = ppsbed::core::input;
namespace fs = std::filesystem;
using ppsbed::core::InputError;

namespace {
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
fs::path tmp(const std::string& name) { return fs::path(testing::TempDir()) / name; }
}  // namespace

TEST(InputFile, AFolderIsNotAFile) {
  fs::create_directories(tmp("dir.yaml"));
  const std::string m =
      messageOf([] { in::checkInputFile(tmp("dir.yaml"), "YAML file", in::kMiB); });
  EXPECT_NE(m.find("dir.yaml: expected a YAML file (a regular file), got a folder"),
            std::string::npos)
      << m;
}

TEST(InputFile, MissingAndTooLarge) {
  EXPECT_NE(messageOf([] {
              in::checkInputFile("/nonexistent/x.urdf", "URDF file", in::kMiB);
            }).find("got nothing (no such file)"),
            std::string::npos);
  std::ofstream(tmp("big.bin")) << std::string(2 * in::kMiB + 10, 'x');
  const std::string m =
      messageOf([] { in::readInputFile(tmp("big.bin"), "BVH file", 2 * in::kMiB); });
  EXPECT_NE(m.find("expected a BVH file of at most 2 MiB, got 2.0 MiB"), std::string::npos) << m;
  std::ofstream(tmp("small.bin")) << "hello";
  EXPECT_EQ(in::readInputFile(tmp("small.bin"), "file", in::kMiB), "hello");
}

TEST(InputFile, DevicesAreRefused) {
  EXPECT_NE(messageOf([] {
              in::checkInputFile("/dev/zero", "image file", in::kMiB);
            }).find("got a device"),
            std::string::npos);
}

TEST(PathLength, LongPathsAndNamesAreRefusedWithTheirLength) {
  const std::string long_path = "/tmp/" + std::string(5000, 'a');
  const std::string m = messageOf([&] { in::checkPathLength(long_path, "output folder"); });
  EXPECT_NE(m.find("expected a path of at most 4095 bytes, got 5005 bytes"), std::string::npos)
      << m;
  EXPECT_LT(m.size(), 300u) << "the path is shortened in the message";
  const std::string m2 =
      messageOf([&] { in::checkPathLength("/tmp/" + std::string(300, 'b') + "/x", "folder"); });
  EXPECT_NE(m2.find("got a name of 300 bytes"), std::string::npos) << m2;
  EXPECT_NO_THROW(in::checkPathLength("/tmp/" + std::string(255, 'c'), "folder"));
}

// The sweep fuzzer's finding: std::filesystem::exists() throws filesystem_error ("File name
// too long") for a name beyond the file system's 255 bytes; pathExists answers it as input.
TEST(PathExists, ANameTooLongIsAnInputErrorNotAFilesystemError) {
  std::ofstream(tmp("here.txt")) << "x";
  EXPECT_TRUE(in::pathExists(tmp("here.txt").string()));
  EXPECT_FALSE(in::pathExists(tmp("not_here.txt").string()));
  EXPECT_FALSE(in::pathExists(tmp("here.txt/below").string())) << "a file is no folder";
  const std::string m =
      messageOf([&] { in::pathExists(tmp("scenarios" + std::string(300, 'a')).string()); });
  EXPECT_NE(m.find("got a name of 309 bytes"), std::string::npos) << m;
  EXPECT_THROW((void)std::filesystem::exists(tmp("scenarios" + std::string(300, 'a'))),
               std::filesystem::filesystem_error)
      << "the reason for pathExists";
}

TEST(SafeName, ConfinesNamesToOneFolderName) {
  for (const char* ok : {"static_reach", "valence", "a.b-c+d=e_1", "X"})
    EXPECT_TRUE(in::isSafeName(ok)) << ok;
  for (const char* bad :
       {"", "..", ".", "../../etc", "a/b", "a\\b", ".hidden", "-rf", "a b", "naïve"})
    EXPECT_FALSE(in::isSafeName(bad)) << bad;
  EXPECT_FALSE(in::isSafeName(std::string(101, 'a')));
  const std::string m = messageOf([] { in::checkSafeName("../../x", "s.yaml: key 'name'"); });
  EXPECT_NE(m.find("s.yaml: key 'name': expected a name of letters"), std::string::npos) << m;
  EXPECT_NE(m.find("got '../../x'"), std::string::npos) << m;
}
