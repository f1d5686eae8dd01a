// Highway's foreach_target re-includes this file once per target; the scalar reference and the
// dispatch table are compiled once (HWY_ONCE).
#include "kernels/simd_distances.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/simd_distances.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Enough lanes of double for every x86-64 target (AVX-512 has 8).
constexpr std::size_t kMaxLanes = 16;

// Per-target bodies are not noexcept (Highway's dispatch table holds plain function pointers);
// the public wrappers are.
void SquaredDistances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                      double* out) {
  const hn::ScalableTag<double> tag;
  const std::size_t lanes = hn::Lanes(tag);
  if (lanes > kMaxLanes) return;  // unreachable on x86-64; keeps the tail buffer in bounds
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    auto acc = hn::Zero(tag);
    for (int k = 0; k < d; ++k) {
      const auto diff = hn::Sub(hn::LoadU(tag, points + static_cast<std::size_t>(k) * stride + i),
                                hn::Set(tag, query[k]));
      acc = hn::MulAdd(diff, diff, acc);
    }
    hn::StoreU(acc, tag, out + i);
  }
  // The remainder is copied into a full-width buffer: a masked load would read past n on
  // targets without fault-suppressing masked loads (SSE2/SSE4), which ASan rightly reports.
  if (i < n) {
    const std::size_t rest = n - i;
    HWY_ALIGN double lane[kMaxLanes] = {};
    auto acc = hn::Zero(tag);
    for (int k = 0; k < d; ++k) {
      const double* row = points + static_cast<std::size_t>(k) * stride + i;
      for (std::size_t j = 0; j < rest; ++j) lane[j] = row[j];
      const auto diff = hn::Sub(hn::Load(tag, lane), hn::Set(tag, query[k]));
      acc = hn::MulAdd(diff, diff, acc);
    }
    hn::Store(acc, tag, lane);
    for (std::size_t j = 0; j < rest; ++j) out[i + j] = lane[j];
  }
}

void DistancesAndProjections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                             const double* direction, double* out_dist2, double* out_projection) {
  const hn::ScalableTag<double> tag;
  const std::size_t lanes = hn::Lanes(tag);
  if (lanes > kMaxLanes) return;
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    auto acc = hn::Zero(tag);
    auto along = hn::Zero(tag);
    for (int k = 0; k < d; ++k) {
      const auto diff =
          hn::Sub(hn::LoadU(tag, points + static_cast<std::size_t>(k) * stride + i), hn::Set(tag, query[k]));
      acc = hn::MulAdd(diff, diff, acc);
      along = hn::MulAdd(diff, hn::Set(tag, direction[k]), along);
    }
    hn::StoreU(acc, tag, out_dist2 + i);
    hn::StoreU(along, tag, out_projection + i);
  }
  if (i < n) {  // the remainder through a full-width buffer, as in SquaredDistances
    const std::size_t rest = n - i;
    HWY_ALIGN double lane[kMaxLanes] = {};
    auto acc = hn::Zero(tag);
    auto along = hn::Zero(tag);
    for (int k = 0; k < d; ++k) {
      const double* row = points + static_cast<std::size_t>(k) * stride + i;
      for (std::size_t j = 0; j < rest; ++j) lane[j] = row[j];
      const auto diff = hn::Sub(hn::Load(tag, lane), hn::Set(tag, query[k]));
      acc = hn::MulAdd(diff, diff, acc);
      along = hn::MulAdd(diff, hn::Set(tag, direction[k]), along);
    }
    hn::Store(acc, tag, lane);
    for (std::size_t j = 0; j < rest; ++j) out_dist2[i + j] = lane[j];
    hn::Store(along, tag, lane);
    for (std::size_t j = 0; j < rest; ++j) out_projection[i + j] = lane[j];
  }
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

HWY_EXPORT(SquaredDistances);
HWY_EXPORT(DistancesAndProjections);

namespace simd {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(SquaredDistances)(points, stride, n, d, query, out);
}
void distances_and_projections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                               const double* direction, double* out_dist2, double* out_projection) noexcept {
  HWY_DYNAMIC_DISPATCH(DistancesAndProjections)(points, stride, n, d, query, direction, out_dist2, out_projection);
}
}  // namespace simd

namespace scalar {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = 0; k < d; ++k) {
      const double diff = points[static_cast<std::size_t>(k) * stride + i] - query[k];
      sum += diff * diff;
    }
    out[i] = sum;
  }
}
void distances_and_projections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                               const double* direction, double* out_dist2, double* out_projection) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0, along = 0.0;
    for (int k = 0; k < d; ++k) {
      const double diff = points[static_cast<std::size_t>(k) * stride + i] - query[k];
      sum += diff * diff;
      along += diff * direction[k];
    }
    out_dist2[i] = sum;
    out_projection[i] = along;
  }
}
}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
