#include "geometry/manipulator_checker.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <cmath>
#include <limits>
#include <sstream>

namespace ritstar {
namespace {

constexpr std::size_t kBatch = 16;  // configurations per forward-kinematics batch

// Squared distance from p to the box (half extents; inverse = world -> box frame).
double box_distance_sq(const StaticBox& box, const Eigen::Isometry3d& inverse, const double* p) noexcept {
  const Eigen::Vector3d local = inverse * Eigen::Vector3d(p[0], p[1], p[2]);
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double excess = std::abs(local[k]) - box.half[k];
    if (excess > 0.0) sum += excess * excess;
  }
  return sum;
}

// Distance from p to the box, 0 inside.
double box_distance(const StaticBox& box, const Eigen::Isometry3d& inverse, const double* p) noexcept {
  return std::sqrt(box_distance_sq(box, inverse, p));
}

}  // namespace

ManipulatorChecker::ManipulatorChecker(const KinematicTree& tree, const Bounds& bounds, std::unique_ptr<EmbreeScene> scene,
                                       const std::vector<std::pair<int, int>>& ignored_pairs)
    : tree_(tree), bounds_(bounds), scene_(std::move(scene)) {
  const int spheres = tree.sphere_count();
  const int bodies = tree.body_count();
  body_first_.assign(static_cast<std::size_t>(bodies), 0);
  body_end_.assign(static_cast<std::size_t>(bodies), 0);
  for (int s = spheres - 1; s >= 0; --s) body_first_[static_cast<std::size_t>(tree.sphere_body(s))] = s;
  for (int s = 0; s < spheres; ++s) body_end_[static_cast<std::size_t>(tree.sphere_body(s))] = s + 1;
  // Body ball radii from the rest pose (the spheres' mutual distances within a body never change).
  std::vector<double> rest(static_cast<std::size_t>(tree.dof()), 0.0);
  for (int i = 0; i < tree.dof(); ++i) rest[static_cast<std::size_t>(i)] = 0.5 * (tree.lower(i) + tree.upper(i));
  std::vector<double> centres(3 * static_cast<std::size_t>(spheres)), centroid(3 * static_cast<std::size_t>(bodies));
  tree.sphere_centres(rest.data(), 1, centres.data());
  body_centroids(centres.data(), 1, 0, centroid.data());
  body_radius_.assign(static_cast<std::size_t>(bodies), 0.0);
  for (int s = 0; s < spheres; ++s) {
    const std::size_t b = static_cast<std::size_t>(tree.sphere_body(s));
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double diff = centres[static_cast<std::size_t>(a * spheres + s)] - centroid[3 * b + static_cast<std::size_t>(a)];
      d2 += diff * diff;
    }
    // A relative allowance for the rounding of the rigid motion.
    body_radius_[b] = std::max(body_radius_[b], (std::sqrt(d2) + tree.sphere_radius(s)) * (1.0 + 1e-9) + 1e-9);
  }
  std::vector<int> probe(static_cast<std::size_t>(tree.group_count()), -1);
  for (int s = 0; s < spheres; ++s) {
    if (tree.sphere_body(s) == 0) continue;
    moving_.push_back(s);
    int& p = probe[static_cast<std::size_t>(tree.sphere_group(s))];
    if (p < 0) p = s;
  }
  for (int b = 1; b < bodies; ++b) {
    if (body_end_[static_cast<std::size_t>(b)] == body_first_[static_cast<std::size_t>(b)]) continue;
    moving_bodies_.push_back(b);
    body_group_first_.push_back(static_cast<int>(group_probe_.size()));
    for (int p : probe)
      if (p >= 0 && tree.sphere_body(p) == b) group_probe_.push_back(p);
    body_group_end_.push_back(static_cast<int>(group_probe_.size()));
  }
  const auto ignored = [&](int x, int y) {
    if (x == y) return true;
    if (x == 0 && y == 0) return true;
    if (tree.parent_body(x) == y || tree.parent_body(y) == x) return true;
    for (const auto& [u, v] : ignored_pairs)
      if ((u == x && v == y) || (u == y && v == x)) return true;
    return false;
  };
  for (int x = 0; x < bodies; ++x) {
    for (int y = x + 1; y < bodies; ++y) {
      if (ignored(x, y)) continue;
      const int first = static_cast<int>(pair_a_.size());
      for (int s = body_first_[static_cast<std::size_t>(x)]; s < body_end_[static_cast<std::size_t>(x)]; ++s) {
        for (int t = body_first_[static_cast<std::size_t>(y)]; t < body_end_[static_cast<std::size_t>(y)]; ++t) {
          pair_a_.push_back(s);
          pair_b_.push_back(t);
          const double reach = tree.sphere_radius(s) + tree.sphere_radius(t);
          pair_reach_sq_.push_back(reach * reach);
          // A joint above both bodies moves the pair rigidly (see check_advancing): only the
          // joints above exactly one of them can change their distance.
          for (int j = 0; j < tree.dof(); ++j) {
            const bool above_x = tree.is_ancestor(j + 1, x), above_y = tree.is_ancestor(j + 1, y);
            pair_reach_.push_back(above_x == above_y ? 0.0
                                  : above_x          ? tree.sphere_reach(s, j)
                                                     : tree.sphere_reach(t, j));
            pair_side_.push_back(static_cast<char>(above_x == above_y ? 0 : above_x ? 1 : 2));
          }
        }
      }
      if (static_cast<int>(pair_a_.size()) == first) continue;
      body_pair_a_.push_back(x);
      body_pair_b_.push_back(y);
      body_pair_first_.push_back(first);
      body_pair_end_.push_back(static_cast<int>(pair_a_.size()));
    }
  }
  joint_below_.assign(static_cast<std::size_t>(tree.dof() * tree.dof()), 0);
  for (int j = 0; j < tree.dof(); ++j)
    for (int i = 0; i < tree.dof(); ++i)
      joint_below_[static_cast<std::size_t>(j * tree.dof() + i)] = i != j && tree.is_ancestor(j + 1, i + 1);
  for (const StaticBox& box : tree.static_boxes()) box_inverse_.push_back(box.pose.inverse());
  for (int b : moving_bodies_) {
    for (std::size_t i = 0; i < tree.static_boxes().size(); ++i) {
      if (ignored(b, tree.static_boxes()[i].body)) continue;
      body_box_body_.push_back(b);
      body_box_index_.push_back(static_cast<int>(i));
      body_box_first_.push_back(static_cast<int>(box_sphere_.size()));
      for (int s = body_first_[static_cast<std::size_t>(b)]; s < body_end_[static_cast<std::size_t>(b)]; ++s) {
        box_sphere_.push_back(s);
        box_index_.push_back(static_cast<int>(i));
      }
      body_box_end_.push_back(static_cast<int>(box_sphere_.size()));
    }
  }
}

