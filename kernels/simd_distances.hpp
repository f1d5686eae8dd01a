#pragma once
// Squared Euclidean distances from one query to a batch of points stored as structure-of-arrays
// (coordinate k of point i at points[k * stride + i]). The neighbour structure keeps its points
// in metric-whitened coordinates (Sec. IV-B), so these are the whitened distances a radius or
// k-nearest query needs. simd:: dispatches at run time to the best instruction set the CPU has
// (kernels/simd_dispatch.hpp); scalar:: is the reference it is tested against.
#include <cstddef>

namespace ritstar::kernels {

// projections: out[i] = sum_k (points_k[i] - origin[k]) * direction[k], the coordinate of each point
// along a line (CARM's ball sums use it to tell which collision points can be near which node of
// an edge, kernels/kde.hpp; only as a bound with a wide margin, so the last bits do not matter).
namespace scalar {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
void projections(const double* points, std::size_t stride, std::size_t n, int d, const double* origin,
                 const double* direction, double* out) noexcept;
}  // namespace scalar

namespace simd {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
void projections(const double* points, std::size_t stride, std::size_t n, int d, const double* origin,
                 const double* direction, double* out) noexcept;
}  // namespace simd

}  // namespace ritstar::kernels
