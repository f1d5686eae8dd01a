// Unit tests of the indexed KDE sums (kernels/kde_index.hpp): on every SIMD target, every structure
// keeps exactly the centres the full scan keeps, and the sums equal the scan's (kernels/kde.hpp)
// bit for bit, in 2, 6 and 14 dimensions, on uniform and clustered centres, with centres placed
// on the reach boundary, at sizes that are not multiples of the vector width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernels/kde.hpp"
#include "kernels/kde_index.hpp"
#include "kernels/simd_distances.hpp"
#include "tests/support/simd_targets.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using kernels::KdeCentreIndex;
using kernels::KdeIndexStructure;
using kernels::KdeQueryScratch;
using namespace test_support;

constexpr KdeIndexStructure kStructures[] = {KdeIndexStructure::kScan, KdeIndexStructure::kKdTree,
                                             KdeIndexStructure::kGrid};
constexpr double kSigma = 0.1;
constexpr double kInv = 1.0 / (2.0 * kSigma * kSigma);

double normal(TestRandom& rng) {
  const double u = 1.0 - rng.uniform01();  // in (0, 1]
  return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * rng.uniform01());
}

// n centres, structure-of-arrays with stride n: uniform in [-pi, pi]^d, or clustered like
// collision points (Gaussian, spread sigma_c, around a few random "surface" points).
std::vector<double> make_centres(TestRandom& rng, std::size_t n, int d, bool clustered) {
  const auto dd = static_cast<std::size_t>(d);
  std::vector<double> soa(n * dd);
  std::vector<double> surfaces(4 * dd);
  for (double& s : surfaces) s = rng.uniform(-3.0, 3.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = rng.below(4);
    for (std::size_t k = 0; k < dd; ++k)
      soa[k * n + i] = clustered ? surfaces[c * dd + k] + 0.15 * normal(rng) : rng.uniform(-3.14, 3.14);
  }
  return soa;
}

// An edge's quadrature-like nodes: m points on the segment from a to b, and its midpoint ball.
struct Edge {
  std::vector<double> points, mid;
  double half_length = 0.0;
};
Edge make_edge(TestRandom& rng, const std::vector<double>& soa, std::size_t n, int d, int m) {
  const auto dd = static_cast<std::size_t>(d);
  Edge e;
  std::vector<double> a(dd), b(dd);
  // Start near a random centre (so edges meet the clusters), end a random length away.
  const std::size_t near = rng.below(n);
  const double length = rng.uniform(0.05, 2.0);
  double norm = 0.0;
  std::vector<double> dir(dd);
  for (std::size_t k = 0; k < dd; ++k) {
    dir[k] = normal(rng);
    norm += dir[k] * dir[k];
  }
  norm = std::sqrt(norm);
  for (std::size_t k = 0; k < dd; ++k) {
    a[k] = soa[k * n + near] + rng.uniform(-0.5, 0.5);
    b[k] = a[k] + length * dir[k] / norm;
  }
  e.mid.resize(dd);
  double len2 = 0.0;
  for (std::size_t k = 0; k < dd; ++k) {
    e.mid[k] = a[k] + 0.5 * (b[k] - a[k]);
    len2 += (b[k] - a[k]) * (b[k] - a[k]);
  }
  e.half_length = 0.5 * std::sqrt(len2);
  for (int p = 0; p < m; ++p) {
    const double t = (p + 0.5) / m;
    for (std::size_t k = 0; k < dd; ++k) e.points.push_back(a[k] + t * (b[k] - a[k]));
  }
  return e;
}

// What the full scan keeps: the SIMD squared distance over the whole array, <= r2.
std::vector<KdeQueryScratch::Hit> scanned(const std::vector<double>& soa, std::size_t n, int d, const double* x,
                                          double r2) {
  std::vector<double> dist2(n);
  kernels::simd::squared_distances(soa.data(), n, n, d, x, dist2.data());
  std::vector<KdeQueryScratch::Hit> hits;
  for (std::size_t i = 0; i < n; ++i)
    if (dist2[i] <= r2) hits.push_back({static_cast<std::uint32_t>(i), dist2[i]});
  return hits;
}

void expect_same_hits(const std::vector<KdeQueryScratch::Hit>& got, const std::vector<KdeQueryScratch::Hit>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].centre, want[i].centre);
    EXPECT_EQ(got[i].dist2, want[i].dist2);
  }
}

