// Microbenchmarks (`build/ritstar_bench`). Speed targets are checked here, never in unit tests.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/rng.hpp"
#include "experiments/app/planners.hpp"
#include "experiments/app/runner.hpp"
#include "core/model/metric_fields.hpp"
#include "geometry/robot_kinematics.hpp"
#include "kernels/gauss_legendre.hpp"
#include "kernels/kde.hpp"
#include "kernels/quadrature.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/simd_mass_diagonal.hpp"

namespace {
using namespace ritstar;

void BM_GaussLegendreSum(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto rule = kernels::gauss_legendre_rule(n);
  std::vector<double> q(static_cast<std::size_t>(n), 2.5);
  for (auto _ : state) benchmark::DoNotOptimize(kernels::gauss_legendre_sum(rule.weights.data(), q.data(), n));
}
BENCHMARK(BM_GaussLegendreSum)->Arg(10)->Arg(20);

void BM_CacheQuadraticForm3D(benchmark::State& state) {
  RadialConformalMetric metric(Eigen::Vector3d(1, 3, 6).asDiagonal(), Eigen::Vector3d(0.5, 0.5, 0.5), 1.0);
  Bounds bounds{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  MetricCache cache;
  cache.build(metric, nullptr, bounds, 32);
  RandomStream rng(1, StreamId::kTesting);
  std::vector<double> points(3000);
  for (auto& p : points) p = rng.uniform01();
  const double delta[3] = {0.05, -0.02, 0.01};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cache.quadratic_form(points.data() + 3 * (i++ % 1000), delta));
  }
}
BENCHMARK(BM_CacheQuadraticForm3D);

void BM_CacheDeflation3D(benchmark::State& state) {
  RadialConformalMetric metric(Eigen::Vector3d(1, 3, 6).asDiagonal(), Eigen::Vector3d(0.5, 0.5, 0.5), 1.0);
  Bounds bounds{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  MetricCache cache;
  cache.build(metric, nullptr, bounds, 32);
  RandomStream rng(2, StreamId::kTesting);
  std::vector<double> points(6000);
  for (auto& p : points) p = rng.uniform01() * 0.8 + 0.1;
  std::size_t i = 0;
  for (auto _ : state) {
    const double* u = points.data() + 6 * (i % 1000);
    double v[3] = {u[0] + 0.1, u[1] - 0.05, u[2] + 0.03};
    benchmark::DoNotOptimize(cache.deflation(u, v));
    ++i;
  }
}
BENCHMARK(BM_CacheDeflation3D);

void BM_KdeGrid(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  std::vector<double> lo(static_cast<std::size_t>(d), 0.0), hi(static_cast<std::size_t>(d), 1.0);
  kernels::RegularGrid grid{d, 32, lo.data(), hi.data()};
  RandomStream rng(3, StreamId::kTesting);
  std::vector<double> centres(n * static_cast<std::size_t>(d));
  for (auto& c : centres) c = rng.uniform01();
  std::vector<double> sums(kernels::grid_node_count(grid));
  std::vector<double> scratch(kernels::kde_grid_scratch_size(grid, n));
  for (auto _ : state) {
    kernels::kde_accumulate_on_grid(grid, centres.data(), n, n, 50.0, sums.data(), nullptr, nullptr, scratch.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n * kernels::grid_node_count(grid)));
}
BENCHMARK(BM_KdeGrid)->Args({2, 1000})->Args({3, 1000});

void use_shipped_environments() {
  if (std::getenv("RITSTAR_DATA_DIR") == nullptr) setenv("RITSTAR_DATA_DIR", RITSTAR_DATA_DIR_DEFAULT, 1);
}

// One whole RIT* run per built-in environment (T = 50 batches; 30 on the manipulators), at
// settings.bit.threads = state.range(0) threads inside the run. Wall time: the thread-scaling target
// (2 threads >= 1.4x inside one 14-D run, issue 6) is about elapsed time.
void BM_PlannerRun(benchmark::State& state, const char* env_name, int batches) {
  use_shipped_environments();
  auto env = load_environment(env_name, {});
  const PlannerSpec& spec = find_planner("rit");
  PlannerSettings settings = resolve_settings(
      spec, *env, {{"max_batches", std::to_string(batches)}, {"threads", std::to_string(state.range(0))}});
  for (auto _ : state) {
    auto planner = make_planner(spec, settings);
    benchmark::DoNotOptimize(planner->solve(env->problem, 60).final_cost);  // the same run each time
  }
}
BENCHMARK_CAPTURE(BM_PlannerRun, random_world_2d, "random_world_2d", 50)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlannerRun, diagonal_3d, "diagonal_3d", 50)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlannerRun, varying_3d, "varying_3d", 50)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlannerRun, ur10_drill_6d, "ur10_drill_6d", 30)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PlannerRun, tiago_bimanual_14d, "tiago_bimanual_14d", 30)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// One RIT* run (T = 50) at one thread with edge_batch = state.range(0) queued edges prepared
// together (the SIMD cascade and Embree packets, then decided in queue order): 1 is one edge at
// a time, the automatic choice (edge_batch = 0) at one thread. Every result is the same at any
// value (tests/core/planners/test_planner.cpp), so this measures only speed, in CPU time: one thread works,
// and CPU time is steadier than wall time on a shared host.
void BM_EdgeBatch(benchmark::State& state, const char* env_name) {
  use_shipped_environments();
  auto env = load_environment(env_name, {});
  const PlannerSpec& spec = find_planner("rit");
  PlannerSettings settings = resolve_settings(
      spec, *env, {{"max_batches", "50"}, {"threads", "1"}, {"edge_batch", std::to_string(state.range(0))}});
  for (auto _ : state) {
    auto planner = make_planner(spec, settings);
    benchmark::DoNotOptimize(planner->solve(env->problem, 60).final_cost);
  }
}
BENCHMARK_CAPTURE(BM_EdgeBatch, random_world_2d, "random_world_2d")->Arg(1)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EdgeBatch, diagonal_3d, "diagonal_3d")->Arg(1)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EdgeBatch, varying_3d, "varying_3d")->Arg(1)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// eta_e of the cascade (MetricCache::deflation) on a manipulator's diag(M(q)) cache at the
// scene's res = 3, per edge: the paper's eigenvalue ratio against the directional bound, which
// also evaluates the entry bounds over the edge's own box (one diag(M) at its centre).
void BM_Deflation(benchmark::State& state, const char* env_name, CascadeDeflation deflation) {
  use_shipped_environments();
  auto env = load_environment(env_name, {});
  const Problem& p = env->problem;
  const int d = p.dim();
  MetricCache cache;
  cache.build(*p.metric, nullptr, p.bounds, 3, deflation);
  RandomStream rng(5, StreamId::kTesting);
  constexpr int kEdges = 256;
  std::vector<double> u(static_cast<std::size_t>(kEdges * d)), v(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const int k = static_cast<int>(i % static_cast<std::size_t>(d));
    u[i] = rng.uniform(p.bounds.lower[k], p.bounds.upper[k]);
    v[i] = std::clamp(u[i] + rng.uniform(-1.0, 1.0), p.bounds.lower[k], p.bounds.upper[k]);
  }
  std::size_t e = 0;
  for (auto _ : state) {
    const std::size_t at = static_cast<std::size_t>(d) * (e++ % kEdges);
    benchmark::DoNotOptimize(cache.deflation(u.data() + at, v.data() + at));
  }
}
BENCHMARK_CAPTURE(BM_Deflation, ur10_eigenvalues, "ur10_drill_6d", CascadeDeflation::kEigenvalues);
BENCHMARK_CAPTURE(BM_Deflation, ur10_directional, "ur10_drill_6d", CascadeDeflation::kDirectional);
BENCHMARK_CAPTURE(BM_Deflation, tiago_eigenvalues, "tiago_bimanual_14d", CascadeDeflation::kEigenvalues);
BENCHMARK_CAPTURE(BM_Deflation, tiago_directional, "tiago_bimanual_14d", CascadeDeflation::kDirectional);

