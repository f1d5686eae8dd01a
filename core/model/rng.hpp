#pragma once
// Seeded random streams. Every random draw of the engine comes from a RandomStream built from an
// explicit (seed, stream) pair: xoshiro256** seeded through splitmix64, with our own uniform
// and normal transforms, so the numbers are the same with every standard library and at every
// thread count.
#include <cstdint>

namespace ritstar {

// Stream identifiers, so that two consumers of one seed never share draws.
enum class StreamId : std::uint64_t {
  kPlannerSampling = 1,
  kEnvironmentGeneration = 2,
  kTesting = 3,
  kVolumeMismatch = 4,  // the Monte Carlo draws of experiments/app/volume_mismatch.cpp
  kPathRefinement = 5,  // the random shortcuts of path refinement (core/search/path_refinement.hpp)
};

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t stream) noexcept;
  RandomStream(std::uint64_t seed, StreamId stream) noexcept
      : RandomStream(seed, static_cast<std::uint64_t>(stream)) {}

  std::uint64_t next_u64() noexcept;
  // Uniform on [0, 1) with 53 random bits.
  double uniform01() noexcept;
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), unbiased (rejection of the short residue class). n must be > 0.
  std::uint64_t below(std::uint64_t n) noexcept;
  // Standard normal by the Box-Muller transform (the second value is kept for the next call).
  double normal() noexcept;

 private:
  std::uint64_t state_[4];
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ritstar
