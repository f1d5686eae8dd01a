// CARM's exact L3 sums (eq. 13 truncated at e^-46, kernels/kde_index.hpp): one edge's 10
// Gauss-Legendre nodes against 10^3, 10^4, 10^5 KDE centres, through the full scan
// (kernels::kde_sums_in_ball; `scan_single` the same with its first pass in single precision,
// `scan_every_node` the scan before its line filter) and through
// each index structure: our kd-tree, our uniform grid,
// and nanoflann's kd-tree (core/search/neighbours.hpp's, queried at the reach radius and followed
// by the same re-test and sums, to compare the trees). Centres are drawn like collision points:
// Gaussian (sigma 0.1 across, 0.4 along) about a few random hyperplanes, so they cluster near
// obstacle surfaces; edges start near a centre and run 0.5-2 in a random
// direction, like the 14-D edges that reach L3. sigma = 0.1. Figures in bench/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/model/rng.hpp"
#include "core/search/neighbours.hpp"
#include "kernels/kde.hpp"
#include "kernels/kde_index.hpp"
#include "kernels/simd_distances.hpp"

namespace {
using namespace ritstar;

constexpr double kSigma = 0.1;
constexpr double kInv = 1.0 / (2.0 * kSigma * kSigma);
constexpr int kNodes = 10;
constexpr std::size_t kEdges = 512;
constexpr int kSurfaces = 6;

struct CentreSet {
  int d = 0;
  std::size_t n = 0;
  std::vector<double> soa;                        // stride n
  std::vector<double> rows;                       // row-major, for NeighbourIndex
  std::vector<double> nodes, mids, half_lengths;  // kEdges edges: kNodes x d nodes, midpoint, |delta|/2
};

double gaussian(RandomStream& rng) {
  const double u = 1.0 - rng.uniform01();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * rng.uniform01());
}

const CentreSet& centre_set(int d, std::size_t n) {
  static std::map<std::pair<int, std::size_t>, CentreSet> cache;
  auto [it, fresh] = cache.try_emplace({d, n});
  CentreSet& set = it->second;
  if (!fresh) return set;
  set.d = d;
  set.n = n;
  const auto dd = static_cast<std::size_t>(d);
  RandomStream rng(4000 + 31 * static_cast<std::uint64_t>(d) + n, StreamId::kTesting);
  std::vector<double> anchor(kSurfaces * dd), normal(kSurfaces * dd);
  for (int s = 0; s < kSurfaces; ++s) {
    double norm = 0.0;
    for (std::size_t k = 0; k < dd; ++k) {
      anchor[s * dd + k] = rng.uniform(-2.0, 2.0);
      normal[s * dd + k] = gaussian(rng);
      norm += normal[s * dd + k] * normal[s * dd + k];
    }
    for (std::size_t k = 0; k < dd; ++k) normal[s * dd + k] /= std::sqrt(norm);
  }
  set.soa.resize(n * dd);
  set.rows.resize(n * dd);
  std::vector<double> p(dd);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(rng.uniform01() * kSurfaces);
    // Spread 0.4 in the surface, 0.1 across it: in 14-D about half the centres then lie within an
    // edge's reach ball, as recorded on tiago_bimanual_14d (bench/README.md, "CARM sums").
    double along_normal = 0.0;
    for (std::size_t k = 0; k < dd; ++k) {
      p[k] = 0.4 * gaussian(rng);
      along_normal += p[k] * normal[s * dd + k];
    }
    const double across = 0.1 * gaussian(rng);
    for (std::size_t k = 0; k < dd; ++k) {
      const double x = anchor[s * dd + k] + p[k] - along_normal * normal[s * dd + k] + across * normal[s * dd + k];
      set.soa[k * n + i] = x;
      set.rows[i * dd + k] = x;
    }
  }
  for (std::size_t e = 0; e < kEdges; ++e) {
    const auto c = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(n));
    const double length = rng.uniform(0.5, 2.0);
    std::vector<double> a(dd), dir(dd);
    double norm = 0.0;
    for (std::size_t k = 0; k < dd; ++k) {
      a[k] = set.soa[k * n + c] + rng.uniform(-0.3, 0.3);
      dir[k] = gaussian(rng);
      norm += dir[k] * dir[k];
    }
    for (std::size_t k = 0; k < dd; ++k) {
      dir[k] *= length / std::sqrt(norm);
      set.mids.push_back(a[k] + 0.5 * dir[k]);
    }
    set.half_lengths.push_back(0.5 * length);
    for (int m = 0; m < kNodes; ++m) {
      const double t = (m + 0.5) / kNodes;
      for (std::size_t k = 0; k < dd; ++k) set.nodes.push_back(a[k] + t * dir[k]);
    }
  }
  return set;
}

