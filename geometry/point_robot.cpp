#include "geometry/point_robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ritstar {

PointRobotChecker::PointRobotChecker(int dim, const Bounds& bounds, std::unique_ptr<EmbreeScene> scene)
    : dim_(dim), bounds_(bounds), scene_(std::move(scene)) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("a point robot lives in 2-D or 3-D");
}

std::array<double, 3> PointRobotChecker::lift(const double* x) const noexcept {
  return {x[0], x[1], dim_ == 3 ? x[2] : 0.0};
}

bool PointRobotChecker::is_state_valid(const double* x) const noexcept {
  return bounds_.contains(x) && !scene_->inside(lift(x));
}

MotionCheck PointRobotChecker::continuous_result(const double* a, const double* b, double t,
                                                 double* first_hit) const noexcept {
  MotionCheck result;
  result.checks = 1;
  if (t >= 0.0) {
    result.valid = false;
    if (first_hit != nullptr) {
      for (int i = 0; i < dim_; ++i) first_hit[i] = a[i] + t * (b[i] - a[i]);
      result.has_hit = true;
    }
  }
  return result;
}

void PointRobotChecker::check_motions(const double* const* a, const double* const* b, int count,
                                      const MotionCheckSettings& settings, MotionCheck* out,
                                      double* first_hits) const noexcept {
  if (!tests_whole_motion(settings.mode)) {
    ValidityChecker::check_motions(a, b, count, settings, out, first_hits);
    return;
  }
  constexpr int kWidth = EmbreeScene::kPacketWidth;
  // A packet pays for its traversal whatever the number of live lanes: measured on the 2-D and
  // 3-D environments (bench/README.md, "Collision: single vs packet queries"), a packet of 4
  // edges is 3-16% slower than 4 single rays, one of 6 already 13-27% faster, one of 16 1.5-1.7x
  // (first hits) and 2.6-2.8x (occlusion) faster. Smaller groups therefore go one ray at a
  // time; both paths give the same answers, so the split never changes a result.
  constexpr int kMinPacketLanes = 6;
  std::array<double, 3> from[kWidth], to[kWidth];
  double t[kWidth];
  bool blocked[kWidth];
  for (int first = 0; first < count; first += kWidth) {
    const int lanes = std::min(kWidth, count - first);
    if (lanes < kMinPacketLanes) {
      ValidityChecker::check_motions(a + first, b + first, lanes, settings, out + first,
                                     first_hits != nullptr ? first_hits + static_cast<std::ptrdiff_t>(first) * dim_ : nullptr);
      continue;
    }
    for (int i = 0; i < lanes; ++i) {
      from[i] = lift(a[first + i]);
      to[i] = lift(b[first + i]);
    }
    if (first_hits != nullptr) {
      scene_->first_hits(from, to, lanes, t);
    } else {
      // Validity alone: an occlusion packet, which stops at any hit.
      scene_->segments_blocked(from, to, lanes, blocked);
      for (int i = 0; i < lanes; ++i) t[i] = blocked[i] ? 0.0 : -1.0;
    }
    for (int i = 0; i < lanes; ++i) {
      const int k = first + i;
      out[k] = continuous_result(a[k], b[k], t[i], first_hits != nullptr ? first_hits + static_cast<std::ptrdiff_t>(k) * dim_ : nullptr);
    }
  }
}

MotionCheck PointRobotChecker::check_motion(const double* a, const double* b, const MotionCheckSettings& settings,
                                            double* first_hit) const noexcept {
  if (tests_whole_motion(settings.mode)) return continuous_result(a, b, scene_->first_hit(lift(a), lift(b)), first_hit);
  MotionCheck result;
  double length_sq = 0.0;
  for (int i = 0; i < dim_; ++i) length_sq += (b[i] - a[i]) * (b[i] - a[i]);
  const int steps = std::max(settings.checks_per_edge, static_cast<int>(std::ceil(std::sqrt(length_sq) / settings.max_step)));
  double point[3];
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    for (int i = 0; i < dim_; ++i) point[i] = a[i] + t * (b[i] - a[i]);
    ++result.checks;
    if (!is_state_valid(point)) {
      result.valid = false;
      if (first_hit != nullptr) {
        for (int i = 0; i < dim_; ++i) first_hit[i] = point[i];
        result.has_hit = true;
      }
      return result;
    }
  }
  return result;
}

}  // namespace ritstar
