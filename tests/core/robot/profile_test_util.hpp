#pragma once
// What the robot-profile tests share: the repository's iCub model, and its default profile
// with one piece of text replaced (written to a temporary file and loaded).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/kinematics/robot_model.hpp"
#include "core/robot/profile.hpp"

namespace ppsbed::core::robot::testing_util {

inline kinematics::RobotModel icub() {
  return kinematics::loadUrdfFile(PPSBED_SOURCE_DIR "/models/icub/icub_upper_body.urdf");
}

// The iCub profile with `replace` substituted for `find` in its text (a test failure when
// `find` is not in it), written to TempDir()/<file> (a relative path).
inline RobotProfile icubProfileWith(const std::string& find, const std::string& replace,
                                    const std::string& file) {
  std::ifstream in(defaultProfileDir() + "/icub.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t at = text.find(find);
  EXPECT_NE(at, std::string::npos) << find;
  if (at != std::string::npos) text.replace(at, find.size(), replace);
  const std::filesystem::path p = std::filesystem::path(testing::TempDir()) / file;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return loadRobotProfile(p.string());
}

}  // namespace ppsbed::core::robot::testing_util
