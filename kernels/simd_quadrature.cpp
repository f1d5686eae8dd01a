// Highway's foreach_target re-includes this file once per target; the scalar references and the
// dispatch table are compiled once (HWY_ONCE).
#include "kernels/simd_quadrature.hpp"

#include <cmath>
#include <limits>

#include "kernels/quadrature.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/simd_quadrature.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "kernels/simd_batch-inl.h"

#ifndef RITSTAR_KERNELS_SIMD_QUADRATURE_ONCE_
#define RITSTAR_KERNELS_SIMD_QUADRATURE_ONCE_
namespace ritstar::kernels::detail {

constexpr int kMaxEdgeDim = kMaxBatchDim;

// What the vectorised interpolation needs of a RegularGrid, computed once per call rather than
// per point: per axis the lower bound, span and node stride (in doubles of the value array),
// and for each of the 2^d cell corners its offset from the lowest corner. Corner c has axis 0
// as its most significant bit, as in multilinear_stencil.
struct DiagonalGridSetup {
  int dim = 0;
  double cells = 0.0;
  // Not zero-initialised: setup_diagonal_grid writes every entry that is read (axes < d,
  // corners < 2^d), and zeroing the 8 KiB on each call cost as much as a planner's block of
  // 16 edges.
  double lower[kMaxDiagonalGridDim];
  double span[kMaxDiagonalGridDim];
  double value_stride[kMaxDiagonalGridDim];
  std::size_t corner_offset[std::size_t{1} << kMaxDiagonalGridDim];
  std::size_t max_corner_offset = 0;  // the highest corner's
  std::size_t value_count = 0;        // doubles in the value array: d per node
};

inline void setup_diagonal_grid(const RegularGrid& grid, DiagonalGridSetup& setup) noexcept {
  const int d = grid.dim;
  setup.dim = d;
  setup.cells = grid.res - 1;
  std::size_t stride = static_cast<std::size_t>(d);  // d values per node
  for (int a = d - 1; a >= 0; --a) {
    setup.lower[a] = grid.lower[a];
    setup.span[a] = grid.upper[a] - grid.lower[a];
    setup.value_stride[a] = static_cast<double>(stride);
    stride *= static_cast<std::size_t>(grid.res);
  }
  for (int c = 0; c < 1 << d; ++c) {
    std::size_t offset = 0;
    for (int a = 0; a < d; ++a) {
      if ((c >> (d - 1 - a)) & 1) offset += static_cast<std::size_t>(setup.value_stride[a]);
    }
    setup.corner_offset[c] = offset;
  }
  setup.max_corner_offset = setup.corner_offset[(1 << d) - 1];
  setup.value_count = stride;
}

inline bool valid_diagonal_grid(const RegularGrid& grid) noexcept {
  return grid.dim >= 1 && grid.dim <= kMaxDiagonalGridDim && grid.res >= 2;
}

inline void fill_nan(double* out, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) out[i] = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace ritstar::kernels::detail
#endif  // RITSTAR_KERNELS_SIMD_QUADRATURE_ONCE_

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using detail::DiagonalGridSetup;
using detail::kMaxEdgeDim;

using DTag = hn::ScalableTag<double>;
using V = hn::Vec<DTag>;

// Every kernel here performs, per lane, the IEEE operations of its scalar reference in the same
// order: separate multiplies and adds, never MulAdd (a fused multiply-add rounds once where the
// reference rounds twice), and the build passes -ffp-contract=off so the compiler does not fuse
// them either. A result then does not depend on the target, the batch it came in or its lane,
// which is what lets a planner evaluate edges a batch at a time without changing a decision.

// Delta^T G Delta for a constant row-major G, one edge per lane: kernels::quadratic_form.
HWY_INLINE V ConstantForm(DTag tag, const double* matrix, const V* delta, int d) {
  V sum = hn::Zero(tag);
  for (int r = 0; r < d; ++r) {
    V row = hn::Zero(tag);
    for (int c = 0; c < d; ++c) row = hn::Add(row, hn::Mul(hn::Set(tag, matrix[r * d + c]), delta[c]));
    sum = hn::Add(sum, hn::Mul(delta[r], row));
  }
  return sum;
}

// Per-target bodies are not noexcept (Highway's dispatch table holds plain function pointers);
// the public wrappers are.
void ConstantMetricEdgeCosts(const double* matrix, const double* delta, std::size_t stride, std::size_t n,
                             int d, double* out) {
  if (d < 1 || d > kMaxEdgeDim) return;
  const DTag tag;
  ForEachBlock(n, {InRows{delta, d}}, stride, {OutRows{out, 1}}, 0,
               [&](const double* const* in, std::size_t s, double* const* o, std::size_t, std::size_t, std::size_t) {
                 V dl[kMaxEdgeDim];
                 for (int a = 0; a < d; ++a) dl[a] = hn::LoadU(tag, in[0] + static_cast<std::size_t>(a) * s);
                 hn::StoreU(hn::Sqrt(ClampNonNegative(ConstantForm(tag, matrix, dl, d))), tag, o[0]);
               });
}

void ConstantDiagonalEdgeCosts(const double* diagonal, const double* delta, std::size_t stride, std::size_t n,
                               int d, double* out) {
  if (d < 1 || d > kMaxEdgeDim) return;
  const DTag tag;
  ForEachBlock(n, {InRows{delta, d}}, stride, {OutRows{out, 1}}, 0,
               [&](const double* const* in, std::size_t s, double* const* o, std::size_t, std::size_t, std::size_t) {
                 V q = hn::Zero(tag);
                 for (int a = 0; a < d; ++a) {
                   const V dl = hn::LoadU(tag, in[0] + static_cast<std::size_t>(a) * s);
                   q = hn::Add(q, hn::Mul(hn::Mul(hn::Set(tag, diagonal[a]), dl), dl));
                 }
                 hn::StoreU(hn::Sqrt(ClampNonNegative(q)), tag, o[0]);
               });
}

// Where the points of one vector of lanes lie on the grid: grid_locate's arithmetic (including
// its clamping, which also keeps every value index inside the array, NaN included), giving per
// axis the multilinear weights low = 1 - t and high = t, and per lane the offset of the lowest
// corner's values.
struct Located {
  V high[kMaxDiagonalGridDim];
  V low[kMaxDiagonalGridDim];
  V base;  // exact in a double: below 2^52
};

HWY_INLINE void Locate(DTag tag, const DiagonalGridSetup& g, const V* x, Located& at) {
  const V zero = hn::Zero(tag);
  const V one = hn::Set(tag, 1.0);
  const V cells = hn::Set(tag, g.cells);
  const V last_cell = hn::Set(tag, g.cells - 1.0);
  at.base = zero;
  for (int a = 0; a < g.dim; ++a) {
    V s = hn::Mul(hn::Div(hn::Sub(x[a], hn::Set(tag, g.lower[a])), hn::Set(tag, g.span[a])), cells);
    s = hn::IfThenElseZero(hn::Ge(s, zero), s);  // also catches NaN
    s = hn::Min(s, cells);
    const V c = hn::Min(hn::Floor(s), last_cell);
    at.high[a] = hn::Sub(s, c);
    at.low[a] = hn::Sub(one, at.high[a]);
    at.base = hn::Add(at.base, hn::Mul(c, hn::Set(tag, g.value_stride[a])));
  }
}

// Non-negative integer doubles below 2^52 plus 2^52 carry the integer in their mantissa bits:
// one add and one subtract instead of an emulated double -> int64 conversion on AVX2.
HWY_INLINE hn::Vec<hn::RebindToSigned<DTag>> ToIndex(DTag tag, V integer) {
  const hn::RebindToSigned<DTag> itag;
  const V magic = hn::Set(tag, 4503599627370496.0);  // 2^52
  return hn::Sub(hn::BitCast(itag, hn::Add(integer, magic)), hn::BitCast(itag, magic));
}

// kernels::diagonal_grid_form, one lane per point, SIMD across the batch: the d values of each
// of the 2^d corners are gathered and accumulated, with the corner's multilinear weight, into
// the d interpolated entries of G~(x); then the form with Delta (dl, per lane).
HWY_INLINE V GatheredForm(DTag tag, const DiagonalGridSetup& g, const double* values, const Located& at,
                          const V* dl) {
  const auto index = ToIndex(tag, at.base);
  V entry[kMaxDiagonalGridDim];
  for (int a = 0; a < g.dim; ++a) entry[a] = hn::Zero(tag);
  for (int c = 0; c < 1 << g.dim; ++c) {
    V w = ((c >> (g.dim - 1)) & 1) ? at.high[0] : at.low[0];
    for (int a = 1; a < g.dim; ++a) w = hn::Mul(w, ((c >> (g.dim - 1 - a)) & 1) ? at.high[a] : at.low[a]);
    const double* node = values + g.corner_offset[c];
    for (int a = 0; a < g.dim; ++a) entry[a] = hn::Add(entry[a], hn::Mul(w, hn::GatherIndex(tag, node + a, index)));
  }
  V q = hn::Zero(tag);
  for (int a = 0; a < g.dim; ++a) q = hn::Add(q, hn::Mul(hn::Mul(entry[a], dl[a]), dl[a]));
  return q;
}

// Room for the entries of Delta per lane laid out along the axes (only the first d are read).
constexpr std::size_t kAxisPad = 16;
// The corner-weight table of AxisVectorForm holds 2^d vectors.
constexpr int kMaxTableDim = 7;

// The same form with the corners' values read as axis vectors: once the lanes are located
// (SIMD across the batch), each lane's 2^d corner weights are tabulated and every corner's d
// contiguous values are read with one unaligned load (SIMD across the axes) instead of d gathers.
// Gathers cost about one load per element on this hardware, so for d >= 3 this reads ~d times
// fewer words. Each axis still sums its corners in order, so the interpolated entries are
// GatheredForm's; the form of each lane is then quadratic_form_diagonal itself.
// delta_lane[j * kAxisPad + a] = Delta_a of lane j.
template <class ATag>
HWY_INLINE V AxisVectorForm(DTag tag, const DiagonalGridSetup& g, const double* values, const Located& at,
                            const double* delta_lane) {
  const std::size_t lanes = hn::Lanes(tag);
  const int d = g.dim;
  const int corners = 1 << d;
  // Corner weights, doubled axis by axis: w[c * lanes + j], corner c with axis 0 as its most
  // significant bit; each weight is the same product, in the same order, as multilinear_stencil's.
  HWY_ALIGN double w[(std::size_t{1} << kMaxTableDim) * kBatchMaxLanes];
  hn::Store(at.low[0], tag, w);
  hn::Store(at.high[0], tag, w + lanes);
  for (int a = 1, m = 2; a < d; ++a, m *= 2) {
    for (int c = m - 1; c >= 0; --c) {
      const V wc = hn::Load(tag, w + static_cast<std::size_t>(c) * lanes);
      hn::Store(hn::Mul(wc, at.high[a]), tag, w + static_cast<std::size_t>(2 * c + 1) * lanes);
      hn::Store(hn::Mul(wc, at.low[a]), tag, w + static_cast<std::size_t>(2 * c) * lanes);
    }
  }
  HWY_ALIGN std::int64_t base[kBatchMaxLanes];
  hn::Store(ToIndex(tag, at.base), hn::RebindToSigned<DTag>(), base);

  const ATag atag;
  using VA = hn::Vec<ATag>;
  const std::size_t width = hn::Lanes(atag);
  const int chunks = static_cast<int>((static_cast<std::size_t>(d) + width - 1) / width);
  HWY_ALIGN double q[kBatchMaxLanes];
  HWY_ALIGN double entry[kAxisPad];
  for (std::size_t j = 0; j < lanes; ++j) {
    VA acc[kAxisPad];
    for (int ch = 0; ch < chunks; ++ch) acc[ch] = hn::Zero(atag);
    const std::size_t first = static_cast<std::size_t>(base[j]);
    // The last chunk of the highest corner may read past the node's d values: into the next
    // node's (harmless: those lanes are never read) or, at the very end of the array, past it,
    // which only a padded copy may do.
    if (first + g.max_corner_offset + static_cast<std::size_t>(chunks) * width <= g.value_count) {
      for (int c = 0; c < corners; ++c) {
        const VA wc = hn::Set(atag, w[static_cast<std::size_t>(c) * lanes + j]);
        const double* node = values + first + g.corner_offset[c];
        for (int ch = 0; ch < chunks; ++ch) {
          acc[ch] = hn::Add(acc[ch], hn::Mul(wc, hn::LoadU(atag, node + static_cast<std::size_t>(ch) * width)));
        }
      }
    } else {
      HWY_ALIGN double padded[kAxisPad] = {};
      for (int c = 0; c < corners; ++c) {
        const VA wc = hn::Set(atag, w[static_cast<std::size_t>(c) * lanes + j]);
        const double* node = values + first + g.corner_offset[c];
        for (int a = 0; a < d; ++a) padded[a] = node[a];
        for (int ch = 0; ch < chunks; ++ch) {
          acc[ch] = hn::Add(acc[ch], hn::Mul(wc, hn::LoadU(atag, padded + static_cast<std::size_t>(ch) * width)));
        }
      }
    }
    for (int ch = 0; ch < chunks; ++ch) hn::Store(acc[ch], atag, entry + static_cast<std::size_t>(ch) * width);
    q[j] = quadratic_form_diagonal(entry, delta_lane + j * kAxisPad, d);
  }
  return hn::Load(tag, q);
}

// The interpolated form for one vector of lanes whose deltas are fixed (an edge's Delta at all
// its quadrature nodes): picks, by dimension, the faster of the two ways of reading the corners.
class DiagonalGridInterpolator {
 public:
  DiagonalGridInterpolator(DTag tag, const DiagonalGridSetup& g, const double* values, const V* delta)
      : tag_(tag), g_(g), values_(values) {
    const std::size_t lanes = hn::Lanes(tag);
    for (int a = 0; a < g.dim; ++a) delta_[a] = delta[a];
    if (!axis_vectors()) return;
    HWY_ALIGN double row[kBatchMaxLanes];
    for (int a = 0; a < g.dim; ++a) {
      hn::Store(delta_[a], tag, row);
      for (std::size_t j = 0; j < lanes; ++j) delta_lane_[j * kAxisPad + static_cast<std::size_t>(a)] = row[j];
    }
  }

