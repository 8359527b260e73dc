#include <gtest/gtest.h>

#include <string>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/ArmError.h"
#include "ompl_deform/arm/RobotModel.h"

using ompl_deform::arm::ArmError;
using ompl_deform::arm::RobotModel;

namespace {

// Two links joined by one revolute joint; the parts are replaced per case.
std::string robot(const std::string& joint,
                  const std::string& geometry = "<sphere radius=\"0.1\"/>",
                  const std::string& extra = "") {
  return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><collision><geometry>" + geometry +
         "</geometry></collision></link>" + joint + extra + "</robot>";
}

std::string joint(const std::string& parent = "a",
                  const std::string& limit = "lower=\"-1\" upper=\"1\"") {
  return "<joint name=\"j1\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/><limit " + limit +
         " effort=\"1\" velocity=\"1\"/></joint>";
}

// The error of parsing \p text, which must fail.
std::string errorOf(const std::string& text, const std::string& base = "a",
                    const std::string& tip = "b") {
  try {
    RobotModel::parse(text, "bad.urdf", base, tip, "/nonexistent-dir");
  } catch (const ArmError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

void expectMentions(const std::string& what, const std::string& a, const std::string& b) {
  EXPECT_NE(what.find("bad.urdf"), std::string::npos) << what;
  EXPECT_NE(what.find(a), std::string::npos) << what;
  EXPECT_NE(what.find(b), std::string::npos) << what;
}

}  // namespace

TEST(UrdfErrors, TheValidBaseCaseParses) {
  EXPECT_NO_THROW(RobotModel::parse(robot(joint()), "ok.urdf", "a", "b"));
}

TEST(UrdfErrors, MissingBaseOrTipLink) {
  expectMentions(errorOf(robot(joint()), "nolink", "b"), "base link", "nolink");
  expectMentions(errorOf(robot(joint()), "a", "nolink"), "tip link", "nolink");
}

TEST(UrdfErrors, MissingJointLeavesTwoRoots) {
  // No joint: links a and b are both roots.
  const std::string what = errorOf(robot(""));
  EXPECT_NE(what.find("bad.urdf"), std::string::npos) << what;
  EXPECT_NE(what.find("root"), std::string::npos) << what;
}

TEST(UrdfErrors, JointWithoutChild) {
  const std::string j = "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/></joint>";
  expectMentions(errorOf(robot(j)), "j1", "child");
}

TEST(UrdfErrors, UnknownParentLink) {
  expectMentions(errorOf(robot(joint("ghost"))), "ghost", "j1");
}

TEST(UrdfErrors, LowerAboveUpper) {
  expectMentions(errorOf(robot(joint("a", "lower=\"1\" upper=\"-1\""))), "joint 'j1'", "lower");
}

TEST(UrdfErrors, MissingMeshFile) {
  expectMentions(errorOf(robot(joint(), "<mesh filename=\"gone.stl\"/>")), "link 'b'", "gone.stl");
  expectMentions(errorOf(robot(joint(), "<mesh filename=\"package://p/m.stl\"/>")), "link 'b'",
                 "package://");
}

TEST(UrdfErrors, ChainDoesNotConnectBaseAndTip) {
  // c hangs on a beside b: b is not below c.
  const std::string extra =
      "<link name=\"c\"/><joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/>"
      "<child link=\"c\"/></joint>";
  expectMentions(errorOf(robot(joint(), "<sphere radius=\"0.1\"/>", extra), "c", "b"), "no chain",
                 "'c'");
}

TEST(UrdfErrors, ZeroOrNegativeShapeSizes) {
  for (const std::string g :
       {"<box size=\"0.1 0 0.1\"/>", "<box size=\"0.1 -0.1 0.1\"/>",
        "<cylinder radius=\"0\" length=\"0.1\"/>", "<cylinder radius=\"0.1\" length=\"-1\"/>",
        "<sphere radius=\"-0.2\"/>", "<sphere radius=\"0\"/>"}) {
    const std::string what = errorOf(robot(joint(), g));
    EXPECT_NE(what.find("bad.urdf"), std::string::npos) << g << ": " << what;
    EXPECT_NE(what.find("link 'b'"), std::string::npos) << g << ": " << what;
  }
}

TEST(UrdfErrors, NotXmlAndNotAFile) {
  EXPECT_NE(errorOf("<robot").find("bad.urdf"), std::string::npos);
  EXPECT_THROW(RobotModel::readFile("/nonexistent/arm.urdf", "", "b"), ArmError);
  EXPECT_THROW(RobotModel::readFile(std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos", "", "b"),
               ArmError);
}

TEST(UrdfErrors, JointCycleAboveTheTip) {
  // b and c are each other's parent; a is the only root.
  const std::string text =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"jb\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>"
      "<joint name=\"jc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>";
  expectMentions(errorOf(text, "a", "b"), "cycle", "tip link 'b'");
}