void ManipulatorChecker::body_centroids(const double* centres, std::size_t count, std::size_t k, double* out) const noexcept {
  const std::size_t spheres = static_cast<std::size_t>(tree_.sphere_count());
  for (std::size_t b = 0; b < body_first_.size(); ++b) {
    const int first = body_first_[b], end = body_end_[b];
    for (int a = 0; a < 3; ++a) {
      double sum = 0.0;
      for (int s = first; s < end; ++s) sum += centres[(static_cast<std::size_t>(a) * spheres + static_cast<std::size_t>(s)) * count + k];
      out[3 * b + static_cast<std::size_t>(a)] = end > first ? sum / (end - first) : 0.0;
    }
  }
}

bool ManipulatorChecker::state_free(const double* centres, std::size_t count, std::size_t k) const noexcept {
  const std::size_t spheres = static_cast<std::size_t>(tree_.sphere_count());
  const auto at = [&](int s, int axis) {
    return centres[(static_cast<std::size_t>(axis) * spheres + static_cast<std::size_t>(s)) * count + k];
  };
  constexpr int kMaxBodies = 64;
  double centroid[3 * kMaxBodies];
  body_centroids(centres, count, k, centroid);
  const auto ball = [&](int b) { return std::array<double, 3>{centroid[3 * b], centroid[3 * b + 1], centroid[3 * b + 2]}; };
  // Cheapest tests first: sphere pairs, base boxes, then the scene; each behind its body balls.
  for (std::size_t bp = 0; bp < body_pair_a_.size(); ++bp) {
    const int x = body_pair_a_[bp], y = body_pair_b_[bp];
    const double dx = centroid[3 * x] - centroid[3 * y], dy = centroid[3 * x + 1] - centroid[3 * y + 1],
                 dz = centroid[3 * x + 2] - centroid[3 * y + 2];
    const double reach = body_radius_[static_cast<std::size_t>(x)] + body_radius_[static_cast<std::size_t>(y)];
    if (dx * dx + dy * dy + dz * dz > reach * reach) continue;
    for (int p = body_pair_first_[bp]; p < body_pair_end_[bp]; ++p) {
      const double ex = at(pair_a_[static_cast<std::size_t>(p)], 0) - at(pair_b_[static_cast<std::size_t>(p)], 0);
      const double ey = at(pair_a_[static_cast<std::size_t>(p)], 1) - at(pair_b_[static_cast<std::size_t>(p)], 1);
      const double ez = at(pair_a_[static_cast<std::size_t>(p)], 2) - at(pair_b_[static_cast<std::size_t>(p)], 2);
      if (ex * ex + ey * ey + ez * ez <= pair_reach_sq_[static_cast<std::size_t>(p)]) return false;
    }
  }
  for (std::size_t bb = 0; bb < body_box_body_.size(); ++bb) {
    const int b = body_box_body_[bb];
    const Eigen::Isometry3d& inverse = box_inverse_[static_cast<std::size_t>(body_box_index_[bb])];
    const StaticBox& box = tree_.static_boxes()[static_cast<std::size_t>(body_box_index_[bb])];
    const double rb = body_radius_[static_cast<std::size_t>(b)];
    if (box_distance_sq(box, inverse, centroid + 3 * b) > rb * rb) continue;
    for (int i = body_box_first_[bb]; i < body_box_end_[bb]; ++i) {
      const int s = box_sphere_[static_cast<std::size_t>(i)];
      const double c[3] = {at(s, 0), at(s, 1), at(s, 2)};
      const double r = tree_.sphere_radius(s);
      if (box_distance_sq(box, inverse, c) <= r * r) return false;
    }
  }
  if (scene_->geometry_count() == 0) return true;
  for (std::size_t m = 0; m < moving_bodies_.size(); ++m) {
    const int b = moving_bodies_[m];
    if (!scene_->sphere_touches(ball(b), body_radius_[static_cast<std::size_t>(b)])) {
      // The body's ball touches no surface: it is wholly inside or wholly outside each solid.
      if (scene_->inside(ball(b))) return false;
      continue;
    }
    for (int s = body_first_[static_cast<std::size_t>(b)]; s < body_end_[static_cast<std::size_t>(b)]; ++s)
      if (scene_->sphere_touches({at(s, 0), at(s, 1), at(s, 2)}, tree_.sphere_radius(s))) return false;
    // No sphere touches a surface, so each group's connected union is wholly inside or wholly
    // outside every solid: one centre per group settles it.
    for (int g = body_group_first_[m]; g < body_group_end_[m]; ++g) {
      const int s = group_probe_[static_cast<std::size_t>(g)];
      if (scene_->inside({at(s, 0), at(s, 1), at(s, 2)})) return false;
    }
  }
  return true;
}

