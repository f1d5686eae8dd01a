#include "kernels/kde.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

double kde_ball_reach_squared(double ball_radius, double inv_two_sigma_sq) noexcept {
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  // The 1e-9 margin keeps the triangle-inequality argument valid under rounding.
  const double reach = (ball_radius + std::sqrt(cutoff)) * (1.0 + 1e-9);
  return reach * reach;
}

namespace {

constexpr int kMaxBallDim = 32;
constexpr int kMaxBallPoints = 64;

// The line through the points (an edge's nodes lie on it): unit direction e, the points'
// coordinates s_p along it from the ball's centre, and the squared distance below which a centre's
// bound admits it (see add_ball_terms). usable is false when there is no line (one point, or all
// points equal) or too many points; then every centre within the reach is tested at every point.
struct PointLine {
  bool usable = false;
  double e[kMaxBallDim];
  double s[kMaxBallPoints];
  double bound2 = 0.0;
  bool ascending = false;  // s_0 <= s_1 <= ... (an edge's nodes in order)
};

PointLine point_line(const double* points, int m, int d, const double* ball_centre, double cutoff) noexcept {
  PointLine line;
  const auto dd = static_cast<std::size_t>(d);
  if (m < 2 || m > kMaxBallPoints || d > kMaxBallDim) return line;
  const double* first = points;
  const double* last = points + static_cast<std::size_t>(m - 1) * dd;
  double len2 = 0.0;
  for (std::size_t k = 0; k < dd; ++k) {
    line.e[k] = last[k] - first[k];
    len2 += line.e[k] * line.e[k];
  }
  if (!(len2 > 0.0)) return line;
  const double inv_len = 1.0 / std::sqrt(len2);
  for (std::size_t k = 0; k < dd; ++k) line.e[k] *= inv_len;
  double off_line = 0.0;
  for (int p = 0; p < m; ++p) {
    const double* x = points + static_cast<std::size_t>(p) * dd;
    double sp = 0.0, w2 = 0.0;
    for (std::size_t k = 0; k < dd; ++k) sp += (x[k] - ball_centre[k]) * line.e[k];
    for (std::size_t k = 0; k < dd; ++k) {
      const double w = x[k] - ball_centre[k] - sp * line.e[k];
      w2 += w * w;
    }
    line.s[p] = sp;
    off_line = std::max(off_line, std::sqrt(w2));
  }
  // The margins (1e-7 relative, plus 1e-9) exceed the rounding of t, s_p and |a|^2 (~1e-15 for the
  // coordinates of the scenes) by orders of magnitude, so no centre with a term is ever dropped.
  const double bound = std::sqrt(cutoff) * (1.0 + 1e-7) + off_line + 1e-9;
  line.bound2 = bound * bound;
  line.usable = true;
  line.ascending = std::is_sorted(line.s, line.s + m);
  return line;
}

// Adds to sums[p] the terms of `count` <= kKdeBallChunk centres (SoA rows with the given stride,
// centre_dist2 their SIMD squared distances to the ball's centre) at each of the m points, in the
// centres' order, skipping those above the cutoff: exactly the terms kde_sum_skipping_negligible
// adds for these centres, because every centre left out provably has none.
//
// With a = c - ball_centre, t = a.e and x_p = ball_centre + s_p e + w_p (w_p orthogonal to e),
// |c - x_p| >= sqrt(|a|^2 - t^2 + (t - s_p)^2) - |w_p|: a centre farther than the cutoff
// distance from the points' line (|a|^2 - t^2 > bound2) has no term at any point, and one beside
// the line only at the points whose s_p is near its t. In 14-D about half the collision points lie
// within an L3 edge's reach ball but only ~3 near each node (tiago_bimanual_14d, bench/README.md),
// so this saves the d-dimensional distances of nearly every (point, centre) pair. The pairs left get
// the scan's SIMD distance and `<= cutoff` test, in the centres' order.
// centre_t: the centres' projections on the line (from distances_and_projections), or null to
// compute them here.
void add_ball_terms(const double* rows, std::size_t stride, std::size_t count, const double* centre_dist2,
                    const double* centre_t, double reach2, const PointLine& line, int d, const double* points, int m,
                    const double* ball_centre, double inv_two_sigma_sq, double* sums) noexcept {
  constexpr std::size_t kChunk = kKdeBallChunk;
  constexpr std::size_t kGather = 64;  // (point, centre) pairs per SIMD call
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  const auto dd = static_cast<std::size_t>(d);
  double t[kChunk], across2[kChunk], dist2[kGather];
  std::uint16_t near[kChunk];
  double gathered[kMaxBallDim * kGather];
  std::uint16_t selected[kChunk];
  // The candidates: within the reach (the scan's own test), and near the line when there is one.
  std::size_t kept = 0;
  if (line.usable) {
    if (centre_t != nullptr) {
      std::copy(centre_t, centre_t + count, t);
    } else {
      simd::distances_and_projections(rows, stride, count, d, ball_centre, line.e, across2, t);
    }
    // Compacted without branches (whether a centre passes is close to a coin toss in 14-D).
    for (std::size_t i = 0; i < count; ++i) {
      const double a2 = centre_dist2[i] - t[i] * t[i];
      const double ti = t[i];
      t[kept] = ti;
      across2[kept] = a2;
      near[kept] = static_cast<std::uint16_t>(i);
      kept += static_cast<std::size_t>((centre_dist2[i] <= reach2) & (a2 <= line.bound2));
    }
  } else {
    for (std::size_t i = 0; i < count; ++i)
      if (centre_dist2[i] <= reach2) near[kept++] = static_cast<std::uint16_t>(i);
  }
  if (kept == 0) return;
  // The terms of point p from the centres of list[p] (in the centres' order), 64 at a time.
  const auto add_terms = [&](int p, const std::uint16_t* list, std::size_t length) {
    const double* x = points + static_cast<std::size_t>(p) * dd;
    double sum = sums[p];
    for (std::size_t begin = 0; begin < length; begin += kGather) {
      const std::size_t picked = std::min(kGather, length - begin);
      for (std::size_t k = 0; k < dd; ++k)
        for (std::size_t q = 0; q < picked; ++q) gathered[k * kGather + q] = rows[k * stride + list[begin + q]];
      simd::squared_distances(gathered, kGather, picked, d, x, dist2);
      for (std::size_t q = 0; q < picked; ++q)
        if (dist2[q] <= cutoff) sum += std::exp(-dist2[q] * inv_two_sigma_sq);
    }
    sums[p] = sum;
  };
  if (!line.usable || !line.ascending) {
    for (int p = 0; p < m; ++p) {
      std::size_t length = 0;
      for (std::size_t j = 0; j < kept; ++j) {
        if (line.usable) {
          const double along = t[j] - line.s[p];
          if (!(across2[j] + along * along <= line.bound2)) continue;
        }
        selected[length++] = near[j];
      }
      add_terms(p, selected, length);
    }
    return;
  }
  // Along the line, centre j can be near only the points with |s_p - t_j| <= sqrt(bound2 -
  // across2_j) (widened by 1e-9): with s ascending, a contiguous run of points found by two binary
  // searches instead of a test per point. Visiting centres in order keeps each point's list in the
  // centres' order.
  std::uint16_t lists[kMaxBallPoints][kChunk];
  std::size_t lengths[kMaxBallPoints] = {};
  for (std::size_t j = 0; j < kept; ++j) {
    const double half = std::sqrt(std::max(0.0, line.bound2 - across2[j])) + 1e-9;
    const double* first = std::lower_bound(line.s, line.s + m, t[j] - half);
    const double* last = std::upper_bound(first, line.s + m, t[j] + half);
    for (const double* sp = first; sp < last; ++sp) {
      const auto p = static_cast<std::size_t>(sp - line.s);
      lists[p][lengths[p]++] = near[j];
    }
  }
  for (int p = 0; p < m; ++p)
    if (lengths[p] > 0) add_terms(p, lists[p], lengths[p]);
}

}  // namespace

