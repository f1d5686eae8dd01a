#pragma once
// A fixed-base kinematic tree built from a RobotModel: forward kinematics of the collision spheres
// (batched over configurations, structure-of-arrays) and the joint-space mass matrix M(q) by the
// composite-rigid-body algorithm (Featherstone, Rigid Body Dynamics Algorithms, Sec. 6.2), plus
// the bounds the inertia metric and the continuous collision check rely on.
//
// Links joined by fixed joints (and by joints the scene holds at a value) are merged into one
// rigid body; each remaining joint is one degree of freedom. Bodies are numbered in depth-first
// order from the root (children in joint-name order), so a body's parent has a smaller index;
// body 0 is the root body, which never moves. DOF i moves body i + 1.
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "geometry/urdf_model.hpp"
#include "kernels/simd_mass_diagonal.hpp"

namespace ritstar {

struct KinematicOptions {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();     // world pose of the root link
  std::vector<std::pair<std::string, double>> fixed_joints;   // joints held at a value
  std::vector<double> armature;  // reflected motor inertia per DOF, added to M_ii (empty: none)
  double margin = 0.0;           // added to every collision radius and box half-size (m)
  // A capsule becomes a chain of spheres whose radius exceeds the (margined) capsule radius by at
  // most this fraction; the spacing follows (see sphere_chain in the .cpp).
  double chain_tolerance = 0.1;
  // A mesh collision element becomes this many spheres (cover_mesh_with_spheres,
  // geometry/sphere_cover.hpp: every point of every triangle inside one; fewer only for a mesh
  // with fewer pieces), each radius plus the margin.
  int mesh_spheres = 32;
};

// A world-frame oriented box of a body that never moves.
struct StaticBox {
  int body = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world pose of the centre
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

class KinematicTree {
 public:
  // Throws InputError naming model.source for a fixed joint that does not exist, a value outside
  // the joint's limits, an armature of the wrong size or negative, a box on a moving body, or a
  // model without degrees of freedom.
  KinematicTree(const RobotModel& model, const KinematicOptions& options);

  int dof() const noexcept { return static_cast<int>(bodies_.size()) - 1; }
  int body_count() const noexcept { return static_cast<int>(bodies_.size()); }
  const std::vector<std::string>& joint_names() const noexcept { return joint_names_; }
  double lower(int i) const noexcept { return lower_[static_cast<std::size_t>(i)]; }
  double upper(int i) const noexcept { return upper_[static_cast<std::size_t>(i)]; }
  int parent_body(int b) const noexcept { return bodies_[static_cast<std::size_t>(b)].parent; }
  // The body a link belongs to (-1 for an unknown link), and the link's pose in the body frame.
  int body_of_link(int link) const noexcept { return link_body_[static_cast<std::size_t>(link)]; }
  const std::string& body_name(int b) const noexcept { return bodies_[static_cast<std::size_t>(b)].name; }
  const std::vector<double>& armature() const noexcept { return armature_; }
  // True when body a is an ancestor of body b (or a == b).
  bool is_ancestor(int a, int b) const noexcept;

  // Collision spheres, in body order.
  int sphere_count() const noexcept { return static_cast<int>(sphere_body_.size()); }
  int sphere_body(int s) const noexcept { return sphere_body_[static_cast<std::size_t>(s)]; }
  double sphere_radius(int s) const noexcept { return sphere_radius_[static_cast<std::size_t>(s)]; }
  // The collision element (link geometry) a sphere comes from: the spheres of one element overlap
  // their neighbours, so their union is connected.
  int sphere_group(int s) const noexcept { return sphere_group_[static_cast<std::size_t>(s)]; }
  int group_count() const noexcept { return group_count_; }
  const std::vector<StaticBox>& static_boxes() const noexcept { return static_boxes_; }
  // R_sj: |d c_s / d q_j| <= R_sj for every configuration (0 when joint j does not move sphere s),
  // from the triangle inequality along the chain; a bound on how far sphere s moves per unit q_j.
  double sphere_reach(int s, int j) const noexcept {
    return sphere_reach_[static_cast<std::size_t>(s) * static_cast<std::size_t>(dof()) + static_cast<std::size_t>(j)];
  }

  // DOF i's joint: its unit axis in the frame of body i + 1 (the body it moves, whose origin lies on
  // the axis) and whether it is prismatic.
  const Eigen::Vector3d& joint_axis(int i) const noexcept { return bodies_[static_cast<std::size_t>(i) + 1].axis; }
  bool joint_is_prismatic(int i) const noexcept {
    return bodies_[static_cast<std::size_t>(i) + 1].type == RobotJointType::kPrismatic;
  }

