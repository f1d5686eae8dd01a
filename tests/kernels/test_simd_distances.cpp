// Every SIMD kernel against its scalar reference, on sizes that are not multiples of any vector
// width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the masked remainder paths are
// exercised on whatever target this CPU dispatches to: squared distances
// (kernels/simd_distances.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_distances.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

using namespace test_support;

TEST(SimdDistances, MatchesScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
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
  });
}

TEST(SimdDistances, DistancesAndProjectionsMatchScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
    for (const int d : {1, 2, 3, 6, 14}) {
      for (const std::size_t n : kAwkwardSizes) {
        const std::size_t stride = n + 3;
        const auto points = uniform_values(stride * static_cast<std::size_t>(d), 13 + n, -2.0, 2.0);
        const auto query = uniform_values(static_cast<std::size_t>(d), 7 + n, -2.0, 2.0);
        const auto direction = uniform_values(static_cast<std::size_t>(d), 9 + n, -1.0, 1.0);
        std::vector<double> dist2(n + 1, -7.0), along(n + 1, -7.0), scalar_dist2(n + 1), scalar_along(n + 1), plain(n);
        kernels::simd::distances_and_projections(points.data(), stride, n, d, query.data(), direction.data(),
                                                 dist2.data(), along.data());
        kernels::scalar::distances_and_projections(points.data(), stride, n, d, query.data(), direction.data(),
                                                   scalar_dist2.data(), scalar_along.data());
        kernels::simd::squared_distances(points.data(), stride, n, d, query.data(), plain.data());
        for (std::size_t i = 0; i < n; ++i) {
          // The distances are squared_distances' own, bit for bit (CARM relies on nothing less).
          ASSERT_EQ(dist2[i], plain[i]) << "d=" << d << " n=" << n;
          // Fused multiply-adds round differently from the scalar products.
          ASSERT_NEAR(dist2[i], scalar_dist2[i], 1e-12 * (1.0 + scalar_dist2[i])) << "d=" << d;
          ASSERT_NEAR(along[i], scalar_along[i], 1e-12 * (1.0 + d)) << "d=" << d;
        }
        EXPECT_EQ(dist2[n], -7.0) << "wrote past the batch, d=" << d << " n=" << n;
        EXPECT_EQ(along[n], -7.0) << "wrote past the batch, d=" << d << " n=" << n;
      }
    }
  });
}

}  // namespace
}  // namespace ritstar
