// Unit tests of the Embree scene (geometry/embree_scene.hpp) against brute-force analytic box
// computations: inside, first hits, packets, and the sphere queries of the manipulator checker.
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
#include <Eigen/Dense>

#include "core/model/rng.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/mesh.hpp"
#include "tests/support/analytic_boxes.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// ----------------------------------------------------------------------------------------------
// EmbreeScene
// ----------------------------------------------------------------------------------------------

TEST(EmbreeScene, EmptySceneIsFree) {
  EmbreeScene scene;
  scene.commit();
  EXPECT_EQ(scene.geometry_count(), 0u);
  EXPECT_FALSE(scene.inside({0.5, 0.5, 0.5}));
  EXPECT_LT(scene.first_hit({0, 0, 0}, {1, 1, 1}), 0.0);
  EXPECT_FALSE(scene.segment_blocked({0, 0, 0}, {1, 1, 1}));
}

TEST(EmbreeScene, InsideMatchesBruteForceForOverlappingBoxes) {
  RandomStream rng(1, StreamId::kTesting);
  for (int trial = 0; trial < 5; ++trial) {
    auto boxes = random_boxes(rng, 8);
    // Force genuine overlaps and a nested pair: a point in the overlap is inside two solids, so
    // a parity count over the whole scene would call it outside.
    boxes.push_back(Box{{0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}});
    boxes.push_back(Box{{0.4, 0.4, 0.4}, {0.8, 0.8, 0.8}});
    boxes.push_back(Box{{0.45, 0.1, 0.1}, {0.55, 0.2, 0.3}});  // nested inside the next one
    boxes.push_back(Box{{0.3, 0.0, 0.0}, {0.7, 0.35, 0.4}});
    const auto scene = scene_of(boxes);
    EXPECT_EQ(scene->geometry_count(), boxes.size());
    int checked = 0, inside = 0, multiply_covered = 0;
    for (int p = 0; p < 4000; ++p) {
      const Vec3 x = random_point(rng, -0.1, 1.3);
      if (near_surface(boxes, x, 1e-4)) continue;
      ++checked;
      const bool expected = analytic_inside(boxes, x);
      int cover = 0;
      for (const auto& b : boxes) cover += b.contains(x);
      multiply_covered += cover >= 2;
      inside += expected;
      EXPECT_EQ(scene->inside(x), expected) << "(" << x[0] << ", " << x[1] << ", " << x[2] << ") covered by " << cover;
    }
    EXPECT_GT(checked, 3800);
    EXPECT_GT(inside, 200);
    EXPECT_GT(multiply_covered, 20);
    // The overlap and the nested box explicitly.
    EXPECT_TRUE(scene->inside({0.5, 0.5, 0.5}));
    EXPECT_TRUE(scene->inside({0.5, 0.15, 0.2}));
  }
}

TEST(EmbreeScene, FirstHitAndBlockedMatchBruteForce) {
  RandomStream rng(2, StreamId::kTesting);
  int hits = 0, misses = 0, checked = 0, from_inside = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const auto boxes = random_boxes(rng, 10);
    const auto scene = scene_of(boxes);
    for (int s = 0; s < 2000; ++s) {
      const Vec3 a = random_point(rng, -0.2, 1.2);
      // Mix long and short segments.
      Vec3 b = random_point(rng, -0.2, 1.2);
      if (s % 3 == 0) b = lerp(a, b, 0.1);
      const double length = distance(a, b);
      if (length < 1e-3) continue;
      // Skip segments whose answer changes when every box grows or shrinks by 1e-4 (grazing an
      // edge, or an end within float precision of a face).
      const double eps = 1e-4;
      const double t = analytic_first_hit(boxes, a, b);
      const double t_grown = analytic_first_hit(boxes, a, b, eps);
      const double t_shrunk = analytic_first_hit(boxes, a, b, -eps);
      if ((t < 0) != (t_grown < 0) || (t < 0) != (t_shrunk < 0)) continue;
      if (t >= 0 && (std::abs(t_grown - t) * length > 10 * eps || std::abs(t_shrunk - t) * length > 10 * eps)) continue;
      if (near_surface(boxes, a, eps) || near_surface(boxes, b, eps)) continue;
      ++checked;
      from_inside += analytic_inside(boxes, a);
      const double got = scene->first_hit(a, b);
      if (t < 0) {
        ++misses;
        EXPECT_LT(got, 0.0) << "segment should be free";
        EXPECT_FALSE(scene->segment_blocked(a, b));
      } else {
        ++hits;
        EXPECT_GE(got, 0.0) << "segment should hit at t = " << t;
        EXPECT_LE(got, 1.0);
        EXPECT_NEAR(got * length, t * length, 1e-5) << "first hit";
        EXPECT_TRUE(scene->segment_blocked(a, b));
      }
    }
  }
  EXPECT_GT(checked, 9000);
  EXPECT_GT(hits, 2000);
  EXPECT_GT(misses, 2000);
  EXPECT_GT(from_inside, 100);  // segments starting inside a solid hit its surface from within
}

// Packets answer exactly as single rays do, segment for segment (same float rays, so the same
// hits), for counts below, at and above the packet width; no segment is skipped as grazing.
TEST(EmbreeScene, PacketQueriesEqualSingleQueries) {
  RandomStream rng(3, StreamId::kTesting);
  int hits = 0, total = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto boxes = random_boxes(rng, 10);
    const auto scene = scene_of(boxes);
    for (const int count : {1, 5, 15, 16, 17, 40, 64}) {
      std::vector<Vec3> a(static_cast<std::size_t>(count)), b(static_cast<std::size_t>(count));
      const Vec3 hub = random_point(rng, -0.2, 1.2);
      for (int i = 0; i < count; ++i) {
        // Alternately a fan from one origin (a vertex and its neighbours) and unrelated segments.
        a[i] = count % 2 == 0 ? hub : random_point(rng, -0.2, 1.2);
        b[i] = i % 3 == 0 ? lerp(a[i], random_point(rng, -0.2, 1.2), 0.1) : random_point(rng, -0.2, 1.2);
      }
      std::vector<double> t(static_cast<std::size_t>(count), 9.0);
      std::unique_ptr<bool[]> blocked(new bool[static_cast<std::size_t>(count)]);
      scene->first_hits(a.data(), b.data(), count, t.data());
      scene->segments_blocked(a.data(), b.data(), count, blocked.get());
      for (int i = 0; i < count; ++i) {
        ++total;
        const double single = scene->first_hit(a[i], b[i]);
        hits += single >= 0.0;
        EXPECT_EQ(t[i], single) << "segment " << i << " of " << count;
        EXPECT_EQ(blocked[i], scene->segment_blocked(a[i], b[i])) << "segment " << i << " of " << count;
        EXPECT_EQ(blocked[i], single >= 0.0) << "segment " << i << " of " << count;
      }
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(total - hits, 200);
  EmbreeScene empty;
  empty.commit();
  const Vec3 a[2] = {{0, 0, 0}, {1, 1, 1}}, b[2] = {{1, 1, 1}, {0, 0, 0}};
  double t[2] = {5, 5};
  bool blocked[2] = {true, true};
  empty.first_hits(a, b, 2, t);
  empty.segments_blocked(a, b, 2, blocked);
  EXPECT_LT(t[0], 0.0);
  EXPECT_LT(t[1], 0.0);
  EXPECT_FALSE(blocked[0] || blocked[1]);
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

}  // namespace
}  // namespace ritstar
