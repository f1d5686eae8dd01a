#pragma once
// Edge costs of eq. (9) and the L1/L2 cascade of Sec. IV-C over a batch of edges, SIMD across
// the batch (one lane per edge). Every batch is structure-of-arrays: coordinate k of edge i's
// start point at start[k * stride + i] and of its delta Delta_i = v_i - u_i at
// delta[k * stride + i]. simd:: dispatches at run time to the best instruction set the CPU has
// (kernels/simd_dispatch.hpp); scalar:: is the reference it is tested against, with the same
// signature. Results go to out[0 .. n); nothing past n is written.
#include <cstddef>
#include <cstdint>

#include "kernels/gauss_legendre.hpp"
#include "kernels/interpolation.hpp"
#include "kernels/simd_dispatch.hpp"

namespace ritstar::kernels {

// The largest dimension of a cached diagonal field: a full grid has 2^d corners per point, and
// beyond this the cache keeps factored sub-grids instead (Sec. V-A).
constexpr int kMaxDiagonalGridDim = 10;

// A general metric field, evaluated a batch at a time: writes q[i] = delta_i^T G(x_i) delta_i for
// i < n, with coordinate k of x_i at points[k * point_stride + i] and of delta_i at
// delta[k * delta_stride + i]. A plain function pointer and a context, so nothing in the hot
// loop allocates or type-erases; it must not throw.
using BatchQuadraticForms = void (*)(void* context, const double* points, std::size_t point_stride,
                                     const double* delta, std::size_t delta_stride, std::size_t n, int d,
                                     double* q) noexcept;

// Doubles of scratch field_edge_costs needs: one batch of quadrature points and their forms.
std::size_t field_edge_costs_scratch_size(std::size_t n, int d) noexcept;

// Outcome of the L1/L2 cascade for one edge (the L3 quadrature and the collision check follow
// for kPassed).
enum class CascadeOutcome : std::uint8_t { kPassed = 0, kRejectedL1 = 1, kRejectedL2 = 2 };

// The kernels, declared once for scalar:: and simd:: so the two signatures cannot drift apart.
//
// constant_metric_edge_costs: constant metric, G a d x d symmetric matrix (row-major). The
//   integrand of eq. (9) is constant along the edge, so GL-n is exact for every n and equals
//   sqrt(Delta^T G Delta) (the weights sum to one): what EdgeEvaluator::exact_cost computes for
//   constant metrics. constant_diagonal_edge_costs: the same for G = diag(diagonal).
// diagonal_grid_quadratic_forms: q_i = Delta_i^T G~(x_i) Delta_i (points x_i, SoA like start),
//   with G~ the multilinear interpolation of a diagonal field stored per node of grid:
//   values[node * d + k] = G_kk at that node, nodes row-major with the last axis fastest
//   (MetricCache's full diagonal grid). Points outside the grid are clamped to it, as
//   grid_locate does. d = grid.dim <= kMaxDiagonalGridDim; otherwise out is filled with NaN.
//   These are the q_start, q_mid, q_end the cascade needs.
// diagonal_grid_edge_costs: GL-n of eq. (9) with that interpolated diagonal field.
// field_edge_costs: GL-n of eq. (9) with a general field. For each node t_k the points
//   u_i + t_k Delta_i of the whole batch are built (into scratch, stride n) and fn is called once
//   for them; the costs accumulate w_k sqrt(max(q, 0)). scratch holds
//   field_edge_costs_scratch_size(n, d) doubles.
// cascade_l1_l2: the L1/L2 cascade of Sec. IV-C per edge, from the cached forms at u,
//   m = (u + v) / 2 and v: the L1 estimate sqrt(q_mid) of eq. (9'), the L2 Simpson estimate of
//   eq. (10) (without the typo'd ||Delta|| factor, kernels/quadrature.hpp) and the outcome:
//   rejected at L1 if l1 / eta >= threshold, else at L2 if l2 / eta >= threshold, else passed.
//   The arithmetic is EdgeEvaluator::evaluate's (IEEE sqrt, add, multiply and divide in the same
//   order), so the decisions agree bit for bit. l2 is computed for every edge.
#define RITSTAR_KERNELS_QUADRATURE_DECLARATIONS                                                         \
  void constant_metric_edge_costs(const double* matrix, const double* delta, std::size_t stride,        \
                                  std::size_t n, int d, double* out) noexcept;                          \
  void constant_diagonal_edge_costs(const double* diagonal, const double* delta, std::size_t stride,   \
                                    std::size_t n, int d, double* out) noexcept;                        \
  void diagonal_grid_quadratic_forms(const RegularGrid& grid, const double* values, const double* points, \
                                     const double* delta, std::size_t stride, std::size_t n,            \
                                     double* out) noexcept;                                             \
  void diagonal_grid_edge_costs(const RegularGrid& grid, const double* values, const double* start,     \
                                const double* delta, std::size_t stride, std::size_t n,                 \
                                const QuadratureRule& rule, double* out) noexcept;                      \
  void field_edge_costs(BatchQuadraticForms fn, void* context, const double* start, const double* delta, \
                        std::size_t stride, std::size_t n, int d, const QuadratureRule& rule,            \
                        double* scratch, double* out) noexcept;                                          \
  void cascade_l1_l2(const double* q_start, const double* q_mid, const double* q_end, const double* eta, \
                     const double* threshold, std::size_t n, double* l1, double* l2,                     \
                     CascadeOutcome* outcome) noexcept;

namespace scalar {
RITSTAR_KERNELS_QUADRATURE_DECLARATIONS
}  // namespace scalar

namespace simd {
RITSTAR_KERNELS_QUADRATURE_DECLARATIONS
}  // namespace simd

#undef RITSTAR_KERNELS_QUADRATURE_DECLARATIONS

}  // namespace ritstar::kernels
