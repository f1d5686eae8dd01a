// The admissible informed set (core/search/admissible_set.hpp): randomised containment of the
// true Riemannian informed set, found by Monte Carlo with relaxed geodesics, on a field of each
// kind the bound distinguishes (conformal, diagonal with entry bounds, general), and the paper's
// set unchanged where it is already exact (a constant metric).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/model/metric_fields.hpp"
#include "core/model/rng.hpp"
#include "core/search/admissible_set.hpp"
#include "core/search/planning_support.hpp"
#include "experiments/app/volume_mismatch.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar {
namespace {

struct Scene {
  Bounds bounds;
  VectorX start, goal;
};

Scene unit_scene(int d) {
  Scene s;
  s.bounds = Bounds{VectorX::Zero(d), VectorX::Ones(d)};
  s.start = VectorX::Constant(d, 0.2);
  s.goal = VectorX::Constant(d, 0.8);
  s.start[0] = 0.1;  // not on the diagonal, so the segment's mean metric differs from the centre's
  return s;
}

// ||W (x - x_s)|| + ||W (x - x_g)||: the whitened set is { f <= c' }.
double whitened_sum(const MatrixX& w, const Scene& s, const VectorX& x) {
  return (w * (x - s.start)).norm() + (w * (x - s.goal)).norm();
}

struct Containment {
  int informed = 0;       // Monte Carlo points certainly in I_R(c) (relaxed geodesics bound d_R above)
  int outside_paper = 0;  // of those, outside the paper's E(c)
  int outside_bound = 0;  // of those, outside E(sampled_cost(c)): must be none
};

// c = factor * (relaxed d_R(x_s, x_g)), the cost of a path that exists. A relaxed polyline's length
// bounds d_R from above, so a point whose relaxed sum is below c lies in I_R(c) for sure.
Containment measure(const MetricField& metric, const Scene& s, double factor, int draws) {
  const MatrixX w =
      mean_metric_whitening(Problem{"t", s.bounds, s.start, s.goal, &metric, nullptr, nullptr}, nullptr, 10);
  const AdmissibleInformedBound bound(metric, s.bounds, s.start, s.goal, w);
  const GeodesicSolver geodesics(metric, 8, 4);
  const double c = factor * geodesics.distance(s.start.data(), s.goal.data());
  const double c_sampled = bound.sampled_cost(c);
  EXPECT_GE(c_sampled, c);
  RandomStream rng(60, StreamId::kTesting);
  const int d = metric.dim();
  Containment out;
  VectorX x(d);
  for (int k = 0; k < draws; ++k) {
    for (int i = 0; i < d; ++i) x[i] = s.bounds.lower[i] + rng.uniform01() * (s.bounds.upper[i] - s.bounds.lower[i]);
    const double f = whitened_sum(w, s, x);
    const double sum = geodesics.distance(s.start.data(), x.data()) + geodesics.distance(x.data(), s.goal.data());
    if (!(sum < c)) continue;
    ++out.informed;
    out.outside_paper += f > c;
    out.outside_bound += f > c_sampled;
  }
  return out;
}

TEST(AdmissibleInformedBound, ConstantMetricKeepsThePapersSet) {
  MatrixX g(3, 3);
  g << 1, 0.2, 0, 0.2, 3, 0.1, 0, 0.1, 6;
  const ConstantMetric metric(g);
  const Scene s = unit_scene(3);
  const MatrixX w = Eigen::LLT<MatrixX>(g).matrixL().transpose();
  const AdmissibleInformedBound bound(metric, s.bounds, s.start, s.goal, w);
  EXPECT_TRUE(bound.exact());
  EXPECT_EQ(bound.sampled_cost(1.7), 1.7);
  // A whitening that is not G's own (BIT*'s sqrt(lambda_min) I of an anisotropic G) is not exact:
  // mu = 1 there too (lambda_min(G) / lambda_min), but the general path must still be valid.
  const double lambda_min = Eigen::SelfAdjointEigenSolver<MatrixX>(g).eigenvalues()(0);
  const AdmissibleInformedBound euclidean(metric, s.bounds, s.start, s.goal,
                                          std::sqrt(lambda_min) * MatrixX::Identity(3, 3));
  EXPECT_NEAR(euclidean.sampled_cost(1.7), 1.7, 1.7 * 1e-5);
  EXPECT_GE(euclidean.sampled_cost(1.7), 1.7 * (1.0 - 1e-12));
}

// varying_3d's field (Sec. IV-A): G = diag(1, 3, 6) (1 + beta ||x - x_c||^2), conformal. At beta = 2
// the paper's set misses part of I_R (experiments/configs/volume_mismatch.yaml); the bound's set
// must miss none, and the test must be able to see a miss (the paper's set does).
TEST(AdmissibleInformedBound, ContainsTheInformedSetOfAConformalField) {
  const Scene s = unit_scene(3);
  const RadialConformalMetric metric(VectorX(Eigen::Vector3d(1, 3, 6)).asDiagonal(), VectorX::Constant(3, 0.5), 2.0);
  const Containment c = measure(metric, s, 1.1, 2500);
  EXPECT_GT(c.informed, 100);
  EXPECT_GT(c.outside_paper, 0) << "the Monte Carlo test could not see the paper set's miss";
  EXPECT_EQ(c.outside_bound, 0) << "of " << c.informed;
}

// A diagonal field with entry bounds (the manipulators' kind: diag(M(q))).
TEST(AdmissibleInformedBound, ContainsTheInformedSetOfADiagonalField) {
  const Scene s = unit_scene(3);
  const test_support::TriangularSupportMetric metric(Eigen::Vector3d(1, 3, 6), Eigen::Vector3d(4, 2, 3),
                                                     VectorX::Constant(3, 0.5), false);
  const Containment c = measure(metric, s, 1.1, 1500);
  EXPECT_GT(c.informed, 100);
  EXPECT_EQ(c.outside_bound, 0) << "of " << c.informed;
}

// A general field: eigenvalue bounds only.
TEST(AdmissibleInformedBound, ContainsTheInformedSetOfAGeneralField) {
  const Scene s = unit_scene(2);
  MatrixX g0(2, 2);
  g0 << 2, 0.5, 0.5, 1;
  const test_support::AxisQuadraticMetric metric(g0, Eigen::Vector2d(6, 3), VectorX::Constant(2, 0.5));
  const Containment c = measure(metric, s, 1.15, 2000);
  EXPECT_GT(c.informed, 100);
  EXPECT_EQ(c.outside_bound, 0) << "of " << c.informed;
}

// The iteration only tightens: the factor does not grow as c falls, and near the optimum it is
// well below the bounds' one when G is smallest far from the start-goal segment (here towards
// the far corner of a large workspace, which no improving path reaches). For varying_3d's field,
// smallest at the centre that every one of the sets contains, the iteration cannot help.
TEST(AdmissibleInformedBound, IterationTightensTheBoxFactor) {
  Scene s;
  s.bounds = Bounds{VectorX::Zero(2), VectorX::Constant(2, 4.0)};
  s.start = Eigen::Vector2d(0.5, 0.5);
  s.goal = Eigen::Vector2d(1.5, 0.5);
  const RadialConformalMetric metric(MatrixX::Identity(2, 2), Eigen::Vector2d(5.0, 5.0), 2.0);
  const MatrixX w =
      mean_metric_whitening(Problem{"t", s.bounds, s.start, s.goal, &metric, nullptr, nullptr}, nullptr, 10);
  const AdmissibleInformedBound bound(metric, s.bounds, s.start, s.goal, w);
  const double c_min = whitened_sum(w, s, s.start);
  double previous_ratio = bound.box_factor() * (1.0 + AdmissibleInformedBound::kQuadratureSlack);
  for (const double factor : {3.0, 2.0, 1.5, 1.2, 1.05}) {
    const double ratio = bound.sampled_cost(factor * c_min) / (factor * c_min);
    EXPECT_LE(ratio, previous_ratio * (1.0 + 1e-12)) << factor;
    EXPECT_GE(ratio, 1.0);
    previous_ratio = ratio;
  }
  EXPECT_LT(previous_ratio, 0.5 * bound.box_factor()) << "box factor " << bound.box_factor();
  const Containment c = measure(metric, s, 1.1, 2000);
  EXPECT_GT(c.informed, 10);
  EXPECT_EQ(c.outside_bound, 0) << "of " << c.informed;
}

}  // namespace
}  // namespace ritstar
