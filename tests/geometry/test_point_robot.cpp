// Unit tests of the point-robot validity checker (geometry/point_robot.hpp) in continuous and
// discrete mode, against brute-force analytic box computations.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/error.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/point_robot.hpp"
#include "tests/support/analytic_boxes.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// ----------------------------------------------------------------------------------------------
// PointRobotChecker
// ----------------------------------------------------------------------------------------------

Bounds unit_bounds(int d) { return Bounds{VectorX::Zero(d), VectorX::Ones(d)}; }

TEST(PointRobot, RejectsUnsupportedDimensions) {
  EXPECT_THROW(PointRobotChecker(1, unit_bounds(1), std::make_unique<EmbreeScene>()), std::invalid_argument);
  EXPECT_THROW(PointRobotChecker(4, unit_bounds(4), std::make_unique<EmbreeScene>()), std::invalid_argument);
}

// 2-D obstacles are prisms through the plane z = 0.
std::vector<Box> random_rectangles(RandomStream& rng, int count) {
  std::vector<Box> boxes = random_boxes(rng, count);
  for (auto& b : boxes) {
    b.lo[2] = -1.0;
    b.hi[2] = 1.0;
  }
  return boxes;
}

Vec3 lift(const double* x, int d) { return {x[0], x[1], d == 3 ? x[2] : 0.0}; }

class PointRobotModes : public ::testing::TestWithParam<int> {};

TEST_P(PointRobotModes, StateValidity) {
  const int d = GetParam();
  RandomStream rng(10 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 6) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  EXPECT_EQ(checker.dim(), d);
  int invalid = 0;
  for (int p = 0; p < 3000; ++p) {
    double x[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) x[i] = rng.uniform(-0.1, 1.1);
    const Vec3 q = lift(x, d);
    if (near_surface(boxes, q, 1e-4)) continue;
    bool in_bounds = true;
    for (int i = 0; i < d; ++i) in_bounds &= x[i] >= 0.0 && x[i] <= 1.0;
    const bool expected = in_bounds && !analytic_inside(boxes, q);
    invalid += !expected;
    EXPECT_EQ(checker.is_state_valid(x), expected);
  }
  EXPECT_GT(invalid, 300);
}

