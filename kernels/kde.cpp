#include "kernels/kde.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/simd_distances.hpp"

namespace ritstar::kernels {

double kde_sum(const double* centres, std::size_t stride, std::size_t n, int d, const double* x,
               double inv_two_sigma_sq) noexcept {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double dist2 = 0.0;
    for (int k = 0; k < d; ++k) {
      const double diff = x[k] - centres[static_cast<std::size_t>(k) * stride + i];
      dist2 += diff * diff;
    }
    sum += std::exp(-dist2 * inv_two_sigma_sq);
  }
  return sum;
}

double kde_sum_skipping_negligible(const double* centres, std::size_t stride, std::size_t n, int d, const double* x,
                                   double inv_two_sigma_sq) noexcept {
  // Chunks keep the distances on the stack; the summation order (by centre index) is fixed, so
  // the result does not depend on the caller or the thread.
  constexpr std::size_t kChunk = 256;
  double dist2[kChunk];
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  double sum = 0.0;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    simd::squared_distances(centres + begin, stride, count, d, x, dist2);
    for (std::size_t i = 0; i < count; ++i)
      if (dist2[i] <= cutoff) sum += std::exp(-dist2[i] * inv_two_sigma_sq);
  }
  return sum;
}

void kde_sums_in_ball(const double* centres, std::size_t stride, std::size_t n, int d, const double* points, int m,
                      const double* ball_centre, double ball_radius, double inv_two_sigma_sq, double* sums) noexcept {
  constexpr std::size_t kChunk = 256;
  constexpr int kMaxDim = 32;
  double dist2[kChunk];
  double near[kMaxDim * kChunk];  // the chunk's surviving centres, SoA with stride kChunk
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  // The 1e-9 margin keeps the triangle-inequality argument valid under rounding.
  const double reach = (ball_radius + std::sqrt(cutoff)) * (1.0 + 1e-9);
  const double reach2 = reach * reach;
  for (int p = 0; p < m; ++p) sums[p] = 0.0;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    simd::squared_distances(centres + begin, stride, count, d, ball_centre, dist2);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (!(dist2[i] <= reach2)) continue;
      for (int k = 0; k < d; ++k)
        near[static_cast<std::size_t>(k) * kChunk + kept] = centres[static_cast<std::size_t>(k) * stride + begin + i];
      ++kept;
    }
    if (kept == 0) continue;
    for (int p = 0; p < m; ++p) {
      simd::squared_distances(near, kChunk, kept, d, points + static_cast<std::size_t>(p) * static_cast<std::size_t>(d),
                              dist2);
      double sum = sums[p];
      for (std::size_t i = 0; i < kept; ++i)
        if (dist2[i] <= cutoff) sum += std::exp(-dist2[i] * inv_two_sigma_sq);
      sums[p] = sum;
    }
  }
}

namespace {

// out[multi-index] += sum_i prod_k factor_k[i][j_k] over the box of `extent` entries per axis,
// with out in row-major order. factor_k is stored centre-major: factor_k[i * extent + j].
// partial holds d rows of n products of the leading axes' factors.
void separable_accumulate(int d, int extent, std::size_t n, const double* const* factors, double* partial,
                          double* out) noexcept {
  constexpr int kMaxDim = 32;
  int index[kMaxDim] = {};
  const auto e = static_cast<std::size_t>(extent);
  std::size_t prefixes = 1;
  for (int k = 0; k + 1 < d; ++k) prefixes *= e;
  std::fill(partial, partial + n, 1.0);  // row 0: the empty product
  int valid_upto = 0;                    // rows 0..valid_upto are current
  const double* last = factors[d - 1];
  for (std::size_t prefix = 0; prefix < prefixes; ++prefix) {
    // Row k + 1 = row k times axis k's factor at index[k].
    for (int k = valid_upto; k + 1 < d; ++k) {
      const double* src = partial + static_cast<std::size_t>(k) * n;
      double* dst = partial + static_cast<std::size_t>(k + 1) * n;
      const double* f = factors[k];
      const auto j = static_cast<std::size_t>(index[k]);
      for (std::size_t i = 0; i < n; ++i) dst[i] = src[i] * f[i * e + j];
    }
    valid_upto = d - 1;
    const double* weights = partial + static_cast<std::size_t>(d - 1) * n;
    double* row = out + prefix * e;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weights[i];
      const double* f = last + i * e;
      for (std::size_t j = 0; j < e; ++j) row[j] += w * f[j];
    }
    for (int k = d - 2; k >= 0; --k) {
      if (++index[k] < extent) {
        valid_upto = std::min(valid_upto, k);
        break;
      }
      index[k] = 0;
    }
  }
}

}  // namespace

std::size_t kde_grid_scratch_size(const RegularGrid& grid, std::size_t n) noexcept {
  return n * static_cast<std::size_t>(3 * grid.res * grid.dim + grid.dim + 1);
}

void kde_accumulate_on_grid(const RegularGrid& grid, const double* centres, std::size_t stride, std::size_t n,
                            double inv_two_sigma_sq, double* node_sums, double* cell_lower_sums,
                            double* cell_upper_sums, double* scratch) noexcept {
  if (n == 0) return;
  const int d = grid.dim;
  const int res = grid.res;
  const int cells = res - 1;
  const std::size_t per_axis = static_cast<std::size_t>(3 * res) * n;
  constexpr int kMaxDim = 32;
  const double* node_f[kMaxDim];
  const double* near_f[kMaxDim];
  const double* far_f[kMaxDim];
  for (int k = 0; k < d; ++k) {
    double* nodes = scratch + static_cast<std::size_t>(k) * per_axis;
    double* nearest = nodes + static_cast<std::size_t>(res) * n;
    double* farthest = nearest + static_cast<std::size_t>(cells) * n;
    const double lo = grid.lower[k];
    const double h = (grid.upper[k] - grid.lower[k]) / cells;
    const double* c = centres + static_cast<std::size_t>(k) * stride;
    for (std::size_t i = 0; i < n; ++i) {
      for (int j = 0; j < res; ++j) {
        const double diff = lo + h * j - c[i];
        nodes[i * static_cast<std::size_t>(res) + static_cast<std::size_t>(j)] = std::exp(-diff * diff * inv_two_sigma_sq);
      }
      if (cell_lower_sums == nullptr && cell_upper_sums == nullptr) continue;
      for (int j = 0; j < cells; ++j) {
        const double a = lo + h * j;
        const double b = lo + h * (j + 1);
        const double near = c[i] < a ? a - c[i] : (c[i] > b ? c[i] - b : 0.0);
        const double far = std::max(std::abs(c[i] - a), std::abs(c[i] - b));
        nearest[i * static_cast<std::size_t>(cells) + static_cast<std::size_t>(j)] = std::exp(-near * near * inv_two_sigma_sq);
        farthest[i * static_cast<std::size_t>(cells) + static_cast<std::size_t>(j)] = std::exp(-far * far * inv_two_sigma_sq);
      }
    }
    node_f[k] = nodes;
    near_f[k] = nearest;
    far_f[k] = farthest;
  }
  double* partial = scratch + static_cast<std::size_t>(d) * per_axis;
  if (node_sums) separable_accumulate(d, res, n, node_f, partial, node_sums);
  if (cell_upper_sums) separable_accumulate(d, cells, n, near_f, partial, cell_upper_sums);
  if (cell_lower_sums) separable_accumulate(d, cells, n, far_f, partial, cell_lower_sums);
}

}  // namespace ritstar::kernels
