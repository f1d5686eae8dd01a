// Unit tests of informed sampling (core/search/sampler.hpp): support, uniformity (two-sample
// chi-square against an independent Monte Carlo reference), volumes, the connection radius of eq.
// (8) and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "core/search/sampler.hpp"
#include "tests/support/statistics.hpp"

namespace ritstar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using test_support::chi_square_critical_p001;

// ----------------------------------------------------------------------------------------------
// Volumes and the connection radius
// ----------------------------------------------------------------------------------------------

TEST(Volumes, UnitBallVolumeClosedForms) {
  const double pi = std::numbers::pi;
  EXPECT_NEAR(unit_ball_volume(1), 2.0, 1e-14);
  EXPECT_NEAR(unit_ball_volume(2), pi, 1e-14);
  EXPECT_NEAR(unit_ball_volume(3), 4.0 * pi / 3.0, 1e-14);
  EXPECT_NEAR(unit_ball_volume(4), pi * pi / 2.0, 1e-14);
  EXPECT_NEAR(unit_ball_volume(5), 8.0 * pi * pi / 15.0, 1e-14);
  EXPECT_NEAR(unit_ball_volume(6), pi * pi * pi / 6.0, 1e-14);
}

TEST(Volumes, ProlateHyperspheroidClosedFormsAndEdgeCases) {
  const double pi = std::numbers::pi;
  // 2-D: an ellipse with semi-axes c/2 and sqrt(c^2 - c_min^2)/2.
  EXPECT_NEAR(prolate_hyperspheroid_volume(2, 5.0, 3.0), pi * 2.5 * 2.0, 1e-12);
  // 3-D: (4/3) pi a b^2.
  EXPECT_NEAR(prolate_hyperspheroid_volume(3, 5.0, 3.0), 4.0 / 3.0 * pi * 2.5 * 4.0, 1e-12);
  // c_min = 0: a ball of radius c/2.
  EXPECT_NEAR(prolate_hyperspheroid_volume(6, 2.0, 0.0), unit_ball_volume(6), 1e-12);
  // Infinite c_best: infinite volume; c_best = c_min: a degenerate segment of volume zero.
  EXPECT_EQ(prolate_hyperspheroid_volume(3, kInf, 1.0), kInf);
  EXPECT_EQ(prolate_hyperspheroid_volume(3, 1.0, 1.0), 0.0);
}

// Monte Carlo volume of { y : |y - f1| + |y - f2| <= c } with foci at +-c_min/2 e_1.
double monte_carlo_hyperspheroid(int d, double c, double c_min, int samples, RandomStream& rng, double& stderr_out) {
  const double a = c / 2.0;
  const double b = std::sqrt(c * c - c_min * c_min) / 2.0;
  double box = 2.0 * a;
  for (int i = 1; i < d; ++i) box *= 2.0 * b;
  int inside = 0;
  std::array<double, 8> y{};
  for (int s = 0; s < samples; ++s) {
    y[0] = rng.uniform(-a, a);
    for (int i = 1; i < d; ++i) y[static_cast<std::size_t>(i)] = rng.uniform(-b, b);
    double r1 = 0.0, r2 = 0.0;
    for (int i = 0; i < d; ++i) {
      const double f = i == 0 ? c_min / 2.0 : 0.0;
      const double yi = y[static_cast<std::size_t>(i)];
      r1 += (yi - f) * (yi - f);
      r2 += (yi + f) * (yi + f);
    }
    inside += std::sqrt(r1) + std::sqrt(r2) <= c;
  }
  const double p = static_cast<double>(inside) / samples;
  stderr_out = box * std::sqrt(p * (1.0 - p) / samples);
  return box * p;
}

TEST(Volumes, ProlateHyperspheroidAgainstMonteCarlo) {
  RandomStream rng(5, StreamId::kTesting);
  for (int d : {2, 3, 6}) {
    for (double ratio : {1.05, 1.4, 3.0}) {
      const double c_min = 1.7;
      const double c = ratio * c_min;
      double se = 0.0;
      const double mc = monte_carlo_hyperspheroid(d, c, c_min, 100000, rng, se);
      const double v = prolate_hyperspheroid_volume(d, c, c_min);
      EXPECT_NEAR(v, mc, 5.0 * se) << "d=" << d << " ratio=" << ratio;
    }
  }
}