bool ManipulatorChecker::is_state_valid(const double* q) const noexcept {
  if (!bounds_.contains(q)) return false;
  thread_local std::vector<double> centres;
  centres.resize(3 * static_cast<std::size_t>(tree_.sphere_count()));
  tree_.sphere_centres(q, 1, centres.data());
  return state_free(centres.data(), 1, 0);
}

MotionCheck ManipulatorChecker::check_motion(const double* a, const double* b, const MotionCheckSettings& settings,
                                             double* first_hit) const noexcept {
  if (settings.mode == CollisionMode::kContinuous) return check_advancing(a, b, 0.0, first_hit);
  if (settings.mode == CollisionMode::kCertified) return check_advancing(a, b, kCertifiedClearance, first_hit);
  MotionCheck result;
  const int d = dim();
  double length_sq = 0.0;
  for (int i = 0; i < d; ++i) length_sq += (b[i] - a[i]) * (b[i] - a[i]);
  const int steps = std::max(settings.checks_per_edge, static_cast<int>(std::ceil(std::sqrt(length_sq) / settings.max_step)));
  thread_local std::vector<double> states, centres;
  states.resize(kBatch * static_cast<std::size_t>(d));
  centres.resize(3 * static_cast<std::size_t>(tree_.sphere_count()) * kBatch);
  for (int first = 1; first <= steps; first += static_cast<int>(kBatch)) {
    const std::size_t count = static_cast<std::size_t>(std::min<int>(static_cast<int>(kBatch), steps - first + 1));
    for (std::size_t k = 0; k < count; ++k) {
      const double t = static_cast<double>(first + static_cast<int>(k)) / steps;
      for (int i = 0; i < d; ++i) states[k * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)] = a[i] + t * (b[i] - a[i]);
    }
    tree_.sphere_centres(states.data(), count, centres.data());
    for (std::size_t k = 0; k < count; ++k) {
      ++result.checks;
      const double* q = states.data() + k * static_cast<std::size_t>(d);
      if (bounds_.contains(q) && state_free(centres.data(), count, k)) continue;
      result.valid = false;
      if (first_hit != nullptr) {
        for (int i = 0; i < d; ++i) first_hit[i] = q[i];
        result.has_hit = true;
      }
      return result;
    }
  }
  return result;
}

