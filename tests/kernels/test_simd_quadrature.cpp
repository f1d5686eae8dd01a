// Every SIMD kernel against its scalar reference, on sizes that are not multiples of any vector
// width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the masked remainder paths are
// exercised on whatever target this CPU dispatches to: quadratic forms and
// cascade decisions (kernels/simd_quadrature.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kernels/gauss_legendre.hpp"
#include "kernels/interpolation.hpp"
#include "kernels/quadrature.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_quadrature.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// A batch of edges as structure-of-arrays, with a stride larger than n as a growing index has.
struct EdgeBatch {
  std::size_t n, stride;
  std::vector<double> start, delta;
  EdgeBatch(std::size_t n_, int d, std::uint64_t seed, double lo = -0.2, double hi = 1.2)
      : n(n_), stride(n_ + 3), start(uniform_values(stride * rows(d), seed, lo, hi)),
        delta(uniform_values(stride * rows(d), seed + 1000, -0.5, 0.5)) {}
};

// The quadrature kernels promise their scalar references' results bit for bit on every target
// (kernels/simd_quadrature.cpp): that is what lets a planner batch its edges without changing a
// decision, so these comparisons are exact.
void expect_identical(const std::vector<double>& simd_out, const std::vector<double>& scalar_out, std::size_t n,
                      const char* what, int d) {
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(simd_out[i], scalar_out[i]) << what << " d=" << d << " n=" << n << " i=" << i;
  }
  EXPECT_EQ(simd_out[n], kGuard) << what << " wrote past the batch, d=" << d << " n=" << n;
  EXPECT_EQ(scalar_out[n], kGuard) << what << " (scalar) wrote past the batch, d=" << d << " n=" << n;
}

// A symmetric positive definite d x d matrix, row-major: A A^T + I.
std::vector<double> spd_matrix(int d, std::uint64_t seed) {
  const auto a = uniform_values(rows(d) * rows(d), seed, -1.0, 1.0);
  std::vector<double> g(rows(d) * rows(d), 0.0);
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) {
      double sum = r == c ? 1.0 : 0.0;
      for (int k = 0; k < d; ++k) sum += a[static_cast<std::size_t>(r * d + k)] * a[static_cast<std::size_t>(c * d + k)];
      g[static_cast<std::size_t>(r * d + c)] = sum;
    }
  return g;
}

TEST(SimdQuadrature, ConstantMetricsMatchScalarReference) {
  for_each_target([&] {
    for (const int d : kDims) {
      const auto matrix = spd_matrix(d, 40 + static_cast<std::uint64_t>(d));
      const auto diagonal = uniform_values(rows(d), 50, 0.5, 4.0);
      for (const std::size_t n : kAwkwardSizes) {
        const EdgeBatch batch(n, d, 60 + n);
        std::vector<double> simd_out(n + 1, kGuard), scalar_out(n + 1, kGuard);
        kernels::simd::constant_metric_edge_costs(matrix.data(), batch.delta.data(), batch.stride, n, d, simd_out.data());
        kernels::scalar::constant_metric_edge_costs(matrix.data(), batch.delta.data(), batch.stride, n, d, scalar_out.data());
        expect_identical(simd_out, scalar_out, n, "full", d);
        std::fill(simd_out.begin(), simd_out.end(), kGuard);
        std::fill(scalar_out.begin(), scalar_out.end(), kGuard);
        kernels::simd::constant_diagonal_edge_costs(diagonal.data(), batch.delta.data(), batch.stride, n, d, simd_out.data());
        kernels::scalar::constant_diagonal_edge_costs(diagonal.data(), batch.delta.data(), batch.stride, n, d, scalar_out.data());
        expect_identical(simd_out, scalar_out, n, "diagonal", d);
      }
    }
  });
}

