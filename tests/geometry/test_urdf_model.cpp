// URDF loading (geometry/urdf_model.hpp): the shipped robots, and bad models rejected with an
// InputError that names the file and the problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

TEST_F(BadUrdf, MissingMeshAndMalformedXml) {
  expect_error(robot(link("a") + link("b", std::string(kInertial) +
                                               "<collision><geometry><mesh filename='x.stl'/></geometry></collision>"),
                     revolute("a", "b", kLimit)),
               "bad.urdf: line 1: link b: collision mesh: ./x.stl: cannot open mesh file");
  expect_error("<robot name='r'><link name='a'>", "not a valid URDF");
  expect_error("<robot name='r'>\n<link name='a'/>\n<link name='b'>\n<joint name='j'\n</robot>\n",
               "bad.urdf: line 5: not a valid URDF");  // where TinyXML stops reading the joint tag
}

// ---------------------------------------------------------------- collision meshes

const std::string kMeshArm = std::string(RITSTAR_SOURCE_DIR) + "/experiments/examples/mesh_arm";

TEST(UrdfMeshes, LoadsStlColladaAndObjWithRelativeAndPackagePaths) {
  const RobotModel arm = load_urdf_file(kMeshArm + "/mesh_arm.urdf");
  const auto bounds = [&](const std::string& link) {
    const RobotCollision& c = arm.links[static_cast<std::size_t>(arm.link_index(link))].collisions.at(0);
    EXPECT_EQ(c.shape, RobotShape::kMesh) << link;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
    for (const auto& v : c.mesh.vertices)
      lo = lo.cwiseMin(Eigen::Vector3f(v[0], v[1], v[2])), hi = hi.cwiseMax(Eigen::Vector3f(v[0], v[1], v[2]));
    EXPECT_EQ(c.mesh.triangles.size(), 12u) << link;
    return std::make_pair(lo, hi);
  };
  // The STL by a relative path, in metres.
  EXPECT_NEAR(bounds("upper_arm").second.x(), 0.5f, 1e-6f);
  // The COLLADA file through package://mesh_arm (the folder above the URDF), written in millimetres
  // with <unit meter="0.001">: read in metres, in the file's own axes (its Z_UP is not turned).
  const auto forearm = bounds("forearm");
  EXPECT_NEAR(forearm.second.x(), 0.4f, 1e-6f);
  EXPECT_NEAR(forearm.second.z(), 0.03f, 1e-6f);
  EXPECT_NEAR(bounds("hand").second.x(), 0.06f, 1e-6f);
}

TEST(UrdfMeshes, PackageRootsFromOptionsAndEnvironment) {
  // A copy of the arm in a folder not named after the package: package://mesh_arm resolves only
  // through a root that holds a folder mesh_arm/.
  namespace fs = std::filesystem;
  const fs::path scratch = fs::temp_directory_path() / ("ritstar_urdf_roots_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "robot");
  fs::copy(kMeshArm + "/mesh_arm.urdf", scratch / "robot" / "arm.urdf");
  fs::copy(kMeshArm + "/meshes", scratch / "robot" / "meshes");
  const std::string urdf = (scratch / "robot" / "arm.urdf").string();
  try {
    load_urdf_file(urdf);
    ADD_FAILURE() << "package://mesh_arm resolved without a root";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh 'package://mesh_arm/meshes/forearm.dae' not found"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("link forearm"), std::string::npos) << e.what();
  }
  const std::string root = (fs::path(kMeshArm).parent_path()).string();  // holds mesh_arm/
  UrdfOptions options;
  options.package_paths = {"/nonexistent", root};
  EXPECT_EQ(load_urdf_file(urdf, options).links.size(), 4u);
  ::setenv("RITSTAR_PACKAGE_PATH", ("/nonexistent:" + root).c_str(), 1);
  EXPECT_EQ(load_urdf_file(urdf).links.size(), 4u);
  ::unsetenv("RITSTAR_PACKAGE_PATH");
  // A root that is the package folder itself.
  options.package_paths = {kMeshArm};
  EXPECT_EQ(load_urdf_file(urdf, options).links.size(), 4u);
  fs::remove_all(scratch);
}

TEST(UrdfMeshes, MalformedMeshesNameTheUrdfLineAndTheMeshFileAndLine) {
  namespace fs = std::filesystem;
  const fs::path scratch = fs::temp_directory_path() / ("ritstar_urdf_bad_mesh_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::ofstream(scratch / "bad.stl")
      << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 oops 0\n";
  std::ofstream(scratch / "bad.dae") << "<COLLADA><library_geometries><geometry";
  for (const auto& [mesh, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"bad.stl", "bad.stl: line 5: an ASCII STL vertex needs three numbers"},
           {"bad.dae", "bad.dae: cannot read the mesh: "},
           {"bad.ply", "unsupported mesh format"}}) {
    std::ofstream(scratch / "r.urdf")
        << "<robot name='r'>\n<link name='a'/>\n<link name='b'>\n<collision><geometry>\n<mesh filename='" << mesh
        << "'/>\n</geometry></collision></link>\n"
        << "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>" << kLimit
        << "</joint></robot>\n";
    if (mesh == "bad.ply") std::ofstream(scratch / "bad.ply") << "ply\n";
    try {
      load_urdf_file((scratch / "r.urdf").string());
      ADD_FAILURE() << mesh << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("r.urdf: line 5: link b: collision mesh: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  fs::remove_all(scratch);
}

TEST(UrdfMeshes, KinematicTreeCoversEachMeshWithTheConfiguredSphereCount) {
  const RobotModel arm = load_urdf_file(kMeshArm + "/mesh_arm.urdf");
  KinematicOptions options;
  options.mesh_spheres = 10;
  const KinematicTree tree(arm, options);
  EXPECT_EQ(tree.dof(), 2);
  // The base's sphere, and 10 per mesh (upper arm, forearm, hand).
  EXPECT_EQ(tree.sphere_count(), 1 + 3 * 10);
  options.mesh_spheres = 0;
  EXPECT_THROW(KinematicTree(arm, options), InputError);
}

}  // namespace
}  // namespace ritstar
