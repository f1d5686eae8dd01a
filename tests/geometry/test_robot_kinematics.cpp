// Forward kinematics and the CRBA mass matrix (geometry/robot_kinematics.hpp), the latter against
// orocos KDL (a test-only dependency) on chains built from the same URDF models.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model/error.hpp"
#include "core/model/rng.hpp"
#include "geometry/robot_kinematics.hpp"
#include "geometry/urdf_model.hpp"
#include "kernels/simd_mass_diagonal.hpp"
#include "tests/support/robot_models.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// ---------------------------------------------------------------- collision spheres

// One revolute arm whose link is a cylinder of the given radius and length (URDF text).
std::string one_cylinder_arm(const std::string& radius, const std::string& length) {
  const std::string cylinder = "<cylinder radius='" + radius + "' length='" + length + "'/>";
  return "<robot name='one_arm'><link name='base'/><link name='arm'>"
         "<inertial><mass value='1'/><inertia ixx='0.1' ixy='0' ixz='0' iyy='0.1' iyz='0' izz='0.1'/></inertial>"
         "<collision><geometry>" +
         cylinder +
         "</geometry></collision></link><joint name='shoulder' type='revolute'><parent link='base'/>"
         "<child link='arm'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
}

// Found by tests/fuzz/fuzz_urdf (regression inputs in tests/fuzz/corpus/urdf/): the sphere count of
// a capsule's chain overflowed an int, or was hundreds of millions (a hang, then std::bad_alloc).
TEST(Kinematics, ACylinderNeedingTooLongASphereChainIsRefused) {
  for (const auto& [radius, length] : {std::pair<std::string, std::string>{"0.0734", "5e7"}, {"1e-300", "1e300"}}) {
    const RobotModel model = parse_urdf_string(one_cylinder_arm(radius, length), "arm.urdf");
    try {
      const KinematicTree tree(model, KinematicOptions{});
      ADD_FAILURE() << "a " << length << " m cylinder was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.input(), "arm.urdf: link arm");
      EXPECT_NE(e.problem().find("more than 1000"), std::string::npos) << e.problem();
    }
  }
  // A long thin rod that fits: 1 m of radius 1 cm.
  const KinematicTree rod(parse_urdf_string(one_cylinder_arm("0.01", "1"), "arm.urdf"), KinematicOptions{});
  EXPECT_GT(rod.sphere_count(), 100);
  EXPECT_LE(rod.sphere_count(), 1000);
}

// ---------------------------------------------------------------- forward kinematics

// The UR10e's DH parameters (d1 = 0.1807, a2 = -0.6127, a3 = -0.57155, d4 = 0.17415, d5 = 0.11985,
// d6 = 0.11655) put tool0 at (a2 + a3, -(d4 + d6), d1 - d5) in the DH base frame at q = 0, and
// base_link is that frame turned by pi about z.
TEST(Kinematics, Ur10eToolAtHandComputedPoses) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  KinematicOptions o;
  o.base.translation() = Eigen::Vector3d(0.1, -0.2, 0.75);
  const KinematicTree tree(ur, o);
  const int tool = ur.link_index("tool0");
  std::vector<double> q(6, 0.0);
  const Eigen::Vector3d p0 = tree.link_pose(q.data(), tool).translation();
  EXPECT_NEAR(p0.x(), 0.1 + 1.18425, 1e-9);
  EXPECT_NEAR(p0.y(), -0.2 + 0.2907, 1e-9);
  EXPECT_NEAR(p0.z(), 0.75 + 0.06085, 1e-9);
  // Panning by pi/2 turns that point about the base's z axis.
  q[0] = M_PI / 2;
  const Eigen::Vector3d p1 = tree.link_pose(q.data(), tool).translation();
  EXPECT_NEAR(p1.x(), 0.1 - 0.2907, 1e-9);
  EXPECT_NEAR(p1.y(), -0.2 + 1.18425, 1e-9);
  EXPECT_NEAR(p1.z(), 0.75 + 0.06085, 1e-9);
  // Shoulder lift -pi/2 turns the stretched arm up about the shoulder axis: the arm's length
  // -(a2 + a3) is added to d1, and the wrist's d5 offset, pointing down at q = 0, turns to -x of
  // the DH frame (+x of base_link).
  q = {0, -M_PI / 2, 0, 0, 0, 0};
  const Eigen::Vector3d p2 = tree.link_pose(q.data(), tool).translation();
  EXPECT_NEAR(p2.x(), 0.1 + 0.11985, 1e-9);
  EXPECT_NEAR(p2.y(), -0.2 + 0.2907, 1e-9);
  EXPECT_NEAR(p2.z(), 0.75 + 0.1807 + 1.18425, 1e-9);
}