TEST(ConnectionRadius, MatchesHandComputationOfEquation8) {
  // r = factor * 2 (1 + 1/d)^{1/d} (mu / zeta_d)^{1/d} (log n / n)^{1/d}, evaluated by hand:
  // d = 2, mu = 3, n = 1000, factor = 1.1, zeta_2 = pi:
  //   2 (3/2)^{1/2} = 2.449489742783178, (3/pi)^{1/2} = 0.9772050238058398,
  //   (ln 1000 / 1000)^{1/2} = 0.0831129068134555, product * 1.1 = 0.21883786699468127.
  EXPECT_NEAR(connection_radius(2, 3.0, 1000, 1.1), 0.21883786699468127, 1e-14);
  EXPECT_NEAR(1.1 * 2.449489742783178 * 0.9772050238058398 * 0.0831129068134555, 0.21883786699468127, 1e-15);
  // d = 3, mu = 0.75, n = 250, factor = 1, zeta_3 = 4 pi / 3:
  //   2 (4/3)^{1/3} = 2.201284832596418, (0.75 / (4 pi / 3))^{1/3} = 0.5636258258934134,
  //   (ln 250 / 250)^{1/3} = 0.2805679105843637, product = 0.348100882123258.
  EXPECT_NEAR(connection_radius(3, 0.75, 250, 1.0), 0.348100882123258, 1e-14);
  // d = 6, mu = 12.5, n = 20000, factor = 1.5, zeta_6 = pi^3 / 6:
  //   2 (7/6)^{1/6} = 2.0520493167654585, (12.5 / (pi^3/6))^{1/6} = 1.1586046687630147,
  //   (ln 20000 / 20000)^{1/6} = 0.2812719089806736, product * 1.5 = 1.0030918179110517.
  EXPECT_NEAR(connection_radius(6, 12.5, 20000, 1.5), 1.0030918179110517, 1e-13);
  // The radius is linear in the factor and shrinks as n grows.
  EXPECT_NEAR(connection_radius(2, 3.0, 1000, 2.2), 2.0 * 0.21883786699468127, 1e-14);
  EXPECT_LT(connection_radius(3, 0.75, 5000, 1.0), connection_radius(3, 0.75, 250, 1.0));
}

TEST(ConnectionK, MatchesHandComputationOfTheRggBound) {
  // k = ceil(f e (1 + 1/d) log n), by hand:
  //   d = 2, n = 102, f = 1: 4.0774227426 x 4.6249728 = 18.858 -> 19 (a first batch of 100 in 2-D);
  //   d = 14, n = 10^4, f = 1: 2.9124383 x 9.2103404 = 26.825 -> 27 (eq. (8) lists ~100 there);
  //   d = 6, n = 20000, f = 1.5: 1.5 x 3.1713265 x 9.9034875 = 47.111 -> 48.
  EXPECT_EQ(connection_k(2, 102, 1.0), 19u);
  EXPECT_EQ(connection_k(14, 10000, 1.0), 27u);
  EXPECT_EQ(connection_k(6, 20000, 1.5), 48u);
  // n below 2 counts as 2 (log 2 = 0.693: 2.83 -> 3), and k is at least 1.
  EXPECT_EQ(connection_k(2, 0, 1.0), 3u);
  EXPECT_EQ(connection_k(2, 1, 1.0), 3u);
  EXPECT_EQ(connection_k(2, 1000, 1e-9), 1u);
  // k grows with n, like log n.
  EXPECT_LT(connection_k(14, 1000, 1.0), connection_k(14, 100000, 1.0));
}

// ----------------------------------------------------------------------------------------------
// InformedSampler
// ----------------------------------------------------------------------------------------------

struct SamplerCase {
  std::string name;
  Bounds bounds;
  VectorX start, goal;
  MatrixX whitening;
};

VectorX vec(std::initializer_list<double> v) {
  VectorX x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double value : v) x[i++] = value;
  return x;
}

std::vector<SamplerCase> cases_3d() {
  Bounds b{vec({0.0, 0.0, 0.0}), vec({1.0, 1.0, 1.0})};
  const VectorX s = vec({0.1, 0.2, 0.15}), g = vec({0.9, 0.7, 0.8});
  std::vector<SamplerCase> out;
  out.push_back({"identity", b, s, g, MatrixX::Identity(3, 3)});
  MatrixX diag = MatrixX::Zero(3, 3);
  diag(0, 0) = 1.0;
  diag(1, 1) = std::sqrt(3.0);
  diag(2, 2) = std::sqrt(6.0);
  out.push_back({"diag(1,sqrt3,sqrt6)", b, s, g, diag});
  MatrixX upper(3, 3);
  upper << 1.2, 0.5, -0.3,  //
      0.0, 0.8, 0.4,        //
      0.0, 0.0, 1.5;
  out.push_back({"upper-triangular", b, s, g, upper});
  return out;
}

