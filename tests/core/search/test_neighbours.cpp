// NeighbourIndex's backends (core/search/neighbours.hpp): the kd-tree, the SIMD scan and the automatic
// choice must return the same identifiers in the same order for radius and k-nearest queries,
// in d = 2, 3, 6, 14, on random points, on lattices full of ties and duplicates, and under
// incremental insertion; and the default backend against brute force under incremental insertion
// and rebuilds (what Informed RRT* needs); every backend under interleaved insertions and removals
// (what RIT*/BIT*'s index of live states needs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/model/rng.hpp"
#include "core/search/neighbours.hpp"
#include "tests/support/simd_targets.hpp"

namespace ritstar {
namespace {

constexpr NeighbourBackend kBackends[] = {NeighbourBackend::kKdTree, NeighbourBackend::kBruteForce,
                                          NeighbourBackend::kAutomatic};

std::string name(NeighbourBackend b) {
  switch (b) {
    case NeighbourBackend::kKdTree: return "kd-tree";
    case NeighbourBackend::kBruteForce: return "scan";
    case NeighbourBackend::kAutomatic: return "automatic";
  }
  return "?";
}

std::vector<double> random_points(std::uint64_t seed, std::size_t count, int d) {
  RandomStream rng(seed, StreamId::kTesting);
  std::vector<double> points(count * static_cast<std::size_t>(d));
  for (auto& p : points) p = rng.uniform01();
  return points;
}

// Integer coordinates in [0, side): every distance is exact, so many points tie, and the radius
// sqrt(r2) of an integer r2 puts points exactly on the boundary. Every point appears twice (two
// identifiers, one point), so ties between duplicates are certain.
std::vector<double> lattice_points(std::uint64_t seed, std::size_t count, int d, int side) {
  RandomStream rng(seed, StreamId::kTesting);
  std::vector<double> points(count * static_cast<std::size_t>(d));
  for (std::size_t i = 0; i < count; i += 2)
    for (int a = 0; a < d; ++a) {
      const double c = std::floor(rng.uniform01() * side);
      points[i * d + a] = c;
      if (i + 1 < count) points[(i + 1) * d + a] = c;
    }
  return points;
}

// Identifiers in an order unrelated to the storage order, so that "ties go to the smaller
// identifier" cannot pass by accident through insertion order.
std::vector<std::uint32_t> scrambled_ids(std::size_t count) {
  std::vector<std::uint32_t> ids(count);
  for (std::size_t i = 0; i < count; ++i) ids[i] = static_cast<std::uint32_t>((i * 7919 + 13) % (count * 3));
  return ids;
}

// (exact squared distance, identifier) of the points at `positions`, sorted: what every query
// over them returns.
std::vector<std::pair<double, std::uint32_t>> sorted_by_distance(const std::vector<double>& points,
                                                                 const std::vector<std::uint32_t>& ids, int d,
                                                                 const std::vector<std::size_t>& positions,
                                                                 const double* q) {
  std::vector<std::pair<double, std::uint32_t>> all;
  for (const std::size_t i : positions) {
    double sum = 0.0;
    for (int a = 0; a < d; ++a) {
      const double diff = q[a] - points[i * d + a];
      sum += diff * diff;
    }
    all.emplace_back(sum, ids[i]);
  }
  std::sort(all.begin(), all.end());
  return all;
}

struct Reference {
  const std::vector<double>& points;
  const std::vector<std::uint32_t>& ids;
  int d;
  // Of the first n points.
  std::vector<std::pair<double, std::uint32_t>> sorted(std::size_t n, const double* q) const {
    std::vector<std::size_t> first(n);
    std::iota(first.begin(), first.end(), std::size_t{0});
    return sorted_by_distance(points, ids, d, first, q);
  }
  std::vector<std::uint32_t> knn(std::size_t n, const double* q, std::size_t k) const {
    const auto all = sorted(n, q);
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < std::min(k, all.size()); ++i) out.push_back(all[i].second);
    return out;
  }
  std::vector<std::uint32_t> radius(std::size_t n, const double* q, double r) const {
    std::vector<std::uint32_t> out;
    for (const auto& [dist, id] : sorted(n, q))
      if (dist < r * r) out.push_back(id);
    return out;
  }
};

// Every backend answers every query exactly as the reference does.
void expect_all_agree(const std::vector<NeighbourIndex*>& indices, const Reference& ref, std::size_t n,
                      const std::vector<double>& queries, const std::vector<double>& radii,
                      const std::vector<std::size_t>& ks, const std::string& where) {
  std::vector<std::uint32_t> out;
  const std::size_t query_count = queries.size() / static_cast<std::size_t>(ref.d);
  for (std::size_t q = 0; q < query_count; ++q) {
    const double* query = queries.data() + q * ref.d;
    for (const double r : radii) {
      const auto expected = ref.radius(n, query, r);
      for (NeighbourIndex* index : indices) {
        index->radius_search(query, r, out);
        ASSERT_EQ(out, expected) << where << " " << name(index->backend()) << " radius " << r << " query " << q;
      }
    }
    for (const std::size_t k : ks) {
      const auto expected = ref.knn(n, query, k);
      for (NeighbourIndex* index : indices) {
        index->knn_search(query, k, out);
        ASSERT_EQ(out, expected) << where << " " << name(index->backend()) << " k " << k << " query " << q;
      }
    }
  }
}

// A radius that returns about `wanted` of the n points around the first query (as the
// planners' radii do): the distance to its wanted-th nearest point.
double radius_for(const Reference& ref, std::size_t n, const double* query, std::size_t wanted) {
  return std::sqrt(ref.sorted(n, query)[wanted].first);
}

// One index per backend (kBackends' order) over the same points.
std::vector<NeighbourIndex> built_indices(const std::vector<double>& points, const std::vector<std::uint32_t>& ids,
                                          std::size_t n, int d) {
  std::vector<NeighbourIndex> indices;
  for (const auto b : kBackends) {
    indices.emplace_back(b);
    indices.back().build(points.data(), ids.data(), n, d);
  }
  return indices;
}

class NeighbourBackends : public ::testing::TestWithParam<int> {};

TEST_P(NeighbourBackends, RandomPointsAgreeForRadiusAndKnn) {
  const int d = GetParam();
  constexpr std::size_t n = 2500;
  const auto points = random_points(11 + d, n, d);
  const auto ids = scrambled_ids(n);
  const auto queries = random_points(12 + d, 12, d);
  const Reference ref{points, ids, d};
  auto indices = built_indices(points, ids, n, d);
  EXPECT_EQ(indices[0].active_backend(), NeighbourBackend::kKdTree);
  EXPECT_EQ(indices[1].active_backend(), NeighbourBackend::kBruteForce);
  EXPECT_EQ(indices[2].active_backend(), NeighbourIndex::automatic_backend(d, n));
  const double r20 = radius_for(ref, n, queries.data(), 20);
  expect_all_agree({&indices[0], &indices[1], &indices[2]}, ref, n, queries, {0.0, r20, 2 * r20, 10.0},
                   {1, 7, 60, n + 5}, "random d=" + std::to_string(d));
}

TEST_P(NeighbourBackends, LatticeTiesAndDuplicatesAgree) {
  const int d = GetParam();
  constexpr std::size_t n = 1200;
  const int side = d <= 3 ? 12 : 3;
  const auto points = lattice_points(21 + d, n, d, side);
  const auto ids = scrambled_ids(n);
  // Queries on lattice points too (some coincide with data points: distance 0 ties).
  const auto queries = lattice_points(22 + d, 16, d, side);
  const Reference ref{points, ids, d};
  auto indices = built_indices(points, ids, n, d);
  // Radii sqrt(integer): points lie exactly on the sphere and must be left out by every backend.
  std::vector<double> radii;
  for (const int r2 : {1, 2, 3, 5, 8}) radii.push_back(std::sqrt(static_cast<double>(r2)));
  expect_all_agree({&indices[0], &indices[1], &indices[2]}, ref, n, queries, radii, {1, 2, 5, 9, 33, 100},
                   "lattice d=" + std::to_string(d));
}

// The scan's first pass runs in single precision with its bound widened past that rounding: it
// must keep every point the exact distance keeps. Points on the sphere of the radius, at
// r (1 -/+ 1e-12) from the query, at coordinates near 500 (where a float rounds by ~3e-5): the
// query returns exactly the inner ones, on every SIMD target.
TEST(NeighbourIndexScan, SinglePrecisionPassKeepsThePointsJustInsideFarFromTheOrigin) {
  test_support::for_each_target([&] {
    for (const int d : {2, 3, 6, 14}) {
      RandomStream rng(40 + static_cast<std::uint64_t>(d), StreamId::kTesting);
      const auto dd = static_cast<std::size_t>(d);
      std::vector<double> query(dd);
      for (double& q : query) q = 500.0 + rng.uniform01();
      const double r = 0.3;
      constexpr std::size_t n = 600;
      std::vector<double> points(n * dd);
      std::vector<std::uint32_t> ids(n), inside;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> w(dd);
        double norm = 0.0;
        for (double& x : w) {
          x = rng.uniform01() - 0.5;
          norm += x * x;
        }
        const double at = r * (i % 2 == 0 ? 1.0 - 1e-12 : 1.0 + 1e-12) / std::sqrt(norm);
        for (std::size_t a = 0; a < dd; ++a) points[i * dd + a] = query[a] + at * w[a];
        ids[i] = static_cast<std::uint32_t>(i);
      }
      const Reference ref{points, ids, d};
      const auto expected = ref.radius(n, query.data(), r);
      EXPECT_GE(expected.size(), n / 2 - 5) << "d=" << d;  // the inner points, up to rounding
      NeighbourIndex scan(NeighbourBackend::kBruteForce);
      scan.build(points.data(), ids.data(), n, d);
      std::vector<std::uint32_t> out;
      scan.radius_search(query.data(), r, out);
      EXPECT_EQ(out, expected) << "d=" << d;
    }
  });
}

