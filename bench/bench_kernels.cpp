// Batch kernels, scalar reference against the run-time dispatched SIMD version (kernels/simd_*.hpp),
// at the sizes the planners use: batches of 1024 edges or points, d = 2, 3, 6, 14. Each pair
// shares one body and differs only in the function it calls, so the two figures are comparable;
// the SIMD runs carry the dispatched target as their label. BENCHMARK_MAIN is in ritstar_bench.cpp.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/rng.hpp"
#include "kernels/gauss_legendre.hpp"
#include "kernels/interpolation.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_kde.hpp"
#include "kernels/simd_quadrature.hpp"
#include "kernels/simd_transforms.hpp"

namespace {
using namespace ritstar;

constexpr std::size_t kBatch = 1024;

std::vector<double> uniform_values(std::size_t count, std::uint64_t seed, double lo, double hi) {
  RandomStream stream(seed, StreamId::kTesting);
  std::vector<double> values(count);
  for (double& v : values) v = stream.uniform(lo, hi);
  return values;
}

std::size_t rows(int d) { return static_cast<std::size_t>(d); }

// Which code a run measures: the scalar reference (kScalar), the SIMD kernels on the CPU's best
// target (kBest), or on a named one (AVX2 on an AVX-512 machine, to see what most CPUs get).
constexpr const char* kScalar = nullptr;
constexpr const char* kBest = "";

// Selects the run's target for its lifetime; the label names it, items are edges or points.
class Run {
 public:
  Run(benchmark::State& state, const char* target, std::size_t items)
      : state_(state), simd_(target != kScalar), items_(items) {
    if (simd_ && !kernels::simd_select_target_for_testing(target)) state.SkipWithError("target not supported");
  }
  ~Run() {
    state_.SetLabel(simd_ ? kernels::simd_target_name() : std::string("scalar"));
    state_.SetItemsProcessed(static_cast<std::int64_t>(state_.iterations()) * static_cast<std::int64_t>(items_));
    if (simd_) kernels::simd_select_target_for_testing(kBest);
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

 private:
  benchmark::State& state_;
  bool simd_;
  std::size_t items_;
};

// A batch of short edges inside the unit box, as a neighbourhood of a batch of samples gives.
struct Edges {
  std::vector<double> start, delta;
  explicit Edges(int d)
      : start(uniform_values(kBatch * rows(d), 1, 0.05, 0.95)), delta(uniform_values(kBatch * rows(d), 2, -0.05, 0.05)) {}
};

// ------------------------------------------------------------------ GL-10, cached diagonal field
using GridCosts = void (*)(const kernels::RegularGrid&, const double*, const double*, const double*, std::size_t,
                           std::size_t, const kernels::QuadratureRule&, double*) noexcept;

// res is the planners' default cache resolution (32) in 2-D and 3-D and the 6-D environment's
// (ur10_drill_6d.yaml: 3); no full diagonal grid exists in 14-D (kMaxDiagonalGridDim).
int grid_resolution(int d) { return d <= 3 ? 32 : 3; }

void BM_GlDiagonalGrid(benchmark::State& state, GridCosts costs, const char* target) {
  const int d = static_cast<int>(state.range(0));
  std::vector<double> lo(rows(d), 0.0), hi(rows(d), 1.0);
  const kernels::RegularGrid grid{d, grid_resolution(d), lo.data(), hi.data()};
  const auto values = uniform_values(kernels::grid_node_count(grid) * rows(d), 3, 0.5, 4.0);
  const auto rule = kernels::gauss_legendre_rule(static_cast<int>(state.range(1)));
  const Edges edges(d);
  std::vector<double> out(kBatch);
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    costs(grid, values.data(), edges.start.data(), edges.delta.data(), kBatch, kBatch, rule, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_GlDiagonalGrid, scalar, &kernels::scalar::diagonal_grid_edge_costs, kScalar)
    ->ArgsProduct({{2, 3, 6}, {10}});
BENCHMARK_CAPTURE(BM_GlDiagonalGrid, simd, &kernels::simd::diagonal_grid_edge_costs, kBest)
    ->ArgsProduct({{2, 3, 6}, {10}});
BENCHMARK_CAPTURE(BM_GlDiagonalGrid, simd_avx2, &kernels::simd::diagonal_grid_edge_costs, "AVX2")
    ->ArgsProduct({{2, 3, 6}, {10}});

// ------------------------------------------------------------------ cached forms (L1/L2 inputs)
using GridForms = void (*)(const kernels::RegularGrid&, const double*, const double*, const double*, std::size_t,
                           std::size_t, double*) noexcept;

void BM_DiagonalGridForms(benchmark::State& state, GridForms forms, const char* target) {
  const int d = static_cast<int>(state.range(0));
  std::vector<double> lo(rows(d), 0.0), hi(rows(d), 1.0);
  const kernels::RegularGrid grid{d, grid_resolution(d), lo.data(), hi.data()};
  const auto values = uniform_values(kernels::grid_node_count(grid) * rows(d), 3, 0.5, 4.0);
  const Edges edges(d);
  std::vector<double> out(kBatch);
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    forms(grid, values.data(), edges.start.data(), edges.delta.data(), kBatch, kBatch, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_DiagonalGridForms, scalar, &kernels::scalar::diagonal_grid_quadratic_forms, kScalar)
    ->Arg(2)->Arg(3)->Arg(6);
BENCHMARK_CAPTURE(BM_DiagonalGridForms, simd, &kernels::simd::diagonal_grid_quadratic_forms, kBest)
    ->Arg(2)->Arg(3)->Arg(6);

// ------------------------------------------------------------------ constant metrics
using ConstantCosts = void (*)(const double*, const double*, std::size_t, std::size_t, int, double*) noexcept;

// full: G a dense d x d matrix; otherwise its diagonal.
void BM_ConstantMetric(benchmark::State& state, ConstantCosts costs, const char* target, bool full) {
  const int d = static_cast<int>(state.range(0));
  const auto g = uniform_values(full ? rows(d) * rows(d) : rows(d), 4, 0.5, 2.0);
  const Edges edges(d);
  std::vector<double> out(kBatch);
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    costs(g.data(), edges.delta.data(), kBatch, kBatch, d, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_ConstantMetric, full_scalar, &kernels::scalar::constant_metric_edge_costs, kScalar, true)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);
BENCHMARK_CAPTURE(BM_ConstantMetric, full_simd, &kernels::simd::constant_metric_edge_costs, kBest, true)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);
BENCHMARK_CAPTURE(BM_ConstantMetric, diagonal_scalar, &kernels::scalar::constant_diagonal_edge_costs, kScalar, false)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);
BENCHMARK_CAPTURE(BM_ConstantMetric, diagonal_simd, &kernels::simd::constant_diagonal_edge_costs, kBest, false)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);

// ------------------------------------------------------------------ GL-10, general field callback
// A cheap closed-form field, G(x) = diag(1 + x_k^2), so the figure is the kernel's own overhead
// (points, the sqrt-and-weight accumulation) rather than the field's.
void growing_diagonal_forms(void*, const double* points, std::size_t point_stride, const double* delta,
                            std::size_t delta_stride, std::size_t n, int d, double* q) noexcept {
  for (std::size_t i = 0; i < n; ++i) q[i] = 0.0;
  for (int k = 0; k < d; ++k) {
    const double* x = points + rows(k) * point_stride;
    const double* dl = delta + rows(k) * delta_stride;
    for (std::size_t i = 0; i < n; ++i) q[i] += (1.0 + x[i] * x[i]) * dl[i] * dl[i];
  }
}

using FieldCosts = void (*)(kernels::BatchQuadraticForms, void*, const double*, const double*, std::size_t,
                            std::size_t, int, const kernels::QuadratureRule&, double*, double*) noexcept;

void BM_GlFieldCallback(benchmark::State& state, FieldCosts costs, const char* target) {
  const int d = static_cast<int>(state.range(0));
  const auto rule = kernels::gauss_legendre_rule(10);
  const Edges edges(d);
  std::vector<double> scratch(kernels::field_edge_costs_scratch_size(kBatch, d)), out(kBatch);
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    costs(growing_diagonal_forms, nullptr, edges.start.data(), edges.delta.data(), kBatch, kBatch, d, rule,
          scratch.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_GlFieldCallback, scalar, &kernels::scalar::field_edge_costs, kScalar)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);
BENCHMARK_CAPTURE(BM_GlFieldCallback, simd, &kernels::simd::field_edge_costs, kBest)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);

