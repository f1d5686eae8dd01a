// Robots: URDF loading, forward kinematics, the CRBA mass matrix (against orocos KDL), the inertia
// metric and its cache, the sphere checker (against brute force) and the two manipulator
// environments of Sec. V-A.
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/evaluation/edge_evaluator.hpp"
#include "core/model/error.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/rng.hpp"
#include "experiments/scenes/environment.hpp"
#include "experiments/app/planners.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/inertia_metric.hpp"
#include "geometry/manipulator_checker.hpp"
#include "geometry/robot_kinematics.hpp"
#include "geometry/urdf_model.hpp"
#include "kernels/quadrature.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

std::string robot_file(const std::string& name) { return std::string(RITSTAR_SOURCE_DIR) + "/experiments/robots/" + name; }

std::vector<double> random_configuration(const KinematicTree& tree, RandomStream& rng) {
  std::vector<double> q(static_cast<std::size_t>(tree.dof()));
  for (int i = 0; i < tree.dof(); ++i) q[static_cast<std::size_t>(i)] = rng.uniform(tree.lower(i), tree.upper(i));
  return q;
}

KinematicOptions tiago_options() {
  KinematicOptions o;
  o.base.translation() = Eigen::Vector3d(0.9, 0.0, 0.0);
  o.base.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  o.fixed_joints = {{"torso_lift_joint", 0.175}};
  return o;
}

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

