#include "ompl_adapter/riemannian_objective.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <string>
#include <utility>

namespace ritstar {
namespace ompl {
namespace {

namespace ob = ::ompl::base;

const double* coords(const ob::State* s) noexcept {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// A user's G(q) as a metric field, with the eigenvalue bounds the user vouches for on every box.
class FunctionMetric final : public MetricField {
 public:
  FunctionMetric(int dim, MetricFunction metric, double lambda_min, double lambda_max)
      : MetricField(dim), metric_(std::move(metric)), bounds_{lambda_min, lambda_max} {}

  void evaluate(const double* x, double* out) const noexcept override { metric_(x, out); }
  EigenBounds eigen_bounds(const double*, const double*) const override { return bounds_; }
  std::string describe() const override {
    return "user G(q) with eigenvalues in [" + std::to_string(bounds_.lower) + ", " + std::to_string(bounds_.upper) +
           "]";
  }

 private:
  MetricFunction metric_;
  EigenBounds bounds_;
};

const ob::RealVectorStateSpace& real_vector_space(const ob::SpaceInformationPtr& si) {
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
  if (space == nullptr)
    throw ::ompl::Exception("ritstar::ompl::RiemannianObjective",
                            "the state space must be a RealVectorStateSpace, got " + si->getStateSpace()->getName());
  return *space;
}

}  // namespace

RiemannianObjective::RiemannianObjective(const ob::SpaceInformationPtr& si, std::shared_ptr<const MetricField> metric,
                                         const PathCostSettings& cost)
    : ob::OptimizationObjective(si), metric_(std::move(metric)), cost_settings_(cost) {
  configure();
}

RiemannianObjective::RiemannianObjective(const ob::SpaceInformationPtr& si, int dim, MetricFunction metric,
                                         double lambda_min, double lambda_max, const PathCostSettings& cost)
    : ob::OptimizationObjective(si), cost_settings_(cost) {
  if (!(lambda_min > 0.0 && lambda_min <= lambda_max && std::isfinite(lambda_max)))
    throw ::ompl::Exception("ritstar::ompl::RiemannianObjective",
                            "eigenvalue bounds must satisfy 0 < lambda_min <= lambda_max < inf");
  metric_ = std::make_shared<FunctionMetric>(dim, std::move(metric), lambda_min, lambda_max);
  configure();
}

RiemannianObjective::~RiemannianObjective() = default;

void RiemannianObjective::configure() {
  description_ = "Riemannian path length, eq. (1)";
  const ob::RealVectorStateSpace& space = real_vector_space(si_);
  if (metric_ == nullptr || metric_->dim() != static_cast<int>(space.getDimension()))
    throw ::ompl::Exception("ritstar::ompl::RiemannianObjective", "the metric's dimension must be the state space's (" +
                                                                      std::to_string(space.getDimension()) + ")");
  const auto& bounds = space.getBounds();
  const EigenBounds eigen = metric_->eigen_bounds(bounds.low.data(), bounds.high.data());
  heuristic_scale_ = std::sqrt(eigen.lower);
  cost_ = std::make_unique<PathCost>(*metric_, cost_settings_);
}

ob::Cost RiemannianObjective::stateCost(const ob::State*) const {
  return identityCost();
}

ob::Cost RiemannianObjective::motionCost(const ob::State* a, const ob::State* b) const {
  return ob::Cost(cost_->segment(coords(a), coords(b)));
}

ob::Cost RiemannianObjective::motionCostHeuristic(const ob::State* a, const ob::State* b) const {
  const double* u = coords(a);
  const double* v = coords(b);
  double sum = 0.0;
  for (int i = 0; i < metric_->dim(); ++i) sum += (u[i] - v[i]) * (u[i] - v[i]);
  return ob::Cost(heuristic_scale_ * std::sqrt(sum));
}

}  // namespace ompl
}  // namespace ritstar