TEST_P(NeighbourBackends, IncrementalInsertsAgreeAcrossRebuildsAndSwitches) {
  const int d = GetParam();
  constexpr std::size_t total = 3200;
  // Half random, half lattice-valued (scaled into the unit cube), so inserts create ties too.
  auto points = random_points(31 + d, total, d);
  const auto lattice = lattice_points(32 + d, total, d, 4);
  for (std::size_t i = 1; i < total; i += 2)
    for (int a = 0; a < d; ++a) points[i * d + a] = lattice[i * d + a] / 4.0;
  const auto ids = scrambled_ids(total);
  const auto queries = random_points(33 + d, 6, d);
  const Reference ref{points, ids, d};
  std::vector<NeighbourIndex> indices;
  for (const auto b : kBackends) {
    indices.emplace_back(b);
    indices.back().build(nullptr, nullptr, 0, d);  // empty start, as an RRT's
  }
  // A fourth index starts from a static build and switches backend while growing.
  NeighbourIndex switching(NeighbourBackend::kBruteForce);
  switching.build(points.data(), ids.data(), 100, d);
  for (std::size_t n = 1; n <= total; ++n) {
    for (auto& index : indices) index.insert(points.data() + (n - 1) * d, ids[n - 1]);
    if (n > 100) switching.insert(points.data() + (n - 1) * d, ids[n - 1]);
    if (n == 700) switching.set_backend(NeighbourBackend::kKdTree);
    if (n == 1900) switching.set_backend(NeighbourBackend::kAutomatic);
    if (n != 1 && n != 33 && n % 397 != 0 && n != total) continue;
    for (auto& index : indices) ASSERT_EQ(index.size(), n);
    const double r = radius_for(ref, n, queries.data(), std::min<std::size_t>(n - 1, 15));
    std::vector<NeighbourIndex*> all{&indices[0], &indices[1], &indices[2]};
    if (n > 100) all.push_back(&switching);
    expect_all_agree(all, ref, n, queries, {r, 0.25}, {1, 4, 40}, "insert d=" + std::to_string(d) + " n=" + std::to_string(n));
  }
  EXPECT_EQ(switching.active_backend(), NeighbourIndex::automatic_backend(d, total));
}