TEST_P(PointRobotModes, ContinuousFirstHitIsOnASurfaceAndThePrefixIsFree) {
  const int d = GetParam();
  RandomStream rng(20 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  MotionCheckSettings settings;
  settings.mode = CollisionMode::kContinuous;
  int collisions = 0, free_edges = 0;
  for (int s = 0; s < 3000; ++s) {
    double a[3] = {0.0, 0.0, 0.0}, b[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) {
      a[i] = rng.uniform(0.0, 1.0);
      b[i] = rng.uniform(0.0, 1.0);
    }
    const Vec3 la = lift(a, d), lb = lift(b, d);
    if (!checker.is_state_valid(a) || !checker.is_state_valid(b)) continue;  // ends must be valid
    if (near_surface(boxes, la, 1e-4) || near_surface(boxes, lb, 1e-4)) continue;
    const double length = distance(la, lb);
    const double t = analytic_first_hit(boxes, la, lb);
    const double t_grown = analytic_first_hit(boxes, la, lb, 1e-4), t_shrunk = analytic_first_hit(boxes, la, lb, -1e-4);
    if ((t < 0) != (t_grown < 0) || (t < 0) != (t_shrunk < 0)) continue;  // grazing
    double hit[3] = {-7.0, -7.0, -7.0};
    const MotionCheck check = checker.check_motion(a, b, settings, hit);
    EXPECT_EQ(check.checks, 1u);
    if (t < 0) {
      ++free_edges;
      EXPECT_TRUE(check.valid);
      EXPECT_FALSE(check.has_hit);
      continue;
    }
    ++collisions;
    ASSERT_FALSE(check.valid);
    ASSERT_TRUE(check.has_hit);
    const Vec3 h = lift(hit, d);
    // The hit lies on the segment...
    double along = 0.0;
    for (int i = 0; i < d; ++i) along += (hit[i] - a[i]) * (b[i] - a[i]);
    along /= length * length;
    EXPECT_NEAR(distance(h, lerp(la, lb, along)), 0.0, 1e-9);
    // ...on the surface of some box...
    double surface = std::numeric_limits<double>::infinity();
    for (const auto& box : boxes) surface = std::min(surface, box.surface_distance(h));
    EXPECT_LT(surface, 1e-5);
    EXPECT_NEAR(along * length, t * length, 1e-5);
    // ...and everything before it is free.
    for (int k = 0; k < 50; ++k) {
      const double u = (along - 2e-4 / length) * k / 49.0;
      if (u <= 0.0) break;
      double x[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < d; ++i) x[i] = a[i] + u * (b[i] - a[i]);
      EXPECT_TRUE(checker.is_state_valid(x)) << "prefix state at u = " << u << " (hit at " << along << ")";
    }
    // Without an output buffer the collision is still reported.
    const MotionCheck blind = checker.check_motion(a, b, settings, nullptr);
    EXPECT_FALSE(blind.valid);
    EXPECT_FALSE(blind.has_hit);
  }
  EXPECT_GT(collisions, 300);
  EXPECT_GT(free_edges, 300);
}

// The batch entry gives, motion for motion, what check_motion gives, in both modes, with and
// without first hits, for batch sizes around the packet width.
TEST_P(PointRobotModes, CheckMotionsEqualsCheckMotionOneByOne) {
  const int d = GetParam();
  RandomStream rng(40 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  int invalid = 0, total = 0;
  for (const CollisionMode mode : {CollisionMode::kContinuous, CollisionMode::kDiscrete}) {
    MotionCheckSettings settings;
    settings.mode = mode;
    for (const int count : {1, 5, 7, 16, 21, 23, 48}) {
      std::vector<double> from(static_cast<std::size_t>(count * d)), to(static_cast<std::size_t>(count * d));
      std::vector<const double*> a, b;
      for (int k = 0; k < count; ++k) {
        do {
          for (int i = 0; i < d; ++i) from[k * d + i] = rng.uniform(0.0, 1.0);
        } while (!checker.is_state_valid(&from[k * d]));
        do {
          for (int i = 0; i < d; ++i) to[k * d + i] = rng.uniform(0.0, 1.0);
        } while (!checker.is_state_valid(&to[k * d]));
        a.push_back(&from[k * d]);
        b.push_back(&to[k * d]);
      }
      std::vector<MotionCheck> batch(static_cast<std::size_t>(count)), blind(static_cast<std::size_t>(count));
      std::vector<double> hits(static_cast<std::size_t>(count * d), -7.0);
      checker.check_motions(a.data(), b.data(), count, settings, batch.data(), hits.data());
      checker.check_motions(a.data(), b.data(), count, settings, blind.data(), nullptr);
      for (int k = 0; k < count; ++k) {
        ++total;
        double hit[3] = {-7.0, -7.0, -7.0};
        const MotionCheck single = checker.check_motion(a[k], b[k], settings, hit);
        invalid += !single.valid;
        EXPECT_EQ(batch[k].valid, single.valid) << k;
        EXPECT_EQ(batch[k].has_hit, single.has_hit) << k;
        EXPECT_EQ(batch[k].checks, single.checks) << k;
        for (int i = 0; i < d; ++i) EXPECT_EQ(hits[k * d + i], hit[i]) << k;  // untouched rows stay -7
        const MotionCheck single_blind = checker.check_motion(a[k], b[k], settings, nullptr);
        EXPECT_EQ(blind[k].valid, single_blind.valid) << k;
        EXPECT_FALSE(blind[k].has_hit);
        EXPECT_EQ(blind[k].checks, single_blind.checks) << k;
      }
    }
  }
  EXPECT_GT(invalid, 50);
  EXPECT_GT(total - invalid, 50);
}

TEST_P(PointRobotModes, DiscreteChecksTheRightStatesAndReportsTheFirstCollidingOne) {
  const int d = GetParam();
  RandomStream rng(30 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  MotionCheckSettings settings;
  settings.mode = CollisionMode::kDiscrete;
  settings.checks_per_edge = 10;
  settings.max_step = 0.05;
  int collisions = 0, free_edges = 0, long_edges = 0;
  for (int s = 0; s < 3000; ++s) {
    double a[3] = {0.0, 0.0, 0.0}, b[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) {
      a[i] = rng.uniform(0.0, 1.0);
      b[i] = rng.uniform(0.0, 1.0);
    }
    if (s % 4 == 0)
      for (int i = 0; i < d; ++i) b[i] = a[i] + 0.1 * (b[i] - a[i]);  // short: n_c states
    if (!checker.is_state_valid(a) || !checker.is_state_valid(b)) continue;
    double length = 0.0;
    for (int i = 0; i < d; ++i) length += (b[i] - a[i]) * (b[i] - a[i]);
    length = std::sqrt(length);
    const double ratio = length / settings.max_step;
    if (std::abs(ratio - std::round(ratio)) < 1e-9) continue;  // avoid ceil() ties
    const int steps = std::max(10, static_cast<int>(std::ceil(ratio)));
    long_edges += steps > 10;
    // The states after a, b included, and the first one inside an obstacle.
    int first = 0;
    bool ambiguous = false;
    for (int k = 1; k <= steps; ++k) {
      double x[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < d; ++i) x[i] = a[i] + (static_cast<double>(k) / steps) * (b[i] - a[i]);
      const Vec3 q = lift(x, d);
      if (near_surface(boxes, q, 1e-4)) {
        ambiguous = true;
        break;
      }
      if (analytic_inside(boxes, q)) {
        first = k;
        break;
      }
    }
    if (ambiguous) continue;
    double hit[3] = {-7.0, -7.0, -7.0};
    const MotionCheck check = checker.check_motion(a, b, settings, hit);
    if (first == 0) {
      ++free_edges;
      EXPECT_TRUE(check.valid);
      EXPECT_FALSE(check.has_hit);
      EXPECT_EQ(check.checks, static_cast<std::uint32_t>(steps)) << "length " << length;
    } else {
      ++collisions;
      EXPECT_FALSE(check.valid);
      EXPECT_TRUE(check.has_hit);
      EXPECT_EQ(check.checks, static_cast<std::uint32_t>(first));
      for (int i = 0; i < d; ++i) EXPECT_NEAR(hit[i], a[i] + (static_cast<double>(first) / steps) * (b[i] - a[i]), 1e-12);
    }
  }
  EXPECT_GT(collisions, 200);
  EXPECT_GT(free_edges, 200);
  EXPECT_GT(long_edges, 200);
}

TEST(PointRobot, DiscreteModeFindsObstacleBetweenCoarseStatesOnlyWithFineSteps) {
  // A thin wall at x in [0.52, 0.53] between two valid ends: with n_c = 2 and a huge l_max the
  // two checked states (t = 0.5, 1) miss it; with l_max = 0.005 the 200 states find it.
  const std::vector<Box> wall = {Box{{0.52, -1.0, -1.0}, {0.53, 2.0, 2.0}}};
  PointRobotChecker checker(2, unit_bounds(2), scene_of(wall));
  const double a[2] = {0.0, 0.5}, b[2] = {1.0, 0.5};
  MotionCheckSettings coarse;
  coarse.mode = CollisionMode::kDiscrete;
  coarse.checks_per_edge = 2;
  coarse.max_step = 10.0;
  const MotionCheck miss = checker.check_motion(a, b, coarse, nullptr);
  EXPECT_TRUE(miss.valid);
  EXPECT_EQ(miss.checks, 2u);
  MotionCheckSettings fine = coarse;
  fine.max_step = 0.0049;  // ceil(1 / 0.0049) = 205 states
  double hit[2];
  const MotionCheck found = checker.check_motion(a, b, fine, hit);
  EXPECT_FALSE(found.valid);
  EXPECT_TRUE(found.has_hit);
  EXPECT_GE(hit[0], 0.52);
  EXPECT_LE(hit[0], 0.53);
  EXPECT_EQ(found.checks, static_cast<std::uint32_t>(std::ceil(hit[0] * 205 - 1e-9)));
  // The continuous mode finds the wall's face exactly.
  MotionCheckSettings exact;
  exact.mode = CollisionMode::kContinuous;
  const MotionCheck face = checker.check_motion(a, b, exact, hit);
  EXPECT_FALSE(face.valid);
  EXPECT_NEAR(hit[0], 0.52, 1e-6);
  EXPECT_NEAR(hit[1], 0.5, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Dims, PointRobotModes, ::testing::Values(2, 3));

}  // namespace
}  // namespace ritstar