// An independent membership test of the informed set, written with Eigen directly.
// (Plain loops rather than Eigen temporaries: it runs for every Monte Carlo draw.)
double whitened_norm(const MatrixX& w, const double* x, const VectorX& p) {
  const auto d = w.rows();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < d; ++i) {
    double row = 0.0;
    for (Eigen::Index j = 0; j < d; ++j) row += w(i, j) * (x[j] - p[j]);
    sum += row * row;
  }
  return std::sqrt(sum);
}

bool in_informed(const SamplerCase& c, const double* x, double c_best, double rel_tol) {
  const double cost = whitened_norm(c.whitening, x, c.start) + whitened_norm(c.whitening, x, c.goal);
  return cost <= c_best * (1.0 + rel_tol);
}

// Axis-aligned bounding box of the informed set (in x) intersected with the bounds.
Bounds informed_bounding_box(const SamplerCase& c, double c_best) {
  if (!std::isfinite(c_best)) return c.bounds;
  const int d = c.bounds.dim();
  const VectorX axis = c.whitening * (c.goal - c.start);
  const double c_min = axis.norm();
  const VectorX a = axis / c_min;
  const double r1 = c_best / 2.0, r2 = std::sqrt(c_best * c_best - c_min * c_min) / 2.0;
  const MatrixX q = r2 * r2 * MatrixX::Identity(d, d) + (r1 * r1 - r2 * r2) * a * a.transpose();
  const MatrixX w_inv = c.whitening.inverse();
  const MatrixX qx = w_inv * q * w_inv.transpose();
  const VectorX centre = 0.5 * (c.start + c.goal);
  Bounds box{VectorX(d), VectorX(d)};
  for (int i = 0; i < d; ++i) {
    const double half = std::sqrt(qx(i, i)) * (1.0 + 1e-9);
    box.lower[i] = std::max(c.bounds.lower[i], centre[i] - half);
    box.upper[i] = std::min(c.bounds.upper[i], centre[i] + half);
  }
  return box;
}

InformedSampler make_sampler(const SamplerCase& c) {
  InformedSampler sampler(c.bounds, c.start, c.goal);
  sampler.set_whitening(c.whitening);
  return sampler;
}

TEST(InformedSampler, MinimumCostMeasuresAndDistances) {
  for (const auto& c : cases_3d()) {
    const InformedSampler sampler = make_sampler(c);
    EXPECT_NEAR(sampler.minimum_cost(), (c.whitening * (c.goal - c.start)).norm(), 1e-14) << c.name;
    EXPECT_NEAR(sampler.bounds_measure(), c.bounds.volume() * std::abs(c.whitening.determinant()), 1e-14) << c.name;
    const double c_best = 1.3 * sampler.minimum_cost();
    EXPECT_NEAR(sampler.hyperspheroid_measure(c_best), prolate_hyperspheroid_volume(3, c_best, sampler.minimum_cost()),
                1e-14);
    EXPECT_DOUBLE_EQ(sampler.informed_measure(c_best),
                     std::min(sampler.hyperspheroid_measure(c_best), sampler.bounds_measure()));
    EXPECT_DOUBLE_EQ(sampler.informed_measure(kInf), sampler.bounds_measure());
    const double a[3] = {0.3, -1.0, 2.0}, b[3] = {1.0, 0.5, -0.5};
    const VectorX diff = vec({a[0] - b[0], a[1] - b[1], a[2] - b[2]});
    EXPECT_NEAR(sampler.whitened_distance(a, b), (c.whitening * diff).norm(), 1e-14) << c.name;
    EXPECT_TRUE(sampler.in_informed_set(c.start.data(), sampler.minimum_cost() * (1 + 1e-12)));
    EXPECT_TRUE(sampler.in_informed_set(a, kInf));
  }
  // The identity whitening is the default.
  const auto c = cases_3d()[0];
  const InformedSampler plain(c.bounds, c.start, c.goal);
  EXPECT_TRUE(plain.whitening().isApprox(MatrixX::Identity(3, 3)));
}

