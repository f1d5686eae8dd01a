#pragma once
// The Gaussian kernel sums of CARM's density estimate, eq. (13), for a batch of points against
// m centres, SIMD across the points (one lane per point). Both are structure-of-arrays:
// coordinate k of point i at points[k * point_stride + i], of centre j at
// centres[k * centre_stride + j]. simd:: dispatches at run time (kernels/simd_dispatch.hpp) and
// uses Highway's vectorised exp (at most 1 ulp; inputs below -1000 give 0, and a NaN distance
// gives 0 where std::exp gives NaN); scalar:: is the reference, kde_sum per point.
#include <cstddef>

#include "kernels/simd_dispatch.hpp"

namespace ritstar::kernels {

// out[i] = sum_j exp(-||x_i - c_j||^2 * inv_two_sigma_sq) for i < n; d <= kMaxBatchDim. The sum
// runs over j in order, so each point's result depends only on that point and the centres.
#define RITSTAR_KERNELS_KDE_DECLARATIONS                                                                \
  void kde_sums(const double* points, std::size_t point_stride, std::size_t n, const double* centres,   \
                std::size_t centre_stride, std::size_t m, int d, double inv_two_sigma_sq,               \
                double* out) noexcept;

namespace scalar {
RITSTAR_KERNELS_KDE_DECLARATIONS
}  // namespace scalar

namespace simd {
RITSTAR_KERNELS_KDE_DECLARATIONS
}  // namespace simd

#undef RITSTAR_KERNELS_KDE_DECLARATIONS

}  // namespace ritstar::kernels
