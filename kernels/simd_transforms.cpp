// Highway's foreach_target re-includes this file once per target; the scalar references and the
// dispatch table are compiled once (HWY_ONCE).
#include "kernels/simd_transforms.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/simd_transforms.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "kernels/simd_batch-inl.h"

#ifndef RITSTAR_KERNELS_SIMD_TRANSFORMS_ONCE_
#define RITSTAR_KERNELS_SIMD_TRANSFORMS_ONCE_
namespace ritstar::kernels::detail {

// rotation * diag(radii), so that the hyperspheroid transform is one affine map: entry (r, c) is
// rotation(r, c) * radii[c], the product the single-point kernel forms.
inline void scale_columns(const double* rotation, const double* radii, int d, double* out) noexcept {
  for (int r = 0; r < d; ++r) {
    for (int c = 0; c < d; ++c) out[r * d + c] = rotation[r * d + c] * radii[c];
  }
}

using AffineTransformFn = void (*)(const double*, const double*, const double*, std::size_t, std::size_t, int,
                                   double*, std::size_t) noexcept;

// The hyperspheroid transform as the affine map x -> (rotation diag(radii)) x + centre.
inline void hyperspheroid_as_affine(AffineTransformFn affine, const double* rotation, const double* radii,
                                    const double* centre, const double* ball, std::size_t in_stride, std::size_t n,
                                    int d, double* out, std::size_t out_stride) noexcept {
  if (d < 1 || d > kMaxBatchDim) return;
  double matrix[kMaxBatchDim * kMaxBatchDim];
  scale_columns(rotation, radii, d, matrix);
  affine(matrix, centre, ball, in_stride, n, d, out, out_stride);
}

}  // namespace ritstar::kernels::detail
#endif  // RITSTAR_KERNELS_SIMD_TRANSFORMS_ONCE_

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Per-target bodies are not noexcept (Highway's dispatch table holds plain function pointers);
// the public wrappers are.
void AffineTransform(const double* matrix, const double* offset, const double* in, std::size_t in_stride,
                     std::size_t n, int d, double* out, std::size_t out_stride) {
  if (d < 1 || d > kMaxBatchDim) return;
  const hn::ScalableTag<double> tag;
  using V = hn::Vec<decltype(tag)>;
  ForEachBlock(n, {InRows{in, d}}, in_stride, {OutRows{out, d}}, out_stride,
               [&](const double* const* src, std::size_t s, double* const* dst, std::size_t os, std::size_t,
                   std::size_t) {
                 V x[kMaxBatchDim];
                 for (int a = 0; a < d; ++a) x[a] = hn::LoadU(tag, src[0] + static_cast<std::size_t>(a) * s);
                 for (int r = 0; r < d; ++r) {
                   V sum = offset != nullptr ? hn::Set(tag, offset[r]) : hn::Zero(tag);
                   for (int c = 0; c < d; ++c) sum = hn::MulAdd(hn::Set(tag, matrix[r * d + c]), x[c], sum);
                   hn::StoreU(sum, tag, dst[0] + static_cast<std::size_t>(r) * os);
                 }
               });
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

HWY_EXPORT(AffineTransform);

namespace simd {

void affine_transform(const double* matrix, const double* offset, const double* in, std::size_t in_stride,
                      std::size_t n, int d, double* out, std::size_t out_stride) noexcept {
  HWY_DYNAMIC_DISPATCH(AffineTransform)(matrix, offset, in, in_stride, n, d, out, out_stride);
}

void prolate_hyperspheroid_batch(const double* rotation, const double* radii, const double* centre,
                                 const double* ball, std::size_t in_stride, std::size_t n, int d, double* out,
                                 std::size_t out_stride) noexcept {
  detail::hyperspheroid_as_affine(affine_transform, rotation, radii, centre, ball, in_stride, n, d, out, out_stride);
}

}  // namespace simd

namespace scalar {

void affine_transform(const double* matrix, const double* offset, const double* in, std::size_t in_stride,
                      std::size_t n, int d, double* out, std::size_t out_stride) noexcept {
  if (d < 1 || d > kMaxBatchDim) return;
  for (std::size_t i = 0; i < n; ++i) {
    for (int r = 0; r < d; ++r) {
      double sum = offset != nullptr ? offset[r] : 0.0;
      for (int c = 0; c < d; ++c) sum += matrix[r * d + c] * in[static_cast<std::size_t>(c) * in_stride + i];
      out[static_cast<std::size_t>(r) * out_stride + i] = sum;
    }
  }
}

void prolate_hyperspheroid_batch(const double* rotation, const double* radii, const double* centre,
                                 const double* ball, std::size_t in_stride, std::size_t n, int d, double* out,
                                 std::size_t out_stride) noexcept {
  detail::hyperspheroid_as_affine(affine_transform, rotation, radii, centre, ball, in_stride, n, d, out, out_stride);
}

}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