// A diagonal field on a grid of res nodes per axis over [0, 1]^d, values positive.
struct DiagonalGrid {
  std::vector<double> lower, upper, values;
  kernels::RegularGrid grid;
  DiagonalGrid(int d, int res, std::uint64_t seed) : lower(rows(d), 0.0), upper(rows(d), 1.0) {
    grid = {d, res, lower.data(), upper.data()};
    std::size_t nodes = d <= kernels::kMaxDiagonalGridDim ? kernels::grid_node_count(grid) : 1;
    values = uniform_values(nodes * rows(d), seed, 0.2, 5.0);
  }
};

TEST(SimdQuadrature, DiagonalGridMatchesScalarReference) {
  for_each_target([&] {
    const auto rule = kernels::gauss_legendre_rule(10);
    // 8 exceeds the corner-weight table of the axis-vector path (kMaxTableDim = 7), so the
    // gather path is checked at a high dimension too; 14 has no full grid.
    for (const int d : {1, 2, 3, 6, 8, 14}) {
      const DiagonalGrid field(d, d <= 3 ? 7 : (d <= 6 ? 3 : 2), 70 + static_cast<std::uint64_t>(d));
      for (const std::size_t n : kAwkwardSizes) {
        if (d == 8 && n > 65) continue;  // 256 corners a point: keep the sanitizer pass quick
        // Start points partly outside the grid exercise the clamping of grid_locate.
        const EdgeBatch batch(n, d, 80 + n);
        std::vector<double> simd_out(n + 1, kGuard), scalar_out(n + 1, kGuard);
        kernels::simd::diagonal_grid_quadratic_forms(field.grid, field.values.data(), batch.start.data(),
                                                     batch.delta.data(), batch.stride, n, simd_out.data());
        kernels::scalar::diagonal_grid_quadratic_forms(field.grid, field.values.data(), batch.start.data(),
                                                       batch.delta.data(), batch.stride, n, scalar_out.data());
        if (d > kernels::kMaxDiagonalGridDim) {  // no full grid at 14-D: the kernels say so with NaN
          EXPECT_TRUE(std::isnan(simd_out[0]) && std::isnan(scalar_out[0]));
          EXPECT_EQ(simd_out[n], kGuard);
          continue;
        }
        expect_identical(simd_out, scalar_out, n, "forms", d);
        std::fill(simd_out.begin(), simd_out.end(), kGuard);
        std::fill(scalar_out.begin(), scalar_out.end(), kGuard);
        kernels::simd::diagonal_grid_edge_costs(field.grid, field.values.data(), batch.start.data(), batch.delta.data(),
                                                batch.stride, n, rule, simd_out.data());
        kernels::scalar::diagonal_grid_edge_costs(field.grid, field.values.data(), batch.start.data(),
                                                  batch.delta.data(), batch.stride, n, rule, scalar_out.data());
        expect_identical(simd_out, scalar_out, n, "GL-10", d);
      }
    }
  });
}

// G(x) = diag(1 + x_k^2): a field only the callback knows.
void growing_diagonal_forms(void* context, const double* points, std::size_t point_stride, const double* delta,
                            std::size_t delta_stride, std::size_t n, int d, double* q) noexcept {
  ++*static_cast<int*>(context);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = 0; k < d; ++k) {
      const double x = points[rows(k) * point_stride + i];
      const double dl = delta[rows(k) * delta_stride + i];
      sum += (1.0 + x * x) * dl * dl;
    }
    q[i] = sum;
  }
}

