#include "core/planners/planner.hpp"

#include <utility>

namespace ritstar {
namespace {

class FunctionPlanner final : public Planner {
 public:
  FunctionPlanner(std::string name, PlannerSettings settings, SolveFunction solve)
      : name_(std::move(name)), settings_(std::move(settings)), solve_(solve) {}
  std::string name() const override { return name_; }
  PlanResult solve(const Problem& problem, std::uint64_t seed, const ImprovementCallback& on_improvement) override {
    return solve_(problem, settings_, seed, on_improvement);
  }

 private:
  std::string name_;
  PlannerSettings settings_;
  SolveFunction solve_;
};

}  // namespace

std::unique_ptr<Planner> make_function_planner(std::string name, PlannerSettings settings, SolveFunction solve) {
  return std::make_unique<FunctionPlanner>(std::move(name), std::move(settings), solve);
}

}  // namespace ritstar
