#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl_adapter/rit_star.hpp>
#include <cmath>
#include <iostream>
namespace ob = ompl::base;
int main() {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  ompl::geometric::SimpleSetup setup(space);
  setup.setStateValidityChecker([](const ob::State* state) {  // a disc of radius 0.2 in the middle
    const double* q = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return std::hypot(q[0] - 0.5, q[1] - 0.5) > 0.2;
  });
  ob::ScopedState<> start(space), goal(space);
  start = std::vector<double>{0.1, 0.1};
  goal = std::vector<double>{0.9, 0.9};
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<ritstar::ompl::RITstar>(setup.getSpaceInformation());
  planner->params().setParam("max_batches", "20");  // any `ritstar list` key; by default it plans until the time is up
  setup.setPlanner(planner);
  if (setup.solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  std::cout << "RIT* cost " << setup.getSolutionPath().cost(setup.getOptimizationObjective()).value() << "\n";
}
