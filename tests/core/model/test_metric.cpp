// The MetricField interface (core/model/metric.hpp): the pointwise SPD check.
#include <gtest/gtest.h>

#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar {
namespace {

using test_support::PolynomialSquareMetric;

TEST(MetricField, IsSpdAtDetectsADegeneratePoint) {
  // G = (1 + (a . x)^3)^2 I vanishes where a . x = -1.
  const PolynomialSquareMetric metric(MatrixX::Identity(2, 2), VectorX::Ones(2), 3);
  const double good[2] = {0.2, 0.3}, bad[2] = {-0.5, -0.5};
  EXPECT_TRUE(is_spd_at(metric, good));
  EXPECT_FALSE(is_spd_at(metric, bad));
}

}  // namespace
}  // namespace ritstar
