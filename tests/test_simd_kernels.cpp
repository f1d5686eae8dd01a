// Every SIMD kernel against its scalar reference (kernels/simd_*.hpp), on sizes that are not
// multiples of any vector width (1, 3, 7, 9, 17, 31, 33, 1001), as Highway's own tests do, so the
// masked remainder paths are exercised on whatever target this CPU dispatches to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "core/evaluation/metric_cache.hpp"
#include "core/model/rng.hpp"
#include "core/model/metric_fields.hpp"
#include "kernels/gauss_legendre.hpp"
#include "kernels/hyperspheroid.hpp"
#include "kernels/quadrature.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_distances.hpp"
#include "kernels/simd_kde.hpp"
#include "kernels/simd_quadrature.hpp"
#include "kernels/simd_transforms.hpp"

namespace ritstar {
namespace {

const std::size_t kAwkwardSizes[] = {1, 2, 3, 5, 7, 9, 15, 17, 31, 33, 63, 65, 1001};
const int kDims[] = {1, 2, 3, 6, 14};
constexpr double kGuard = -7.0;  // one value past n checks that nothing beyond the batch is written

std::vector<double> uniform_values(std::size_t count, std::uint64_t seed, double lo, double hi) {
  RandomStream stream(seed, StreamId::kTesting);
  std::vector<double> values(count);
  for (double& v : values) v = stream.uniform(lo, hi);
  return values;
}

// Runs body once per compiled target this CPU supports (AVX3, AVX2, SSE4, ... on an AVX-512
// machine), so every code path is checked here, then restores the best target.
template <class Body>
void for_each_target(const Body& body) {
  for (const std::string& target : kernels::simd_compiled_targets()) {
    ASSERT_TRUE(kernels::simd_select_target_for_testing(target));
    ASSERT_EQ(kernels::simd_target_name(), target);
    SCOPED_TRACE("target " + target);
    body();
  }
  kernels::simd_select_target_for_testing("");
}

TEST(SimdDispatch, ReportsATarget) {
  EXPECT_FALSE(kernels::simd_target_name().empty());
  EXPECT_NE(kernels::simd_target_name(), "none");
  EXPECT_FALSE(kernels::simd_compiled_targets().empty());
  const std::string best = kernels::simd_target_name();
  EXPECT_FALSE(kernels::simd_select_target_for_testing("no such target"));
  EXPECT_EQ(kernels::simd_target_name(), best);
}

TEST(SimdDistances, MatchesScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
    for (const int d : {1, 2, 3, 6, 14}) {
      for (const std::size_t n : kAwkwardSizes) {
        const std::size_t stride = n + 3;  // a stride larger than n, as a growing index has
        const auto points = uniform_values(stride * static_cast<std::size_t>(d), 11 + n, -2.0, 2.0);
        const auto query = uniform_values(static_cast<std::size_t>(d), 5 + n, -2.0, 2.0);
        // One guard value past n checks that nothing beyond the batch is written.
        std::vector<double> simd_out(n + 1, -7.0), scalar_out(n + 1, -7.0);
        kernels::simd::squared_distances(points.data(), stride, n, d, query.data(), simd_out.data());
        kernels::scalar::squared_distances(points.data(), stride, n, d, query.data(), scalar_out.data());
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_NEAR(simd_out[i], scalar_out[i], 1e-12 * (1.0 + scalar_out[i])) << "d=" << d << " n=" << n;
        }
        EXPECT_EQ(simd_out[n], -7.0) << "wrote past the batch, d=" << d << " n=" << n;
      }
    }
  });
}

std::size_t rows(int d) { return static_cast<std::size_t>(d); }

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

