// RIT* as an OMPL planner (ompl_adapter/rit_star.hpp), driven through OMPL's API as an OMPL user
// drives it: the same path and cost as `ritstar plan` on the same scene and seed when our checker is
// the motion validator (CARM off), every setting a planner parameter, the termination condition
// honoured inside a batch, anytime solutions in the problem definition, clear() repeating a run, and
// the tree in getPlannerData().
#include <gtest/gtest.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/app/planners.hpp"
#include "experiments/scenes/environment.hpp"
#include "ompl_adapter/riemannian_objective.hpp"
#include "ompl_adapter/rit_star.hpp"
#include "tests/support/binary_runner.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

const double* coords(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// Our checker as OMPL's state validity checker and motion validator, in the settings' collision
// mode: RIT* through OMPL then sees exactly the answers our planner sees.
class OurValidity final : public ob::StateValidityChecker {
 public:
  OurValidity(ob::SpaceInformation* si, const ritstar::ValidityChecker& checker)
      : ob::StateValidityChecker(si), checker_(checker) {}
  bool isValid(const ob::State* state) const override { return checker_.is_state_valid(coords(state)); }

 private:
  const ritstar::ValidityChecker& checker_;
};

class OurMotions final : public ob::MotionValidator {
 public:
  OurMotions(ob::SpaceInformation* si, const ritstar::ValidityChecker& checker,
             const ritstar::MotionCheckSettings& settings)
      : ob::MotionValidator(si), checker_(checker), settings_(settings) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    std::vector<double> hit(static_cast<std::size_t>(checker_.dim()));
    return checker_.check_motion(coords(a), coords(b), settings_, hit.data()).valid;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    // CARM is off in the comparison, so the last valid state is never read: the start will do.
    si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const ritstar::ValidityChecker& checker_;
  ritstar::MotionCheckSettings settings_;
};

struct OmplScene {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
};

OmplScene ompl_scene(const ritstar::Problem& problem, const ritstar::MotionCheckSettings& motion) {
  const auto d = static_cast<unsigned int>(problem.dim());
  auto space = std::make_shared<ob::RealVectorStateSpace>(d);
  ob::RealVectorBounds bounds(d);
  for (unsigned int i = 0; i < d; ++i) {
    bounds.setLow(i, problem.bounds.lower[i]);
    bounds.setHigh(i, problem.bounds.upper[i]);
  }
  space->setBounds(bounds);
  OmplScene scene;
  scene.si = std::make_shared<ob::SpaceInformation>(space);
  scene.si->setStateValidityChecker(std::make_shared<OurValidity>(scene.si.get(), *problem.validity));
  scene.si->setMotionValidator(std::make_shared<OurMotions>(scene.si.get(), *problem.validity, motion));
  scene.si->setup();
  scene.pdef = std::make_shared<ob::ProblemDefinition>(scene.si);
  ob::ScopedState<> start(space), goal(space);
  for (unsigned int i = 0; i < d; ++i) {
    start[i] = problem.start[static_cast<int>(i)];
    goal[i] = problem.goal[static_cast<int>(i)];
  }
  scene.pdef->setStartAndGoalStates(start, goal);
  return scene;
}

class RitStarThroughOmpl : public ::testing::Test {
 protected:
  void SetUp() override {
    ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
    env_ = ritstar::load_builtin_environment("random_world_2d");
    // `ritstar plan --env random_world_2d --planner rit --set carm.enabled=false --max-batches 20`.
    settings_ = ritstar::resolve_settings(ritstar::find_planner("rit"), *env_, {{"carm.enabled", "false"}});
    settings_.max_batches = 20;
  }

  // A RITstar on the scene with every setting given through params(), as OMPL's Benchmark and
  // MoveIt's planner configurations set them; under the scene's metric as a RiemannianObjective.
  std::shared_ptr<ritstar::ompl::RITstar> planner_on(OmplScene& scene, std::uint64_t seed) {
    // The scene's metric, borrowed (the environment outlives the test's planners).
    std::shared_ptr<const ritstar::MetricField> metric(std::shared_ptr<void>(), env_->problem.metric);
    scene.pdef->setOptimizationObjective(
        std::make_shared<ritstar::ompl::RiemannianObjective>(scene.si, metric, settings_.report));
    auto planner = std::make_shared<ritstar::ompl::RITstar>(scene.si);
    for (const auto& [key, value] : ritstar::settings_to_key_values(settings_, ritstar::PlannerFamily::kBatchInformed))
      EXPECT_TRUE(planner->params().setParam(key, value)) << key;
    EXPECT_TRUE(planner->params().setParam("seed", std::to_string(seed)));
    planner->setProblemDefinition(scene.pdef);
    planner->setup();
    return planner;
  }

  std::unique_ptr<ritstar::Environment> env_;
  ritstar::PlannerSettings settings_;
};

TEST_F(RitStarThroughOmpl, GivesThePathAndCostOfRitstarPlan) {
  constexpr std::uint64_t kSeed = 61;
  // What `ritstar plan` runs (experiments/app/runner.cpp): the registry's planner on the problem;
  // the program itself is run below.
  const ritstar::PlanResult ours =
      ritstar::make_planner(ritstar::find_planner("rit"), settings_)->solve(env_->problem, kSeed);
  ASSERT_TRUE(ours.success);

  OmplScene scene = ompl_scene(env_->problem, settings_.motion);
  auto planner = planner_on(scene, kSeed);
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  auto* path = scene.pdef->getSolutionPath()->as<og::PathGeometric>();
  ASSERT_EQ(path->getStateCount(), ours.path.size());
  for (std::size_t i = 0; i < ours.path.size(); ++i)
    for (int k = 0; k < ours.path.dim; ++k) EXPECT_EQ(coords(path->getState(i))[k], ours.path.at(i)[k]) << i;
  const double cost = path->cost(scene.pdef->getOptimizationObjective()).value();
  EXPECT_NEAR(cost, ours.final_cost, 1e-12 * ours.final_cost);
  EXPECT_NEAR(planner->bestCost().value(), ours.final_cost, 1e-12 * ours.final_cost);
  EXPECT_EQ(planner->numIterations(), ours.counters.batches);

  // And the program itself: its path.csv (17 significant digits, so each value reads back exactly)
  // holds the same waypoints.
  const ritstar::test_support::ScratchDir out("rit_star_plan");
  const auto run = ritstar::test_support::run_ritstar(
      "plan --env random_world_2d --planner rit --seed 61 --max-batches 20 --set carm.enabled=false --out " +
      out.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream csv(ritstar::test_support::slurp((out.path() / "path.csv").string()));
  std::string line;
  std::getline(csv, line);  // q0,q1
  std::size_t row = 0;
  for (; std::getline(csv, line); ++row) {
    ASSERT_LT(row, path->getStateCount());
    const auto comma = line.find(',');
    EXPECT_EQ(std::stod(line.substr(0, comma)), coords(path->getState(row))[0]) << row;
    EXPECT_EQ(std::stod(line.substr(comma + 1)), coords(path->getState(row))[1]) << row;
  }
  EXPECT_EQ(row, path->getStateCount());
}

TEST_F(RitStarThroughOmpl, NamesEverySettingAsAParameter) {
  OmplScene scene = ompl_scene(env_->problem, settings_.motion);
  ritstar::ompl::RITstar planner(scene.si);
  std::vector<std::string> names;
  planner.params().getParamNames(names);
  std::set<std::string> declared(names.begin(), names.end());
  for (const auto& setting : ritstar::setting_descriptions(ritstar::PlannerFamily::kBatchInformed))
    EXPECT_EQ(declared.count(setting.key), 1u) << setting.key;
  EXPECT_EQ(declared.count("seed"), 1u);
  EXPECT_TRUE(planner.params().setParam("carm.sigma", "0.25"));
  EXPECT_EQ(planner.settings().carm.sigma, 0.25);
  EXPECT_EQ(planner.params().getParams().at("carm.sigma")->getValue(), "0.25");
  EXPECT_EQ(planner.params()["informed_set"].getRangeSuggestion(), "paper,admissible");
  // A bad value is refused with the key's own message, as `--set` refuses it.
  EXPECT_THROW(planner.params().setParam("batch_size", "many"), ::ompl::Exception);
  EXPECT_THROW(planner.params().setParam("seed", "-1"), ::ompl::Exception);
}

TEST_F(RitStarThroughOmpl, StopsInsideABatchWhenTheTerminationConditionSaysSo) {
  OmplScene scene = ompl_scene(env_->problem, settings_.motion);
  settings_.max_batches = 1000;
  auto planner = planner_on(scene, 60);
  // True from the 20th poll on: RIT* polls between edge evaluations, so it stops inside its first
  // batch, after a handful of edges.
  int polls = 0;
  const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] { return ++polls > 20; }));
  EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner->numIterations(), 1u);
  EXPECT_LE(planner->numEdgeCollisionChecks(), 25u);
}