// Conservative advancement (the certified check; kContinuous is the same with a floor of 0).
//
// The bound. Along the motion q(t) = a + t (b - a), t in [0, 1], the centre c_s of a sphere on
// body k moves with dc_s/dt = sum_j (dc_s/dq_j) (b_j - a_j), the sum over the joints j on k's chain
// (the others do not move it). A revolute joint j turns the subtree about its axis (unit a_j
// through the origin o_j of body j's frame), so |dc_s/dq_j| = |a_j x (c_s - o_j)| <= |c_s - o_j|,
// and |c_s - o_j| <= sum over the bodies m from j's child down to k of |origin of m in its parent|
// (plus the largest travel of each prismatic joint among them) + |centre of s in k's frame|, by the
// triangle inequality along the chain whatever q is; a prismatic joint translates the subtree
// along its unit axis, |dc_s/dq_j| = 1. These are KinematicTree::sphere_reach's R_sj, so
//   |c_s(t') - c_s(t)| <= V_s |t' - t|,   V_s = sum_j R_sj |b_j - a_j|.
// The distance from a point to a fixed set is 1-Lipschitz, so the clearance of sphere s from the
// scene (or a box of the fixed base), C_s(t) = dist(c_s(t), scene) - r_s, satisfies
// C_s(t') >= C_s(t) - V_s |t' - t|. For a sphere pair (x, y) with u = c_x - c_y, a revolute joint
// above both bodies contributes a_j x u to du/dt, which is orthogonal to u, and a prismatic one
// contributes 0, so d|u|/dt only sees the joints above exactly one of the two:
//   |d|u|/dt| <= V_xy = sum over j above x only of R_xj |b_j - a_j| + (the same for y),
// and C_xy(t') >= C_xy(t) - V_xy |t' - t| (V_xy <= V_x + V_y).
// A tighter bound for one sphere from the measured state t: |dc_s/dq_j| = rho_sj, the distance of
// c_s from joint j's axis, which the joints above j and j itself leave unchanged (they move the
// axis and the sphere rigidly, or turn the sphere about the axis); only the joints i strictly
// below j change it, at a rate of at most W_sj = sum_i R_si |b_i - a_i|. So the speed at t + h is
// at most V0 + V1 h with V0 = sum_j |b_j - a_j| rho_sj(t) (1 for a prismatic j) and V1 = sum over
// revolute j of |b_j - a_j| W_sj, and the sphere moves at most V0 h + V1 h^2 / 2 by t + h. A
// pair's distance likewise changes at a rate of at most V0 + V1 h summed over the joints above
// exactly one of its spheres (that joint's term for that sphere). Both bounds hold, so a test's
// horizon is the later of the two (on tiago_bimanual_14d the second saves a fifth of the CPU time;
// the report in bench/README.md, "Certified collision checking"). Hence a test that measured a
// clearance C > floor at t stays above floor until t + (C - floor) / V (or until the root h of
// V0 h + V1 h^2 / 2 = C - floor, if later). Each test (sphere against
// the scene, sphere against a box, sphere pair) keeps its own certified horizon; the motion only
// stops at the earliest one, where the tests that expired are measured again (forward kinematics
// at that t, one Embree point query per expired sphere) and the others are left alone, so a sphere
// far from everything is measured once per edge. The edge is accepted when every horizon passes
// t = 1 (every clearance stayed above floor along the whole motion, b included) and refused at the
// first measured clearance <= floor. A sphere wholly inside a closed obstacle has no surface near
// it, but a starts free (the contract) and no sphere reaches a surface, so none enters a solid.
// Rounding: the centres are double (errors ~1e-15 m), the distances are computed in double from
// the scene's float vertices (the triangles the discrete check sees), so a floor of 1e-6 m covers
// them many times over. A motion that needs more than kMaxAdvances stops (a clearance creeping
// down towards the floor) is refused, which is conservative.
MotionCheck ManipulatorChecker::check_advancing(const double* a, const double* b, double floor,
                                                double* first_hit) const noexcept {
  constexpr int kMaxAdvances = 100000;
  MotionCheck result;
  const int d = dim();
  const std::size_t spheres = static_cast<std::size_t>(tree_.sphere_count());
  thread_local std::vector<double> q, centres, speed, pair_speed, growth, scene_until, box_until, pair_until;
  thread_local std::vector<double> rotations, positions, rate;
  thread_local std::vector<int> rate_stamp;
  rotations.resize(9 * static_cast<std::size_t>(tree_.body_count()));
  positions.resize(3 * static_cast<std::size_t>(tree_.body_count()));
  q.resize(static_cast<std::size_t>(d));
  centres.resize(3 * spheres);
  speed.resize(spheres);
  const std::size_t du = static_cast<std::size_t>(d);
  // V_s: the most sphere s can move per unit of the motion's parameter.
  for (std::size_t s = 0; s < spheres; ++s) {
    double v = 0.0;
    for (int j = 0; j < d; ++j) v += tree_.sphere_reach(static_cast<int>(s), j) * std::abs(b[j] - a[j]);
    speed[s] = v;
  }
  // growth[s d + j] = |b_j - a_j| W_sj for a revolute j above s (W_sj = sum over i strictly below j
  // of R_si |b_i - a_i|): how fast joint j's share of the sphere's speed can grow.
  growth.assign(spheres * du, 0.0);
  for (std::size_t s = 0; s < spheres; ++s) {
    for (int j = 0; j < d; ++j) {
      if (tree_.joint_is_prismatic(j) || tree_.sphere_reach(static_cast<int>(s), j) == 0.0) continue;
      double w = 0.0;
      for (int i = 0; i < d; ++i)
        if (joint_below_[static_cast<std::size_t>(j * d + i)])
          w += tree_.sphere_reach(static_cast<int>(s), i) * std::abs(b[i] - a[i]);
      growth[s * du + static_cast<std::size_t>(j)] = std::abs(b[j] - a[j]) * w;
    }
  }
  pair_speed.resize(pair_a_.size());
  for (std::size_t p = 0; p < pair_a_.size(); ++p) {
    const double* reach = pair_reach_.data() + p * du;
    double v = 0.0;
    for (int j = 0; j < d; ++j) v += reach[j] * std::abs(b[j] - a[j]);
    pair_speed[p] = v;
  }
  // rate[s d + j] = |b_j - a_j| rho_sj at the current t, filled on demand (rate_stamp[s] = the
  // advance it was computed at).
  rate.resize(spheres * du);
  rate_stamp.assign(spheres, -1);
  // Certified horizons (parameter values up to which each test is known to stay above floor);
  // 0 = to be measured at the current t. 2 stands for "past the end".
  scene_until.assign(moving_.size(), scene_->geometry_count() ? 0.0 : 2.0);
  box_until.assign(box_sphere_.size(), 0.0);
  pair_until.assign(pair_a_.size(), 0.0);
  const auto refuse = [&](double t, bool at_contact) {
    result.valid = false;
    if (first_hit != nullptr && at_contact) {
      for (int i = 0; i < d; ++i) first_hit[i] = a[i] + t * (b[i] - a[i]);
      result.has_hit = true;
    }
    return result;
  };
  // The horizon a clearance c > floor measured at t certifies for a test whose centres move at
  // rate v (past the end when nothing moves), and the one from a rate v0 + v1 h at t + h.
  const auto horizon = [floor](double t, double c, double v) { return v > 0.0 ? t + (c - floor) / v : 2.0; };
  const auto growing_horizon = [floor](double t, double c, double v0, double v1) {
    const double slack = c - floor, denominator = v0 + std::sqrt(v0 * v0 + 2.0 * v1 * slack);
    return denominator > 0.0 ? t + 2.0 * slack / denominator : 2.0;
  };
  double t = 0.0;
  for (int advance = 0; advance < kMaxAdvances; ++advance) {
    for (int i = 0; i < d; ++i) q[static_cast<std::size_t>(i)] = a[i] + t * (b[i] - a[i]);
    tree_.sphere_centres(q.data(), 1, centres.data());
    bool posed = false;  // body poses computed at this t
    ++result.checks;
    const auto at = [&](int s, int axis) { return centres[static_cast<std::size_t>(axis) * spheres + static_cast<std::size_t>(s)]; };
    // The per-joint rates of sphere s at this t (see above).
    const auto rates = [&](int s) -> const double* {
      double* out = rate.data() + static_cast<std::size_t>(s) * du;
      if (rate_stamp[static_cast<std::size_t>(s)] == advance) return out;
      rate_stamp[static_cast<std::size_t>(s)] = advance;
      if (!posed) {
        tree_.body_poses(q.data(), rotations.data(), positions.data());
        posed = true;
      }
      const Eigen::Vector3d centre(at(s, 0), at(s, 1), at(s, 2));
      for (int j = 0; j < d; ++j) {
        double rho = 0.0;
        if (tree_.sphere_reach(s, j) == 0.0) {
        } else if (tree_.joint_is_prismatic(j)) {
          rho = 1.0;
        } else {
          const std::size_t body = static_cast<std::size_t>(j) + 1;
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(rotations.data() + 9 * body);
          const Eigen::Map<const Eigen::Vector3d> origin(positions.data() + 3 * body);
          rho = (rotation * tree_.joint_axis(j)).cross(centre - origin).norm();
        }
        out[j] = std::abs(b[j] - a[j]) * rho;
      }
      return out;
    };
    // The later of the global horizon and the one from V0 + V1 h at this state.
    const auto sphere_horizon = [&](int s, double c) {
      const double global = horizon(t, c, speed[static_cast<std::size_t>(s)]);
      if (global >= 1.0) return global;
      const double* r = rates(s);
      const double* g = growth.data() + static_cast<std::size_t>(s) * du;
      double v0 = 0.0, v1 = 0.0;
      for (int j = 0; j < d; ++j) v0 += r[j], v1 += g[j];
      return std::max(global, growing_horizon(t, c, v0, v1));
    };
    // The same for a pair, over the joints above exactly one of its spheres.
    const auto pair_horizon = [&](std::size_t p, double c) {
      const double global = horizon(t, c, pair_speed[p]);
      if (global >= 1.0) return global;
      const int x = pair_a_[p], y = pair_b_[p];
      const double *rx = rates(x), *ry = rates(y);
      const double *gx = growth.data() + static_cast<std::size_t>(x) * du,
                   *gy = growth.data() + static_cast<std::size_t>(y) * du;
      const char* side = pair_side_.data() + p * du;
      double v0 = 0.0, v1 = 0.0;
      for (int j = 0; j < d; ++j) {
        if (side[j] == 1) v0 += rx[j], v1 += gx[j];
        if (side[j] == 2) v0 += ry[j], v1 += gy[j];
      }
      return std::max(global, growing_horizon(t, c, v0, v1));
    };
    double next = 2.0;
    const double remaining = 1.0 - t;
    for (std::size_t m = 0; m < moving_.size(); ++m) {
      if (scene_until[m] <= t) {
        const int s = moving_[m];
        const double r = tree_.sphere_radius(s);
        const double v = speed[static_cast<std::size_t>(s)];
        // Only distances the rest of the motion could close matter: a surface farther than
        // `reach` certifies the rest of the motion as well as any exact distance would.
        const double reach = r + floor + v * remaining + 1e-9;
        const double c = scene_->surface_distance({at(s, 0), at(s, 1), at(s, 2)}, reach) - r;
        if (c <= floor) return refuse(t, true);
        scene_until[m] = sphere_horizon(s, c);
      }
      next = std::min(next, scene_until[m]);
    }
    for (std::size_t i = 0; i < box_sphere_.size(); ++i) {
      if (box_until[i] <= t) {
        const int s = box_sphere_[i];
        const double p[3] = {at(s, 0), at(s, 1), at(s, 2)};
        const std::size_t box = static_cast<std::size_t>(box_index_[i]);
        const double c = box_distance(tree_.static_boxes()[box], box_inverse_[box], p) - tree_.sphere_radius(s);
        if (c <= floor) return refuse(t, true);
        box_until[i] = sphere_horizon(s, c);
      }
      next = std::min(next, box_until[i]);
    }
    for (std::size_t p = 0; p < pair_a_.size(); ++p) {
      if (pair_until[p] <= t) {
        const int x = pair_a_[p], y = pair_b_[p];
        const double dx = at(x, 0) - at(y, 0), dy = at(x, 1) - at(y, 1), dz = at(x, 2) - at(y, 2);
        const double c = std::sqrt(dx * dx + dy * dy + dz * dz) - tree_.sphere_radius(x) - tree_.sphere_radius(y);
        if (c <= floor) return refuse(t, true);
        pair_until[p] = pair_horizon(p, c);
      }
      next = std::min(next, pair_until[p]);
    }
    if (next >= 1.0) return result;
    // A horizon that rounding cannot move past t would stall the advancement.
    if (!(next > t)) return refuse(t, true);
    t = next;
  }
  return refuse(t, false);
}

