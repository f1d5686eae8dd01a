#pragma once
// Squared Euclidean distances from one query to a batch of points stored as structure-of-arrays
// (coordinate k of point i at points[k * stride + i]). The neighbour structure keeps its points
// in metric-whitened coordinates (Sec. IV-B), so these are the whitened distances a radius or
// k-nearest query needs. simd:: dispatches at run time to the best instruction set the CPU has
// (kernels/simd_dispatch.hpp); scalar:: is the reference it is tested against.
#include <cstddef>

namespace ritstar::kernels {

namespace scalar {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
}  // namespace scalar

namespace simd {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
}  // namespace simd

}  // namespace ritstar::kernels