TEST(SimdQuadrature, FieldCallbackMatchesScalarReference) {
  for_each_target([&] {
    const auto rule = kernels::gauss_legendre_rule(10);
    for (const int d : kDims) {
      for (const std::size_t n : kAwkwardSizes) {
        const EdgeBatch batch(n, d, 100 + n);
        std::vector<double> scratch(kernels::field_edge_costs_scratch_size(n, d));
        std::vector<double> simd_out(n + 1, kGuard), scalar_out(n + 1, kGuard);
        int calls = 0;
        kernels::simd::field_edge_costs(growing_diagonal_forms, &calls, batch.start.data(), batch.delta.data(),
                                        batch.stride, n, d, rule, scratch.data(), simd_out.data());
        EXPECT_EQ(calls, 10) << "one call per quadrature node";
        kernels::scalar::field_edge_costs(growing_diagonal_forms, &calls, batch.start.data(), batch.delta.data(),
                                          batch.stride, n, d, rule, scratch.data(), scalar_out.data());
        expect_identical(simd_out, scalar_out, n, "field", d);
        // And eq. (9) edge by edge, as EdgeEvaluator::exact_cost sums it.
        for (std::size_t i = 0; i < n; i += 97) {
          double cost = 0.0;
          for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
            double q = 0.0;
            for (int a = 0; a < d; ++a) {
              const double dl = batch.delta[rows(a) * batch.stride + i];
              const double x = batch.start[rows(a) * batch.stride + i] + rule.nodes[k] * dl;
              q += (1.0 + x * x) * dl * dl;
            }
            cost += rule.weights[k] * std::sqrt(q);
          }
          EXPECT_EQ(simd_out[i], cost);
        }
      }
    }
  });
}

TEST(SimdQuadrature, CascadeDecisionsAreBitIdentical) {
  for_each_target([&] {
    for (const std::size_t n : kAwkwardSizes) {
      auto q_start = uniform_values(n, 110 + n, 0.0, 4.0);
      auto q_mid = uniform_values(n, 210 + n, 0.0, 4.0);
      auto q_end = uniform_values(n, 310 + n, 0.0, 4.0);
      auto eta = uniform_values(n, 410 + n, 1.0, 1.5);
      auto threshold = uniform_values(n, 510 + n, 0.5, 2.0);
      for (std::size_t i = 0; i < n; ++i) {
        // The awkward values, then ties (l / eta == threshold exactly, which must reject).
        if (i % 7 == 3) q_start[i] = -1e-300;
        if (i % 11 == 4) q_mid[i] = std::numeric_limits<double>::quiet_NaN();
        if (i % 13 == 5) eta[i] = std::numeric_limits<double>::infinity();
        const double l1 = kernels::midpoint_estimate(q_mid[i]);
        const double l2 = kernels::simpson_estimate(q_start[i], q_mid[i], q_end[i]);
        if (i % 5 == 1) threshold[i] = l1 / eta[i];
        if (i % 5 == 2) threshold[i] = l2 / eta[i];
      }
      std::vector<double> l1_simd(n + 1, kGuard), l2_simd(n + 1, kGuard), l1_ref(n + 1, kGuard), l2_ref(n + 1, kGuard);
      const auto sentinel = static_cast<kernels::CascadeOutcome>(0xEE);
      std::vector<kernels::CascadeOutcome> out_simd(n + 1, sentinel), out_ref(n + 1, sentinel);
      kernels::simd::cascade_l1_l2(q_start.data(), q_mid.data(), q_end.data(), eta.data(), threshold.data(), n,
                                   l1_simd.data(), l2_simd.data(), out_simd.data());
      kernels::scalar::cascade_l1_l2(q_start.data(), q_mid.data(), q_end.data(), eta.data(), threshold.data(), n,
                                     l1_ref.data(), l2_ref.data(), out_ref.data());
      std::size_t outcomes[3] = {0, 0, 0};
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(out_simd[i], out_ref[i]) << "n=" << n << " i=" << i;
        ASSERT_EQ(l1_simd[i], l1_ref[i]) << "n=" << n << " i=" << i;
        ASSERT_EQ(l2_simd[i], l2_ref[i]) << "n=" << n << " i=" << i;
        ++outcomes[static_cast<int>(out_ref[i])];
        if (i % 5 == 1) {
          EXPECT_EQ(out_ref[i], kernels::CascadeOutcome::kRejectedL1);
        }
      }
      if (n == 1001) {
        EXPECT_TRUE(outcomes[0] > 0 && outcomes[1] > 0 && outcomes[2] > 0);
      }
      EXPECT_EQ(out_simd[n], sentinel);
      EXPECT_EQ(l1_simd[n], kGuard);
      EXPECT_EQ(l2_simd[n], kGuard);
    }
  });
}

}  // namespace
}  // namespace ritstar