TEST(Kinematics, TiagoShoulderFromBaseAndFixedTorso) {
  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  const KinematicTree tree(tiago, tiago_options());
  RandomStream rng(3, StreamId::kTesting);
  const auto q = random_configuration(tree, rng);
  // base (0.9, 0, 0) turned by pi; torso_lift_link at (-0.0245, 0, 0.0762 + 0.215 + 0.5545 + 0.175)
  // in the robot frame; arm_left_1_joint at (0.08976, 0.15918, -0.092008) from it.
  const Eigen::Vector3d p = tree.link_pose(q.data(), tiago.link_index("arm_left_1_link")).translation();
  EXPECT_NEAR(p.x(), 0.9 - (-0.0245 + 0.08976), 1e-9);
  EXPECT_NEAR(p.y(), -0.15918, 1e-9);
  EXPECT_NEAR(p.z(), 0.0762 + 0.215 + 0.5545 + 0.175 - 0.092008, 1e-9);
  // Wrist flange 0.017 m along arm_left_7's z axis.
  const Eigen::Isometry3d seven = tree.link_pose(q.data(), tiago.link_index("arm_left_7_link"));
  const Eigen::Isometry3d tool = tree.link_pose(q.data(), tiago.link_index("arm_left_tool_link"));
  EXPECT_LT((tool.translation() - (seven * Eigen::Vector3d(0, 0, 0.017))).norm(), 1e-12);
}

TEST(Kinematics, SphereCentresBatchedEqualSingleAndLinkFrames) {
  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  const KinematicTree tree(tiago, tiago_options());
  RandomStream rng(4, StreamId::kTesting);
  const int n = 5, d = tree.dof();
  const std::size_t s_count = static_cast<std::size_t>(tree.sphere_count());
  std::vector<double> qs;
  for (int k = 0; k < n; ++k) {
    const auto q = random_configuration(tree, rng);
    qs.insert(qs.end(), q.begin(), q.end());
  }
  std::vector<double> batch(3 * s_count * n), single(3 * s_count);
  tree.sphere_centres(qs.data(), n, batch.data());
  for (int k = 0; k < n; ++k) {
    tree.sphere_centres(qs.data() + k * d, 1, single.data());
    for (std::size_t s = 0; s < s_count; ++s)
      for (int a = 0; a < 3; ++a)
        EXPECT_EQ(batch[(a * s_count + s) * n + static_cast<std::size_t>(k)], single[a * s_count + s]);
  }
  // Each arm link's capsule is covered: the sphere chain's end centres are the capsule's ends.
  std::vector<double> q(qs.begin(), qs.begin() + d);
  tree.sphere_centres(q.data(), 1, single.data());
  const int link = tiago.link_index("arm_left_3_link");
  const Eigen::Isometry3d pose = tree.link_pose(q.data(), link);
  const Eigen::Vector3d a = pose * Eigen::Vector3d(0, 0, 0.0190), b = pose * Eigen::Vector3d(0.0204, 0.0054, 0.1624);
  double best_a = 1e9, best_b = 1e9;
  for (std::size_t s = 0; s < s_count; ++s) {
    if (tree.sphere_body(static_cast<int>(s)) != tree.body_of_link(link)) continue;
    const Eigen::Vector3d c(single[s], single[s_count + s], single[2 * s_count + s]);
    best_a = std::min(best_a, (c - a).norm());
    best_b = std::min(best_b, (c - b).norm());
  }
  EXPECT_LT(best_a, 1e-6);
  EXPECT_LT(best_b, 1e-6);
}

TEST(Kinematics, SphereReachBoundsTheSphereSpeed) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  const KinematicTree tree(ur, {});
  RandomStream rng(5, StreamId::kTesting);
  const std::size_t s_count = static_cast<std::size_t>(tree.sphere_count());
  std::vector<double> c0(3 * s_count), c1(3 * s_count);
  for (int trial = 0; trial < 50; ++trial) {
    auto q = random_configuration(tree, rng);
    tree.sphere_centres(q.data(), 1, c0.data());
    for (int j = 0; j < tree.dof(); ++j) {
      const double h = 1e-6;
      q[static_cast<std::size_t>(j)] += h;
      tree.sphere_centres(q.data(), 1, c1.data());
      q[static_cast<std::size_t>(j)] -= h;
      for (std::size_t s = 0; s < s_count; ++s) {
        const double speed = std::sqrt(std::pow(c1[s] - c0[s], 2) + std::pow(c1[s_count + s] - c0[s_count + s], 2) +
                                       std::pow(c1[2 * s_count + s] - c0[2 * s_count + s], 2)) / h;
        EXPECT_LE(speed, tree.sphere_reach(static_cast<int>(s), j) * (1 + 1e-6) + 1e-6);
      }
    }
  }
}