TEST_F(RitStarThroughOmpl, ReportsEachImprovementAndRepeatsARunAfterClear) {
  OmplScene scene = ompl_scene(env_->problem, settings_.motion);
  auto planner = planner_on(scene, 60);
  std::vector<double> reported;
  scene.pdef->setIntermediateSolutionCallback([&](const ob::Planner*, const std::vector<const ob::State*>&,
                                                  const ob::Cost cost) { reported.push_back(cost.value()); });
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_FALSE(reported.empty());
  for (std::size_t i = 1; i < reported.size(); ++i) EXPECT_LT(reported[i], reported[i - 1]);
  EXPECT_EQ(scene.pdef->getSolutionCount(), reported.size());
  EXPECT_EQ(scene.pdef->getSolutionPath()->cost(scene.pdef->getOptimizationObjective()).value(), reported.back());
  const double first = planner->bestCost().value();
  EXPECT_EQ(planner->getPlannerProgressProperties().count("best cost DOUBLE"), 1u);
  EXPECT_EQ(planner->getPlannerProgressProperties().count("edge collision checks INTEGER"), 1u);

  ob::PlannerData data(scene.si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.numEdges() + 1, data.numVertices());  // a tree

  planner->clear();
  scene.pdef->clearSolutionPaths();
  reported.clear();
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner->bestCost().value(), first);
}

