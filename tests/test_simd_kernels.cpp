// Every SIMD kernel against its scalar reference (kernels/simd_*.hpp), on sizes that are not
// multiples of any vector width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the
// masked remainder paths are exercised on whatever target this CPU dispatches to.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/rng.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_distances.hpp"

namespace ritstar {
namespace {

const std::size_t kAwkwardSizes[] = {1, 2, 3, 5, 7, 9, 15, 17, 31, 33, 63, 65, 1001};

std::vector<double> uniform_values(std::size_t count, std::uint64_t seed, double lo, double hi) {
  RandomStream stream(seed, StreamId::kTesting);
  std::vector<double> values(count);
  for (double& v : values) v = stream.uniform(lo, hi);
  return values;
}

TEST(SimdDispatch, ReportsATarget) {
  EXPECT_FALSE(kernels::simd_target_name().empty());
  EXPECT_NE(kernels::simd_target_name(), "none");
  EXPECT_FALSE(kernels::simd_compiled_targets().empty());
}

TEST(SimdDistances, MatchesScalarReferenceOnAwkwardSizes) {
  for (const int d : {1, 2, 3, 6, 14}) {
    for (const std::size_t n : kAwkwardSizes) {
      const std::size_t stride = n + 3;  // a stride larger than n, as a growing index has
      const auto points = uniform_values(stride * static_cast<std::size_t>(d), 11 + n, -2.0, 2.0);
      const auto query = uniform_values(static_cast<std::size_t>(d), 5 + n, -2.0, 2.0);
      // One guard value past n checks that nothing beyond the batch is written.
      std::vector<double> simd_out(n + 1, -7.0), scalar_out(n + 1, -7.0);
      kernels::simd::squared_distances(points.data(), stride, n, d, query.data(), simd_out.data());
      kernels::scalar::squared_distances(points.data(), stride, n, d, query.data(), scalar_out.data());
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_NEAR(simd_out[i], scalar_out[i], 1e-12 * (1.0 + scalar_out[i])) << "d=" << d << " n=" << n;
      }
      EXPECT_EQ(simd_out[n], -7.0) << "wrote past the batch, d=" << d << " n=" << n;
    }
  }
}

}  // namespace
}  // namespace ritstar