// The certified collision check's displacement bound (ManipulatorChecker::check_advancing): along a
// straight joint motion a -> b, sphere s travels at most V_s = sum_j R_sj |b_j - a_j|. Checked on
// random finite motions of the UR10e and of the Tiago Pro with its prismatic torso free (15 DOF):
// the length of the sampled centre path (which bounds every displacement between two of its
// states, and is itself bounded by the true path length) never exceeds V_s, nor the
// state-dependent V0 t + V1 t^2 / 2 from a.
TEST(Kinematics, SphereDisplacementBoundHoldsOnRandomMotions) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  // The torso free carries the head, whose boxes the tree refuses on a moving link: drop them.
  RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  for (RobotLink& link : tiago.links)
    std::erase_if(link.collisions, [](const RobotCollision& c) { return c.shape == RobotShape::kBox; });
  KinematicOptions torso_free = tiago_options();
  torso_free.fixed_joints.clear();
  const KinematicTree ur_tree(ur, {}), tiago_tree(tiago, torso_free);
  ASSERT_EQ(tiago_tree.dof(), 15);
  RandomStream rng(17, StreamId::kTesting);
  for (const KinematicTree* tree : {&ur_tree, &tiago_tree}) {
    const int d = tree->dof();
    const std::size_t s_count = static_cast<std::size_t>(tree->sphere_count());
    constexpr int kSamples = 200;
    std::vector<double> c0(3 * s_count), c1(3 * s_count), q(static_cast<std::size_t>(d));
    double tightest = 0.0;  // the largest ratio of travelled length to bound seen
    for (int trial = 0; trial < 40; ++trial) {
      const auto a = random_configuration(*tree, rng);
      // Short and long motions alike (a random state in the limits is far from a).
      auto b = random_configuration(*tree, rng);
      const double shrink = trial % 2 == 0 ? 1.0 : 0.05;
      for (int i = 0; i < d; ++i)
        b[static_cast<std::size_t>(i)] =
            a[static_cast<std::size_t>(i)] + shrink * (b[static_cast<std::size_t>(i)] - a[static_cast<std::size_t>(i)]);
      std::vector<double> bound(s_count, 0.0), travelled(s_count, 0.0);
      for (std::size_t s = 0; s < s_count; ++s)
        for (int j = 0; j < d; ++j)
          bound[s] += tree->sphere_reach(static_cast<int>(s), j) *
                      std::abs(b[static_cast<std::size_t>(j)] - a[static_cast<std::size_t>(j)]);
      // The state-dependent form: speed at most V0 + V1 t from a (rho_sj: distance of the centre from
      // joint j's axis at a; W_sj: the reach of the joints strictly below j).
      std::vector<double> rotations(9 * static_cast<std::size_t>(tree->body_count())),
          positions(3 * static_cast<std::size_t>(tree->body_count()));
      tree->body_poses(a.data(), rotations.data(), positions.data());
      tree->sphere_centres(a.data(), 1, c0.data());
      std::vector<double> v0(s_count, 0.0), v1(s_count, 0.0);
      for (std::size_t s = 0; s < s_count; ++s) {
        const Eigen::Vector3d centre(c0[s], c0[s_count + s], c0[2 * s_count + s]);
        for (int j = 0; j < d; ++j) {
          const double dq = std::abs(b[static_cast<std::size_t>(j)] - a[static_cast<std::size_t>(j)]);
          if (tree->sphere_reach(static_cast<int>(s), j) == 0.0) continue;
          if (tree->joint_is_prismatic(j)) {
            v0[s] += dq;
            continue;
          }
          const std::size_t body = static_cast<std::size_t>(j) + 1;
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(rotations.data() + 9 * body);
          const Eigen::Map<const Eigen::Vector3d> origin(positions.data() + 3 * body);
          v0[s] += dq * (rotation * tree->joint_axis(j)).cross(centre - origin).norm();
          double w = 0.0;
          for (int i = 0; i < d; ++i)
            if (i != j && tree->is_ancestor(j + 1, i + 1))
              w += tree->sphere_reach(static_cast<int>(s), i) *
                   std::abs(b[static_cast<std::size_t>(i)] - a[static_cast<std::size_t>(i)]);
          v1[s] += dq * w;
        }
      }
      const std::vector<double> start = c0;
      for (int k = 1; k <= kSamples; ++k) {
        const double t = static_cast<double>(k) / kSamples;
        for (int i = 0; i < d; ++i)
          q[static_cast<std::size_t>(i)] =
              a[static_cast<std::size_t>(i)] + t * (b[static_cast<std::size_t>(i)] - a[static_cast<std::size_t>(i)]);
        tree->sphere_centres(q.data(), 1, c1.data());
        for (std::size_t s = 0; s < s_count; ++s) {
          const auto gap = [&](const std::vector<double>& u, const std::vector<double>& v) {
            return std::sqrt(std::pow(u[s] - v[s], 2) + std::pow(u[s_count + s] - v[s_count + s], 2) +
                             std::pow(u[2 * s_count + s] - v[2 * s_count + s], 2));
          };
          travelled[s] += gap(c1, c0);
          // Over the first fraction t of the motion, at most t V_s.
          EXPECT_LE(gap(c1, start), t * bound[s] * (1 + 1e-12) + 1e-12);
          EXPECT_LE(travelled[s], (v0[s] * t + 0.5 * v1[s] * t * t) * (1 + 1e-12) + 1e-12);
        }
        std::swap(c0, c1);
      }
      for (std::size_t s = 0; s < s_count; ++s) {
        EXPECT_LE(travelled[s], bound[s] * (1 + 1e-12) + 1e-12) << "sphere " << s << ", trial " << trial;
        if (bound[s] > 0.0) tightest = std::max(tightest, travelled[s] / bound[s]);
      }
    }
    // Not vacuous: some sphere's path comes within a factor of a few of its bound.
    EXPECT_GT(tightest, 0.2);
  }
}