// The full scan, as CARM did before the index.
void BM_CarmSumsScan(benchmark::State& state, int d, std::size_t n) {
  const CentreSet& set = centre_set(d, n);
  const auto dd = static_cast<std::size_t>(d);
  double sums[kNodes];
  std::size_t e = 0;
  for (auto _ : state) {
    const std::size_t i = e++ % kEdges;
    kernels::kde_sums_in_ball(set.soa.data(), n, n, d, set.nodes.data() + i * kNodes * dd, kNodes,
                              set.mids.data() + i * dd, set.half_lengths[i], kInv, sums);
    benchmark::DoNotOptimize(sums);
  }
}

// The scan with its first pass in single precision (CARM's l3_scales since session 12).
void BM_CarmSumsScanSingle(benchmark::State& state, int d, std::size_t n) {
  const CentreSet& set = centre_set(d, n);
  const auto dd = static_cast<std::size_t>(d);
  const std::vector<float> single(set.soa.begin(), set.soa.end());
  double max_abs = 0.0;
  for (const double c : set.soa) max_abs = std::max(max_abs, std::abs(c));
  const kernels::KdeSinglePrecisionCopy copy{single.data(), max_abs};
  double sums[kNodes];
  std::size_t e = 0;
  for (auto _ : state) {
    const std::size_t i = e++ % kEdges;
    kernels::kde_sums_in_ball(set.soa.data(), copy, n, n, d, set.nodes.data() + i * kNodes * dd, kNodes,
                              set.mids.data() + i * dd, set.half_lengths[i], kInv, sums);
    benchmark::DoNotOptimize(sums);
  }
}

// The scan as it was before the line filter (commit 23b90cf): every centre within the reach
// gets its SIMD distance at every node. For the before/after figures only.
void BM_CarmSumsScanEveryNode(benchmark::State& state, int d, std::size_t n) {
  const CentreSet& set = centre_set(d, n);
  const auto dd = static_cast<std::size_t>(d);
  constexpr std::size_t kChunk = 256;
  std::vector<double> near(dd * kChunk), dist2(kChunk);
  const double cutoff = kernels::kKdeNegligibleExponent / kInv;
  double sums[kNodes];
  std::size_t e = 0;
  for (auto _ : state) {
    const std::size_t i = e++ % kEdges;
    const double* mid = set.mids.data() + i * dd;
    const double reach2 = kernels::kde_ball_reach_squared(set.half_lengths[i], kInv);
    for (double& sum : sums) sum = 0.0;
    for (std::size_t begin = 0; begin < n; begin += kChunk) {
      const std::size_t count = std::min(kChunk, n - begin);
      kernels::simd::squared_distances(set.soa.data() + begin, n, count, d, mid, dist2.data());
      std::size_t kept = 0;
      for (std::size_t j = 0; j < count; ++j) {
        if (!(dist2[j] <= reach2)) continue;
        for (std::size_t k = 0; k < dd; ++k) near[k * kChunk + kept] = set.soa[k * n + begin + j];
        ++kept;
      }
      for (int m = 0; m < kNodes && kept > 0; ++m) {
        kernels::simd::squared_distances(near.data(), kChunk, kept, d, set.nodes.data() + (i * kNodes + m) * dd,
                                         dist2.data());
        for (std::size_t j = 0; j < kept; ++j)
          if (dist2[j] <= cutoff) sums[m] += std::exp(-dist2[j] * kInv);
      }
    }
    benchmark::DoNotOptimize(sums);
  }
}

