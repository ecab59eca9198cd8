#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/kinematics/chain.hpp"
#include "core/kinematics/robot_model.hpp"

namespace kin = ppsbed::core::kinematics;

namespace {
std::string errorOf(const std::string& xml) {
  try {
    kin::loadUrdfString(xml, "test.urdf", "/tmp");
  } catch (const kin::ModelError& e) {
    return e.what();
  }
  return "";
}
const char* kHead = "<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>";
}  // namespace

TEST(RobotModelBadInput, MalformedXml) {
  const std::string e = errorOf("<robot name=\"r\"><link name=\"a\">");
  EXPECT_NE(e.find("test.urdf"), std::string::npos);
  EXPECT_NE(e.find("cannot parse"), std::string::npos);
}

TEST(RobotModelBadInput, RevoluteJointWithoutLimits) {
  const std::string e =
      errorOf(std::string(kHead) +
              "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
              "<axis xyz=\"0 0 1\"/></joint></robot>");
  EXPECT_NE(e.find("test.urdf"), std::string::npos);
  EXPECT_NE(e.find("j"), std::string::npos);
}

TEST(RobotModelBadInput, NonFiniteNumber) {
  const std::string e =
      errorOf(std::string(kHead) +
              "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
              "<origin xyz=\"0 nan 0\"/></joint></robot>");
  // urdfdom rejects the number itself; the message names the value and the joint.
  EXPECT_NE(e.find("test.urdf"), std::string::npos);
  EXPECT_NE(e.find("nan"), std::string::npos);
  EXPECT_NE(e.find("[j]"), std::string::npos);
}

TEST(RobotModelBadInput, MissingMeshFile) {
  const std::string e = errorOf(
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"nope/missing.obj\"/>"
      "</geometry></visual></link></robot>");
  EXPECT_NE(e.find("link 'a'"), std::string::npos);
  EXPECT_NE(e.find("missing.obj"), std::string::npos);
  EXPECT_NE(e.find("does not exist"), std::string::npos);
}

TEST(RobotModelBadInput, Loop) {
  const std::string e = errorOf(
      std::string(kHead) +
      "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>");
  EXPECT_NE(e.find("test.urdf"), std::string::npos);
  EXPECT_FALSE(e.empty());
}

TEST(RobotModelBadInput, MissingFile) {
  EXPECT_THROW(kin::loadUrdfFile("/nonexistent/robot.urdf"), kin::ModelError);
}

TEST(RobotModelBadInput, UnknownFrameInChain) {
  const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  try {
    kin::makeChain(m, "root_link", "l_hand_eee");
    FAIL();
  } catch (const kin::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("l_hand_eee"), std::string::npos);
  }
  EXPECT_THROW(kin::makeChain(m, "l_hand_ee", "root_link"), kin::ModelError);
}