// ---------------------------------------------------------------- dynamics

// A KDL chain from root_link to tip_link of our model: each URDF joint becomes a segment whose
// joint sits at the joint origin with the axis in the parent frame, tip frame = the joint origin,
// and the child link's inertia in the child frame (the construction of ROS's kdl_parser). Joints
// the tree holds fixed become fixed segments at their value.
KDL::Chain kdl_chain(const RobotModel& model, const std::string& root, const std::string& tip,
                     const std::vector<std::pair<std::string, double>>& held = {}) {
  std::vector<int> joints;
  for (int link = model.link_index(tip); link != model.link_index(root);) {
    const int j = model.links[static_cast<std::size_t>(link)].parent_joint;
    joints.insert(joints.begin(), j);
    link = model.joints[static_cast<std::size_t>(j)].parent_link;
  }
  KDL::Chain chain;
  for (int j : joints) {
    const RobotJoint& joint = model.joints[static_cast<std::size_t>(j)];
    Eigen::Isometry3d origin = joint.origin;
    bool fixed = joint.type == RobotJointType::kFixed;
    for (const auto& [name, value] : held) {
      if (name != joint.name) continue;
      fixed = true;
      if (joint.type == RobotJointType::kPrismatic) origin.translation() += origin.linear() * joint.axis * value;
      else origin.linear() = origin.linear() * Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
    }
    KDL::Frame f;
    for (int r = 0; r < 3; ++r) {
      f.p(r) = origin.translation()[r];
      for (int c = 0; c < 3; ++c) f.M(r, c) = origin.linear()(r, c);
    }
    const Eigen::Vector3d axis = joint.origin.linear() * joint.axis;
    KDL::Joint kj(joint.name + "_fixed", KDL::Joint::Fixed);
    if (!fixed)
      kj = KDL::Joint(joint.name, f.p, KDL::Vector(axis.x(), axis.y(), axis.z()),
                      joint.type == RobotJointType::kPrismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    const RobotLink& child = model.links[static_cast<std::size_t>(joint.child_link)];
    KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();
    if (child.has_inertial) {
      const Eigen::Matrix3d& i = child.inertial.inertia;
      inertia = KDL::RigidBodyInertia(child.inertial.mass, KDL::Vector(child.inertial.com.x(), child.inertial.com.y(), child.inertial.com.z()),
                                      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
    }
    chain.addSegment(KDL::Segment(child.name, kj, f, inertia));
  }
  return chain;
}

MatrixX kdl_mass(const KDL::Chain& chain, const std::vector<double>& q) {
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray jq(chain.getNrOfJoints());
  for (unsigned i = 0; i < chain.getNrOfJoints(); ++i) jq(i) = q[i];
  KDL::JntSpaceInertiaMatrix h(chain.getNrOfJoints());
  dyn.JntToMass(jq, h);
  return h.data;
}

TEST(Dynamics, Ur10eMassMatrixEqualsKdl) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  const KinematicTree tree(ur, {});
  const KDL::Chain chain = kdl_chain(ur, "base_link", "robotiq_85_base_link");
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  RandomStream rng(6, StreamId::kTesting);
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = random_configuration(tree, rng);
    const MatrixX ours = our_mass(tree, q.data());
    const MatrixX kdl = kdl_mass(chain, q);
    EXPECT_LT((ours - kdl).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    EXPECT_LT((ours - ours.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(Eigen::LLT<MatrixX>(ours).info(), Eigen::Success);
  }
}

TEST(Dynamics, TiagoMassMatrixIsBlockDiagonalAndEqualsKdlPerArm) {
  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  const KinematicTree tree(tiago, tiago_options());
  const KDL::Chain left = kdl_chain(tiago, "torso_lift_link", "gripper_left_grasping_link");
  const KDL::Chain right = kdl_chain(tiago, "torso_lift_link", "gripper_right_grasping_link");
  ASSERT_EQ(left.getNrOfJoints(), 7u);
  RandomStream rng(7, StreamId::kTesting);
  for (int trial = 0; trial < 30; ++trial) {
    const auto q = random_configuration(tree, rng);
    const MatrixX ours = our_mass(tree, q.data());
    EXPECT_EQ(ours.block(0, 7, 7, 7).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(ours.block(7, 0, 7, 7).cwiseAbs().maxCoeff(), 0.0);
    const MatrixX kl = kdl_mass(left, std::vector<double>(q.begin(), q.begin() + 7));
    const MatrixX kr = kdl_mass(right, std::vector<double>(q.begin() + 7, q.end()));
    EXPECT_LT((ours.block(0, 0, 7, 7) - kl).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((ours.block(7, 7, 7, 7) - kr).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_EQ(Eigen::LLT<MatrixX>(ours).info(), Eigen::Success);
  }
}

TEST(Dynamics, ArmatureAddsToTheDiagonalAndDiagonalRecursionAgrees) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  KinematicOptions o;
  o.armature = {1.0, 2.0, 3.0, 0.5, 0.25, 0.125};
  const KinematicTree plain(ur, {}), armed(ur, o);
  RandomStream rng(8, StreamId::kTesting);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = random_configuration(plain, rng);
    const MatrixX diff = our_mass(armed, q.data()) - our_mass(plain, q.data());
    EXPECT_LT((diff - VectorX::Map(o.armature.data(), 6).asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff(), 1e-12);
    std::vector<double> diagonal(6);
    armed.mass_diagonal(q.data(), diagonal.data());
    const MatrixX m = our_mass(armed, q.data());
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(diagonal[static_cast<std::size_t>(i)], m(i, i), 1e-12);
  }
}

// ---------------------------------------------------------------- batched diagonal

std::vector<double> random_configurations(const KinematicTree& tree, std::size_t count, std::uint64_t seed) {
  RandomStream rng(seed, StreamId::kTesting);
  std::vector<double> q;
  for (std::size_t k = 0; k < count; ++k) {
    const auto one = random_configuration(tree, rng);
    q.insert(q.end(), one.begin(), one.end());
  }
  return q;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// The scalar reference of the SIMD kernel (kernels::scalar::mass_diagonals, explicit arithmetic in
// Eigen's order) and KinematicTree::mass_diagonals on every compiled target give mass_diagonal's
// Eigen values bit for bit, on batch sizes that are not multiples of any vector width.
void expect_batched_diagonal_is_mass_diagonal(const KinematicTree& tree, std::uint64_t seed) {
  const std::size_t d = static_cast<std::size_t>(tree.dof());
  constexpr std::size_t kCount = 1001;
  const std::vector<double> q = random_configurations(tree, kCount, seed);
  std::vector<double> reference(kCount * d);
  for (std::size_t k = 0; k < kCount; ++k) tree.mass_diagonal(q.data() + k * d, reference.data() + k * d);

  std::vector<double> q_soa(kCount * d), scalar_soa(kCount * d);
  for (std::size_t k = 0; k < kCount; ++k)
    for (std::size_t j = 0; j < d; ++j) q_soa[j * kCount + k] = q[k * d + j];
  kernels::scalar::mass_diagonals(tree.mass_tree(), q_soa.data(), kCount, kCount, scalar_soa.data(), kCount);
  for (std::size_t k = 0; k < kCount; ++k)
    for (std::size_t j = 0; j < d; ++j)
      ASSERT_TRUE(same_bits(scalar_soa[j * kCount + k], reference[k * d + j]))
          << "scalar reference, configuration " << k << " M_" << j << j << ": " << scalar_soa[j * kCount + k] << " vs "
          << reference[k * d + j];

  for_each_target([&] {
    for (const std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{10}, std::size_t{17}, kCount}) {
      std::vector<double> out(count * d + 1, kGuard);
      tree.mass_diagonals(q.data(), count, out.data());
      for (std::size_t at = 0; at < count * d; ++at)
        ASSERT_TRUE(same_bits(out[at], reference[at]))
            << "count " << count << " entry " << at << ": " << out[at] << " vs " << reference[at];
      EXPECT_EQ(out[count * d], kGuard) << "wrote past the batch";
    }
  });
}

TEST(Dynamics, BatchedDiagonalIsMassDiagonalBitForBitUr10e) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  KinematicOptions armed;
  armed.armature = {1.0, 2.0, 3.0, 0.5, 0.25, 0.125};
  expect_batched_diagonal_is_mass_diagonal(KinematicTree(ur, {}), 21);
  expect_batched_diagonal_is_mass_diagonal(KinematicTree(ur, armed), 22);
}

TEST(Dynamics, BatchedDiagonalIsMassDiagonalBitForBitTiago) {
  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  expect_batched_diagonal_is_mass_diagonal(KinematicTree(tiago, tiago_options()), 23);
  // The torso free: a prismatic degree of freedom carrying both arms (a branching tree). The tree
  // refuses boxes on moving links (the head's), which the mass matrix does not need.
  RobotModel without_boxes = tiago;
  for (RobotLink& link : without_boxes.links)
    std::erase_if(link.collisions, [](const RobotCollision& c) { return c.shape == RobotShape::kBox; });
  KinematicOptions free_torso = tiago_options();
  free_torso.fixed_joints.clear();
  const KinematicTree with_torso(without_boxes, free_torso);
  ASSERT_EQ(with_torso.dof(), 15);
  expect_batched_diagonal_is_mass_diagonal(with_torso, 24);
}

TEST(Dynamics, BatchedDiagonalEqualsKdlDiagonal) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  const KinematicTree ur_tree(ur, {});
  const KDL::Chain ur_chain = kdl_chain(ur, "base_link", "robotiq_85_base_link");
  constexpr std::size_t kCount = 50;
  std::vector<double> q = random_configurations(ur_tree, kCount, 25), diagonal(kCount * 6);
  ur_tree.mass_diagonals(q.data(), kCount, diagonal.data());
  for (std::size_t k = 0; k < kCount; ++k) {
    const MatrixX kdl = kdl_mass(ur_chain, std::vector<double>(q.begin() + static_cast<std::ptrdiff_t>(6 * k),
                                                               q.begin() + static_cast<std::ptrdiff_t>(6 * k + 6)));
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(diagonal[6 * k + static_cast<std::size_t>(i)], kdl(i, i), 1e-10) << "configuration " << k;
  }

  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  const KinematicTree tiago_tree(tiago, tiago_options());
  const KDL::Chain left = kdl_chain(tiago, "torso_lift_link", "gripper_left_grasping_link");
  const KDL::Chain right = kdl_chain(tiago, "torso_lift_link", "gripper_right_grasping_link");
  q = random_configurations(tiago_tree, kCount, 26);
  diagonal.assign(kCount * 14, 0.0);
  tiago_tree.mass_diagonals(q.data(), kCount, diagonal.data());
  for (std::size_t k = 0; k < kCount; ++k) {
    const auto at = [&](std::size_t j) { return q.begin() + static_cast<std::ptrdiff_t>(14 * k + j); };
    const MatrixX kl = kdl_mass(left, std::vector<double>(at(0), at(7)));
    const MatrixX kr = kdl_mass(right, std::vector<double>(at(7), at(14)));
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(diagonal[14 * k + static_cast<std::size_t>(i)], kl(i, i), 1e-10) << "configuration " << k;
      EXPECT_NEAR(diagonal[14 * k + 7 + static_cast<std::size_t>(i)], kr(i, i), 1e-10) << "configuration " << k;
    }
  }
}

}  // namespace
}  // namespace ritstar