TEST(KdeIndex, SquaredDistanceOfAPointDoesNotDependOnItsBatchPosition) {
  // The index tests centres in its own order and batch sizes (leaves, cells): that is the scan's
  // test only if a point's SIMD distance is the same in a vector lane and in the remainder.
  for_each_target([] {
    for (int d : kDims) {
      for (std::size_t n : kAwkwardSizes) {
        const auto soa = uniform_values(n * rows(d), 100 + n, -3.0, 3.0);
        const auto query = uniform_values(rows(d), 200 + n, -3.0, 3.0);
        std::vector<double> whole(n), alone(1), shifted(n);
        kernels::simd::squared_distances(soa.data(), n, n, d, query.data(), whole.data());
        for (std::size_t i = 0; i < n; ++i) {
          kernels::simd::squared_distances(soa.data() + i, n, 1, d, query.data(), alone.data());
          EXPECT_EQ(alone[0], whole[i]) << "d=" << d << " n=" << n << " i=" << i;
        }
        // The batch starting one later: every point moves between lanes and the remainder.
        if (n > 1) {
          kernels::simd::squared_distances(soa.data() + 1, n, n - 1, d, query.data(), shifted.data());
          for (std::size_t i = 1; i < n; ++i) EXPECT_EQ(shifted[i - 1], whole[i]);
        }
      }
    }
  });
}

TEST(KdeIndex, WithinKeepsExactlyTheScannedCentres) {
  for_each_target([] {
    TestRandom rng(11);
    for (int d : {2, 6, 14}) {
      for (std::size_t n : {std::size_t{1}, std::size_t{17}, std::size_t{65}, std::size_t{1001}, std::size_t{3001}}) {
        for (bool clustered : {false, true}) {
          const auto soa = make_centres(rng, n, d, clustered);
          for (KdeIndexStructure s : kStructures) {
            KdeCentreIndex index;
            index.build(soa.data(), n, n, d, s, 0.96);
            KdeQueryScratch scratch;
            for (int q = 0; q < 20; ++q) {
              const Edge e = make_edge(rng, soa, n, d, 1);
              const double r2 = rng.uniform(0.01, 4.0);
              index.within(e.points.data(), r2, scratch);
              SCOPED_TRACE(std::string(kernels::kde_index_structure_name(s)) + " d=" + std::to_string(d) +
                           " n=" + std::to_string(n));
              expect_same_hits(scratch.hits, scanned(soa, n, d, e.points.data(), r2));
            }
          }
        }
      }
    }
  });
}

TEST(KdeIndex, SumsInABallEqualTheScanBitForBit) {
  for_each_target([] {
    TestRandom rng(13);
    for (int d : {2, 6, 14}) {
      for (std::size_t n : {std::size_t{3}, std::size_t{33}, std::size_t{257}, std::size_t{1001}, std::size_t{4099}}) {
        for (bool clustered : {false, true}) {
          const auto soa = make_centres(rng, n, d, clustered);
          for (KdeIndexStructure s : kStructures) {
            KdeCentreIndex index;
            index.build(soa.data(), n, n, d, s, std::sqrt(kernels::kKdeNegligibleExponent / kInv));
            KdeQueryScratch scratch;
            for (int q = 0; q < 30; ++q) {
              const int m = 1 + static_cast<int>(rng.below(10));
              const Edge e = make_edge(rng, soa, n, d, m);
              std::vector<double> want(static_cast<std::size_t>(m)), got(static_cast<std::size_t>(m), -1.0);
              kernels::kde_sums_in_ball(soa.data(), n, n, d, e.points.data(), m, e.mid.data(), e.half_length, kInv,
                                        want.data());
              kernels::kde_sums_in_ball(index, e.points.data(), m, e.mid.data(), e.half_length, kInv, got.data(),
                                        scratch);
              for (int p = 0; p < m; ++p) {
                const auto pp = static_cast<std::size_t>(p);
                EXPECT_EQ(got[pp], want[pp]) << kernels::kde_index_structure_name(s) << " d=" << d << " n=" << n;
                // Both equal the single-point truncated sum over every centre (the reference the
                // ball's pruning must reproduce), which the index also computes.
                const double* x = e.points.data() + pp * static_cast<std::size_t>(d);
                const double reference = kernels::kde_sum_skipping_negligible(soa.data(), n, n, d, x, kInv);
                EXPECT_EQ(want[pp], reference);
                EXPECT_EQ(kernels::kde_sum_skipping_negligible(index, x, kInv, scratch), reference);
              }
            }
          }
        }
      }
    }
  });
}