TEST(RitStarObjectives, PlansUnderPathLengthAndAUserMetric) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  for (const bool user_metric : {false, true}) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>{0.1, 0.1};
    goal = std::vector<double>{0.9, 0.5};
    pdef->setStartAndGoalStates(start, goal);
    // G(q) = diag(4, 1): the straight line costs sqrt(4 * 0.8^2 + 0.4^2).
    if (user_metric)
      pdef->setOptimizationObjective(std::make_shared<ritstar::ompl::RiemannianObjective>(
          si, 2, [](const double*, double* g) { g[0] = 4.0, g[1] = g[2] = 0.0, g[3] = 1.0; }, 1.0, 4.0));
    else
      pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    ritstar::ompl::RITstar planner(si);
    planner.params().setParam("max_batches", "5");
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const double straight = user_metric ? std::sqrt(4.0 * 0.64 + 0.16) : std::sqrt(0.64 + 0.16);
    // Free space: near the straight line after five batches, never below it.
    EXPECT_GE(planner.bestCost().value(), straight - 1e-9);
    EXPECT_LE(planner.bestCost().value(), 1.02 * straight);
  }
}

TEST(RitStarObjectives, RefusesOtherStateSpaces) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  auto space = std::make_shared<ob::SO2StateSpace>();
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  ritstar::ompl::RITstar planner(si);
  planner.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(si));
  planner.setup();
  EXPECT_FALSE(planner.isSetup());
}

}  // namespace
