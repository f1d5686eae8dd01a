// Neighbour structures (core/search/neighbours.hpp): kd-tree, SIMD scan and the automatic choice, at
// d = 2, 3, 6, 14 and 10^3, 10^4, 10^5 uniform points in the unit cube. Radius queries use a
// radius that returns about 20 neighbours (the median distance to the 20th nearest point over
// 64 queries), as the planners' connection radii do; k-nearest queries ask for 20; build and
// insert cost the whole index.
// The automatic thresholds in core/search/neighbours.cpp come from these figures (bench/README.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/search/neighbours.hpp"
#include "core/model/rng.hpp"

namespace {
using namespace ritstar;

struct Dataset {
  int d;
  std::size_t n;
  std::vector<double> points;  // row-major
  std::vector<std::uint32_t> ids;
  std::vector<double> queries;  // kQueries fresh samples, row-major
  double radius;
};

constexpr std::size_t kQueries = 1024;
constexpr std::size_t kNeighbours = 20;

double squared_distance(const double* a, const double* b, int d) {
  double sum = 0.0;
  for (int k = 0; k < d; ++k) sum += (a[k] - b[k]) * (a[k] - b[k]);
  return sum;
}

// One dataset per (d, n), shared by every backend's benchmark so all see the same points.
const Dataset& dataset(int d, std::size_t n) {
  static std::map<std::pair<int, std::size_t>, Dataset> cache;
  auto [it, fresh] = cache.try_emplace({d, n});
  Dataset& data = it->second;
  if (!fresh) return data;
  data.d = d;
  data.n = n;
  RandomStream rng(1000 + 17 * static_cast<std::uint64_t>(d) + n, StreamId::kTesting);
  data.points.resize(n * static_cast<std::size_t>(d));
  for (auto& p : data.points) p = rng.uniform01();
  data.ids.resize(n);
  for (std::size_t i = 0; i < n; ++i) data.ids[i] = static_cast<std::uint32_t>(i);
  data.queries.resize(kQueries * static_cast<std::size_t>(d));
  for (auto& q : data.queries) q = rng.uniform01();
  NeighbourIndex scan(NeighbourBackend::kBruteForce);
  scan.build(data.points.data(), data.ids.data(), n, d);
  std::vector<double> kth;
  std::vector<std::uint32_t> out;
  for (std::size_t q = 0; q < 64; ++q) {
    const double* query = data.queries.data() + q * static_cast<std::size_t>(d);
    scan.knn_search(query, kNeighbours, out);
    kth.push_back(squared_distance(query, data.points.data() + out.back() * static_cast<std::size_t>(d), d));
  }
  std::nth_element(kth.begin(), kth.begin() + 32, kth.end());
  // Just above the median 20th distance: the radius test is strict.
  data.radius = std::nextafter(std::sqrt(kth[32]), 1.0e300);
  return data;
}

void BM_NeighbourRadius(benchmark::State& state, NeighbourBackend backend, int d, std::size_t n) {
  const Dataset& data = dataset(d, n);
  NeighbourIndex index(backend);
  index.build(data.points.data(), data.ids.data(), n, d);
  std::vector<std::uint32_t> out;
  std::size_t q = 0, found = 0;
  for (auto _ : state) {
    index.radius_search(data.queries.data() + (q % kQueries) * static_cast<std::size_t>(d), data.radius, out);
    found += out.size();
    ++q;
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["neighbours"] = static_cast<double>(found) / static_cast<double>(std::max<std::size_t>(q, 1));
  state.SetLabel(index.active_backend() == NeighbourBackend::kKdTree ? "kd-tree" : "scan");
}

// k-nearest queries with k = kNeighbours, at the same query points.
void BM_NeighbourKnn(benchmark::State& state, NeighbourBackend backend, int d, std::size_t n) {
  const Dataset& data = dataset(d, n);
  NeighbourIndex index(backend);
  index.build(data.points.data(), data.ids.data(), n, d);
  std::vector<std::uint32_t> out;
  std::size_t q = 0;
  for (auto _ : state) {
    index.knn_search(data.queries.data() + (q++ % kQueries) * static_cast<std::size_t>(d), kNeighbours, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(index.active_backend() == NeighbourBackend::kKdTree ? "kd-tree" : "scan");
}

void BM_NeighbourBuild(benchmark::State& state, NeighbourBackend backend, int d, std::size_t n) {
  const Dataset& data = dataset(d, n);
  for (auto _ : state) {
    NeighbourIndex index(backend);
    index.build(data.points.data(), data.ids.data(), n, d);
    benchmark::DoNotOptimize(index.size());
  }
}

// Growing an index from empty by n single inserts (an RRT's use); time per whole growth.
void BM_NeighbourInsert(benchmark::State& state, NeighbourBackend backend, int d, std::size_t n) {
  const Dataset& data = dataset(d, n);
  for (auto _ : state) {
    NeighbourIndex index(backend);
    index.build(nullptr, nullptr, 0, d);
    for (std::size_t i = 0; i < n; ++i)
      index.insert(data.points.data() + i * static_cast<std::size_t>(d), data.ids[i]);
    benchmark::DoNotOptimize(index.size());
  }
  state.counters["per_insert"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                  benchmark::Counter::kInvert);
}

// The machine is shared: the minimum over repetitions is the figure least disturbed by others.
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

[[maybe_unused]] const bool registered = [] {
  const std::pair<NeighbourBackend, const char*> backends[] = {
      {NeighbourBackend::kKdTree, "kdtree"}, {NeighbourBackend::kBruteForce, "scan"}, {NeighbourBackend::kAutomatic, "auto"}};
  using Bench = void (*)(benchmark::State&, NeighbourBackend, int, std::size_t);
  const std::pair<Bench, const char*> kinds[] = {
      {BM_NeighbourRadius, "radius"}, {BM_NeighbourKnn, "knn"}, {BM_NeighbourBuild, "build"},
      {BM_NeighbourInsert, "insert"}};
  for (const auto& [bench, kind] : kinds)
    for (const int d : {2, 3, 6, 14})
      for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}})
        for (const auto& [backend, backend_name] : backends) {
          const std::string name = std::string("Neighbours/") + kind + "/d:" + std::to_string(d) +
                                   "/n:" + std::to_string(n) + "/" + backend_name;
          benchmark::RegisterBenchmark(name.c_str(), bench, backend, d, n)
              ->Unit(bench == BM_NeighbourRadius || bench == BM_NeighbourKnn ? benchmark::kMicrosecond
                                                                             : benchmark::kMillisecond)
              ->ComputeStatistics("min", minimum);
        }
  // Where the two structures cross over, for the automatic thresholds: radius queries only,
  // at sizes between the grid's, and at d = 10 (no environment has it; it bounds the choice for
  // 7 <= d <= 13).
  const std::pair<int, std::vector<std::size_t>> sweeps[] = {
      {2, {250, 500, 2000}}, {3, {250, 500, 2000}}, {6, {2000, 3000, 5000, 7000}}, {10, {1000, 10000, 30000, 100000}}, {14, {30000}}};
  for (const auto& [d, sizes] : sweeps)
    for (const std::size_t n : sizes)
      for (const auto& [backend, backend_name] : backends) {
        if (backend == NeighbourBackend::kAutomatic) continue;
        const std::string name = "NeighboursCrossover/radius/d:" + std::to_string(d) + "/n:" + std::to_string(n) + "/" + backend_name;
        benchmark::RegisterBenchmark(name.c_str(), BM_NeighbourRadius, backend, d, n)
            ->Unit(benchmark::kMicrosecond)
            ->ComputeStatistics("min", minimum);
      }
  return true;
}();

}  // namespace