TEST(InformedSampler, InformedSetMeasureMatchesMonteCarloInOriginalCoordinates) {
  // The x-space volume of the informed set times |det W| is the whitened hyperspheroid measure.
  for (auto c : cases_3d()) {
    c.bounds = Bounds{vec({-10.0, -10.0, -10.0}), vec({10.0, 10.0, 10.0})};  // contains the set
    const InformedSampler sampler = make_sampler(c);
    const double c_best = 1.4 * sampler.minimum_cost();
    const Bounds box = informed_bounding_box(c, c_best);
    RandomStream rng(8, StreamId::kTesting);
    const int n = 100000;
    int inside = 0;
    double x[3];
    for (int s = 0; s < n; ++s) {
      for (int i = 0; i < 3; ++i) x[i] = rng.uniform(box.lower[i], box.upper[i]);
      inside += in_informed(c, x, c_best, 0.0);
    }
    const double p = static_cast<double>(inside) / n;
    const double volume = box.volume() * p * std::abs(c.whitening.determinant());
    const double se = box.volume() * std::sqrt(p * (1 - p) / n) * std::abs(c.whitening.determinant());
    EXPECT_NEAR(sampler.hyperspheroid_measure(c_best), volume, 5.0 * se) << c.name;
  }
}

TEST(InformedSampler, EverySampleLiesInInformedSetAndBounds) {
  for (const auto& c : cases_3d()) {
    const InformedSampler sampler = make_sampler(c);
    const double c_min = sampler.minimum_cost();
    RandomStream rng(101, StreamId::kPlannerSampling);
    for (double ratio : {1.0001, 1.05, 1.3, 2.0, 6.0}) {
      const double c_best = ratio * c_min;
      double x[3];
      for (int s = 0; s < 5000; ++s) {
        ASSERT_TRUE(sampler.sample(rng, c_best, x)) << c.name << " ratio " << ratio;
        ASSERT_TRUE(c.bounds.contains(x)) << c.name << " ratio " << ratio;
        ASSERT_TRUE(in_informed(c, x, c_best, 1e-12)) << c.name << " ratio " << ratio;
        ASSERT_TRUE(sampler.in_informed_set(x, c_best * (1 + 1e-12))) << c.name;
      }
    }
    for (int s = 0; s < 2000; ++s) {
      double x[3];
      ASSERT_TRUE(sampler.sample(rng, kInf, x));
      ASSERT_TRUE(c.bounds.contains(x));
    }
  }
}

TEST(InformedSampler, SamplingIsDeterministicForASeed) {
  for (const auto& c : cases_3d()) {
    const InformedSampler sampler = make_sampler(c);
    const double c_best = 1.3 * sampler.minimum_cost();
    RandomStream r1(42, StreamId::kPlannerSampling), r2(42, StreamId::kPlannerSampling), r3(43, StreamId::kPlannerSampling);
    const InformedSampler copy = make_sampler(c);
    bool any_difference = false;
    for (int s = 0; s < 500; ++s) {
      double a[3], b[3], e[3];
      const double cost = s % 3 == 0 ? kInf : c_best;
      ASSERT_TRUE(sampler.sample(r1, cost, a));
      ASSERT_TRUE(copy.sample(r2, cost, b));
      ASSERT_TRUE(sampler.sample(r3, cost, e));
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(a[i], b[i]) << c.name << " sample " << s;
        any_difference |= a[i] != e[i];
      }
    }
    EXPECT_TRUE(any_difference) << "a different seed should give different samples";
  }
}

TEST(InformedSampler, ReturnsFalseWhenTheInformedSetMissesTheBounds) {
  // Start and goal outside the box: the informed set for a tight c_best lies outside the
  // bounds, and no sample may be clipped into them.
  const Bounds b{vec({0.0, 0.0}), vec({1.0, 1.0})};
  InformedSampler sampler(b, vec({2.0, 2.0}), vec({3.0, 2.0}));
  RandomStream rng(3, StreamId::kTesting);
  double x[2];
  EXPECT_FALSE(sampler.sample(rng, 1.2, x, 2000));
  // A generous c_best does reach the box.
  EXPECT_TRUE(sampler.sample(rng, 4.0, x, 100000));
  EXPECT_TRUE(b.contains(x));
  EXPECT_LE(std::hypot(x[0] - 2.0, x[1] - 2.0) + std::hypot(x[0] - 3.0, x[1] - 2.0), 4.0 * (1 + 1e-12));
}

