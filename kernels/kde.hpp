#pragma once
// The Gaussian kernel sums behind CARM's density estimate, eq. (13). Centres are stored as
// structure-of-arrays: coordinate k of centre i at centres[k * stride + i].
#include <cstddef>

#include "kernels/interpolation.hpp"

namespace ritstar::kernels {

// sum_i exp(-||x - c_i||^2 * inv_two_sigma_sq) over n centres.
double kde_sum(const double* centres, std::size_t stride, std::size_t n, int d, const double* x,
               double inv_two_sigma_sq) noexcept;

// The same sum with the squared distances computed by the SIMD kernel (kernels/simd_distances.hpp)
// and the terms whose exponent exceeds kKdeNegligibleExponent skipped: each skipped term is below
// e^-46 ~ 1e-20, so for s = 1 + alpha f with f = sum / n the skipped mass changes s by less than
// alpha * 1e-20, far below the rounding of s >= 1 (2.2e-16), for any alpha below 10^3. In high
// dimension almost every centre is that far from x, so the sum costs little more than the
// distances.
constexpr double kKdeNegligibleExponent = 46.0;
double kde_sum_skipping_negligible(const double* centres, std::size_t stride, std::size_t n, int d, const double* x,
                                   double inv_two_sigma_sq) noexcept;

// kde_sum_skipping_negligible at m points (row-major, m x d) that all lie within ball_radius of
// ball_centre, such as the quadrature nodes of one edge around its midpoint: one distance pass
// from the ball's centre discards every centre farther than ball_radius + the cutoff distance
// (its terms are skipped at every point), and only the rest is summed per point. When the points
// lie on a line (an edge's nodes), the centres' projections on it also show, without their
// distance to the point, which of them cannot come within the cutoff of a given point (most, in
// high dimension). The remaining terms are computed and added in the same order as
// kde_sum_skipping_negligible, so sums[p] equals kde_sum_skipping_negligible(..., points + p * d,
// ...) bit for bit.
void kde_sums_in_ball(const double* centres, std::size_t stride, std::size_t n, int d, const double* points, int m,
                      const double* ball_centre, double ball_radius, double inv_two_sigma_sq, double* sums) noexcept;

// The centres rounded to single precision (the same layout and stride as the double centres) and
// a bound on the absolute value of every coordinate of the double centres.
struct KdeSinglePrecisionCopy {
  const float* rows = nullptr;
  double max_abs_coordinate = 0.0;
};

// kde_sums_in_ball with the pass over all n centres made in single precision
// (kernels::simd::line_candidates: half the bytes, twice the lanes), its limits widened past the
// rounding of that arithmetic (kernels::line_candidates_slack), and only the centres it
// keeps re-tested in double, by the same kernel and the same tests: so the same centres reach the
// per-point sums, in the same order, and sums equal kde_sums_in_ball's bit for bit.
void kde_sums_in_ball(const double* centres, const KdeSinglePrecisionCopy& single, std::size_t stride, std::size_t n,
                      int d, const double* points, int m, const double* ball_centre, double ball_radius,
                      double inv_two_sigma_sq, double* sums) noexcept;

// kde_sums_in_ball's sums over `kept` centres already known (SoA near with the given stride,
// near_dist2 their SIMD squared distances to ball_centre), added to sums[p] in place as a running
// sum in the centres' order: applied to successive groups of centres in ascending order (the
// indexed sums of kernels/kde_index.hpp), it gives the scan's sums bit for bit.
constexpr std::size_t kKdeBallChunk = 256;
void kde_add_sums_near_ball(const double* near, std::size_t stride, std::size_t kept, const double* near_dist2, int d,
                            const double* points, int m, const double* ball_centre, double ball_radius,
                            double inv_two_sigma_sq, double* sums) noexcept;

// The squared reach of kde_sums_in_ball: a centre whose squared distance to the ball's centre
// exceeds it has no term above the cutoff at any point of the ball. One function, so that the
// scan and the indexed sums (kernels/kde_index.hpp) keep exactly the same centres.
double kde_ball_reach_squared(double ball_radius, double inv_two_sigma_sq) noexcept;

// Adds, at every node of a regular grid, the sum over the n centres of exp(-||x - c_i||^2 *
// inv_two_sigma_sq); and, per grid cell, a lower and an upper bound of that sum over the whole
// closed cell. The Gaussian kernel factorises over axes, and both the nearest and the farthest
// point of an axis-aligned box to a centre are found axis by axis, so every quantity is a sum
// over centres of products of per-axis factors: no exponential is evaluated per node, and the
// innermost loop runs along the last grid axis. Outputs are accumulated (+=), so centres can be
// added in instalments. node_sums needs grid_node_count entries, cell_lower_sums and
// cell_upper_sums grid_cell_count entries each (any may be null); scratch needs
// kde_grid_scratch_size doubles.
std::size_t kde_grid_scratch_size(const RegularGrid& grid, std::size_t n) noexcept;

void kde_accumulate_on_grid(const RegularGrid& grid, const double* centres, std::size_t stride, std::size_t n,
                            double inv_two_sigma_sq, double* node_sums, double* cell_lower_sums,
                            double* cell_upper_sums, double* scratch) noexcept;

}  // namespace ritstar::kernels
