// Every SIMD kernel against its scalar reference, on sizes that are not multiples of any vector
// width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the masked remainder paths are
// exercised on whatever target this CPU dispatches to: squared distances
// and, in single precision, the candidates near a line (kernels/simd_distances.hpp).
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

TEST(SimdDistances, LineCandidatesMatchScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
    for (const int d : {1, 2, 3, 6, 14}) {
      for (const std::size_t n : kAwkwardSizes) {
        const std::size_t stride = n + 3;
        const auto values = uniform_values(stride * static_cast<std::size_t>(d), 17 + n, -1.0, 1.0);
        const std::vector<float> points(values.begin(), values.end());
        const auto query_values = uniform_values(static_cast<std::size_t>(d), 19 + n, -0.5, 0.5);
        const std::vector<float> query(query_values.begin(), query_values.end());
        auto raw_direction = uniform_values(static_cast<std::size_t>(d), 23 + n, -1.0, 1.0);
        double norm = 0.0;
        for (const double e : raw_direction) norm += e * e;
        std::vector<float> direction;
        for (const double e : raw_direction) direction.push_back(static_cast<float>(e / std::sqrt(norm)));
        // Limits that keep some of the points and drop others, in every dimension.
        const float max_dist2 = 0.45f * static_cast<float>(d);
        const float max_across2 = 0.3f * static_cast<float>(d);
        std::vector<std::uint32_t> simd_out(n + 1, 7777u), scalar_out(n + 1, 7777u);
        const std::size_t simd_kept = kernels::simd::line_candidates(
            points.data(), stride, n, d, query.data(), direction.data(), max_dist2, max_across2, simd_out.data());
        const std::size_t scalar_kept = kernels::scalar::line_candidates(
            points.data(), stride, n, d, query.data(), direction.data(), max_dist2, max_across2, scalar_out.data());
        EXPECT_EQ(simd_out[simd_kept], 7777u) << "wrote past the kept indices, d=" << d << " n=" << n;
        simd_out.resize(simd_kept);
        scalar_out.resize(scalar_kept);
        EXPECT_TRUE(std::is_sorted(simd_out.begin(), simd_out.end()));
        // The two agree on every point not within rounding of a limit (fused multiply-adds round
        // differently from the scalar products); with these inputs that is every point.
        std::size_t near_a_limit = 0;
        for (std::size_t i = 0; i < n; ++i) {
          double dist2 = 0.0, along = 0.0;
          for (int k = 0; k < d; ++k) {
            const double diff = static_cast<double>(points[static_cast<std::size_t>(k) * stride + i]) -
                                static_cast<double>(query[static_cast<std::size_t>(k)]);
            dist2 += diff * diff;
            along += diff * static_cast<double>(direction[static_cast<std::size_t>(k)]);
          }
          const bool near_limit =
              std::abs(dist2 - max_dist2) < 1e-5 || std::abs(dist2 - along * along - max_across2) < 1e-5;
          near_a_limit += near_limit ? 1 : 0;
          const bool in_simd = std::binary_search(simd_out.begin(), simd_out.end(), static_cast<std::uint32_t>(i));
          const bool in_scalar =
              std::binary_search(scalar_out.begin(), scalar_out.end(), static_cast<std::uint32_t>(i));
          const bool expected = dist2 <= max_dist2 && dist2 - along * along <= max_across2;
          if (!near_limit) {
            ASSERT_EQ(in_simd, expected) << "d=" << d << " n=" << n << " i=" << i;
            ASSERT_EQ(in_scalar, expected) << "d=" << d << " n=" << n << " i=" << i;
          }
        }
        EXPECT_EQ(near_a_limit, 0u);
        if (n == 1001) {  // the inputs exercise both outcomes
          EXPECT_GT(simd_kept, 0u) << "d=" << d;
          EXPECT_LT(simd_kept, n) << "d=" << d;
        }
      }
    }
  });
}

}  // namespace
}  // namespace ritstar