// c_best below the minimum cost: the informed set is empty, so sample() must report failure (or
// at least return only points of the set).
// BUG (core/search/sampler.cpp, sample_hyperspheroid): the degenerate hyperspheroid (conjugate radius
// clamped to 0) is sampled on the focal segment and accepted whenever the point is in the
// bounds, so sample() returns true with points that in_informed_set() rejects. This is reachable
// from RIT*: with a spatially varying metric c_min = sqrt(D^T G_bar D) = sqrt(mean_k q_k) exceeds
// the cost of the straight start-goal edge ~ mean sqrt(q) (Jensen). Below, G = I (1 + 5 |x - c|^2)
// with c the segment's midpoint: G_bar over the 10 points of Sec. IV-A gives c_min = 1.22852,
// while the straight edge costs 1.18041; once that edge is the solution, every later "informed"
// sample lies on the start-goal line.
TEST(InformedSampler, NoSampleOutsideAnEmptyInformedSet) {
  const Bounds b{vec({0.0, 0.0}), vec({1.0, 1.0})};
  const VectorX start = vec({0.0, 0.5}), goal = vec({1.0, 0.5});
  // G_bar = mean of G at 10 evenly spaced points of the segment, endpoints included.
  double mean_factor = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double t = k / 9.0;
    mean_factor += (1.0 + 5.0 * (t - 0.5) * (t - 0.5)) / 10.0;
  }
  InformedSampler sampler(b, start, goal);
  sampler.set_whitening(std::sqrt(mean_factor) * MatrixX::Identity(2, 2));
  EXPECT_NEAR(sampler.minimum_cost(), 1.2285191326386655, 1e-12);
  // The straight edge's cost, int_0^1 sqrt(1 + 5 (t - 1/2)^2) dt, by the midpoint rule.
  double c_best = 0.0;
  for (int k = 0; k < 20000; ++k) c_best += std::sqrt(1.0 + 5.0 * ((k + 0.5) / 20000.0 - 0.5) * ((k + 0.5) / 20000.0 - 0.5)) / 20000.0;
  ASSERT_NEAR(c_best, 1.1804089, 1e-6);
  ASSERT_LT(c_best, sampler.minimum_cost());
  RandomStream rng(4, StreamId::kTesting);
  double x[2];
  int returned = 0;
  for (int s = 0; s < 100; ++s) {
    if (!sampler.sample(rng, c_best, x, 100)) continue;
    ++returned;
    EXPECT_TRUE(sampler.in_informed_set(x, c_best)) << "sample (" << x[0] << ", " << x[1] << ") from an empty set";
  }
  EXPECT_EQ(returned, 0) << "sample() reported success on an empty informed set";
}

// Two-sample chi-square of sampler draws against an independent uniform Monte Carlo reference,
// over a grid of cells covering the bounding box of the informed set (intersected with the
// bounds). Cells expecting few samples are pooled into one bucket.
struct ChiSquare {
  double statistic = 0.0;
  int dof = 0;
  double critical = 0.0;
};

