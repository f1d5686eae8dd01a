// Unit tests of the prolate-hyperspheroid transform of informed sampling (kernels/hyperspheroid.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "kernels/hyperspheroid.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using test_support::TestRandom;

// ----------------------------------------------------------------------------------------------
// Prolate hyperspheroid transform
// ----------------------------------------------------------------------------------------------

TEST(HyperspheroidTransform, MatchesEigen) {
  TestRandom rng(41);
  for (int d = 1; d <= 7; ++d) {
    const std::size_t n = 13;
    Eigen::MatrixXd rotation(d, d);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) rotation(i, j) = rng.uniform(-1.0, 1.0);
    Eigen::VectorXd radii(d), centre(d);
    for (int i = 0; i < d; ++i) {
      radii[i] = rng.uniform(0.1, 3.0);
      centre[i] = rng.uniform(-2.0, 2.0);
    }
    Eigen::MatrixXd ball(d, static_cast<Eigen::Index>(n));  // column p is point p
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i) ball(i, static_cast<Eigen::Index>(p)) = rng.uniform(-1.0, 1.0);
    const Eigen::MatrixXd expected = (rotation * radii.asDiagonal() * ball).colwise() + centre;

    std::vector<double> rot_rm(static_cast<std::size_t>(d * d)), ball_rm(n * static_cast<std::size_t>(d)),
        out(n * static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) rot_rm[static_cast<std::size_t>(i * d + j)] = rotation(i, j);
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i) ball_rm[p * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)] = ball(i, static_cast<Eigen::Index>(p));
    kernels::prolate_hyperspheroid_transform(ball_rm.data(), n, d, rot_rm.data(), radii.data(), centre.data(),
                                             out.data());
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i)
        EXPECT_NEAR(out[p * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)], expected(i, static_cast<Eigen::Index>(p)), 1e-13)
            << "d=" << d << " point " << p << " coord " << i;
  }
}

}  // namespace
}  // namespace ritstar
