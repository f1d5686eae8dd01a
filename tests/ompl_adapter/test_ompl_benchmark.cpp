// RIT* in OMPL's own benchmarking tools: ompl::tools::Benchmark runs ritstar::ompl::RITstar beside
// OMPL's BIT*, ABIT* and AIT* on OMPL-defined problems (2-D and 6-D, a user's validity checker:
// spheres in the unit cube), writes OMPL's log, and ompl_benchmark_statistics (Debian's
// ompl-demos) loads it into its database, with every planner's runs, RIT*'s parameters and its
// progress properties. Short runs: a benchmark, not a measurement.
#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "ompl_adapter/rit_star.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

// Spheres of radius 0.15 at the centre of the unit cube and at two more points on its diagonal
// plane: the straight line from (0.1, ...) to (0.9, ...) crosses the middle one.
bool outside_spheres(const ob::State* state, unsigned int d) {
  const double* q = state->as<ob::RealVectorStateSpace::StateType>()->values;
  const double centres[3][2] = {{0.5, 0.5}, {0.25, 0.7}, {0.7, 0.25}};
  for (const auto& c : centres) {
    double sum = 0.0;
    for (unsigned int i = 0; i < d; ++i) {
      const double centre = i % 2 == 0 ? c[0] : c[1];
      sum += (q[i] - centre) * (q[i] - centre);
    }
    if (sum < 0.15 * 0.15) return false;
  }
  return true;
}

// OMPL 1.5's BIT* and ABIT* declare progress properties ("vertices", ...) that walk their GNAT
// nearest-neighbour structure from Benchmark's progress thread while the planner prunes it: a data
// race inside OMPL that crashed this test about one run in five (SIGSEGV in
// NearestNeighborsGNATNoThreadSafety::Node::list under BITstar::currentVertexProgressProperty,
// beside ImplicitGraph::pruneSamples on the planner's thread). Their planning is untouched; only
// the racy sampling of their properties is left out. RIT*'s properties are atomics and stay.
template <class OmplPlanner>
class WithoutProgressProperties final : public OmplPlanner {
 public:
  explicit WithoutProgressProperties(const ob::SpaceInformationPtr& si) : OmplPlanner(si) {
    this->plannerProgressProperties_.clear();
  }
};

std::string run_benchmark(unsigned int d, const std::filesystem::path& dir) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(d);
  space->setBounds(0.0, 1.0);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([d](const ob::State* state) { return outside_spheres(state, d); });
  ob::ScopedState<> start(space), goal(space);
  for (unsigned int i = 0; i < d; ++i) start[i] = 0.1, goal[i] = 0.9;
  setup.setStartAndGoalStates(start, goal);
  setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation()));
  const auto si = setup.getSpaceInformation();

  ::ompl::tools::Benchmark benchmark(setup, "ritstar_" + std::to_string(d) + "d");
  auto rit = std::make_shared<ritstar::ompl::RITstar>(si);
  rit->params().setParam("batch_size", "50");  // set by name, as Benchmark's users and MoveIt do
  benchmark.addPlanner(rit);
  benchmark.addPlanner(std::make_shared<WithoutProgressProperties<og::BITstar>>(si));
  benchmark.addPlanner(std::make_shared<WithoutProgressProperties<og::ABITstar>>(si));
  benchmark.addPlanner(std::make_shared<og::AITstar>(si));
  ::ompl::tools::Benchmark::Request request(/*maxTime=*/0.3, /*maxMem=*/4096.0, /*runCount=*/2,
                                            /*timeBetweenUpdates=*/0.05, /*displayProgress=*/false,
                                            /*saveConsoleOutput=*/false, /*simplify=*/false);
  benchmark.benchmark(request);
  const std::string log = (dir / ("ritstar_" + std::to_string(d) + "d.log")).string();
  EXPECT_TRUE(benchmark.saveResultsToFile(log.c_str()));
  // Every planner ran both times; RIT* solved its problem every time.
  const auto& experiment = benchmark.getRecordedExperimentData();
  EXPECT_EQ(experiment.planners.size(), 4u);
  for (const auto& planner : experiment.planners) EXPECT_EQ(planner.runs.size(), 2u) << planner.name;
  for (const auto& run : experiment.planners.front().runs) EXPECT_EQ(run.at("solved BOOLEAN"), "1");
  EXPECT_EQ(experiment.planners.front().runsProgressData.size(), 2u);
  return log;
}

TEST(OmplBenchmark, RunsRitStarBesideOmplsInformedTreesAndLoadsTheLog) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  const ritstar::test_support::ScratchDir scratch("ritstar_ompl_benchmark");
  const std::filesystem::path& dir = scratch.path();
  std::vector<std::string> logs = {run_benchmark(2, dir), run_benchmark(6, dir)};

  // ompl_benchmark_statistics loads both logs into one database; a query counts each planner's runs.
  const std::string database = (dir / "benchmark.db").string();
  std::string command = std::string(RITSTAR_OMPL_BENCHMARK_STATISTICS) + " -d " + database;
  for (const auto& log : logs) command += " " + log;
  ASSERT_EQ(std::system((command + " > " + (dir / "statistics.out").string() + " 2>&1").c_str()), 0) << command;
  const std::string counts = (dir / "counts.txt").string();
  const std::string query =
      "python3 -c \"import sqlite3; c = sqlite3.connect('" + database +
      "'); print('\\n'.join(f'{n} {k}' for n, k in c.execute('SELECT plannerConfigs.name, COUNT(*) FROM runs JOIN "
      "plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name ORDER BY "
      "plannerConfigs.name')))\" > " +
      counts;
  ASSERT_EQ(std::system(query.c_str()), 0) << query;
  std::ifstream in(counts);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // Two problems x two runs of each planner (OMPL names planner configurations geometric_<name>,
  // and its BIT* and ABIT* are the k-nearest kBITstar and kABITstar by default).
  const std::vector<std::string> expected = {"geometric_AITstar 4", "geometric_RITstar 4", "geometric_kABITstar 4",
                                             "geometric_kBITstar 4"};
  EXPECT_EQ(lines, expected);
  // RIT*'s parameters are in its configuration (the log's section after geometric_RITstar), by
  // their `ritstar list` keys.
  std::ifstream log(logs.front());
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  const std::size_t section = text.find("geometric_RITstar\n");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(text.find("\nbatch_size = 50\n", section), std::string::npos);
  EXPECT_NE(text.find("\ncarm.enabled = true\n", section), std::string::npos);
}

}  // namespace