void kde_add_sums_near_ball(const double* near, std::size_t stride, std::size_t kept, const double* near_dist2, int d,
                            const double* points, int m, const double* ball_centre, double ball_radius,
                            double inv_two_sigma_sq, double* sums) noexcept {
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  const double reach2 = kde_ball_reach_squared(ball_radius, inv_two_sigma_sq);
  const PointLine line = point_line(points, m, d, ball_centre, cutoff);
  for (std::size_t begin = 0; begin < kept; begin += kKdeBallChunk)
    add_ball_terms(near + begin, stride, std::min(kKdeBallChunk, kept - begin), near_dist2 + begin, nullptr, reach2,
                   line, d, points, m, ball_centre, inv_two_sigma_sq, sums);
}

void kde_sums_in_ball(const double* centres, std::size_t stride, std::size_t n, int d, const double* points, int m,
                      const double* ball_centre, double ball_radius, double inv_two_sigma_sq, double* sums) noexcept {
  constexpr std::size_t kChunk = kKdeBallChunk;
  double dist2[kChunk], t[kChunk];
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  const double reach2 = kde_ball_reach_squared(ball_radius, inv_two_sigma_sq);
  const PointLine line = point_line(points, m, d, ball_centre, cutoff);
  for (int p = 0; p < m; ++p) sums[p] = 0.0;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    // One pass over the centres gives both the distances to the midpoint and the projections.
    if (line.usable) {
      simd::distances_and_projections(centres + begin, stride, count, d, ball_centre, line.e, dist2, t);
    } else {
      simd::squared_distances(centres + begin, stride, count, d, ball_centre, dist2);
    }
    add_ball_terms(centres + begin, stride, count, dist2, line.usable ? t : nullptr, reach2, line, d, points, m,
                   ball_centre, inv_two_sigma_sq, sums);
  }
}

