// URDF loading (geometry/urdf_model.hpp): the shipped robots, and bad models rejected with an
// InputError that names the file and the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "core/model/error.hpp"
#include "geometry/robot_kinematics.hpp"
#include "geometry/urdf_model.hpp"
#include "tests/support/robot_models.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// ---------------------------------------------------------------- URDF loading

TEST(Urdf, LoadsTheShippedRobots) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  EXPECT_EQ(ur.name, "ur10e_robotiq85");
  EXPECT_EQ(ur.links[static_cast<std::size_t>(ur.root_link)].name, "base_link");
  const KinematicTree ur_tree(ur, {});
  ASSERT_EQ(ur_tree.dof(), 6);
  EXPECT_EQ(ur_tree.joint_names().front(), "shoulder_pan_joint");
  EXPECT_EQ(ur_tree.joint_names().back(), "wrist_3_joint");
  EXPECT_DOUBLE_EQ(ur_tree.lower(2), -M_PI);
  EXPECT_DOUBLE_EQ(ur_tree.upper(0), 2 * M_PI);

  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  const KinematicTree tiago_tree(tiago, tiago_options());
  ASSERT_EQ(tiago_tree.dof(), 14);
  EXPECT_EQ(tiago_tree.joint_names()[0], "arm_left_1_joint");
  EXPECT_EQ(tiago_tree.joint_names()[7], "arm_right_1_joint");
  // Without fixing the torso it is a 15-DOF tree, and its torso box would move: rejected.
  EXPECT_THROW(KinematicTree(tiago, {}), InputError);
}

class BadUrdf : public ::testing::Test {
 protected:
  static std::string robot(const std::string& links, const std::string& joints) {
    return "<robot name='r'>" + links + joints + "</robot>";
  }
  static std::string link(const std::string& name, const std::string& body = "") {
    return "<link name='" + name + "'>" + body + "</link>";
  }
  static std::string revolute(const std::string& parent, const std::string& child, const std::string& limit) {
    return "<joint name='j' type='revolute'><parent link='" + parent + "'/><child link='" + child +
           "'/><axis xyz='0 0 1'/>" + limit + "</joint>";
  }
  static void expect_error(const std::string& xml, const std::string& fragment) {
    try {
      parse_urdf_string(xml, "bad.urdf");
      FAIL() << "accepted: " << xml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_EQ(e.input().rfind("bad.urdf", 0), 0u) << e.what();
    }
  }
};

const char* kLimit = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
const char* kInertial = "<inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>";

TEST_F(BadUrdf, MissingFile) { EXPECT_THROW(load_urdf_file("/nonexistent/robot.urdf"), InputError); }

TEST_F(BadUrdf, UnknownParentLink) {
  expect_error(robot(link("a") + link("b"), revolute("nowhere", "b", kLimit)), "nowhere");
}

TEST_F(BadUrdf, JointWithoutLimits) { expect_error(robot(link("a") + link("b"), revolute("a", "b", "")), "limit"); }

// Two links joined by a revolute joint, the child with the given mass and inertia attributes.
std::string two_links(const std::string& mass, const std::string& inertia) {
  return "<robot name='r'><link name='a'/><link name='b'><inertial><mass value='" + mass + "'/><inertia " + inertia +
         "/></inertial></link><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>" +
         kLimit + "</joint></robot>";
}
const char* kUnitInertia = "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'";

TEST_F(BadUrdf, NonPositiveMass) {
  expect_error(two_links("0", kUnitInertia), "mass");
  expect_error(two_links("-2", kUnitInertia), "mass");
}

TEST_F(BadUrdf, NonPositiveInertia) {
  expect_error(two_links("1", "ixx='0' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'"), "positive definite");
  expect_error(two_links("1", "ixx='1' ixy='2' ixz='0' iyy='1' iyz='0' izz='1'"), "positive definite");
}

TEST_F(BadUrdf, MeshCollisionAndMalformedXml) {
  expect_error(robot(link("a") + link("b", std::string(kInertial) + "<collision><geometry><mesh filename='x.stl'/></geometry></collision>"),
                     revolute("a", "b", kLimit)),
               "mesh");
  expect_error("<robot name='r'><link name='a'>", "not a valid URDF");
}

}  // namespace
}  // namespace ritstar