// A scene with a bad URDF fails on the command line with exit code 2 and a message naming it.
TEST(BadUrdfCli, ExitCodeTwo) {
  const fs::path dir = fs::temp_directory_path() / ("ritstar_robots_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.urdf") << "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
                                     "<parent link='ghost'/><child link='b'/><axis xyz='0 0 1'/>"
                                     "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  std::ofstream(dir / "scene.yaml") << "robot:\n  urdf: bad.urdf\nstart: [0]\ngoal: [0.5]\n";
  const std::string out = (dir / "err.txt").string();
  const int status = std::system((std::string(RITSTAR_BINARY) + " plan --scene " + (dir / "scene.yaml").string() +
                                  " --out " + (dir / "out").string() + " > /dev/null 2> " + out).c_str());
  std::ifstream in(out);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove_all(dir);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(err.find("bad.urdf"), std::string::npos) << err;
  EXPECT_NE(err.find("ghost"), std::string::npos) << err;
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

MatrixX our_mass(const KinematicTree& tree, const double* q) {
  const int d = tree.dof();
  std::vector<double> m(static_cast<std::size_t>(d * d));
  tree.mass_matrix(q, m.data());
  return Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(m.data(), d, d);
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

// ---------------------------------------------------------------- the inertia metric

TEST(InertiaMetricTest, SupportBoundsAndLipschitzHold) {
  const RobotModel tiago = load_urdf_file(robot_file("tiago_pro.urdf"));
  KinematicOptions o = tiago_options();
  o.armature.assign(14, 0.1);
  const KinematicTree tree(tiago, o);
  const InertiaMetric metric(tree, InertiaMetricKind::kDiagonal, "tiago");
  RandomStream rng(9, StreamId::kTesting);
  std::vector<double> g0(14), g1(14);
  for (int trial = 0; trial < 40; ++trial) {
    // A random box and points in it: every diagonal entry lies within the eigenvalue bounds.
    std::vector<double> lo(14), hi(14), q(14);
    for (int i = 0; i < 14; ++i) {
      const double a = rng.uniform(tree.lower(i), tree.upper(i)), b = rng.uniform(tree.lower(i), tree.upper(i));
      lo[static_cast<std::size_t>(i)] = std::min(a, b);
      hi[static_cast<std::size_t>(i)] = std::max(a, b);
    }
    const EigenBounds bounds = metric.eigen_bounds(lo.data(), hi.data());
    for (int k = 0; k < 20; ++k) {
      for (int i = 0; i < 14; ++i) q[static_cast<std::size_t>(i)] = rng.uniform(lo[static_cast<std::size_t>(i)], hi[static_cast<std::size_t>(i)]);
      tree.mass_diagonal(q.data(), g0.data());
      for (double g : g0) {
        EXPECT_GE(g, bounds.lower);
        EXPECT_LE(g, bounds.upper);
      }
    }
    // G_ii ignores every coordinate outside its support, and moves within L_ij per unit q_j.
    for (int i = 0; i < 14; ++i) {
      int support[14];
      const int count = metric.diagonal_support(i, support);
      for (int j = 0; j < 14; ++j) {
        auto q2 = q;
        q2[static_cast<std::size_t>(j)] += 1e-5;
        tree.mass_diagonal(q2.data(), g1.data());
        tree.mass_diagonal(q.data(), g0.data());
        const bool in_support = std::find(support, support + count, j) != support + count;
        const double slope = std::abs(g1[static_cast<std::size_t>(i)] - g0[static_cast<std::size_t>(i)]) / 1e-5;
        if (!in_support) {
          EXPECT_LT(slope, 1e-8) << i << " " << j;
        }
        EXPECT_LE(slope, tree.diagonal_lipschitz(i, j) + 1e-6) << i << " " << j;
      }
    }
  }
}

TEST(InertiaMetricTest, FullKindBoundsHold) {
  const RobotModel ur = load_urdf_file(robot_file("ur10e_robotiq85.urdf"));
  KinematicOptions o;
  o.armature.assign(6, 1.4);
  const KinematicTree tree(ur, o);
  const InertiaMetric metric(tree, InertiaMetricKind::kFull, "ur10e");
  EXPECT_FALSE(metric.is_diagonal());
  std::vector<double> lo(6), hi(6);
  for (int i = 0; i < 6; ++i) {
    lo[static_cast<std::size_t>(i)] = tree.lower(i);
    hi[static_cast<std::size_t>(i)] = tree.upper(i);
  }
  const EigenBounds b = metric.eigen_bounds(lo.data(), hi.data());
  RandomStream rng(10, StreamId::kTesting);
  for (int trial = 0; trial < 200; ++trial) {
    const auto q = random_configuration(tree, rng);
    const Eigen::SelfAdjointEigenSolver<MatrixX> eig(our_mass(tree, q.data()));
    EXPECT_GE(eig.eigenvalues().minCoeff(), b.lower);
    EXPECT_LE(eig.eigenvalues().maxCoeff(), b.upper);
  }
}

// A view of a metric that hides its sparse support, so the cache stores the full res^d grid.
class FullSupport final : public MetricField {
 public:
  explicit FullSupport(const MetricField& m) : MetricField(m.dim()), m_(m) {}
  void evaluate(const double* x, double* out) const noexcept override { m_.evaluate(x, out); }
  bool is_diagonal() const noexcept override { return m_.is_diagonal(); }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override { return m_.eigen_bounds(lo, hi); }
  std::string describe() const override { return m_.describe(); }

 private:
  const MetricField& m_;
};

TEST(InertiaMetricTest, FactoredCacheEqualsTheFullGridAndTheCascadeStaysSound) {
  auto env = load_builtin_environment("ur10_drill_6d");
  const Problem& p = env->problem;
  MetricCache factored, full;
  factored.build(*p.metric, nullptr, p.bounds, 3);
  const FullSupport hidden(*p.metric);
  full.build(hidden, nullptr, p.bounds, 3);
  EXPECT_TRUE(factored.factored());
  EXPECT_FALSE(full.factored());
  EXPECT_LT(factored.stored_values(), full.stored_values() / 10);
  RandomStream rng(11, StreamId::kTesting);
  Counters counters;
  EdgeEvaluator evaluator(*p.metric, *p.validity, MotionCheckSettings{}, 10);
  evaluator.set_cache(&factored);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> u(6), v(6), delta(6);
    for (int i = 0; i < 6; ++i) {
      u[static_cast<std::size_t>(i)] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
      v[static_cast<std::size_t>(i)] = std::clamp(u[static_cast<std::size_t>(i)] + rng.uniform(-1.0, 1.0), p.bounds.lower[i], p.bounds.upper[i]);
      delta[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)] - u[static_cast<std::size_t>(i)];
    }
    const double a = factored.quadratic_form(u.data(), delta.data()), b = full.quadratic_form(u.data(), delta.data());
    EXPECT_NEAR(a, b, 1e-9 * (1.0 + b));
    // Sec. IV-C's guarantee: an edge whose exact cost is below the threshold is never rejected by
    // L1 or L2.
    const double cost = evaluator.exact_cost(u.data(), v.data(), counters);
    const EdgeEvaluation e = evaluator.evaluate(u.data(), v.data(), cost * (1 + 1e-9), true, nullptr, counters);
    EXPECT_NE(e.outcome, EdgeOutcome::kRejectedL1);
    EXPECT_NE(e.outcome, EdgeOutcome::kRejectedL2);
  }
}

