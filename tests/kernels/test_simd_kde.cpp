// Every SIMD kernel against its scalar reference, on sizes that are not multiples of any vector
// width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the masked remainder paths are
// exercised on whatever target this CPU dispatches to: KDE sums
// (kernels/simd_kde.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kernels/kde.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_kde.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

using namespace test_support;

TEST(SimdKde, MatchesScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
    // exp(-y) amplifies an error in y = ||x - c||^2 / (2 sigma^2) into the same relative error of
    // the term: the FMA-contracted distance (one rounding less than the reference's) differs by an
    // ulp of y, so a term with y = 500 may differ by ~1e-13 relative although Highway's Exp is
    // within 1 ulp. The bound is relative, 1e-12, with an absolute floor of 1e-18: CARM adds the
    // sum to a scale s = 1 + alpha f(x) (eq. 14), where terms that small are invisible.
    double max_rel = 0.0, max_rel_large = 0.0;
    for (const double sigma : {0.05, 0.3}) {
      const double inv_two_sigma_sq = 1.0 / (2.0 * sigma * sigma);
      for (const int d : kDims) {
        for (const std::size_t m : {std::size_t{0}, std::size_t{1}, std::size_t{37}, std::size_t{200}}) {
          const auto centres = uniform_values((m + 1) * rows(d), 120 + m, 0.0, 1.0);
          for (const std::size_t n : kAwkwardSizes) {
            const std::size_t stride = n + 3;
            const auto points = uniform_values(stride * rows(d), 130 + n, -0.5, 1.5);
            std::vector<double> simd_out(n + 1, kGuard), scalar_out(n + 1, kGuard);
            kernels::simd::kde_sums(points.data(), stride, n, centres.data(), m + 1, m, d, inv_two_sigma_sq,
                                    simd_out.data());
            kernels::scalar::kde_sums(points.data(), stride, n, centres.data(), m + 1, m, d, inv_two_sigma_sq,
                                      scalar_out.data());
            for (std::size_t i = 0; i < n; ++i) {
              const double err = std::abs(simd_out[i] - scalar_out[i]);
              ASSERT_LE(err, 1e-12 * scalar_out[i] + 1e-18) << "d=" << d << " m=" << m << " n=" << n << " i=" << i;
              if (scalar_out[i] > 0.0) max_rel = std::max(max_rel, err / scalar_out[i]);
              if (scalar_out[i] > 1e-6) max_rel_large = std::max(max_rel_large, err / scalar_out[i]);
            }
            EXPECT_EQ(simd_out[n], kGuard) << "wrote past the batch, d=" << d << " n=" << n;
          }
        }
      }
    }
    std::cout << "[ measured ] KDE on " << kernels::simd_target_name() << ", Highway Exp vs std::exp: max relative error " << max_rel
              << " over all sums, " << max_rel_large << " over sums > 1e-6\n";
    RecordProperty("max_relative_error", std::to_string(max_rel));
  });
}

}  // namespace
}  // namespace ritstar
