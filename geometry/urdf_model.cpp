#include "geometry/urdf_model.hpp"

#include <Eigen/Dense>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/model/error.hpp"

namespace ritstar {

int RobotModel::link_index(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::joint_index(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

// urdfdom reports its errors through console_bridge; we keep them to put in the InputError instead
// of letting them reach stderr.
class CollectingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

bool finite_pose(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

// What mesh resolution needs beside the collision element: the URDF text (for line numbers) and
// the search paths.
struct MeshContext {
  const std::string& xml;
  const UrdfOptions& options;
};

std::vector<std::string> split_path_list(const char* list) {
  std::vector<std::string> out;
  if (list == nullptr) return out;
  std::string item;
  for (const char* p = list;; ++p) {
    if (*p == ':' || *p == '\0') {
      if (!item.empty()) out.push_back(item);
      item.clear();
      if (*p == '\0') break;
    } else {
      item += *p;
    }
  }
  return out;
}

// "line N" of the first `filename="uri"` (or single-quoted) in the URDF text, or "" when absent.
std::string line_of_filename(const std::string& xml, const std::string& uri) {
  for (const std::string& attribute : {"filename=\"" + uri + "\"", "filename='" + uri + "'"}) {
    const auto at = xml.find(attribute);
    if (at != std::string::npos)
      return "line " + std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }
  return "";
}

// The mesh file a URDF filename names (the rules are in urdf_model.hpp); throws with the places tried.
std::string resolve_mesh_file(const std::string& uri, const UrdfOptions& options, const std::string& where) {
  namespace fs = std::filesystem;
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(file_scheme, 0) == 0) return uri.substr(file_scheme.size());
  if (uri.rfind(package_scheme, 0) != 0) {
    const fs::path p(uri);
    return p.is_absolute() ? p.string() : (fs::path(options.base_directory) / p).string();
  }
  const std::string rest = uri.substr(package_scheme.size());
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0)
    throw InputError(where, "mesh '" + uri + "': expected package://<package>/<path>");
  const std::string package = rest.substr(0, slash), inside = rest.substr(slash + 1);
  std::vector<std::string> roots = options.package_paths;
  for (const char* variable : {"RITSTAR_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
    for (const std::string& root : split_path_list(std::getenv(variable))) roots.push_back(root);
  std::vector<fs::path> candidates;
  for (const std::string& root : roots) {
    candidates.push_back(fs::path(root) / package / inside);
    if (fs::path(root).filename() == package) candidates.push_back(fs::path(root) / inside);
  }
  std::error_code ec;
  for (fs::path dir = fs::absolute(options.base_directory, ec); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package) candidates.push_back(dir / inside);
    if (dir == dir.parent_path()) break;
  }
  std::string tried;
  for (const fs::path& candidate : candidates) {
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw InputError(where, "mesh '" + uri + "' not found (tried: " + (tried.empty() ? "no place" : tried) +
                              "; package roots come from the scene's robot.package_paths, $RITSTAR_PACKAGE_PATH "
                              "and $ROS_PACKAGE_PATH, and a folder named '" +
                              package + "' above the URDF)");
}

RobotCollision convert_collision(const urdf::Collision& c, const std::string& source, const std::string& link,
                                 const MeshContext& context) {
  const std::string where = source + ": link " + link;
  if (!c.geometry) throw InputError(where, "a <collision> without <geometry>");
  RobotCollision out;
  out.origin = to_isometry(c.origin);
  if (!finite_pose(out.origin)) throw InputError(where, "non-finite collision origin");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      out.shape = RobotShape::kSphere;
      out.radius = s.radius;
      if (!(s.radius > 0.0) || !std::isfinite(s.radius)) throw InputError(where, "sphere radius must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      // Read as the capsule around it (same axis, radius and length, hemispherical caps): a
      // conservative bound of the cylinder that sphere chains cover tightly.
      const auto& s = static_cast<const urdf::Cylinder&>(*c.geometry);
      out.shape = RobotShape::kCapsule;
      out.radius = s.radius;
      out.length = s.length;
      if (!(s.radius > 0.0) || !std::isfinite(s.radius) || !(s.length >= 0.0) || !std::isfinite(s.length))
        throw InputError(where, "cylinder radius must be positive and length non-negative");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& s = static_cast<const urdf::Box&>(*c.geometry);
      out.shape = RobotShape::kBox;
      out.size = Eigen::Vector3d(s.dim.x, s.dim.y, s.dim.z);
      if (!(out.size.minCoeff() > 0.0) || !out.size.allFinite()) throw InputError(where, "box sizes must be positive");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      const std::string line = line_of_filename(context.xml, m.filename);
      const std::string mesh_where = source + (line.empty() ? "" : ": " + line) + ": link " + link;
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      if (!scale.allFinite() || !(scale.cwiseAbs().minCoeff() > 0.0))
        throw InputError(mesh_where, "mesh scale must be finite and non-zero");
      out.shape = RobotShape::kMesh;
      out.mesh_file = resolve_mesh_file(m.filename, context.options, mesh_where);
      try {
        out.mesh = load_mesh(out.mesh_file);
      } catch (const InputError& e) {
        throw InputError(mesh_where, std::string("collision mesh: ") + e.what());
      }
      for (auto& v : out.mesh.vertices)
        for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(scale[k] * v[k]);
      break;
    }
  }
  return out;
}

RobotModel convert(const urdf::ModelInterface& model, const std::string& source, const MeshContext& context) {
  RobotModel out;
  out.name = model.getName();
  out.source = source;
  // Links and joints in name order (urdfdom keeps them in maps), so indices are deterministic.
  std::map<std::string, int> link_ids;
  for (const auto& [name, link] : model.links_) {
    link_ids[name] = static_cast<int>(out.links.size());
    RobotLink l;
    l.name = name;
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      const std::string where = source + ": link " + name;
      if (!(in.mass > 0.0) || !std::isfinite(in.mass))
        throw InputError(where, "mass must be positive and finite, got " + std::to_string(in.mass));
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!inertia.allFinite()) throw InputError(where, "non-finite inertia");
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
      if (!(eig.eigenvalues().minCoeff() > 0.0))
        throw InputError(where, "the inertia tensor must be positive definite (its smallest eigenvalue is " +
                                    std::to_string(eig.eigenvalues().minCoeff()) + ")");
      const Eigen::Isometry3d frame = to_isometry(in.origin);
      if (!finite_pose(frame)) throw InputError(where, "non-finite inertial origin");
      l.has_inertial = true;
      l.inertial.mass = in.mass;
      l.inertial.com = frame.translation();
      l.inertial.inertia = frame.linear() * inertia * frame.linear().transpose();
    }
    for (const auto& c : link->collision_array)
      if (c) l.collisions.push_back(convert_collision(*c, source, name, context));
    if (link->collision_array.empty() && link->collision)
      l.collisions.push_back(convert_collision(*link->collision, source, name, context));
    out.links.push_back(std::move(l));
  }
  for (const auto& [name, joint] : model.joints_) {
    const std::string where = source + ": joint " + name;
    RobotJoint j;
    j.name = name;
    const auto parent = link_ids.find(joint->parent_link_name);
    const auto child = link_ids.find(joint->child_link_name);
    if (parent == link_ids.end()) throw InputError(where, "unknown parent link '" + joint->parent_link_name + "'");
    if (child == link_ids.end()) throw InputError(where, "unknown child link '" + joint->child_link_name + "'");
    j.parent_link = parent->second;
    j.child_link = child->second;
    j.origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (!finite_pose(j.origin)) throw InputError(where, "non-finite origin");
    switch (joint->type) {
      case urdf::Joint::FIXED: j.type = RobotJointType::kFixed; break;
      case urdf::Joint::REVOLUTE: j.type = RobotJointType::kRevolute; break;
      case urdf::Joint::PRISMATIC: j.type = RobotJointType::kPrismatic; break;
      case urdf::Joint::CONTINUOUS: j.type = RobotJointType::kContinuous; break;
      default: throw InputError(where, "unsupported joint type (supported: revolute, prismatic, continuous, fixed)");
    }
    if (joint->mimic && j.type != RobotJointType::kFixed)
      throw InputError(where, "mimic joints are not supported: fix the joint in the scene's robot.fixed_joints");
    if (j.type != RobotJointType::kFixed) {
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!axis.allFinite() || !(axis.norm() > 1e-9)) throw InputError(where, "the axis must be a non-zero vector");
      j.axis = axis.normalized();
    }
    if (joint->limits && (j.type == RobotJointType::kRevolute || j.type == RobotJointType::kPrismatic)) {
      j.has_limits = true;
      j.lower = joint->limits->lower;
      j.upper = joint->limits->upper;
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.upper >= j.lower))
        throw InputError(where, "limits need finite lower <= upper");
    } else if (j.type == RobotJointType::kRevolute || j.type == RobotJointType::kPrismatic) {
      throw InputError(where, "a revolute or prismatic joint needs <limit lower=... upper=...>");
    }
    out.joints.push_back(std::move(j));
  }
  for (std::size_t i = 0; i < out.joints.size(); ++i) {
    RobotLink& child = out.links[static_cast<std::size_t>(out.joints[i].child_link)];
    if (child.parent_joint >= 0) throw InputError(source + ": link " + child.name, "has two parent joints");
    child.parent_joint = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < out.links.size(); ++i) {
    if (out.links[i].parent_joint >= 0) continue;
    if (out.root_link >= 0) throw InputError(source, "more than one root link ('" + out.links[static_cast<std::size_t>(out.root_link)].name + "' and '" + out.links[i].name + "')");
    out.root_link = static_cast<int>(i);
  }
  if (out.root_link < 0) throw InputError(source, "no root link (the joints form a cycle)");
  return out;
}

}  // namespace

RobotModel parse_urdf_string(const std::string& xml, const std::string& source, const UrdfOptions& options) {
  // console_bridge's handler is process-wide: serialise parses that swap it.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CollectingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    handler.messages += (handler.messages.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::useOutputHandler(previous);
  if (!model) {
    // urdfdom does not say where malformed XML breaks; TinyXML (its parser) does.
    TiXmlDocument document;
    document.Parse(xml.c_str());
    const std::string where =
        document.Error() && document.ErrorRow() > 0 ? source + ": line " + std::to_string(document.ErrorRow()) : source;
    throw InputError(where, "not a valid URDF" + (handler.messages.empty() ? std::string() : ": " + handler.messages));
  }
  return convert(*model, source, MeshContext{xml, options});
}

RobotModel load_urdf_file(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path);
  if (!in || std::filesystem::is_directory(path)) throw InputError(path, "cannot read the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  UrdfOptions with_folder = options;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  with_folder.base_directory = (folder.empty() ? std::filesystem::path(".") : folder).string();
  return parse_urdf_string(text.str(), path, with_folder);
}

}  // namespace ritstar
