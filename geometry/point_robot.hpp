#pragma once
// Validity for a point robot in 2-D or 3-D among triangle-mesh obstacles. 2-D scenes live in the
// plane z = 0 of a 3-D Embree scene (rectangles become prisms through that plane).
#include <memory>

#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "geometry/embree_scene.hpp"

namespace ritstar {

class PointRobotChecker final : public ValidityChecker {
 public:
  PointRobotChecker(int dim, const Bounds& bounds, std::unique_ptr<EmbreeScene> scene);

  int dim() const noexcept override { return dim_; }
  // Inside the bounds and inside no obstacle.
  bool is_state_valid(const double* x) const noexcept override;
  // Continuous: one segment query (a ray with tfar at the edge's end); the first hit is exact.
  // Discrete: max(n_c, ceil(length / l_max)) evenly spaced states after a, b included; the first
  // state found in collision is the hit.
  MotionCheck check_motion(const double* a, const double* b, const MotionCheckSettings& settings,
                           double* first_hit) const noexcept override;
  // Continuous mode: the motions go to Embree 16 at a time as ray packets (rtcIntersect16 when
  // first hits are wanted, rtcOccluded16 otherwise), each answer equal to check_motion's; a
  // group of fewer than 6 (where a packet is slower) goes one ray at a time. Discrete mode: one
  // motion at a time (ValidityChecker's loop; its states' inside tests are not packetised).
  void check_motions(const double* const* a, const double* const* b, int count, const MotionCheckSettings& settings,
                     MotionCheck* out, double* first_hits) const noexcept override;

  const EmbreeScene& scene() const noexcept { return *scene_; }

 private:
  std::array<double, 3> lift(const double* x) const noexcept;
  // The continuous result for a segment whose first hit is at parameter t (negative: free).
  MotionCheck continuous_result(const double* a, const double* b, double t, double* first_hit) const noexcept;

  int dim_;
  Bounds bounds_;
  std::unique_ptr<EmbreeScene> scene_;
};

}  // namespace ritstar