void BM_CarmSumsIndexed(benchmark::State& state, int d, std::size_t n, kernels::KdeIndexStructure structure) {
  const CentreSet& set = centre_set(d, n);
  const auto dd = static_cast<std::size_t>(d);
  kernels::KdeCentreIndex index;
  index.build(set.soa.data(), n, n, d, structure, std::sqrt(kernels::kKdeNegligibleExponent / kInv));
  kernels::KdeQueryScratch scratch;
  double sums[kNodes];
  std::size_t e = 0, kept = 0;
  for (auto _ : state) {
    const std::size_t i = e++ % kEdges;
    kernels::kde_sums_in_ball(index, set.nodes.data() + i * kNodes * dd, kNodes, set.mids.data() + i * dd,
                              set.half_lengths[i], kInv, sums, scratch);
    kept += scratch.hits.size();
    benchmark::DoNotOptimize(sums);
  }
  state.counters["kept"] = static_cast<double>(kept) / static_cast<double>(std::max<std::size_t>(e, 1));
}

// nanoflann's tree through NeighbourIndex: the candidates within the reach (plus the prune margin),
// sorted, re-tested with the scan's SIMD distance, then summed like kde_sums_in_ball.
void BM_CarmSumsNanoflann(benchmark::State& state, int d, std::size_t n) {
  const CentreSet& set = centre_set(d, n);
  const auto dd = static_cast<std::size_t>(d);
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::uint32_t>(i);
  NeighbourIndex tree(NeighbourBackend::kKdTree);
  tree.build(set.rows.data(), ids.data(), n, d);
  std::vector<std::uint32_t> found;
  std::vector<double> near, dist2;
  double sums[kNodes];
  std::size_t e = 0;
  for (auto _ : state) {
    const std::size_t i = e++ % kEdges;
    const double* mid = set.mids.data() + i * dd;
    const double reach2 = kernels::kde_ball_reach_squared(set.half_lengths[i], kInv);
    tree.radius_search_unordered(mid, std::sqrt(reach2) * (1.0 + 1e-6), found);
    std::sort(found.begin(), found.end());
    near.resize(found.size() * dd);
    dist2.resize(found.size());
    for (std::size_t j = 0; j < found.size(); ++j)
      for (std::size_t k = 0; k < dd; ++k) near[k * found.size() + j] = set.soa[k * n + found[j]];
    kernels::simd::squared_distances(near.data(), found.size(), found.size(), d, mid, dist2.data());
    std::size_t kept = 0;
    for (std::size_t j = 0; j < found.size(); ++j) {
      if (!(dist2[j] <= reach2)) continue;
      for (std::size_t k = 0; k < dd; ++k) near[k * found.size() + kept] = near[k * found.size() + j];
      dist2[kept++] = dist2[j];
    }
    for (double& sum : sums) sum = 0.0;
    kernels::kde_add_sums_near_ball(near.data(), found.size(), kept, dist2.data(), d,
                                    set.nodes.data() + i * kNodes * dd, kNodes, mid, set.half_lengths[i], kInv, sums);
    benchmark::DoNotOptimize(sums);
  }
}

double minimum(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

[[maybe_unused]] const bool registered = [] {
  for (const int d : {2, 3, 6, 14})
    for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}}) {
      const std::string prefix = "CarmSums/d:" + std::to_string(d) + "/n:" + std::to_string(n) + "/";
      benchmark::RegisterBenchmark((prefix + "scan").c_str(), BM_CarmSumsScan, d, n)->ComputeStatistics("min", minimum);
      benchmark::RegisterBenchmark((prefix + "scan_single").c_str(), BM_CarmSumsScanSingle, d, n)
          ->ComputeStatistics("min", minimum);
      benchmark::RegisterBenchmark((prefix + "scan_every_node").c_str(), BM_CarmSumsScanEveryNode, d, n)
          ->ComputeStatistics("min", minimum);
      benchmark::RegisterBenchmark((prefix + "kdtree").c_str(), BM_CarmSumsIndexed, d, n,
                                   kernels::KdeIndexStructure::kKdTree)
          ->ComputeStatistics("min", minimum);
      benchmark::RegisterBenchmark((prefix + "grid").c_str(), BM_CarmSumsIndexed, d, n,
                                   kernels::KdeIndexStructure::kGrid)
          ->ComputeStatistics("min", minimum);
      benchmark::RegisterBenchmark((prefix + "nanoflann").c_str(), BM_CarmSumsNanoflann, d, n)
          ->ComputeStatistics("min", minimum);
    }
  return true;
}();

}  // namespace
