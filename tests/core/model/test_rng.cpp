// Unit tests of the seeded random streams (core/model/rng.hpp): reproducibility, independence of
// streams and seeds, and the moments of the uniform, integer and normal draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/model/rng.hpp"
#include "tests/support/statistics.hpp"

namespace ritstar {
namespace {

using test_support::chi_square_critical_p001;

// ----------------------------------------------------------------------------------------------
// RandomStream
// ----------------------------------------------------------------------------------------------

TEST(RandomStream, SameSeedAndStreamGiveSameSequence) {
  RandomStream a(12345, 7), b(12345, 7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64()) << "draw " << i;
  RandomStream c(99, StreamId::kPlannerSampling), d(99, static_cast<std::uint64_t>(StreamId::kPlannerSampling));
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(c.uniform01(), d.uniform01());
    ASSERT_EQ(c.normal(), d.normal());
    ASSERT_EQ(c.below(17), d.below(17));
  }
}

TEST(RandomStream, DifferentStreamsAndSeedsDiffer) {
  std::vector<std::vector<std::uint64_t>> sequences;
  for (std::uint64_t seed : {0ull, 1ull, 2ull}) {
    for (std::uint64_t stream : {0ull, 1ull, 2ull, 3ull}) {
      RandomStream r(seed, stream);
      std::vector<std::uint64_t> s;
      for (int i = 0; i < 8; ++i) s.push_back(r.next_u64());
      sequences.push_back(s);
    }
  }
  for (std::size_t i = 0; i < sequences.size(); ++i)
    for (std::size_t j = i + 1; j < sequences.size(); ++j) {
      // Not merely different sequences: no shared value at any position.
      for (std::size_t k = 0; k < 8; ++k) EXPECT_NE(sequences[i][k], sequences[j][k]) << i << " vs " << j;
    }
}

TEST(RandomStream, Uniform01InHalfOpenUnitIntervalWithRightMoments) {
  RandomStream r(2024, StreamId::kTesting);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0, lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
  // uniform(lo, hi) stays in [lo, hi).
  for (int i = 0; i < 10000; ++i) {
    const double x = r.uniform(-3.0, 5.0);
    ASSERT_GE(x, -3.0);
    ASSERT_LT(x, 5.0);
  }
}

TEST(RandomStream, BelowIsInRangeAndUniform) {
  RandomStream r(77, StreamId::kTesting);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(r.below(1), 0u);
  // Chi-square over 10 and over 7 buckets.
  for (std::uint64_t buckets : {std::uint64_t{10}, std::uint64_t{7}}) {
    const int n = 100000;
    std::vector<int> counts(buckets, 0);
    for (int i = 0; i < n; ++i) {
      const std::uint64_t k = r.below(buckets);
      ASSERT_LT(k, buckets);
      ++counts[k];
    }
    const double expected = static_cast<double>(n) / static_cast<double>(buckets);
    double chi2 = 0.0;
    for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, chi_square_critical_p001(static_cast<int>(buckets) - 1)) << buckets << " buckets";
  }
  // A modulus of 3 * 2^62: a quarter of all 64-bit values must be rejected. A plain r % n would
  // put twice the density on [0, n/3), giving mean 5n/12 and P(k < n/3) = 1/2 instead of n/2
  // and 1/3.
  const std::uint64_t big = std::uint64_t{3} << 62;
  double mean = 0.0;
  int low_third = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = r.below(big);
    ASSERT_LT(k, big);
    mean += static_cast<double>(k) / static_cast<double>(big) / n;
    low_third += k < (std::uint64_t{1} << 62);
  }
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(static_cast<double>(low_third) / n, 1.0 / 3.0, 5.0 * std::sqrt(2.0 / 9.0 / n));
}

TEST(RandomStream, NormalHasStandardMoments) {
  RandomStream r(31337, StreamId::kTesting);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int within_one = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
    within_one += std::abs(z) < 1.0;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum_4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  const double p = 0.682689492137;
  EXPECT_NEAR(static_cast<double>(within_one) / n, p, 5.0 * std::sqrt(p * (1 - p) / n));
}

}  // namespace
}  // namespace ritstar