// ---------------------------------------------------------------- collision

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

// Brute force, by a different construction than the scene's: the projection onto the plane when
// it falls inside the triangle (same-side tests), else the nearest of the three edges.
double brute_distance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = 1e300;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]][0] * Eigen::Vector3d::UnitX() + mesh.vertices[t[0]][1] * Eigen::Vector3d::UnitY() + mesh.vertices[t[0]][2] * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d b(mesh.vertices[t[1]][0], mesh.vertices[t[1]][1], mesh.vertices[t[1]][2]);
    const Eigen::Vector3d c(mesh.vertices[t[2]][0], mesh.vertices[t[2]][1], mesh.vertices[t[2]][2]);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d proj = p - n.dot(p - a) * n;
    const bool inside = (b - a).cross(proj - a).dot(n) >= 0 && (c - b).cross(proj - b).dot(n) >= 0 && (a - c).cross(proj - c).dot(n) >= 0;
    double d = inside ? (p - proj).norm() : 1e300;
    d = std::min({d, (p - closest_on_segment(p, a, b)).norm(), (p - closest_on_segment(p, b, c)).norm(), (p - closest_on_segment(p, c, a)).norm()});
    best = std::min(best, d);
  }
  return best;
}

TEST(Collision, SphereQueriesMatchBruteForce) {
  TriangleMesh all;
  EmbreeScene scene;
  RandomStream rng(12, StreamId::kTesting);
  for (int k = 0; k < 6; ++k) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    TriangleMesh box = make_box({x, y, z}, {x + rng.uniform(0.05, 0.5), y + rng.uniform(0.05, 0.5), z + rng.uniform(0.05, 0.5)});
    scene.add_mesh(box);
    const unsigned offset = static_cast<unsigned>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), box.vertices.begin(), box.vertices.end());
    for (auto t : box.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  scene.commit();
  int touching = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d p(rng.uniform(-1.5, 2), rng.uniform(-1.5, 2), rng.uniform(-1.5, 2));
    const double r = rng.uniform(0.01, 0.4);
    const double d = brute_distance(all, p);
    if (std::abs(d - r) < 1e-6) continue;  // float vertices: too close to call
    const bool touches = scene.sphere_touches({p.x(), p.y(), p.z()}, r);
    EXPECT_EQ(touches, d <= r) << "d " << d << " r " << r;
    touching += touches;
    EXPECT_NEAR(scene.surface_distance({p.x(), p.y(), p.z()}, 10.0), d, 1e-6);
    EXPECT_NEAR(scene.surface_distance({p.x(), p.y(), p.z()}, 0.5 * d), 0.5 * d, 1e-12);
  }
  // Both outcomes are exercised (148 of the 3000 spheres touch with this seed).
  EXPECT_GT(touching, 100);
  EXPECT_LT(touching, 2900);
}

