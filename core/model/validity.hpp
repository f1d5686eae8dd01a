#pragma once
// Validity checking as the planners see it. Implementations (geometry/) are immutable and safe to
// call from several threads at once.
#include <cstddef>
#include <cstdint>

namespace ritstar {

enum class CollisionMode {
  kContinuous,  // exact: the whole segment is tested (a ray query for a point robot)
  kDiscrete,    // the paper's mode: states at a fixed resolution along the edge (Table III)
  // Continuous with a guarantee that covers rounding: an accepted motion keeps a small positive
  // clearance all along (for a manipulator, conservative advancement refusing at a clearance of at
  // most ManipulatorChecker::kCertifiedClearance; for a point robot the exact segment query, as
  // kContinuous). The check every returned path passes (path_is_valid_exact).
  kCertified,
};

// True for the modes that test the whole segment rather than states along it.
constexpr bool tests_whole_motion(CollisionMode mode) noexcept {
  return mode != CollisionMode::kDiscrete;
}

struct MotionCheckSettings {
  CollisionMode mode = CollisionMode::kContinuous;
  // Discrete mode: the edge is checked at max(checks_per_edge, ceil(length / max_step)) evenly
  // spaced interior states plus its end state. Table III gives n_c = 10 and l_max = 0.05 (2-D,
  // 3-D) or 0.10 rad (6-D, 14-D); we read l_max as the largest spacing between checked states,
  // so long edges are never checked more coarsely than l_max.
  int checks_per_edge = 10;
  double max_step = 0.05;
};

struct MotionCheck {
  bool valid = true;
  bool has_hit = false;       // first_hit was written (the first collision along the edge)
  std::uint32_t checks = 0;   // collision queries spent
};

class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  virtual int dim() const noexcept = 0;
  virtual bool is_state_valid(const double* x) const noexcept = 0;
  // Checks the straight motion from a to b; both ends are assumed valid states. On collision,
  // when a first colliding point is known it is written to first_hit (dim values).
  virtual MotionCheck check_motion(const double* a, const double* b,
                                   const MotionCheckSettings& settings,
                                   double* first_hit) const noexcept = 0;
  // Checks count motions a[i] -> b[i] at once: out[i] is what check_motion(a[i], b[i], settings,
  // hit_i) returns, with hit_i = first_hits + i * dim() (or nullptr when first_hits is nullptr,
  // the validity alone being wanted); rows of motions found free are left untouched. A batch
  // lets a checker trace several motions together (the point robot's Embree ray packets); this
  // default checks them one at a time.
  virtual void check_motions(const double* const* a, const double* const* b, int count,
                             const MotionCheckSettings& settings, MotionCheck* out,
                             double* first_hits) const noexcept {
    for (int i = 0; i < count; ++i)
      out[i] = check_motion(a[i], b[i], settings,
                            first_hits != nullptr ? first_hits + static_cast<std::ptrdiff_t>(i) * dim() : nullptr);
  }
};

}  // namespace ritstar
