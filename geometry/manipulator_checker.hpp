#pragma once
// Validity of a manipulator among triangle meshes (Sec. V-A's 6-D and 14-D tasks). The robot is a
// set of collision spheres (KinematicTree); a configuration is valid when it is within the joint
// limits, no sphere of a moving body touches a triangle of the scene (an Embree point query) or
// lies inside a closed obstacle, no two spheres of non-adjacent bodies overlap (self-collision),
// and no sphere of a moving body overlaps a box of the fixed base (torso, head).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/robot_kinematics.hpp"

namespace ritstar {

class ManipulatorChecker final : public ValidityChecker {
 public:
  // Borrows tree (it must outlive the checker); owns the scene. ignored_pairs are body pairs
  // (KinematicTree body indices) whose spheres are never tested against each other, beside the
  // automatic ones: a body and its parent (adjacent links always touch at their joint) and two
  // bodies that never move.
  ManipulatorChecker(const KinematicTree& tree, const Bounds& bounds, std::unique_ptr<EmbreeScene> scene,
                     const std::vector<std::pair<int, int>>& ignored_pairs);

  int dim() const noexcept override { return tree_.dof(); }
  bool is_state_valid(const double* q) const noexcept override;
  // Discrete (Table III): max(n_c, ceil(|b - a| / l_max)) evenly spaced states after a, b included,
  // their sphere centres computed in batches; the first invalid state is the hit.
  // Certified: conservative advancement (derivation beside check_advancing in the .cpp). Every
  // sphere's clearance (distance to the nearest triangle, box or other sphere, less the radii) is
  // bounded from below along the motion by its value at a measured state less V_s |dt|, with V_s =
  // sum_j R_sj |b_j - a_j| (KinematicTree::sphere_reach); the edge is accepted only when every
  // clearance stays above kCertifiedClearance from a to b. Continuous: the same with a floor of 0
  // (exact up to grazing contact, not covering rounding).
  // Both continuous modes assume a is a valid state (a sphere cannot enter a solid unseen).
  static constexpr double kCertifiedClearance = 1e-6;  // m
  MotionCheck check_motion(const double* a, const double* b, const MotionCheckSettings& settings,
                           double* first_hit) const noexcept override;

  // Which parts collide at q, for messages (empty when q is valid).
  std::string explain(const double* q) const;
  std::size_t self_pair_count() const noexcept { return pair_a_.size(); }
  const KinematicTree& tree() const noexcept { return tree_; }
  const EmbreeScene& scene() const noexcept { return *scene_; }

 private:
  // Tests the spheres of configuration k of a batch of `count` (centres as sphere_centres gives).
  bool state_free(const double* centres, std::size_t count, std::size_t k) const noexcept;
  // Conservative advancement: accepts when every clearance stays above floor along a -> b.
  MotionCheck check_advancing(const double* a, const double* b, double floor, double* first_hit) const noexcept;

  const KinematicTree& tree_;
  Bounds bounds_;
  std::unique_ptr<EmbreeScene> scene_;
  // Broad phase: each body's spheres are contiguous (KinematicTree orders them by body) and move
  // rigidly, so the mean of their world centres is the image of their local mean, and a ball of
  // constant radius about it (body_radius_) holds them all. Body pairs, body-box pairs and the
  // scene are tested against these balls first.
  void body_centroids(const double* centres, std::size_t count, std::size_t k, double* out) const noexcept;

  std::vector<int> moving_;        // spheres of moving bodies
  std::vector<int> group_probe_;   // per group of a moving body: one of its spheres
  std::vector<int> pair_a_, pair_b_;  // self-collision sphere pairs
  std::vector<double> pair_reach_sq_;  // (R_a + R_b)^2
  std::vector<double> pair_reach_;     // per pair, dof values: how fast a joint can change its distance
  std::vector<char> pair_side_;    // per pair, dof values: 1 (2) when the joint is above its first (second) sphere only
  std::vector<char> joint_below_;  // dof x dof: DOF i moves a body strictly below DOF j's
  std::vector<int> box_sphere_, box_index_;  // sphere-box tests
  std::vector<Eigen::Isometry3d> box_inverse_;  // world -> box frame
  std::vector<int> body_first_, body_end_;      // sphere range per body
  std::vector<double> body_radius_;
  std::vector<int> moving_bodies_;              // bodies > 0 with spheres
  std::vector<int> body_pair_a_, body_pair_b_;  // body pairs with sphere pairs to test
  std::vector<int> body_pair_first_, body_pair_end_;  // their range in pair_a_/pair_b_
  std::vector<int> body_box_body_, body_box_index_, body_box_first_, body_box_end_;  // ranges in box_sphere_
  std::vector<int> body_group_first_, body_group_end_;  // ranges in group_probe_
};

}  // namespace ritstar
