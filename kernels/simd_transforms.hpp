#pragma once
// Linear maps of a batch of points, SIMD across the batch (one lane per point). Input and output
// are structure-of-arrays: coordinate k of point i at in[k * in_stride + i] and
// out[k * out_stride + i]; in and out must not overlap. simd:: dispatches at run time
// (kernels/simd_dispatch.hpp); scalar:: is the reference with the same signature.
#include <cstddef>

#include "kernels/simd_dispatch.hpp"

namespace ritstar::kernels {

// affine_transform: out_i = matrix * x_i + offset, matrix d x d row-major; offset may be null
//   (a linear map, e.g. the whitening y = W x of Sec. IV-B with W = L^T for G = L L^T).
// prolate_hyperspheroid_batch: out_i = rotation * diag(radii) * ball_i + centre, the transform
//   of direct informed sampling (kernels/hyperspheroid.hpp) for a batch of unit-ball samples.
// Both need d <= kMaxBatchDim.
#define RITSTAR_KERNELS_TRANSFORM_DECLARATIONS                                                          \
  void affine_transform(const double* matrix, const double* offset, const double* in, std::size_t in_stride, \
                        std::size_t n, int d, double* out, std::size_t out_stride) noexcept;           \
  void prolate_hyperspheroid_batch(const double* rotation, const double* radii, const double* centre,   \
                                   const double* ball, std::size_t in_stride, std::size_t n, int d,     \
                                   double* out, std::size_t out_stride) noexcept;

namespace scalar {
RITSTAR_KERNELS_TRANSFORM_DECLARATIONS
}  // namespace scalar

namespace simd {
RITSTAR_KERNELS_TRANSFORM_DECLARATIONS
}  // namespace simd

#undef RITSTAR_KERNELS_TRANSFORM_DECLARATIONS

}  // namespace ritstar::kernels