  // World poses of all bodies at q (dof values). rotations: 9 per body (row-major), positions: 3.
  void body_poses(const double* q, double* rotations, double* positions) const noexcept;
  // Sphere centres for `count` configurations q (count x dof, row-major), structure-of-arrays:
  // out[(axis * sphere_count() + s) * count + k] is coordinate `axis` of sphere s at
  // configuration k. No allocation.
  void sphere_centres(const double* q, std::size_t count, double* out) const noexcept;
  // The world pose of a link at q.
  Eigen::Isometry3d link_pose(const double* q, int link) const;

  // M(q), dof x dof row-major, armature included on the diagonal (CRBA in world coordinates).
  void mass_matrix(const double* q, double* out) const noexcept;
  // Only the diagonal of M(q) (armature included): the same recursion without the off-diagonal
  // walk.
  void mass_diagonal(const double* q, double* out) const noexcept;
  // mass_diagonal for `count` configurations q (count x dof, row-major) into out (count x dof,
  // row-major), bit for bit the same values: the recursion runs SIMD across the configurations
  // (kernels/simd_mass_diagonal.hpp), so L3's Gauss-Legendre nodes of an edge share one pass.
  // Trees with more than kernels::kMaxMassTreeBodies bodies take mass_diagonal one by one. No
  // allocation.
  void mass_diagonals(const double* q, std::size_t count, double* out) const noexcept;
  // The tree's constant data as the plain arrays of kernels::MassTree (valid while the tree lives).
  kernels::MassTree mass_tree() const noexcept;
  // M_ii depends only on the DOFs strictly below DOF i in the tree (a rotation of joint i or of
  // any joint above it moves the whole subtree rigidly about or along joint i's axis).
  const std::vector<int>& diagonal_support(int i) const noexcept { return support_[static_cast<std::size_t>(i)]; }
  // Constant bounds floor_i <= M_ii(q) <= ceiling_i for every q in the joint limits: the floor is
  // the armature plus joint i's own body about its axis (which q cannot change), the ceiling adds
  // the largest inertia every body below could present (lambda_max of its rotational inertia plus
  // m D^2 with D a chain-length bound of its COM's distance from the axis).
  double diagonal_floor(int i) const noexcept { return floor_[static_cast<std::size_t>(i)]; }
  double diagonal_ceiling(int i) const noexcept { return ceiling_[static_cast<std::size_t>(i)]; }
  // L_ij: |d M_ii / d q_j| <= L_ij everywhere (0 unless j is strictly below i); derived in the .cpp.
  double diagonal_lipschitz(int i, int j) const noexcept {
    return lipschitz_[static_cast<std::size_t>(i) * static_cast<std::size_t>(dof()) + static_cast<std::size_t>(j)];
  }

 private:
  struct Body {
    std::string name;  // the first link of the body
    int parent = -1;
    RobotJointType type = RobotJointType::kFixed;
    Eigen::Matrix3d tree_rotation = Eigen::Matrix3d::Identity();  // parent body frame -> joint frame
    Eigen::Vector3d tree_translation = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the body (= joint) frame
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();          // body frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the COM, body axes
  };

  struct Composite;
  void prepare(const double* q, Composite& st) const noexcept;
  void build(const RobotModel& model, const KinematicOptions& options);
  void build_bounds();

  std::vector<Body> bodies_;
  std::vector<int> link_body_;
  std::vector<Eigen::Isometry3d> link_in_body_;
  std::vector<std::string> joint_names_;
  std::vector<double> lower_, upper_, armature_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  // Spheres, structure-of-arrays: body, centre in the body frame, radius.
  std::vector<int> sphere_body_;
  std::vector<double> sphere_local_;  // 3 per sphere
  std::vector<double> sphere_radius_;
  std::vector<int> sphere_group_;
  int group_count_ = 0;
  std::vector<StaticBox> static_boxes_;
  std::vector<double> sphere_reach_;
  std::vector<std::vector<int>> support_;
  std::vector<double> floor_, ceiling_, lipschitz_;
  // The bodies' constant data for kernels::MassTree, structure-of-arrays (matrices row-major).
  struct MassArrays {
    std::vector<int> parent;
    std::vector<unsigned char> prismatic;
    double base_rotation[9] = {};
    double base_position[3] = {};
    std::vector<double> tree_rotation, tree_translation, axis, mass, com, inertia;
  };
  MassArrays mass_arrays_;
  void build_mass_arrays();
};

}  // namespace ritstar
