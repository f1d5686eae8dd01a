#pragma once
// A seeded random source for the kernels' tests. The kernels wing sits below core, so its tests
// cannot use core/model/rng's RandomStream; std::mt19937_64 is specified to the bit by the
// standard, and the transforms below are our own (never a std:: distribution, whose output
// differs between standard libraries), so every run draws the same inputs on every platform.
#include <cstdint>
#include <random>

namespace ritstar::test_support {

class TestRandom {
 public:
  explicit TestRandom(std::uint64_t seed) : engine_(seed) {}
  // Uniform on [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n) for the small n of the tests (the bias of n / 2^53 is immaterial).
  std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>(uniform01() * static_cast<double>(n)); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace ritstar::test_support
