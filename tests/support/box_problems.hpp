#pragma once
// Hand-built point-robot problems for the planner tests: a box of bounds, rectangles extruded
// into prisms (so the same scene serves 2-D and 3-D), and a constant or radial metric. The
// problem owns its metric and checker, so a test can hold it in one unique_ptr.
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/types.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/mesh.hpp"
#include "core/model/metric_fields.hpp"
#include "geometry/point_robot.hpp"

namespace ritstar::test_support {

// An axis-aligned rectangle in the first two coordinates, extruded over z in [-1, 1].
struct Rect {
  double x0, y0, x1, y1;
};

struct BoxProblem {
  std::unique_ptr<MetricField> metric;
  std::unique_ptr<PointRobotChecker> checker;
  Problem problem;
  std::vector<Rect> rects;
};

// A vector from its entries, for writing bounds, starts and goals inline.
inline VectorX vec(std::initializer_list<double> values) {
  VectorX v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// beta > 0: G(x) = g (1 + beta ||x - c||^2) about the centre c of the bounds (Sec. IV-A);
// otherwise the constant g. Throws what validate_problem throws for a bad problem.
inline std::unique_ptr<BoxProblem> make_box_problem(const VectorX& lower, const VectorX& upper, const VectorX& start,
                                                    const VectorX& goal, const MatrixX& g, std::vector<Rect> rects,
                                                    double beta = 0.0, const std::string& name = "test") {
  auto p = std::make_unique<BoxProblem>();
  const int d = static_cast<int>(lower.size());
  if (beta > 0.0) {
    p->metric = std::make_unique<RadialConformalMetric>(g, 0.5 * (lower + upper), beta);
  } else {
    p->metric = std::make_unique<ConstantMetric>(g);
  }
  auto scene = std::make_unique<EmbreeScene>();
  for (const auto& r : rects) scene->add_mesh(make_box({r.x0, r.y0, -1.0}, {r.x1, r.y1, 1.0}));
  scene->commit();
  p->problem.name = name;
  p->problem.bounds = Bounds{lower, upper};
  p->problem.start = start;
  p->problem.goal = goal;
  p->checker = std::make_unique<PointRobotChecker>(d, p->problem.bounds, std::move(scene));
  p->problem.metric = p->metric.get();
  p->problem.validity = p->checker.get();
  p->rects = std::move(rects);
  validate_problem(p->problem, name + " problem");
  return p;
}

}  // namespace ritstar::test_support
