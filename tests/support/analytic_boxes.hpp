#pragma once
// Axis-aligned boxes with analytic answers (inside, first surface crossing), and the Embree scene of
// the same boxes, for the tests of the scene and of the point-robot checker.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "core/model/rng.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/mesh.hpp"

namespace ritstar::test_support {

using Vec3 = std::array<double, 3>;

// ----------------------------------------------------------------------------------------------
// Analytic boxes
// ----------------------------------------------------------------------------------------------

struct Box {
  Vec3 lo, hi;
  bool contains(const Vec3& p, double grow = 0.0) const {
    for (int i = 0; i < 3; ++i)
      if (!(p[i] >= lo[i] - grow && p[i] <= hi[i] + grow)) return false;
    return true;
  }
  Box grown(double e) const {
    Box b = *this;
    for (int i = 0; i < 3; ++i) {
      b.lo[i] -= e;
      b.hi[i] += e;
    }
    return b;
  }
  // Distance from p to the box's surface (p inside or outside).
  double surface_distance(const Vec3& p) const {
    if (contains(p)) {
      double d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) d = std::min({d, p[i] - lo[i], hi[i] - p[i]});
      return d;
    }
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = p[i] < lo[i] ? lo[i] - p[i] : (p[i] > hi[i] ? p[i] - hi[i] : 0.0);
      sq += e * e;
    }
    return std::sqrt(sq);
  }
};

// Parameters t in [0, 1] where the segment a -> b crosses the surface of the box (slab method);
// empty when it misses.
inline std::vector<double> surface_crossings(const Box& box, const Vec3& a, const Vec3& b) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] < box.lo[i] || a[i] > box.hi[i]) return {};
      continue;
    }
    double ta = (box.lo[i] - a[i]) / d, tb = (box.hi[i] - a[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return {};
  std::vector<double> out;
  if (t0 >= 0.0 && t0 <= 1.0) out.push_back(t0);
  if (t1 >= 0.0 && t1 <= 1.0 && t1 != t0) out.push_back(t1);
  return out;
}

// First surface crossing over all boxes, or -1.
inline double analytic_first_hit(const std::vector<Box>& boxes, const Vec3& a, const Vec3& b, double grow = 0.0) {
  double best = -1.0;
  for (const auto& box : boxes)
    for (double t : surface_crossings(box.grown(grow), a, b))
      if (best < 0.0 || t < best) best = t;
  return best;
}

inline bool analytic_inside(const std::vector<Box>& boxes, const Vec3& p, double grow = 0.0) {
  for (const auto& box : boxes)
    if (box.contains(p, grow)) return true;
  return false;
}

// Within eps of some box surface: the float-precision Embree answer is not decisive there.
inline bool near_surface(const std::vector<Box>& boxes, const Vec3& p, double eps) {
  for (const auto& box : boxes)
    if (box.surface_distance(p) < eps) return true;
  return false;
}

inline std::unique_ptr<EmbreeScene> scene_of(const std::vector<Box>& boxes) {
  auto scene = std::make_unique<EmbreeScene>();
  for (const auto& b : boxes) scene->add_mesh(make_box(b.lo, b.hi));
  scene->commit();
  return scene;
}

inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

inline double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

inline Vec3 random_point(RandomStream& rng, double lo, double hi) { return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)}; }

inline std::vector<Box> random_boxes(RandomStream& rng, int count) {
  std::vector<Box> boxes;
  for (int k = 0; k < count; ++k) {
    Box b;
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = rng.uniform(0.0, 0.8);
      b.hi[i] = b.lo[i] + rng.uniform(0.05, 0.4);
    }
    boxes.push_back(b);
  }
  return boxes;
}

}  // namespace ritstar::test_support
