// Highway's foreach_target re-includes this file once per target; the scalar reference and the
// dispatch table are compiled once (HWY_ONCE).
#include "kernels/simd_distances.hpp"

#include <cmath>
#include <cstdint>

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

// Single precision: twice the lanes and half the bytes of the double kernels. Only a filter
// (kernels/kde.cpp widens both thresholds past this arithmetic's rounding), so its last bits do
// not matter; the lanes of one call are computed alike, so a point's verdict does not depend on
// where it sits in the batch.
std::size_t LineCandidates(const float* points, std::size_t stride, std::size_t n, int d, const float* query,
                           const float* direction, float max_dist2, float max_across2, std::uint32_t* out) {
  const hn::ScalableTag<float> tag;
  const hn::RebindToUnsigned<decltype(tag)> index_tag;
  const std::size_t lanes = hn::Lanes(tag);
  if (lanes > 2 * kMaxLanes) return 0;
  const auto reach = hn::Set(tag, max_dist2);
  const auto across_limit = hn::Set(tag, max_across2);
  std::size_t kept = 0;
  // The verdicts of `count` lanes starting at index i, loaded through `load(k)` for axis k.
  const auto filter = [&](std::size_t i, auto load, std::size_t count) HWY_ATTR {
    auto dist2 = hn::Zero(tag);
    auto along = hn::Zero(tag);
    for (int k = 0; k < d; ++k) {
      const auto diff = hn::Sub(load(k), hn::Set(tag, query[k]));
      dist2 = hn::MulAdd(diff, diff, dist2);
      along = hn::MulAdd(diff, hn::Set(tag, direction[k]), along);
    }
    const auto across2 = hn::NegMulAdd(along, along, dist2);
    auto keep = hn::And(hn::Le(dist2, reach), hn::Le(across2, across_limit));
    keep = hn::And(keep, hn::FirstN(tag, count));
    const auto indices = hn::Iota(index_tag, static_cast<std::uint32_t>(i));
    kept += hn::CompressBlendedStore(indices, hn::RebindMask(index_tag, keep), index_tag, out + kept);
  };
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes)
    filter(
        i, [&](int k) HWY_ATTR { return hn::LoadU(tag, points + static_cast<std::size_t>(k) * stride + i); }, lanes);
  if (i < n) {  // the remainder through a full-width buffer, as in SquaredDistances
    const std::size_t rest = n - i;
    HWY_ALIGN float lane[2 * kMaxLanes] = {};
    filter(
        i,
        [&](int k) HWY_ATTR {
          const float* row = points + static_cast<std::size_t>(k) * stride + i;
          for (std::size_t j = 0; j < rest; ++j) lane[j] = row[j];
          return hn::Load(tag, lane);
        },
        rest);
  }
  return kept;
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

// With u = 2^-24, M the magnitude bound, a unit (or zero) direction e and R = max_dist2: each
// difference c_k - q_k is off by at most eta = 2uM + u|c_k - q_k| <= 4uM after the inputs' and the
// subtraction's rounding; so the sum of squares by at most 2 eta sum|delta_k| + d eta^2 <=
// 8uM sqrt(dR) + O(u^2), and the chain of d fused multiply-adds adds at most d u R (twice that
// on targets without them: one rounding for the product, one for the sum). The projection
// t = delta.e is off by at most eta sqrt(d) + u sqrt(R) from its inputs and d u sqrt(R) from its
// chain, and |t| <= sqrt(R); the across distance d2 - t^2 (one rounding) by at most the d2 error,
// 2 sqrt(R) times the t error and u R: u (16 M sqrt(dR) + 3 (d + 1) R) in all, which bounds the
// d2 error too. The slack is eight times that, with M^2 + 1 added for the second-order terms.
// Below M = 10^6 no coordinate, difference or sum comes near single precision's range.
double line_candidates_slack(int d, double magnitude, double max_dist2) noexcept {
  constexpr double kUnitRoundoff = 1.0 / 16777216.0;  // 2^-24
  const double dd = static_cast<double>(d);
  return 8.0 * kUnitRoundoff *
         (16.0 * magnitude * std::sqrt(dd * max_dist2) + 3.0 * (dd + 1.0) * max_dist2 + magnitude * magnitude + 1.0);
}

HWY_EXPORT(SquaredDistances);
HWY_EXPORT(DistancesAndProjections);
HWY_EXPORT(LineCandidates);

namespace simd {
void squared_distances(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                       double* out) noexcept {
  HWY_DYNAMIC_DISPATCH(SquaredDistances)(points, stride, n, d, query, out);
}
void distances_and_projections(const double* points, std::size_t stride, std::size_t n, int d, const double* query,
                               const double* direction, double* out_dist2, double* out_projection) noexcept {
  HWY_DYNAMIC_DISPATCH(DistancesAndProjections)(points, stride, n, d, query, direction, out_dist2, out_projection);
}
std::size_t line_candidates(const float* points, std::size_t stride, std::size_t n, int d, const float* query,
                            const float* direction, float max_dist2, float max_across2, std::uint32_t* out) noexcept {
  return HWY_DYNAMIC_DISPATCH(LineCandidates)(points, stride, n, d, query, direction, max_dist2, max_across2, out);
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
std::size_t line_candidates(const float* points, std::size_t stride, std::size_t n, int d, const float* query,
                            const float* direction, float max_dist2, float max_across2, std::uint32_t* out) noexcept {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float dist2 = 0.0f, along = 0.0f;
    for (int k = 0; k < d; ++k) {
      const float diff = points[static_cast<std::size_t>(k) * stride + i] - query[k];
      dist2 += diff * diff;
      along += diff * direction[k];
    }
    if (dist2 <= max_dist2 && dist2 - along * along <= max_across2) out[kept++] = static_cast<std::uint32_t>(i);
  }
  return kept;
}
}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
