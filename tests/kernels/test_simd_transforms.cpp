// Every SIMD kernel against its scalar reference, on sizes that are not multiples of any vector
// width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the masked remainder paths are
// exercised on whatever target this CPU dispatches to: affine and
// prolate-hyperspheroid transforms (kernels/simd_transforms.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kernels/hyperspheroid.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_transforms.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// Output rows of stride n + 1: the last entry of each row is the guard.
void expect_rows_close(const std::vector<double>& simd_out, const std::vector<double>& scalar_out, std::size_t n,
                       int d, double rel, const char* what) {
  for (int r = 0; r < d; ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = rows(r) * (n + 1) + i;
      ASSERT_NEAR(simd_out[at], scalar_out[at], rel * (1.0 + std::abs(scalar_out[at]))) << what << " d=" << d << " n=" << n;
    }
    EXPECT_EQ(simd_out[rows(r) * (n + 1) + n], kGuard) << what << " wrote past the batch, d=" << d << " n=" << n;
  }
}

TEST(SimdTransforms, AffineAndHyperspheroidMatchScalarReference) {
  for_each_target([&] {
    for (const int d : kDims) {
      const auto matrix = uniform_values(rows(d) * rows(d), 140 + static_cast<std::uint64_t>(d), -1.0, 1.0);
      const auto radii = uniform_values(rows(d), 150, 0.1, 3.0);
      const auto centre = uniform_values(rows(d), 160, -2.0, 2.0);
      for (const std::size_t n : kAwkwardSizes) {
        const std::size_t stride = n + 3;
        const auto in = uniform_values(stride * rows(d), 170 + n, -1.0, 1.0);
        std::vector<double> simd_out((n + 1) * rows(d), kGuard), scalar_out((n + 1) * rows(d), kGuard);
        kernels::simd::affine_transform(matrix.data(), nullptr, in.data(), stride, n, d, simd_out.data(), n + 1);
        kernels::scalar::affine_transform(matrix.data(), nullptr, in.data(), stride, n, d, scalar_out.data(), n + 1);
        expect_rows_close(simd_out, scalar_out, n, d, 1e-13, "whitening");
        kernels::simd::prolate_hyperspheroid_batch(matrix.data(), radii.data(), centre.data(), in.data(), stride, n, d,
                                                   simd_out.data(), n + 1);
        kernels::scalar::prolate_hyperspheroid_batch(matrix.data(), radii.data(), centre.data(), in.data(), stride, n,
                                                     d, scalar_out.data(), n + 1);
        expect_rows_close(simd_out, scalar_out, n, d, 1e-13, "hyperspheroid");
        // The scalar batch is the single-sample kernel of kernels/hyperspheroid.hpp, point by point.
        std::vector<double> ball(rows(d)), one(rows(d));
        for (std::size_t i = 0; i < n; i += 13) {
          for (int a = 0; a < d; ++a) ball[rows(a)] = in[rows(a) * stride + i];
          kernels::prolate_hyperspheroid_transform(ball.data(), 1, d, matrix.data(), radii.data(), centre.data(),
                                                   one.data());
          for (int a = 0; a < d; ++a) ASSERT_EQ(scalar_out[rows(a) * (n + 1) + i], one[rows(a)]);
        }
      }
    }
  });
}

}  // namespace
}  // namespace ritstar
