// Shared per-target helpers of the batch kernels in kernels/simd_*.cpp. Highway's -inl.h
// convention: re-included once per target by foreach_target (the toggle guard below), so it is
// included only from those translation units and never from a public header.
#if defined(RITSTAR_KERNELS_SIMD_BATCH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef RITSTAR_KERNELS_SIMD_BATCH_INL_H_
#undef RITSTAR_KERNELS_SIMD_BATCH_INL_H_
#else
#define RITSTAR_KERNELS_SIMD_BATCH_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Enough lanes of double for every x86-64 target (AVX-512 has 8).
constexpr std::size_t kBatchMaxLanes = 16;
// Rows one batch kernel reads (or writes) in all: start points and deltas of up to 32 axes.
constexpr int kBatchMaxRows = 64;

// A structure-of-arrays operand: `rows` rows, row r of the current items at base + r * stride.
struct InRows {
  const double* base;
  int rows;
};
struct OutRows {
  double* base;
  int rows;
};

// Runs block(in, in_stride, out, out_stride, first, count) over the batch, one full vector of
// items at a time: in[a] and out[b] point at item `first` of operand a / b, `count` items are
// real. Full vectors read and write the caller's arrays in place. The remainder (n not a
// multiple of the lane count) is copied into full-width aligned buffers and only its `count`
// results are copied back: a masked load would read past n on targets without
// fault-suppressing masked loads (SSE2/SSE4), which ASan rightly reports. The unused lanes
// repeat the last real item, so they compute something finite and harmless. D is the vector
// type's tag (the target's full width unless a kernel caps it).
template <class D = hn::ScalableTag<double>, std::size_t kIn, std::size_t kOut, class Block>
HWY_INLINE void ForEachBlock(std::size_t n, const InRows (&in)[kIn], std::size_t in_stride,
                             const OutRows (&out)[kOut], std::size_t out_stride, const Block& block) {
  const D tag;
  const std::size_t lanes = hn::Lanes(tag);
  if (lanes > kBatchMaxLanes) return;  // unreachable on x86-64; keeps the tail buffers in bounds
  int in_rows = 0, out_rows = 0;
  for (const InRows& operand : in) in_rows += operand.rows;
  for (const OutRows& operand : out) out_rows += operand.rows;
  if (in_rows > kBatchMaxRows || out_rows > kBatchMaxRows) return;  // callers bound their rows
  const double* in_ptr[kIn];
  double* out_ptr[kOut];
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    for (std::size_t a = 0; a < kIn; ++a) in_ptr[a] = in[a].base + i;
    for (std::size_t b = 0; b < kOut; ++b) out_ptr[b] = out[b].base + i;
    block(in_ptr, in_stride, out_ptr, out_stride, i, lanes);
  }
  if (i == n) return;
  const std::size_t rest = n - i;
  HWY_ALIGN double in_buf[kBatchMaxRows * kBatchMaxLanes];
  HWY_ALIGN double out_buf[kBatchMaxRows * kBatchMaxLanes];
  std::size_t row = 0;
  for (std::size_t a = 0; a < kIn; ++a) {
    in_ptr[a] = in_buf + row * kBatchMaxLanes;
    for (int r = 0; r < in[a].rows; ++r, ++row) {
      const double* src = in[a].base + static_cast<std::size_t>(r) * in_stride + i;
      double* dst = in_buf + row * kBatchMaxLanes;
      for (std::size_t j = 0; j < lanes; ++j) dst[j] = src[j < rest ? j : rest - 1];
    }
  }
  row = 0;
  for (std::size_t b = 0; b < kOut; ++b) {
    out_ptr[b] = out_buf + row * kBatchMaxLanes;
    row += static_cast<std::size_t>(out[b].rows);
  }
  block(in_ptr, kBatchMaxLanes, out_ptr, kBatchMaxLanes, i, rest);
  for (std::size_t b = 0; b < kOut; ++b) {
    for (int r = 0; r < out[b].rows; ++r) {
      const double* src = out_ptr[b] + static_cast<std::size_t>(r) * kBatchMaxLanes;
      double* dst = out[b].base + static_cast<std::size_t>(r) * out_stride + i;
      for (std::size_t j = 0; j < rest; ++j) dst[j] = src[j];
    }
  }
}

// max(q, 0) as std::fmax(q, 0.0) has it, NaN included (-> 0): the clamp of eq. (9)'s integrand
// sqrt(Delta^T G Delta) against round-off in an interpolated or indefinite form.
template <class V>
HWY_INLINE V ClampNonNegative(V q) {
  return hn::IfThenElseZero(hn::Gt(q, hn::Zero(hn::DFromV<V>())), q);
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