  V Form(const V* x) const {
    Located at;
    Locate(tag_, g_, x, at);
    if (!axis_vectors()) return GatheredForm(tag_, g_, values_, at, delta_);
    if (g_.dim <= 2) return AxisVectorForm<hn::CappedTag<double, 2>>(tag_, g_, values_, at, delta_lane_);
    if (g_.dim <= 4) return AxisVectorForm<hn::CappedTag<double, 4>>(tag_, g_, values_, at, delta_lane_);
    return AxisVectorForm<hn::CappedTag<double, 8>>(tag_, g_, values_, at, delta_lane_);
  }

 private:
  bool axis_vectors() const { return g_.dim >= kAxisVectorMinDim && g_.dim <= kMaxTableDim; }

  // Measured at d = 2 (BM_GlDiagonalGrid, 1024 edges, at 7fd3af1 with fused multiply-adds): AVX-512's 8-wide gathers match the axis
  // vectors (54 vs 55 us), AVX2's 4-wide gathers lose to them (75 vs 60 us), and SSE4 has no
  // gather instruction at all. From d = 3 the axis vectors win on every target.
  static constexpr int kAxisVectorMinDim = HWY_TARGET <= HWY_AVX3 ? 3 : 2;
  DTag tag_;
  const DiagonalGridSetup& g_;
  const double* values_;
  V delta_[kMaxDiagonalGridDim];
  HWY_ALIGN double delta_lane_[kBatchMaxLanes * kAxisPad];
};

// Loads a block's d rows of a SoA operand.
HWY_INLINE void LoadRows(DTag tag, const double* rows, std::size_t stride, int d, V* out) {
  for (int a = 0; a < d; ++a) out[a] = hn::LoadU(tag, rows + static_cast<std::size_t>(a) * stride);
}

// The frame both cached-diagonal kernels share: per vector of lanes, the d rows of `rows` (the
// points, or the edges' start points) and of delta are loaded, an interpolator is set up for the
// lanes' deltas, and body(rows, delta, interpolator) gives the lanes' results.
template <class Body>
HWY_INLINE void ForEachGridBlock(const RegularGrid& grid, const double* values, const double* rows,
                                 const double* delta, std::size_t stride, std::size_t n, double* out,
                                 const Body& body) {
  DiagonalGridSetup g;
  detail::setup_diagonal_grid(grid, g);
  const int d = grid.dim;
  const DTag tag;
  ForEachBlock(n, {InRows{rows, d}, InRows{delta, d}}, stride, {OutRows{out, 1}}, 0,
               [&](const double* const* in, std::size_t s, double* const* o, std::size_t, std::size_t, std::size_t) {
                 V r[kMaxDiagonalGridDim];
                 V dl[kMaxDiagonalGridDim];
                 LoadRows(tag, in[0], s, d, r);
                 LoadRows(tag, in[1], s, d, dl);
                 hn::StoreU(body(r, dl, DiagonalGridInterpolator(tag, g, values, dl)), tag, o[0]);
               });
}

void DiagonalGridQuadraticForms(const RegularGrid& grid, const double* values, const double* points,
                                const double* delta, std::size_t stride, std::size_t n, double* out) {
  ForEachGridBlock(grid, values, points, delta, stride, n, out,
                   [](const V* x, const V*, const DiagonalGridInterpolator& interpolator) {
                     return interpolator.Form(x);
                   });
}

void DiagonalGridEdgeCosts(const RegularGrid& grid, const double* values, const double* start,
                           const double* delta, std::size_t stride, std::size_t n, const double* nodes,
                           const double* weights, int count, double* out) {
  const int d = grid.dim;
  const DTag tag;
  ForEachGridBlock(grid, values, start, delta, stride, n, out,
                   [&](const V* u, const V* dl, const DiagonalGridInterpolator& interpolator) {
                     V x[kMaxDiagonalGridDim];
                     V cost = hn::Zero(tag);
                     for (int k = 0; k < count; ++k) {  // eq. (9): sum_k w_k sqrt(q(u + t_k Delta))
                       const V t = hn::Set(tag, nodes[k]);
                       for (int a = 0; a < d; ++a) x[a] = hn::Add(u[a], hn::Mul(t, dl[a]));  // edge_points
                       cost = hn::Add(cost, hn::Mul(hn::Set(tag, weights[k]),
                                                    hn::Sqrt(ClampNonNegative(interpolator.Form(x)))));
                     }
                     return cost;
                   });
}

void FieldEdgeCosts(BatchQuadraticForms fn, void* context, const double* start, const double* delta,
                    std::size_t stride, std::size_t n, int d, const double* nodes, const double* weights, int count,
                    double* scratch, double* out) {
  if (d < 1 || d > kMaxEdgeDim) return;
  const DTag tag;
  double* points = scratch;  // d rows of n
  double* q = scratch + static_cast<std::size_t>(d) * n;
  for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
  for (int k = 0; k < count; ++k) {
    const V t = hn::Set(tag, nodes[k]);
    // Row by row rather than all d rows per block: with n a multiple of 512 the rows are 4 KiB
    // apart and interleaved loads and stores across them alias (measured 1.7x slower than the
    // scalar reference at d = 14 before this).
    for (int a = 0; a < d; ++a) {
      const std::size_t row = static_cast<std::size_t>(a);
      ForEachBlock(n, {InRows{start + row * stride, 1}, InRows{delta + row * stride, 1}}, 0,
                   {OutRows{points + row * n, 1}}, 0,
                   [&](const double* const* in, std::size_t, double* const* o, std::size_t, std::size_t, std::size_t) {
                     hn::StoreU(hn::Add(hn::LoadU(tag, in[0]), hn::Mul(t, hn::LoadU(tag, in[1]))), tag, o[0]);
                   });
    }
    fn(context, points, n, delta, stride, n, d, q);
    const V w = hn::Set(tag, weights[k]);
    ForEachBlock(n, {InRows{q, 1}, InRows{out, 1}}, 0, {OutRows{out, 1}}, 0,
                 [&](const double* const* in, std::size_t, double* const* o, std::size_t, std::size_t, std::size_t) {
                   const V sum = hn::Add(hn::LoadU(tag, in[1]), hn::Mul(w, hn::Sqrt(ClampNonNegative(hn::LoadU(tag, in[0])))));
                   hn::StoreU(sum, tag, o[0]);
                 });
  }
}

void CascadeL1L2(const double* q_start, const double* q_mid, const double* q_end, const double* eta,
                 const double* threshold, std::size_t n, double* l1, double* l2, CascadeOutcome* outcome) {
  const DTag tag;
  const V four = hn::Set(tag, 4.0);
  const V six = hn::Set(tag, 6.0);
  const V passed = hn::Set(tag, static_cast<double>(CascadeOutcome::kPassed));
  const V at_l1 = hn::Set(tag, static_cast<double>(CascadeOutcome::kRejectedL1));
  const V at_l2 = hn::Set(tag, static_cast<double>(CascadeOutcome::kRejectedL2));
  ForEachBlock(n, {InRows{q_start, 1}, InRows{q_mid, 1}, InRows{q_end, 1}, InRows{eta, 1}, InRows{threshold, 1}}, 0,
               {OutRows{l1, 1}, OutRows{l2, 1}}, 0,
               [&](const double* const* in, std::size_t, double* const* o, std::size_t, std::size_t first,
                   std::size_t count) {
                 // midpoint_estimate and simpson_estimate of kernels/quadrature.cpp, operation
                 // for operation: the estimates, and so the decisions, are bit-identical.
                 const V mid = hn::Sqrt(ClampNonNegative(hn::LoadU(tag, in[1])));
                 const V simpson =
                     hn::Div(hn::Add(hn::Add(hn::Sqrt(ClampNonNegative(hn::LoadU(tag, in[0]))), hn::Mul(four, mid)),
                                     hn::Sqrt(ClampNonNegative(hn::LoadU(tag, in[2])))),
                             six);
                 const V e = hn::LoadU(tag, in[3]);
                 const V limit = hn::LoadU(tag, in[4]);
                 const V code = hn::IfThenElse(hn::Ge(hn::Div(mid, e), limit), at_l1,
                                               hn::IfThenElse(hn::Ge(hn::Div(simpson, e), limit), at_l2, passed));
                 hn::StoreU(mid, tag, o[0]);
                 hn::StoreU(simpson, tag, o[1]);
                 HWY_ALIGN double codes[kBatchMaxLanes] = {};  // GCC cannot see count <= lanes
                 hn::Store(code, tag, codes);
                 for (std::size_t j = 0; j < count; ++j) outcome[first + j] = static_cast<CascadeOutcome>(codes[j]);
               });
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

HWY_EXPORT(ConstantMetricEdgeCosts);
HWY_EXPORT(ConstantDiagonalEdgeCosts);
HWY_EXPORT(DiagonalGridQuadraticForms);
HWY_EXPORT(DiagonalGridEdgeCosts);
HWY_EXPORT(FieldEdgeCosts);
HWY_EXPORT(CascadeL1L2);

std::size_t field_edge_costs_scratch_size(std::size_t n, int d) noexcept {
  return n * static_cast<std::size_t>(d + 1);
}

namespace simd {

void constant_metric_edge_costs(const double* matrix, const double* delta, std::size_t stride, std::size_t n,
                                int d, double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(ConstantMetricEdgeCosts)(matrix, delta, stride, n, d, out);
}

void constant_diagonal_edge_costs(const double* diagonal, const double* delta, std::size_t stride,
                                  std::size_t n, int d, double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(ConstantDiagonalEdgeCosts)(diagonal, delta, stride, n, d, out);
}

void diagonal_grid_quadratic_forms(const RegularGrid& grid, const double* values, const double* points,
                                   const double* delta, std::size_t stride, std::size_t n, double* out) noexcept {
  if (!detail::valid_diagonal_grid(grid)) return detail::fill_nan(out, n);
  HWY_DYNAMIC_DISPATCH(DiagonalGridQuadraticForms)(grid, values, points, delta, stride, n, out);
}

void diagonal_grid_edge_costs(const RegularGrid& grid, const double* values, const double* start,
                              const double* delta, std::size_t stride, std::size_t n, const QuadratureRule& rule,
                              double* out) noexcept {
  if (!detail::valid_diagonal_grid(grid)) return detail::fill_nan(out, n);
  HWY_DYNAMIC_DISPATCH(DiagonalGridEdgeCosts)(grid, values, start, delta, stride, n, rule.nodes.data(),
                                              rule.weights.data(), static_cast<int>(rule.nodes.size()), out);
}

void field_edge_costs(BatchQuadraticForms fn, void* context, const double* start, const double* delta,
                      std::size_t stride, std::size_t n, int d, const QuadratureRule& rule, double* scratch,
                      double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(FieldEdgeCosts)(fn, context, start, delta, stride, n, d, rule.nodes.data(),
                                       rule.weights.data(), static_cast<int>(rule.nodes.size()), scratch, out);
}

void cascade_l1_l2(const double* q_start, const double* q_mid, const double* q_end, const double* eta,
                   const double* threshold, std::size_t n, double* l1, double* l2,
                   CascadeOutcome* outcome) noexcept {
  HWY_DYNAMIC_DISPATCH(CascadeL1L2)(q_start, q_mid, q_end, eta, threshold, n, l1, l2, outcome);
}

}  // namespace simd

namespace scalar {
namespace {

constexpr int kMaxEdgeDim = detail::kMaxEdgeDim;

// Item i of a structure-of-arrays batch into a contiguous vector.
void gather_item(const double* soa, std::size_t stride, std::size_t i, int d, double* item) noexcept {
  for (int a = 0; a < d; ++a) item[a] = soa[static_cast<std::size_t>(a) * stride + i];
}

}  // namespace

void constant_metric_edge_costs(const double* matrix, const double* delta, std::size_t stride, std::size_t n,
                                int d, double* out) noexcept {
  if (d < 1 || d > kMaxEdgeDim) return;
  double dl[kMaxEdgeDim];
  for (std::size_t i = 0; i < n; ++i) {
    gather_item(delta, stride, i, d, dl);
    out[i] = midpoint_estimate(quadratic_form(matrix, dl, d));
  }
}

void constant_diagonal_edge_costs(const double* diagonal, const double* delta, std::size_t stride,
                                  std::size_t n, int d, double* out) noexcept {
  if (d < 1 || d > kMaxEdgeDim) return;
  double dl[kMaxEdgeDim];
  for (std::size_t i = 0; i < n; ++i) {
    gather_item(delta, stride, i, d, dl);
    out[i] = midpoint_estimate(quadratic_form_diagonal(diagonal, dl, d));
  }
}

void diagonal_grid_quadratic_forms(const RegularGrid& grid, const double* values, const double* points,
                                   const double* delta, std::size_t stride, std::size_t n, double* out) noexcept {
  if (!detail::valid_diagonal_grid(grid)) return detail::fill_nan(out, n);
  double x[kMaxDiagonalGridDim], dl[kMaxDiagonalGridDim];
  for (std::size_t i = 0; i < n; ++i) {
    gather_item(points, stride, i, grid.dim, x);
    gather_item(delta, stride, i, grid.dim, dl);
    out[i] = diagonal_grid_form(grid, values, x, dl);
  }
}

void diagonal_grid_edge_costs(const RegularGrid& grid, const double* values, const double* start,
                              const double* delta, std::size_t stride, std::size_t n, const QuadratureRule& rule,
                              double* out) noexcept {
  if (!detail::valid_diagonal_grid(grid)) return detail::fill_nan(out, n);
  const int d = grid.dim;
  const int count = static_cast<int>(rule.nodes.size());
  double u[kMaxDiagonalGridDim], dl[kMaxDiagonalGridDim], x[kMaxDiagonalGridDim];
  double q[256];  // gauss_legendre_rule's largest n
  for (std::size_t i = 0; i < n; ++i) {
    gather_item(start, stride, i, d, u);
    gather_item(delta, stride, i, d, dl);
    for (int k = 0; k < count && k < 256; ++k) {
      edge_points(u, dl, d, rule.nodes.data() + k, 1, x);
      q[k] = diagonal_grid_form(grid, values, x, dl);
    }
    out[i] = gauss_legendre_sum(rule.weights.data(), q, count < 256 ? count : 256);  // eq. (9)
  }
}

void field_edge_costs(BatchQuadraticForms fn, void* context, const double* start, const double* delta,
                      std::size_t stride, std::size_t n, int d, const QuadratureRule& rule, double* scratch,
                      double* out) noexcept {
  if (d < 1 || d > kMaxEdgeDim) return;
  double* points = scratch;
  double* q = scratch + static_cast<std::size_t>(d) * n;
  for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double t = rule.nodes[k];
    for (int a = 0; a < d; ++a) {
      const double* u = start + static_cast<std::size_t>(a) * stride;
      const double* dl = delta + static_cast<std::size_t>(a) * stride;
      double* x = points + static_cast<std::size_t>(a) * n;
      for (std::size_t i = 0; i < n; ++i) x[i] = u[i] + t * dl[i];
    }
    fn(context, points, n, delta, stride, n, d, q);
    for (std::size_t i = 0; i < n; ++i) out[i] += rule.weights[k] * std::sqrt(std::fmax(q[i], 0.0));
  }
}

void cascade_l1_l2(const double* q_start, const double* q_mid, const double* q_end, const double* eta,
                   const double* threshold, std::size_t n, double* l1, double* l2,
                   CascadeOutcome* outcome) noexcept {
  // EdgeEvaluator::evaluate's arithmetic, edge by edge.
  for (std::size_t i = 0; i < n; ++i) {
    l1[i] = midpoint_estimate(q_mid[i]);                          // eq. (9')
    l2[i] = simpson_estimate(q_start[i], q_mid[i], q_end[i]);    // eq. (10)
    outcome[i] = l1[i] / eta[i] >= threshold[i]   ? CascadeOutcome::kRejectedL1
                 : l2[i] / eta[i] >= threshold[i] ? CascadeOutcome::kRejectedL2
                                                  : CascadeOutcome::kPassed;
  }
}

}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
