#pragma once
// For the tests of the SIMD kernels: sizes that are not multiples of any vector width, the
// dimensions of the paper's scenes, seeded inputs, and a loop over every compiled SIMD target.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/simd_dispatch.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar::test_support {

inline constexpr std::size_t kAwkwardSizes[] = {1, 2, 3, 5, 7, 9, 15, 17, 31, 33, 63, 65, 1001};
inline constexpr int kDims[] = {1, 2, 3, 6, 14};
inline constexpr double kGuard = -7.0;  // one value past n checks that nothing beyond the batch is written

inline std::vector<double> uniform_values(std::size_t count, std::uint64_t seed, double lo, double hi) {
  TestRandom stream(seed);
  std::vector<double> values(count);
  for (double& v : values) v = stream.uniform(lo, hi);
  return values;
}

// Runs body once per compiled target this CPU supports (AVX3, AVX2, SSE4, ... on an AVX-512
// machine), so every code path is checked here, then restores the best target.
template <class Body>
void for_each_target(const Body& body) {
  for (const std::string& target : kernels::simd_compiled_targets()) {
    ASSERT_TRUE(kernels::simd_select_target_for_testing(target));
    ASSERT_EQ(kernels::simd_target_name(), target);
    SCOPED_TRACE("target " + target);
    body();
  }
  kernels::simd_select_target_for_testing("");
}

inline std::size_t rows(int d) { return static_cast<std::size_t>(d); }

}  // namespace ritstar::test_support
