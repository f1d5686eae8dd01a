// Highway's foreach_target re-includes this file once per target; the scalar reference and the
// dispatch table are compiled once (HWY_ONCE).
#include "kernels/simd_kde.hpp"

#include "kernels/kde.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/simd_kde.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "kernels/simd_batch-inl.h"

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Per-target bodies are not noexcept (Highway's dispatch table holds plain function pointers);
// the public wrapper is. One lane per point; the centres are broadcast one at a time, so the
// accumulator stays in a register and the centres are read once per vector of points.
void KdeSums(const double* points, std::size_t point_stride, std::size_t n, const double* centres,
             std::size_t centre_stride, std::size_t m, int d, double inv_two_sigma_sq, double* out) {
  if (d < 1 || d > kMaxBatchDim) return;
  const hn::ScalableTag<double> tag;
  using V = hn::Vec<decltype(tag)>;
  const V scale = hn::Set(tag, -inv_two_sigma_sq);
  ForEachBlock(n, {InRows{points, d}}, point_stride, {OutRows{out, 1}}, 0,
               [&](const double* const* in, std::size_t s, double* const* o, std::size_t, std::size_t, std::size_t) {
                 V x[kMaxBatchDim];
                 for (int a = 0; a < d; ++a) x[a] = hn::LoadU(tag, in[0] + static_cast<std::size_t>(a) * s);
                 V sum = hn::Zero(tag);
                 for (std::size_t j = 0; j < m; ++j) {
                   V dist2 = hn::Zero(tag);
                   for (int a = 0; a < d; ++a) {
                     const V diff = hn::Sub(x[a], hn::Set(tag, centres[static_cast<std::size_t>(a) * centre_stride + j]));
                     dist2 = hn::MulAdd(diff, diff, dist2);
                   }
                   sum = hn::Add(sum, hn::Exp(tag, hn::Mul(dist2, scale)));  // eq. (13)'s kernel
                 }
                 hn::StoreU(sum, tag, o[0]);
               });
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

HWY_EXPORT(KdeSums);

namespace simd {
void kde_sums(const double* points, std::size_t point_stride, std::size_t n, const double* centres,
              std::size_t centre_stride, std::size_t m, int d, double inv_two_sigma_sq, double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(KdeSums)(points, point_stride, n, centres, centre_stride, m, d, inv_two_sigma_sq, out);
}
}  // namespace simd

namespace scalar {
void kde_sums(const double* points, std::size_t point_stride, std::size_t n, const double* centres,
              std::size_t centre_stride, std::size_t m, int d, double inv_two_sigma_sq, double* out) noexcept {
  if (d < 1 || d > kMaxBatchDim) return;
  double x[kMaxBatchDim];
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < d; ++a) x[a] = points[static_cast<std::size_t>(a) * point_stride + i];
    out[i] = kde_sum(centres, centre_stride, m, d, x, inv_two_sigma_sq);
  }
}
}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