// The live points of a growing and shrinking set, answered by brute force: what an index kept
// across batches by insert() and remove() must return.
struct LiveSet {
  const std::vector<double>& points;
  const std::vector<std::uint32_t>& ids;
  int d;
  std::vector<std::size_t> live;  // positions in points, in any order
  std::vector<std::pair<double, std::uint32_t>> sorted(const double* q) const {
    return sorted_by_distance(points, ids, d, live, q);
  }
};

// Interleaved insertions and removals, as BIT*'s index of live states sees them (new samples in,
// pruned states out), against brute force over the live set: radius queries sorted and unsorted,
// k-nearest queries, sizes, and remove()'s answer for identifiers not (or no longer) present. Half
// the points sit on an integer lattice and radii 1 and 2 are exact, so points lie exactly on the
// sphere (excluded) and ties abound; removals outnumber a quarter of the points many times over,
// so the marked points are dropped and the structure rebuilt repeatedly, from a static build too.
TEST_P(NeighbourBackends, InsertsAndRemovesMatchBruteForce) {
  const int d = GetParam();
  constexpr std::size_t total = 2400;
  const int side = d <= 3 ? 10 : 3;
  auto points = random_points(41 + d, total, d);
  const auto lattice = lattice_points(42 + d, total, d, side);
  for (std::size_t i = 0; i < total; ++i)
    for (int a = 0; a < d; ++a) points[i * d + a] = i % 2 ? lattice[i * d + a] : points[i * d + a] * side;
  const auto ids = scrambled_ids(total);
  const auto queries = lattice_points(43 + d, 8, d, side);
  for (const auto backend : kBackends) {
    for (const std::size_t built : {std::size_t{0}, std::size_t{600}}) {
      const std::string where = name(backend) + " d=" + std::to_string(d) + " built=" + std::to_string(built);
      NeighbourIndex index(backend);
      index.build(points.data(), ids.data(), built, d);
      LiveSet ref{points, ids, d, {}};
      for (std::size_t i = 0; i < built; ++i) ref.live.push_back(i);
      RandomStream rng(44 + d, StreamId::kTesting);
      std::vector<std::uint32_t> out;
      for (std::size_t n = built; n < total; ++n) {
        index.insert(points.data() + n * d, ids[n]);
        ref.live.push_back(n);
        // Remove a random live point 45% of the time: the set still grows, slowly.
        if (rng.uniform01() < 0.45) {
          const auto k = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(ref.live.size()));
          const std::uint32_t gone = ids[ref.live[k]];
          ref.live.erase(ref.live.begin() + static_cast<std::ptrdiff_t>(k));
          ASSERT_TRUE(index.remove(gone)) << where;
          ASSERT_FALSE(index.remove(gone)) << where << ": removed twice";
        }
        if (n % 211 != 0 && n + 1 != total) continue;
        ASSERT_EQ(index.size(), ref.live.size()) << where;
        ASSERT_FALSE(index.remove(static_cast<std::uint32_t>(total * 3 + 1))) << where << ": unknown identifier";
        for (std::size_t q = 0; q < 8; ++q) {
          const double* query = queries.data() + q * d;
          const auto all = ref.sorted(query);
          for (const double r : {1.0, 2.0, std::sqrt(5.0), all.empty() ? 1.0 : std::sqrt(all[all.size() / 3].first)}) {
            std::vector<std::uint32_t> expected;
            for (const auto& [dist, id] : all)
              if (dist < r * r) expected.push_back(id);
            index.radius_search(query, r, out);
            ASSERT_EQ(out, expected) << where << " n " << n << " radius " << r;
            index.radius_search_unordered(query, r, out);
            std::sort(out.begin(), out.end());
            std::sort(expected.begin(), expected.end());
            ASSERT_EQ(out, expected) << where << " n " << n << " unordered radius " << r;
          }
          for (const std::size_t k : {std::size_t{1}, std::size_t{6}, std::size_t{50}}) {
            std::vector<std::uint32_t> expected;
            for (std::size_t i = 0; i < std::min(k, all.size()); ++i) expected.push_back(all[i].second);
            index.knn_search(query, k, out);
            ASSERT_EQ(out, expected) << where << " n " << n << " k " << k;
          }
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NeighbourBackends, ::testing::Values(2, 3, 6, 14));

TEST(NeighbourIndexAutomatic, FollowsTheSizeWhileGrowing) {
  // Under kAutomatic, growing by inserts switches to the kd-tree exactly where automatic_backend
  // says so (the thresholds are monotone in n); forcing overrides it.
  constexpr int d = 2;
  const auto points = random_points(41, 20000, d);
  NeighbourIndex automatic;
  automatic.build(nullptr, nullptr, 0, d);
  for (std::size_t n = 1; n <= 20000; ++n) {
    automatic.insert(points.data() + (n - 1) * d, static_cast<std::uint32_t>(n));
    ASSERT_EQ(automatic.active_backend(), NeighbourIndex::automatic_backend(d, n)) << n;
  }
  EXPECT_EQ(NeighbourIndex::automatic_backend(d, 20000), NeighbourBackend::kKdTree);
  EXPECT_EQ(NeighbourIndex::automatic_backend(14, 100000), NeighbourBackend::kBruteForce);
  automatic.set_backend(NeighbourBackend::kBruteForce);
  EXPECT_EQ(automatic.active_backend(), NeighbourBackend::kBruteForce);
  EXPECT_EQ(automatic.backend(), NeighbourBackend::kBruteForce);
  EXPECT_THROW(automatic.build(points.data(), nullptr, 0, 0), std::invalid_argument);
}

// ---- NeighbourIndex: incremental insertion and k-nearest search --------------------------------

// Ids (= insertion order) sorted by squared distance, then id: what every query must return.
std::vector<std::uint32_t> brute_force(const std::vector<double>& points, std::size_t count, int d, const double* q) {
  std::vector<std::pair<double, std::uint32_t>> all;
  for (std::size_t i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int a = 0; a < d; ++a) sum += (q[a] - points[i * d + a]) * (q[a] - points[i * d + a]);
    all.emplace_back(sum, static_cast<std::uint32_t>(i));
  }
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> ids;
  for (const auto& [dist, id] : all) ids.push_back(id);
  return ids;
}

TEST(NeighbourIndexIncremental, KnnAndRadiusMatchBruteForceAcrossRebuilds) {
  constexpr int d = 3;
  constexpr std::size_t total = 1500;
  const auto points = random_points(7, total, d);
  const auto queries = random_points(8, 20, d);
  NeighbourIndex index;
  // A static start (200 points) then one insertion at a time, crossing many buffer merges.
  std::vector<std::uint32_t> ids(200);
  for (std::uint32_t i = 0; i < 200; ++i) ids[i] = i;
  index.build(points.data(), ids.data(), 200, d);
  std::vector<std::uint32_t> out;
  for (std::size_t n = 200; n <= total; ++n) {
    if (n > 200) index.insert(points.data() + (n - 1) * d, static_cast<std::uint32_t>(n - 1));
    ASSERT_EQ(index.size(), n);
    if (n % 53 != 0 && n != total) continue;
    for (int q = 0; q < 20; ++q) {
      const double* query = queries.data() + q * d;
      const auto expected = brute_force(points, n, d, query);
      for (const std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{60}}) {
        index.knn_search(query, k, out);
        ASSERT_EQ(out, std::vector<std::uint32_t>(expected.begin(), expected.begin() + k)) << "n " << n << " k " << k;
      }
      const double radius = 0.2;
      index.radius_search(query, radius, out);
      std::vector<std::uint32_t> within;
      for (const std::uint32_t id : expected) {
        double sum = 0.0;
        for (int a = 0; a < d; ++a) sum += (query[a] - points[id * d + a]) * (query[a] - points[id * d + a]);
        if (sum < radius * radius) within.push_back(id);
      }
      ASSERT_EQ(out, within) << "n " << n;
    }
  }
}

TEST(NeighbourIndexIncremental, EmptyStartSmallKAndRebuild) {
  constexpr int d = 2;
  NeighbourIndex index;
  const double p[2] = {0.5, 0.5};
  EXPECT_THROW(index.insert(p, 0), std::logic_error);  // no dimension yet
  index.build(nullptr, nullptr, 0, d);
  std::vector<std::uint32_t> out{99};
  index.knn_search(p, 3, out);
  EXPECT_TRUE(out.empty());
  const auto points = random_points(9, 10, d);
  for (std::uint32_t i = 0; i < 10; ++i) index.insert(points.data() + i * d, 100 + i);
  index.knn_search(p, 50, out);  // k > size: every point, nearest first
  EXPECT_EQ(out.size(), 10u);
  EXPECT_EQ(out, [&] {
    auto ids = brute_force(points, 10, d, p);
    for (auto& id : ids) id += 100;
    return ids;
  }());
  index.knn_search(p, 0, out);
  EXPECT_TRUE(out.empty());
  // build() replaces everything, inserted points included.
  const std::uint32_t one = 5;
  index.build(p, &one, 1, d);
  EXPECT_EQ(index.size(), 1u);
  index.knn_search(points.data(), 4, out);
  EXPECT_EQ(out, std::vector<std::uint32_t>{5});
}

// A radius query's matches are ordered by a radix sort of their distances rounded to floats,
// then each run of equal floats by the exact distance and the identifier. Distances closer than
// a float resolves (squares of 0.5 (1 + k 1e-13)), each point twice under two identifiers, in a
// storage order unrelated to the distance order, and far more than the radix sort's threshold:
// every backend must return them in exact (distance, identifier) order.
TEST(NeighbourIndex, RadiusMatchesCloserThanAFloatResolvesAreInExactOrder) {
  constexpr int d = 3;
  constexpr std::size_t kDistinct = 300;
  std::vector<double> points;
  std::vector<std::uint32_t> ids;
  std::vector<std::pair<double, std::uint32_t>> expected;
  for (std::size_t k = 0; k < kDistinct; ++k) {
    const std::size_t spread = (k * 7919) % kDistinct;  // a permutation of 0..kDistinct-1
    const double x = 0.5 * (1.0 + static_cast<double>(spread) * 1e-13);
    for (int copy = 0; copy < 2; ++copy) {
      const auto id = static_cast<std::uint32_t>((k * 104729 + static_cast<std::size_t>(copy) * 7) % 1000003);
      points.insert(points.end(), {x, 0.0, 0.0});
      ids.push_back(id);
      expected.emplace_back(x * x, id);
    }
  }
  // Points beyond the radius, which no backend may return.
  for (std::size_t k = 0; k < 50; ++k) {
    points.insert(points.end(), {0.0, 2.0 + static_cast<double>(k), 0.0});
    ids.push_back(static_cast<std::uint32_t>(2000000 + k));
  }
  std::sort(expected.begin(), expected.end());
  std::vector<std::uint32_t> expected_ids;
  for (const auto& e : expected) expected_ids.push_back(e.second);
  // The test is only worth something if floats merge most of these distances.
  std::size_t distinct_floats = 1;
  for (std::size_t i = 1; i < expected.size(); ++i)
    distinct_floats += static_cast<float>(expected[i].first) != static_cast<float>(expected[i - 1].first);
  ASSERT_LT(distinct_floats, kDistinct / 4);
  const double query[d] = {0.0, 0.0, 0.0};
  for (const NeighbourBackend backend : kBackends) {
    NeighbourIndex index(backend);
    index.build(points.data(), ids.data(), ids.size(), d);
    std::vector<std::uint32_t> found;
    index.radius_search(query, 1.0, found);
    EXPECT_EQ(found, expected_ids) << name(backend);
  }
}

}  // namespace
}  // namespace ritstar
