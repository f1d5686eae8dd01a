#pragma once
// ritstar::ompl::RiemannianObjective: the path cost of eq. (1), the integral of sqrt(q'^T G(q) q')
// along the path, as an OMPL optimisation objective, for RIT* (ompl_adapter/rit_star.hpp) and for
// any other OMPL planner. The metric G(q) is one of our metric fields (core/model/metric_fields.hpp,
// the manipulators' inertia metric, ...) or a user callback. A public header of the installed
// package: C++17.
#include <ompl/base/OptimizationObjective.h>

#include <functional>
#include <memory>

#include "core/evaluation/path_cost.hpp"
#include "core/model/metric.hpp"

namespace ritstar {
namespace ompl {

// G(q) for a configuration q (dim values), written row-major into g (dim x dim). It must be
// symmetric positive definite, and safe to call from several threads at once when RIT* runs with
// threads > 1.
using MetricFunction = std::function<void(const double* q, double* g)>;

class RiemannianObjective : public ::ompl::base::OptimizationObjective {
 public:
  // Under one of our metric fields (of the state space's dimension). The state space must be a
  // RealVectorStateSpace (its bounds bound the heuristic's eigenvalue).
  RiemannianObjective(const ::ompl::base::SpaceInformationPtr& si, std::shared_ptr<const MetricField> metric,
                      const PathCostSettings& cost = {});
  // Under a user's G(q), with eigenvalue bounds that hold everywhere in the state space's bounds:
  // lambda_min <= every eigenvalue of G(q) <= lambda_max, 0 < lambda_min <= lambda_max. RIT*'s
  // cascade (Sec. IV-C) and heuristic (Remark 1) rely on them: bounds that do not hold can discard
  // edges that would have improved the path.
  RiemannianObjective(const ::ompl::base::SpaceInformationPtr& si, int dim, MetricFunction metric, double lambda_min,
                      double lambda_max, const PathCostSettings& cost = {});
  ~RiemannianObjective() override;

  // The path cost is the motions' costs added (no state cost).
  ::ompl::base::Cost stateCost(const ::ompl::base::State* state) const override;
  // Eq. (1) along the straight motion a-b by composite Gauss-Legendre quadrature (PathCostSettings:
  // GL order and pieces per motion; exact for a constant G), the same rule as RIT*'s reported
  // costs, so an OMPL path's cost(objective) is the cost `ritstar plan` reports.
  ::ompl::base::Cost motionCost(const ::ompl::base::State* a, const ::ompl::base::State* b) const override;
  // sqrt(lambda_min) ||a - b||, a lower bound of the motion cost (Remark 1).
  ::ompl::base::Cost motionCostHeuristic(const ::ompl::base::State* a, const ::ompl::base::State* b) const override;

  const MetricField& metric() const noexcept { return *metric_; }
  std::shared_ptr<const MetricField> shared_metric() const noexcept { return metric_; }
  const PathCostSettings& cost_settings() const noexcept { return cost_settings_; }

 private:
  void configure();

  std::shared_ptr<const MetricField> metric_;
  PathCostSettings cost_settings_;
  std::unique_ptr<PathCost> cost_;
  double heuristic_scale_ = 1.0;  // sqrt(lambda_min) over the state space's bounds
};

}  // namespace ompl
}  // namespace ritstar