std::string ManipulatorChecker::explain(const double* q) const {
  std::ostringstream out;
  const int d = dim();
  std::set<std::string> said;
  for (int i = 0; i < d; ++i)
    if (!(q[i] >= bounds_.lower[i] && q[i] <= bounds_.upper[i]))
      out << "joint " << tree_.joint_names()[static_cast<std::size_t>(i)] << " outside its bounds; ";
  std::vector<double> centres(3 * static_cast<std::size_t>(tree_.sphere_count()));
  tree_.sphere_centres(q, 1, centres.data());
  const std::size_t spheres = static_cast<std::size_t>(tree_.sphere_count());
  const auto at = [&](int s, int axis) { return centres[static_cast<std::size_t>(axis) * spheres + static_cast<std::size_t>(s)]; };
  for (std::size_t p = 0; p < pair_a_.size(); ++p) {
    const int x = pair_a_[p], y = pair_b_[p];
    const double dx = at(x, 0) - at(y, 0), dy = at(x, 1) - at(y, 1), dz = at(x, 2) - at(y, 2);
    if (dx * dx + dy * dy + dz * dz <= pair_reach_sq_[p])
      said.insert(tree_.body_name(tree_.sphere_body(x)) + " touches " + tree_.body_name(tree_.sphere_body(y)));
  }
  for (std::size_t i = 0; i < box_sphere_.size(); ++i) {
    const int s = box_sphere_[i];
    const double c[3] = {at(s, 0), at(s, 1), at(s, 2)};
    if (box_distance(tree_.static_boxes()[static_cast<std::size_t>(box_index_[i])], box_inverse_[static_cast<std::size_t>(box_index_[i])], c) <= tree_.sphere_radius(s))
      said.insert(tree_.body_name(tree_.sphere_body(s)) + " touches a box of the fixed base");
  }
  for (int s : moving_)
    if (scene_->sphere_touches({at(s, 0), at(s, 1), at(s, 2)}, tree_.sphere_radius(s)))
      said.insert(tree_.body_name(tree_.sphere_body(s)) + " touches an obstacle");
  for (int s : group_probe_)
    if (scene_->inside({at(s, 0), at(s, 1), at(s, 2)})) said.insert(tree_.body_name(tree_.sphere_body(s)) + " is inside an obstacle");
  for (const std::string& s : said) out << s << "; ";
  std::string text = out.str();
  if (text.size() >= 2) text.resize(text.size() - 2);
  return text;
}

}  // namespace ritstar
