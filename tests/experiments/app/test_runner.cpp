// The bench runner (experiments/app/runner.hpp).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "experiments/app/planners.hpp"
#include "experiments/app/results_io.hpp"
#include "experiments/app/runner.hpp"

namespace ritstar {
namespace {

// The bench runner: the same seeds give bit-identical trials.csv rows (timing columns aside)
// in two runs and at 1 and 2 threads.
std::vector<std::string> untimed_rows(const BenchOutcome& outcome) {
  std::vector<std::string> rows;
  const auto& columns = trial_columns();
  for (const auto& row : outcome.rows) {
    std::string text;
    for (std::size_t i = 0; i < row.size(); ++i)
      if (!is_timing_column(columns[i])) text += row[i] + ",";
    rows.push_back(text);
  }
  return rows;
}

TEST(BenchRunner, BitIdenticalAcrossRunsAndThreadCounts) {
  RunOptions options;
  options.envs = {"random_world_2d", "varying_3d"};
  options.planners = {planner_specs().front().name};
  options.trials = 3;
  options.seed = 11;
  options.max_batches = 20;
  std::ostringstream log;
  options.threads = 1;
  const auto one = untimed_rows(run_bench(options, log));
  const auto again = untimed_rows(run_bench(options, log));
  options.threads = 2;
  const auto two = untimed_rows(run_bench(options, log));
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(one, again);
  EXPECT_EQ(one, two);
  // Different trials really differ (the seeds are used).
  EXPECT_NE(one[0], one[1]);
}

TEST(BenchRunner, SummaryHasThePaperColumnsAndCostsFall) {
  RunOptions options;
  options.envs = {"diagonal_3d"};
  options.planners = {"rit"};
  options.trials = 2;
  options.max_batches = 30;
  std::ostringstream log;
  const auto rows = summarise_rows(run_bench(options, log).rows);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].successes, 2);
  EXPECT_LT(rows[0].c_final_median, rows[0].c_init_median);
  EXPECT_NE(log.str().find("t_init median"), std::string::npos);
}

}  // namespace
}  // namespace ritstar
