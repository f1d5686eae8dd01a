#pragma once
// Squared Euclidean distances from one query to a batch of points stored as structure-of-arrays
// (coordinate k of point i at points[k * stride + i]). The neighbour structure keeps its points
// in metric-whitened coordinates (Sec. IV-B), so these are the whitened distances a radius or
// k-nearest query needs. simd:: dispatches at run time to the best instruction set the CPU has
// (kernels/simd_dispatch.hpp); scalar:: is the reference it is tested against.
#include <cstddef>
#include <cstdint>

namespace ritstar::kernels {

// distances_and_projections: squared_distances from `query` (the same values: the same operations
// per lane) and, in the same pass, out_projection[i] = sum_k (points_k[i] - query[k]) * direction[k],
// the coordinate of each point along a line through the query. CARM's ball sums use the pair to
// tell which collision points can be near which node of an edge (kernels/kde.hpp), the projection
// only as a bound with a wide margin, so its last bits do not matter.
//
// line_candidates: in single precision, the indices i (ascending, written to out, which needs n
// entries; the count is returned) of the points whose squared distance to `query` is at most
// max_dist2 and whose squared distance to the line through `query` along the unit `direction`,
// dist2 - along^2, is at most max_across2 (a zero direction makes that dist2 again). A filter for
// CARM's ball sums (kernels/kde.cpp) and the neighbour index's radius scans
// (core/search/neighbours.cpp), which widen the limits past the rounding of single precision
// and re-test the points it keeps in double; the scalar reference rounds differently (no fused
// multiply-adds), so the two agree except for points within rounding of a limit.
//
// line_candidates_slack: how far line_candidates' single-precision dist2 and dist2 - along^2 can lie below the exact
// values of the same double inputs, for every point whose exact dist2 is at most max_dist2,
// when no coordinate of the points or the query exceeds `magnitude` in absolute value (at most
// kLineCandidatesMaxMagnitude) and the direction has unit length or is zero (the derivation is
// beside the definition). A caller that widens both limits by it, and by the limits' own rounding
// to float, keeps every point its double tests would keep.
constexpr double kLineCandidatesMaxMagnitude = 1e6;
double line_candidates_slack(int d, double magnitude, double max_dist2) noexcept;

namespace scalar {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
void distances_and_projections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                               const double* direction, double* out_dist2, double* out_projection) noexcept;
std::size_t line_candidates(const float* points, std::size_t stride, std::size_t n, int d, const float* query,
                            const float* direction, float max_dist2, float max_across2, std::uint32_t* out) noexcept;
}  // namespace scalar

namespace simd {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept;
void distances_and_projections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                               const double* direction, double* out_dist2, double* out_projection) noexcept;
std::size_t line_candidates(const float* points, std::size_t stride, std::size_t n, int d, const float* query,
                            const float* direction, float max_dist2, float max_across2, std::uint32_t* out) noexcept;
}  // namespace simd

}  // namespace ritstar::kernels