void kde_sums_in_ball(const double* centres, const KdeSinglePrecisionCopy& single, std::size_t stride, std::size_t n,
                      int d, const double* points, int m, const double* ball_centre, double ball_radius,
                      double inv_two_sigma_sq, double* sums) noexcept {
  constexpr std::size_t kChunk = kKdeBallChunk;
  const double cutoff = kKdeNegligibleExponent / inv_two_sigma_sq;
  const double reach2 = kde_ball_reach_squared(ball_radius, inv_two_sigma_sq);
  const PointLine line = point_line(points, m, d, ball_centre, cutoff);
  double magnitude = single.max_abs_coordinate;
  for (int k = 0; k < d; ++k) magnitude = std::max(magnitude, std::abs(ball_centre[k]));
  if (!line.usable || single.rows == nullptr || !(magnitude <= kLineCandidatesMaxMagnitude)) {
    kde_sums_in_ball(centres, stride, n, d, points, m, ball_centre, ball_radius, inv_two_sigma_sq, sums);
    return;
  }
  // The limits in single precision, widened by the slack (and by 1e-6 for their own rounding).
  const double slack = line_candidates_slack(d, magnitude, reach2);
  const auto max_dist2 = static_cast<float>((reach2 + slack) * (1.0 + 1e-6));
  const auto max_across2 = static_cast<float>((line.bound2 + slack) * (1.0 + 1e-6));
  float query[kMaxBallDim], direction[kMaxBallDim];
  for (int k = 0; k < d; ++k) {
    query[k] = static_cast<float>(ball_centre[k]);
    direction[k] = static_cast<float>(line.e[k]);
  }
  for (int p = 0; p < m; ++p) sums[p] = 0.0;
  // The centres the filter keeps, copied in order into a block of kChunk and passed to
  // add_ball_terms as the scan passes its chunks: the same distances and projections (the SIMD
  // kernel's value for a centre does not depend on its lane), so the same centres and terms.
  std::uint32_t candidates[kChunk];
  double block[kMaxBallDim * kChunk];
  double dist2[kChunk], t[kChunk];
  std::size_t held = 0;
  const auto flush = [&] {
    simd::distances_and_projections(block, kChunk, held, d, ball_centre, line.e, dist2, t);
    add_ball_terms(block, kChunk, held, dist2, t, reach2, line, d, points, m, ball_centre, inv_two_sigma_sq, sums);
    held = 0;
  };
  const auto dd = static_cast<std::size_t>(d);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    const std::size_t kept = simd::line_candidates(single.rows + begin, stride, count, d, query, direction, max_dist2,
                                                   max_across2, candidates);
    for (std::size_t j = 0; j < kept; ++j) {
      if (held == kChunk) flush();
      const std::size_t i = begin + candidates[j];
      for (std::size_t k = 0; k < dd; ++k) block[k * kChunk + held] = centres[k * stride + i];
      ++held;
    }
  }
  if (held > 0) flush();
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
