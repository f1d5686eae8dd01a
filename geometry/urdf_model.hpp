#pragma once
// A robot description read from URDF. The engine's only door to urdfdom (Debian's liburdfdom) is
// urdf_model.cpp: everything else sees these plain structures, so a user's own robot loads the same
// way as the shipped ones. What the loader supports is documented in experiments/README.md
// ("Robot section"): revolute, prismatic and fixed joints (continuous joints only when the scene
// fixes them, since the planner needs position bounds); spheres, cylinders (read as capsules, which
// contain them), boxes (on links that never move) and meshes (STL, OBJ, COLLADA; KinematicTree
// covers them with spheres, geometry/sphere_cover.hpp) as collision geometry.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace ritstar {

enum class RobotJointType { kFixed, kRevolute, kPrismatic, kContinuous };

struct RobotInertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, axes of the link frame
};

enum class RobotShape { kSphere, kCapsule, kBox, kMesh };

struct RobotCollision {
  RobotShape shape = RobotShape::kSphere;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  double radius = 0.0;  // sphere, capsule
  double length = 0.0;  // capsule: segment length along the origin's z axis (URDF cylinder convention)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full edge lengths
  TriangleMesh mesh;      // mesh: the triangles, scaled, in the origin's frame
  std::string mesh_file;  // mesh: the file it was read from (resolved), for messages
};

struct RobotLink {
  std::string name;
  bool has_inertial = false;
  RobotInertial inertial;
  std::vector<RobotCollision> collisions;
  int parent_joint = -1;  // index into RobotModel::joints, -1 for the root
};

struct RobotJoint {
  std::string name;
  RobotJointType type = RobotJointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();            // unit, in the joint frame
  bool has_limits = false;
  double lower = 0.0;
  double upper = 0.0;
};

struct RobotModel {
  std::string name;
  std::string source;  // the file it came from, for messages
  std::vector<RobotLink> links;
  std::vector<RobotJoint> joints;
  int root_link = -1;

  // Index by name, or -1.
  int link_index(const std::string& name) const noexcept;
  int joint_index(const std::string& name) const noexcept;
};

// Where a collision <mesh filename="..."> is found (documented in experiments/README.md, "What the
// URDF loader supports"):
//   - `package://NAME/REST`: in order, for each root of package_paths, then of the
//     colon-separated $RITSTAR_PACKAGE_PATH, then of $ROS_PACKAGE_PATH: ROOT/NAME/REST, or ROOT/REST
//     when ROOT's own folder is named NAME; then the URDF's folder and its ancestors: DIR/REST for
//     the nearest DIR named NAME. The first file that exists is taken.
//   - `file:///absolute/path`, an absolute path: as written.
//   - a relative path: relative to base_directory (the URDF's folder).
struct UrdfOptions {
  std::vector<std::string> package_paths;
  std::string base_directory = ".";  // load_urdf_file sets it to the URDF's folder
};

// Reads a URDF file. Throws InputError naming the file for a missing or unreadable file, malformed
// XML or URDF (urdfdom's own message is passed on: an unknown parent link, a revolute or prismatic
// joint without <limit>, ...), a limit with lower > upper, a non-positive or non-finite mass, an
// inertia tensor that is not symmetric positive definite, a non-positive geometry size, a collision
// mesh that is not found (the places tried are listed) or cannot be read (the mesh loader's message,
// with the mesh file and line), or a zero or non-finite mesh scale; a mesh's message also names the
// URDF line of its filename.
RobotModel load_urdf_file(const std::string& path, const UrdfOptions& options = {});
// The same for URDF text; source names it in messages.
RobotModel parse_urdf_string(const std::string& xml, const std::string& source, const UrdfOptions& options = {});

}  // namespace ritstar