// ---------------------------------------------------------------- the environments

struct EnvCase {
  const char* name;
  int dim;
  double paper_kappa;
};

class ManipulatorEnvironment : public ::testing::TestWithParam<EnvCase> {};

TEST_P(ManipulatorEnvironment, StartGoalFreeStraightMotionBlockedKappaNearPaper) {
  const EnvCase c = GetParam();
  auto env = load_builtin_environment(c.name);
  const Problem& p = env->problem;
  ASSERT_EQ(p.dim(), c.dim);
  ASSERT_TRUE(env->robot);
  for (int i = 0; i < c.dim; ++i) {
    EXPECT_EQ(p.bounds.lower[i], env->robot->lower(i));
    EXPECT_EQ(p.bounds.upper[i], env->robot->upper(i));
  }
  EXPECT_TRUE(p.validity->is_state_valid(p.start.data()));
  EXPECT_TRUE(p.validity->is_state_valid(p.goal.data()));
  // The straight start-goal motion collides, both at a fine discrete resolution and exactly.
  MotionCheckSettings fine;
  fine.mode = CollisionMode::kDiscrete;
  fine.max_step = 0.005;
  EXPECT_FALSE(p.validity->check_motion(p.start.data(), p.goal.data(), fine, nullptr).valid);
  MotionCheckSettings exact;
  EXPECT_FALSE(p.validity->check_motion(p.start.data(), p.goal.data(), exact, nullptr).valid);
  // Table III's collision settings and res = 3 come with the scene.
  const KeyValues& s = env->planner_settings;
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("collision.mode"), std::string("discrete"))), s.end());
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("collision.max_step"), std::string("0.1"))), s.end());
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("cache_resolution"), std::string("3"))), s.end());
  // The documented armature brings kappa near the paper's (Table III).
  const double kappa = measured_condition_number(*p.metric, p.bounds, 10000);
  EXPECT_NEAR(kappa, c.paper_kappa, 0.25 * c.paper_kappa);
  // The diagonal cache is factored: far below the res^d x d doubles of a full grid.
  MetricCache cache;
  cache.build(*p.metric, nullptr, p.bounds, 3);
  EXPECT_TRUE(cache.factored());
  EXPECT_LT(cache.stored_values(), 100000u);
}

TEST_P(ManipulatorEnvironment, ContinuousCheckIsSoundAgainstFineSampling) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  RandomStream rng(13, StreamId::kTesting);
  MotionCheckSettings exact, fine;
  fine.mode = CollisionMode::kDiscrete;
  fine.max_step = 0.002;
  int valid_edges = 0;
  for (int trial = 0; trial < 400 && valid_edges < 25; ++trial) {
    std::vector<double> a(static_cast<std::size_t>(d)), b(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) {
      a[static_cast<std::size_t>(i)] = p.start[i] + rng.uniform(-0.6, 0.6);
      b[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(i)] + rng.uniform(-0.4, 0.4);
    }
    if (!p.validity->is_state_valid(a.data()) || !p.validity->is_state_valid(b.data())) continue;
    if (!p.validity->check_motion(a.data(), b.data(), exact, nullptr).valid) continue;
    ++valid_edges;
    EXPECT_TRUE(p.validity->check_motion(a.data(), b.data(), fine, nullptr).valid);
  }
  EXPECT_GT(valid_edges, 5);
}