// The joint-space inertia M(q) by the composite-rigid-body algorithm (geometry/robot_kinematics):
// the full matrix and the diagonal RIT*'s cache and L3 evaluate (Sec. V-A), per configuration.
void BM_MassMatrix(benchmark::State& state, const char* env_name, bool diagonal_only) {
  use_shipped_environments();
  auto env = load_environment(env_name, {});
  const KinematicTree& robot = *env->robot;
  const int d = robot.dof();
  RandomStream rng(4, StreamId::kTesting);
  std::vector<double> qs(static_cast<std::size_t>(64 * d));
  for (int i = 0; i < 64; ++i)
    for (int k = 0; k < d; ++k) qs[static_cast<std::size_t>(i * d + k)] = rng.uniform(robot.lower(k), robot.upper(k));
  std::vector<double> out(static_cast<std::size_t>(d * d));
  std::size_t i = 0;
  for (auto _ : state) {
    const double* q = qs.data() + static_cast<std::size_t>(d) * (i++ % 64);
    if (diagonal_only) {
      robot.mass_diagonal(q, out.data());
    } else {
      robot.mass_matrix(q, out.data());
    }
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK_CAPTURE(BM_MassMatrix, ur10_full, "ur10_drill_6d", false);
BENCHMARK_CAPTURE(BM_MassMatrix, ur10_diagonal, "ur10_drill_6d", true);
BENCHMARK_CAPTURE(BM_MassMatrix, tiago_full, "tiago_bimanual_14d", false);
BENCHMARK_CAPTURE(BM_MassMatrix, tiago_diagonal, "tiago_bimanual_14d", true);

// diag(M(q)) at the 10 Gauss-Legendre nodes of one L3 edge (Sec. V-A): the full M(q) ten times,
// mass_diagonal ten times (what L3 did before quadratic_forms), the batched recursion's scalar
// reference (kernels::scalar::mass_diagonals, structure-of-arrays) and the batched SIMD kernel
// through KinematicTree::mass_diagonals (transposes included), at the CPU's best target or a named
// one ("AVX2": 10 nodes are 3 vectors of 4 there, 2 of 8 with AVX-512). All but the full M(q)
// give the same bits.
enum class DiagonalBatch { kFullLoop, kDiagonalLoop, kScalarBatch, kSimdBatch };
void BM_MassDiagonals10(benchmark::State& state, const char* env_name, DiagonalBatch mode, const char* target = "") {
  use_shipped_environments();
  if (!kernels::simd_select_target_for_testing(target)) state.SkipWithError("target not supported");
  auto env = load_environment(env_name, {});
  const KinematicTree& robot = *env->robot;
  const auto d = static_cast<std::size_t>(robot.dof());
  constexpr std::size_t kNodes = 10, kSets = 64;
  RandomStream rng(4, StreamId::kTesting);
  std::vector<double> qs(kSets * kNodes * d), soa(kSets * kNodes * d);
  for (std::size_t i = 0; i < kSets * kNodes; ++i)
    for (std::size_t k = 0; k < d; ++k)
      qs[i * d + k] = rng.uniform(robot.lower(static_cast<int>(k)), robot.upper(static_cast<int>(k)));
  for (std::size_t set = 0; set < kSets; ++set)
    for (std::size_t n = 0; n < kNodes; ++n)
      for (std::size_t k = 0; k < d; ++k) soa[set * kNodes * d + k * kNodes + n] = qs[(set * kNodes + n) * d + k];
  std::vector<double> out(kNodes * d * d);
  const kernels::MassTree tree = robot.mass_tree();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t set = i++ % kSets;
    const double* q = qs.data() + set * kNodes * d;
    switch (mode) {
      case DiagonalBatch::kFullLoop:
        for (std::size_t n = 0; n < kNodes; ++n) robot.mass_matrix(q + n * d, out.data() + n * d * d);
        break;
      case DiagonalBatch::kDiagonalLoop:
        for (std::size_t n = 0; n < kNodes; ++n) robot.mass_diagonal(q + n * d, out.data() + n * d);
        break;
      case DiagonalBatch::kScalarBatch:
        kernels::scalar::mass_diagonals(tree, soa.data() + set * kNodes * d, kNodes, kNodes, out.data(), kNodes);
        break;
      case DiagonalBatch::kSimdBatch:
        robot.mass_diagonals(q, kNodes, out.data());
        break;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(kernels::simd_target_name());
  kernels::simd_select_target_for_testing("");
}
BENCHMARK_CAPTURE(BM_MassDiagonals10, ur10_full_loop, "ur10_drill_6d", DiagonalBatch::kFullLoop);
BENCHMARK_CAPTURE(BM_MassDiagonals10, ur10_diagonal_loop, "ur10_drill_6d", DiagonalBatch::kDiagonalLoop);
BENCHMARK_CAPTURE(BM_MassDiagonals10, ur10_scalar_batch, "ur10_drill_6d", DiagonalBatch::kScalarBatch);
BENCHMARK_CAPTURE(BM_MassDiagonals10, ur10_simd_batch, "ur10_drill_6d", DiagonalBatch::kSimdBatch);
BENCHMARK_CAPTURE(BM_MassDiagonals10, tiago_full_loop, "tiago_bimanual_14d", DiagonalBatch::kFullLoop);
BENCHMARK_CAPTURE(BM_MassDiagonals10, tiago_diagonal_loop, "tiago_bimanual_14d", DiagonalBatch::kDiagonalLoop);
BENCHMARK_CAPTURE(BM_MassDiagonals10, tiago_scalar_batch, "tiago_bimanual_14d", DiagonalBatch::kScalarBatch);
BENCHMARK_CAPTURE(BM_MassDiagonals10, tiago_simd_batch, "tiago_bimanual_14d", DiagonalBatch::kSimdBatch);
BENCHMARK_CAPTURE(BM_MassDiagonals10, ur10_simd_batch_avx2, "ur10_drill_6d", DiagonalBatch::kSimdBatch, "AVX2");
BENCHMARK_CAPTURE(BM_MassDiagonals10, tiago_simd_batch_avx2, "tiago_bimanual_14d", DiagonalBatch::kSimdBatch, "AVX2");

// A campaign through the real runner (run_bench: trials in parallel over --threads, per-trial
// files written atomically): 8 trials of RIT* on diagonal_3d, T = 100, at state.range(0) threads.
// Target: 2 threads >= 1.8x faster than 1 (issue 6).
void BM_Campaign(benchmark::State& state) {
  use_shipped_environments();
  int run = 0;
  for (auto _ : state) {
    RunOptions options;
    options.envs = {"diagonal_3d"};
    options.planners = {"rit"};
    options.trials = 8;
    options.threads = static_cast<int>(state.range(0));
    options.max_batches = 100;
    options.out_dir = "/tmp/ritstar_bench_campaign_" + std::to_string(state.range(0)) + "_" + std::to_string(run++);
    std::filesystem::remove_all(options.out_dir);
    std::ostringstream log;
    benchmark::DoNotOptimize(run_bench(options, log).ran);
    state.PauseTiming();
    std::filesystem::remove_all(options.out_dir);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Campaign)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