// The node layout is MetricCache's: its interpolated form for a full diagonal grid (a radial
// conformal field on a diagonal base is not factored) equals the kernel's on values sampled
// the way MetricCache::build samples them.
TEST(SimdQuadrature, DiagonalGridLayoutIsMetricCaches) {
  for_each_target([&] {
    const int d = 3, res = 9;
    RadialConformalMetric metric(Eigen::Vector3d(1, 3, 6).asDiagonal(), Eigen::Vector3d(0.5, 0.4, 0.6), 2.0);
    Bounds bounds{Eigen::Vector3d(-1.0, 0.0, 0.5), Eigen::Vector3d(1.0, 2.0, 1.5)};
    MetricCache cache;
    cache.build(metric, nullptr, bounds, res);
    ASSERT_FALSE(cache.factored());
    const kernels::RegularGrid grid = cache.grid();
    std::vector<double> values(kernels::grid_node_count(grid) * rows(d));
    int index[3] = {0, 0, 0};
    for (std::size_t node = 0; node < kernels::grid_node_count(grid); ++node) {
      double x[3], g[9];
      for (int a = 0; a < d; ++a) x[a] = grid.lower[a] + (grid.upper[a] - grid.lower[a]) / (res - 1) * index[a];
      metric.evaluate(x, g);
      for (int a = 0; a < d; ++a) values[node * rows(d) + rows(a)] = g[a * d + a];
      for (int a = d - 1; a >= 0; --a) {
        if (++index[a] < res) break;
        index[a] = 0;
      }
    }
    const std::size_t n = 101;
    const auto points = uniform_values(n * rows(d), 90, -1.0, 2.0);
    const auto delta = uniform_values(n * rows(d), 91, -0.5, 0.5);
    std::vector<double> q(n);
    kernels::simd::diagonal_grid_quadratic_forms(grid, values.data(), points.data(), delta.data(), n, n, q.data());
    for (std::size_t i = 0; i < n; ++i) {
      double x[3], dl[3];
      for (int a = 0; a < d; ++a) {
        x[a] = points[rows(a) * n + i];
        dl[a] = delta[rows(a) * n + i];
      }
      ASSERT_EQ(q[i], cache.quadratic_form(x, dl)) << i;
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

TEST(SimdKde, MatchesScalarReferenceOnAwkwardSizes) {
  for_each_target([&] {
    // exp(-y) amplifies an error in y = ||x - c||^2 / (2 sigma^2) into the same relative error of
    // the term: the FMA-contracted distance (one rounding less than the reference's) differs by an
    // ulp of y, so a term with y = 500 may differ by ~1e-13 relative although Highway's Exp is
    // within 1 ulp. The bound is relative, 1e-12, with an absolute floor of 1e-18: CARM adds the
    // sum to a scale s = 1 + alpha f(x) (eq. 14), where terms that small are invisible.
    double max_rel = 0.0, max_rel_large = 0.0;
    for (const double sigma : {0.05, 0.3}) {
      const double inv_two_sigma_sq = 1.0 / (2.0 * sigma * sigma);
      for (const int d : kDims) {
        for (const std::size_t m : {std::size_t{0}, std::size_t{1}, std::size_t{37}, std::size_t{200}}) {
          const auto centres = uniform_values((m + 1) * rows(d), 120 + m, 0.0, 1.0);
          for (const std::size_t n : kAwkwardSizes) {
            const std::size_t stride = n + 3;
            const auto points = uniform_values(stride * rows(d), 130 + n, -0.5, 1.5);
            std::vector<double> simd_out(n + 1, kGuard), scalar_out(n + 1, kGuard);
            kernels::simd::kde_sums(points.data(), stride, n, centres.data(), m + 1, m, d, inv_two_sigma_sq,
                                    simd_out.data());
            kernels::scalar::kde_sums(points.data(), stride, n, centres.data(), m + 1, m, d, inv_two_sigma_sq,
                                      scalar_out.data());
            for (std::size_t i = 0; i < n; ++i) {
              const double err = std::abs(simd_out[i] - scalar_out[i]);
              ASSERT_LE(err, 1e-12 * scalar_out[i] + 1e-18) << "d=" << d << " m=" << m << " n=" << n << " i=" << i;
              if (scalar_out[i] > 0.0) max_rel = std::max(max_rel, err / scalar_out[i]);
              if (scalar_out[i] > 1e-6) max_rel_large = std::max(max_rel_large, err / scalar_out[i]);
            }
            EXPECT_EQ(simd_out[n], kGuard) << "wrote past the batch, d=" << d << " n=" << n;
          }
        }
      }
    }
    std::cout << "[ measured ] KDE on " << kernels::simd_target_name() << ", Highway Exp vs std::exp: max relative error " << max_rel
              << " over all sums, " << max_rel_large << " over sums > 1e-6\n";
    RecordProperty("max_relative_error", std::to_string(max_rel));
  });
}

// Output rows of stride n + 1: the last entry of each row is the guard.
void expect_rows_close(const std::vector<double>& simd_out, const std::vector<double>& scalar_out, std::size_t n,
                       int d, double rel, const char* what) {
  for (int r = 0; r < d; ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = rows(r) * (n + 1) + i;
      ASSERT_NEAR(simd_out[at], scalar_out[at], rel * (1.0 + std::abs(scalar_out[at]))) << what << " d=" << d << " n=" << n;
    }
    EXPECT_EQ(simd_out[rows(r) * (n + 1) + n], kGuard) << what << " wrote past the batch, d=" << d << " n=" << n;
  }
}

TEST(SimdTransforms, AffineAndHyperspheroidMatchScalarReference) {
  for_each_target([&] {
    for (const int d : kDims) {
      const auto matrix = uniform_values(rows(d) * rows(d), 140 + static_cast<std::uint64_t>(d), -1.0, 1.0);
      const auto radii = uniform_values(rows(d), 150, 0.1, 3.0);
      const auto centre = uniform_values(rows(d), 160, -2.0, 2.0);
      for (const std::size_t n : kAwkwardSizes) {
        const std::size_t stride = n + 3;
        const auto in = uniform_values(stride * rows(d), 170 + n, -1.0, 1.0);
        std::vector<double> simd_out((n + 1) * rows(d), kGuard), scalar_out((n + 1) * rows(d), kGuard);
        kernels::simd::affine_transform(matrix.data(), nullptr, in.data(), stride, n, d, simd_out.data(), n + 1);
        kernels::scalar::affine_transform(matrix.data(), nullptr, in.data(), stride, n, d, scalar_out.data(), n + 1);
        expect_rows_close(simd_out, scalar_out, n, d, 1e-13, "whitening");
        kernels::simd::prolate_hyperspheroid_batch(matrix.data(), radii.data(), centre.data(), in.data(), stride, n, d,
                                                   simd_out.data(), n + 1);
        kernels::scalar::prolate_hyperspheroid_batch(matrix.data(), radii.data(), centre.data(), in.data(), stride, n,
                                                     d, scalar_out.data(), n + 1);
        expect_rows_close(simd_out, scalar_out, n, d, 1e-13, "hyperspheroid");
        // The scalar batch is the single-sample kernel of kernels/hyperspheroid.hpp, point by point.
        std::vector<double> ball(rows(d)), one(rows(d));
        for (std::size_t i = 0; i < n; i += 13) {
          for (int a = 0; a < d; ++a) ball[rows(a)] = in[rows(a) * stride + i];
          kernels::prolate_hyperspheroid_transform(ball.data(), 1, d, matrix.data(), radii.data(), centre.data(),
                                                   one.data());
          for (int a = 0; a < d; ++a) ASSERT_EQ(scalar_out[rows(a) * (n + 1) + i], one[rows(a)]);
        }
      }
    }
  });
}

}  // namespace
}  // namespace ritstar