TEST(KdeIndex, PointsOffTheirLineStillGetEveryTerm) {
  // The pruning of (point, centre) pairs assumes nothing about where the points lie in the ball:
  // points scattered off the first-to-last line (and repeated points) still get the full sums.
  for_each_target([] {
    TestRandom rng(19);
    for (int d : {2, 6, 14}) {
      const auto dd = static_cast<std::size_t>(d);
      const std::size_t n = 1003;
      const auto soa = make_centres(rng, n, d, true);
      for (int q = 0; q < 20; ++q) {
        const Edge e = make_edge(rng, soa, n, d, 2);
        const int m = 7;
        std::vector<double> points;
        for (int p = 0; p < m; ++p)
          for (std::size_t k = 0; k < dd; ++k)
            points.push_back(p == 3 ? points[k] : e.mid[k] + rng.uniform(-0.5, 0.5) * e.half_length / std::sqrt(d));
        std::vector<double> got(static_cast<std::size_t>(m));
        // A ball that holds the points: radius half_length covers the scattered ones.
        kernels::kde_sums_in_ball(soa.data(), n, n, d, points.data(), m, e.mid.data(), e.half_length, kInv, got.data());
        for (int p = 0; p < m; ++p)
          EXPECT_EQ(got[static_cast<std::size_t>(p)],
                    kernels::kde_sum_skipping_negligible(soa.data(), n, n, d,
                                                         points.data() + static_cast<std::size_t>(p) * dd, kInv))
              << "d=" << d << " point " << p;
      }
    }
  });
}

TEST(KdeIndex, CentresOnTheReachBoundaryAreDecidedLikeTheScan) {
  // Centres at the ball's reach (and one ulp-scale step either side) along random directions:
  // the index's pruning must not drop one the scan keeps, nor keep one it drops.
  for_each_target([] {
    TestRandom rng(17);
    for (int d : {2, 6, 14}) {
      const auto dd = static_cast<std::size_t>(d);
      const double half_length = rng.uniform(0.2, 1.0);
      const double reach2 = kernels::kde_ball_reach_squared(half_length, kInv);
      const double reach = std::sqrt(reach2);
      std::vector<double> mid(dd);
      for (double& v : mid) v = rng.uniform(-1.0, 1.0);
      const std::size_t n = 3 * 331;  // not a multiple of any vector width
      std::vector<double> soa(n * dd);
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> dir(dd);
        double norm = 0.0;
        for (double& v : dir) {
          v = normal(rng);
          norm += v * v;
        }
        norm = std::sqrt(norm);
        const double r = reach * (1.0 + (static_cast<double>(i % 3) - 1.0) * 1e-15);
        for (std::size_t k = 0; k < dd; ++k) soa[k * n + i] = mid[k] + r * dir[k] / norm;
      }
      // Points of the ball: the midpoint and the edge's ends along one axis.
      std::vector<double> points;
      for (double t : {-1.0, 0.0, 1.0})
        for (std::size_t k = 0; k < dd; ++k) points.push_back(mid[k] + (k == 0 ? t * half_length : 0.0));
      const auto want_hits = scanned(soa, n, d, mid.data(), reach2);
      EXPECT_GT(want_hits.size(), 0u);
      EXPECT_LT(want_hits.size(), n);
      for (KdeIndexStructure s : kStructures) {
        KdeCentreIndex index;
        index.build(soa.data(), n, n, d, s, 0.96);
        KdeQueryScratch scratch;
        index.within(mid.data(), reach2, scratch);
        SCOPED_TRACE(kernels::kde_index_structure_name(s));
        expect_same_hits(scratch.hits, want_hits);
        double want[3], got[3];
        kernels::kde_sums_in_ball(soa.data(), n, n, d, points.data(), 3, mid.data(), half_length, kInv, want);
        kernels::kde_sums_in_ball(index, points.data(), 3, mid.data(), half_length, kInv, got, scratch);
        for (int p = 0; p < 3; ++p) EXPECT_EQ(got[p], want[p]);
      }
    }
  });
}

TEST(KdeIndex, EmptyAndDegenerateSets) {
  KdeCentreIndex index;
  KdeQueryScratch scratch;
  const double x[2] = {0.0, 0.0};
  for (KdeIndexStructure s : kStructures) {
    index.build(nullptr, 0, 0, 2, s);
    index.within(x, 1.0, scratch);
    EXPECT_TRUE(scratch.hits.empty());
    double sum = -1.0;
    kernels::kde_sums_in_ball(index, x, 1, x, 0.5, kInv, &sum, scratch);
    EXPECT_EQ(sum, 0.0);
    // Many copies of one point: no split is possible, one leaf/cell holds them all.
    std::vector<double> same(2 * 100, 0.25);
    index.build(same.data(), 100, 100, 2, s);
    index.within(x, 1.0, scratch);
    EXPECT_EQ(scratch.hits.size(), 100u);
    EXPECT_EQ(kernels::kde_sum_skipping_negligible(index, x, kInv, scratch),
              kernels::kde_sum_skipping_negligible(same.data(), 100, 100, 2, x, kInv));
  }
}

}  // namespace
}  // namespace ritstar