// The cascade on diag(M(q)) at the scene's res = 3: with either deflation the L1 and L2 bounds
// stay below the exact L3 cost of random edges (no edge an exact evaluation accepts is rejected,
// Sec. IV-C), and the directional one is never looser than the paper's eigenvalue ratio.
TEST_P(ManipulatorEnvironment, CascadeDeflationsStayBelowTheExactCost) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  MetricCache directional, eigenvalues;
  directional.build(*p.metric, nullptr, p.bounds, 3, CascadeDeflation::kDirectional);
  eigenvalues.build(*p.metric, nullptr, p.bounds, 3, CascadeDeflation::kEigenvalues);
  ASSERT_TRUE(directional.directional());
  ASSERT_FALSE(eigenvalues.directional());
  EdgeEvaluator evaluator(*p.metric, *p.validity, MotionCheckSettings{}, 10);  // exact_cost checks nothing
  RandomStream rng(14, StreamId::kTesting);
  Counters counters;
  double sum_directional = 0.0, sum_eigenvalues = 0.0;
  const int edges = 60;
  for (int e = 0; e < edges; ++e) {
    VectorX u(d), v(d);
    const double reach = e % 2 == 0 ? 0.3 : 1.5;  // short and long edges
    for (int i = 0; i < d; ++i) {
      u[i] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
      v[i] = std::clamp(u[i] + rng.uniform(-reach, reach), p.bounds.lower[i], p.bounds.upper[i]);
    }
    const double exact = evaluator.exact_cost(u.data(), v.data(), counters);
    const VectorX delta = v - u, mid = 0.5 * (u + v);
    for (const MetricCache* cache : {&directional, &eigenvalues}) {
      const double eta = cache->deflation(u.data(), v.data());
      const double l1 = kernels::midpoint_estimate(cache->quadratic_form(mid.data(), delta.data()));
      const double l2 = kernels::simpson_estimate(cache->quadratic_form(u.data(), delta.data()),
                                                  cache->quadratic_form(mid.data(), delta.data()),
                                                  cache->quadratic_form(v.data(), delta.data()));
      EXPECT_LE(l1 / eta, exact * (1 + 1e-12)) << "edge " << e;
      EXPECT_LE(l2 / eta, exact * (1 + 1e-12)) << "edge " << e;
    }
    const double a = directional.deflation(u.data(), v.data());
    const double b = eigenvalues.deflation(u.data(), v.data());
    EXPECT_LE(a, b * (1 + 1e-12)) << "edge " << e;
    sum_directional += a;
    sum_eigenvalues += b;
  }
  EXPECT_LT(sum_directional, sum_eigenvalues);
  std::cout << GetParam().name << ": mean eta directional " << sum_directional / edges << ", eigenvalues "
            << sum_eigenvalues / edges << "\n";
}

// The deflation changes which level rejects an edge, never which edges are rejected: RIT* and
// BIT* find the same paths at the same costs under both (the edge counters may differ).
TEST_P(ManipulatorEnvironment, SamePathsUnderBothDeflations) {
  auto env = load_builtin_environment(GetParam().name);
  for (const std::string name : {"rit", "bit"}) {
    SCOPED_TRACE(name);
    const PlannerSpec& spec = find_planner(name);
    PlanResult results[2];
    int k = 0;
    for (const char* deflation : {"directional", "eigenvalues"}) {
      const PlannerSettings settings = resolve_settings(
          spec, *env, {{"max_batches", "8"}, {"time_limit", "1e9"}, {"cascade_deflation", deflation}});
      results[k++] = make_planner(spec, settings)->solve(env->problem, 61);
    }
    EXPECT_EQ(results[0].success, results[1].success);
    EXPECT_EQ(results[0].final_cost, results[1].final_cost);
    EXPECT_EQ(results[0].path.waypoints, results[1].path.waypoints);
    ASSERT_EQ(results[0].progress.size(), results[1].progress.size());
    for (std::size_t i = 0; i < results[0].progress.size(); ++i)
      EXPECT_EQ(results[0].progress[i].best_cost, results[1].progress[i].best_cost);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ManipulatorEnvironment,
                         ::testing::Values(EnvCase{"ur10_drill_6d", 6, 12.0}, EnvCase{"tiago_bimanual_14d", 14, 18.0}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ritstar