// ------------------------------------------------------------------ L1/L2 cascade
using Cascade = void (*)(const double*, const double*, const double*, const double*, const double*, std::size_t,
                         double*, double*, kernels::CascadeOutcome*) noexcept;

void BM_Cascade(benchmark::State& state, Cascade cascade, const char* target) {
  const auto q_start = uniform_values(kBatch, 5, 0.0, 4.0), q_mid = uniform_values(kBatch, 6, 0.0, 4.0);
  const auto q_end = uniform_values(kBatch, 7, 0.0, 4.0), eta = uniform_values(kBatch, 8, 1.0, 1.5);
  const auto threshold = uniform_values(kBatch, 9, 0.5, 2.0);
  std::vector<double> l1(kBatch), l2(kBatch);
  std::vector<kernels::CascadeOutcome> outcome(kBatch);
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    cascade(q_start.data(), q_mid.data(), q_end.data(), eta.data(), threshold.data(), kBatch, l1.data(), l2.data(),
            outcome.data());
    benchmark::DoNotOptimize(outcome.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_Cascade, scalar, &kernels::scalar::cascade_l1_l2, kScalar);
BENCHMARK_CAPTURE(BM_Cascade, simd, &kernels::simd::cascade_l1_l2, kBest);

// ------------------------------------------------------------------ CARM KDE
using KdeSums = void (*)(const double*, std::size_t, std::size_t, const double*, std::size_t, std::size_t, int,
                         double, double*) noexcept;

// 1024 points against range(1) collision centres.
void BM_KdeSums(benchmark::State& state, KdeSums sums, const char* target) {
  const int d = static_cast<int>(state.range(0));
  const auto m = static_cast<std::size_t>(state.range(1));
  const auto points = uniform_values(kBatch * rows(d), 10, 0.0, 1.0);
  const auto centres = uniform_values(m * rows(d), 11, 0.0, 1.0);
  std::vector<double> out(kBatch);
  const Run run(state, target, kBatch * m);
  for (auto _ : state) {
    sums(points.data(), kBatch, kBatch, centres.data(), m, m, d, 50.0, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_KdeSums, scalar, &kernels::scalar::kde_sums, kScalar)->ArgsProduct({{2, 3, 6, 14}, {256}});
BENCHMARK_CAPTURE(BM_KdeSums, simd, &kernels::simd::kde_sums, kBest)->ArgsProduct({{2, 3, 6, 14}, {256}});

// ------------------------------------------------------------------ transforms
using Hyperspheroid = void (*)(const double*, const double*, const double*, const double*, std::size_t, std::size_t,
                               int, double*, std::size_t) noexcept;

void BM_HyperspheroidBatch(benchmark::State& state, Hyperspheroid transform, const char* target) {
  const int d = static_cast<int>(state.range(0));
  const auto rotation = uniform_values(rows(d) * rows(d), 12, -1.0, 1.0);
  const auto radii = uniform_values(rows(d), 13, 0.5, 2.0), centre = uniform_values(rows(d), 14, 0.0, 1.0);
  const auto ball = uniform_values(kBatch * rows(d), 15, -0.5, 0.5);
  std::vector<double> out(kBatch * rows(d));
  const Run run(state, target, kBatch);
  for (auto _ : state) {
    transform(rotation.data(), radii.data(), centre.data(), ball.data(), kBatch, kBatch, d, out.data(), kBatch);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_HyperspheroidBatch, scalar, &kernels::scalar::prolate_hyperspheroid_batch, kScalar)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);
BENCHMARK_CAPTURE(BM_HyperspheroidBatch, simd, &kernels::simd::prolate_hyperspheroid_batch, kBest)
    ->Arg(2)->Arg(3)->Arg(6)->Arg(14);

}  // namespace