ChiSquare uniformity_statistic(const SamplerCase& c, double c_best, int cells_per_axis, int n_samples,
                               int n_reference, std::uint64_t seed, bool biased) {
  const int d = c.bounds.dim();
  const InformedSampler sampler = make_sampler(c);
  const Bounds region = informed_bounding_box(c, c_best);
  int cell_count = 1;
  for (int i = 0; i < d; ++i) cell_count *= cells_per_axis;
  auto cell_of = [&](const double* x) {
    int index = 0;
    for (int i = 0; i < d; ++i) {
      const double u = (x[i] - region.lower[i]) / (region.upper[i] - region.lower[i]);
      const int k = std::clamp(static_cast<int>(std::floor(u * cells_per_axis)), 0, cells_per_axis - 1);
      index = index * cells_per_axis + k;
    }
    return index;
  };
  std::vector<double> observed(static_cast<std::size_t>(cell_count), 0.0), reference(observed);
  std::array<double, 8> x{};
  RandomStream rng(seed, StreamId::kPlannerSampling);
  RandomStream thinning(seed, StreamId::kTesting);
  const double split = 0.5 * (region.lower[0] + region.upper[0]);
  for (int s = 0; s < n_samples;) {
    EXPECT_TRUE(sampler.sample(rng, c_best, x.data()));
    for (int i = 0; i < d; ++i) {
      EXPECT_GE(x[static_cast<std::size_t>(i)], region.lower[i]);
      EXPECT_LE(x[static_cast<std::size_t>(i)], region.upper[i]);
    }
    // The negative control: a 20% density deficit on one half of the region.
    if (biased && x[0] < split && thinning.uniform01() < 0.2) continue;
    observed[static_cast<std::size_t>(cell_of(x.data()))] += 1.0;
    ++s;
  }
  RandomStream mc(seed + 1000, StreamId::kTesting);
  double reference_total = 0.0;
  for (int s = 0; s < n_reference; ++s) {
    for (int i = 0; i < d; ++i) x[static_cast<std::size_t>(i)] = mc.uniform(region.lower[i], region.upper[i]);
    if (!c.bounds.contains(x.data()) || !in_informed(c, x.data(), c_best, 0.0)) continue;
    reference[static_cast<std::size_t>(cell_of(x.data()))] += 1.0;
    reference_total += 1.0;
  }
  // Buckets: cells whose reference count promises >= 10 expected samples, plus one pool.
  const double scale_to_samples = n_samples / reference_total;
  std::vector<std::pair<double, double>> buckets;
  std::pair<double, double> pool{0.0, 0.0};
  for (int k = 0; k < cell_count; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (reference[kk] * scale_to_samples >= 10.0) buckets.emplace_back(observed[kk], reference[kk]);
    else pool = {pool.first + observed[kk], pool.second + reference[kk]};
  }
  if (pool.first + pool.second > 0.0) buckets.push_back(pool);
  const double k1 = std::sqrt(reference_total / n_samples), k2 = std::sqrt(n_samples / reference_total);
  ChiSquare result;
  for (const auto& [o, e] : buckets) {
    if (o + e == 0.0) continue;
    result.statistic += (k1 * o - k2 * e) * (k1 * o - k2 * e) / (o + e);
    ++result.dof;
  }
  result.dof -= 1;
  result.critical = chi_square_critical_p001(result.dof);
  return result;
}

TEST(InformedSampler, UniformOnTheInformedSetByChiSquare) {
  std::uint64_t seed = 500;
  for (const auto& c : cases_3d()) {
    const InformedSampler sampler = make_sampler(c);
    const double c_min = sampler.minimum_cost();
    // Direct hyperspheroid sampling (cut by the bounds) and box-first rejection.
    const double direct = 1.1 * c_min, box_first = 2.5 * c_min;
    ASSERT_LT(sampler.hyperspheroid_measure(direct), sampler.bounds_measure()) << c.name;
    ASSERT_GE(sampler.hyperspheroid_measure(box_first), sampler.bounds_measure()) << c.name;
    for (double c_best : {direct, box_first, kInf}) {
      const ChiSquare chi = uniformity_statistic(c, c_best, 4, 50000, 200000, ++seed, false);
      EXPECT_GE(chi.dof, 20) << c.name;
      EXPECT_LT(chi.statistic, chi.critical) << c.name << " c_best=" << c_best << " dof=" << chi.dof;
    }
  }
}

TEST(InformedSampler, UniformIn2DByChiSquare) {
  const SamplerCase c{"2-D", Bounds{vec({0.0, 0.0}), vec({2.0, 1.0})}, vec({0.2, 0.3}), vec({1.8, 0.6}),
                      MatrixX::Identity(2, 2)};
  const double c_min = make_sampler(c).minimum_cost();
  std::uint64_t seed = 900;
  for (double ratio : {1.02, 1.1, 1.5}) {
    const ChiSquare chi = uniformity_statistic(c, ratio * c_min, 8, 50000, 200000, ++seed, false);
    EXPECT_GE(chi.dof, 20);
    EXPECT_LT(chi.statistic, chi.critical) << "ratio " << ratio << " dof=" << chi.dof;
  }
}

TEST(InformedSampler, ChiSquareTestDetectsANonUniformSampler) {
  // The negative control: the same machinery must flag a sampler whose density is 20% low on
  // half of the region; otherwise the uniformity tests above could not fail.
  const auto c = cases_3d()[2];
  const double c_min = make_sampler(c).minimum_cost();
  const ChiSquare chi = uniformity_statistic(c, 1.3 * c_min, 4, 30000, 120000, 77, true);
  EXPECT_GT(chi.statistic, chi.critical) << "dof=" << chi.dof;
}

}  // namespace
}  // namespace ritstar
