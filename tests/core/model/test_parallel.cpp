// Unit tests of the parallel wrapper (core/model/parallel.hpp), in whichever backend the build
// was configured with (RITSTAR_PARALLEL_BACKEND): every index runs exactly once, results placed by
// index do not depend on the thread count, exceptions reach the caller, a pool serves many calls
// and pools nest inside parallel campaigns. The ThreadSanitizer build runs these too
// (scripts/ci/tsan.sh), so the std::thread backend's own synchronisation is checked there.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/parallel.hpp"

namespace ritstar {
namespace {

// A value per index that takes some work, so that threads overlap.
double work_of(std::size_t i) {
  double v = static_cast<double>(i);
  for (int k = 0; k < 200; ++k) v = std::sin(v) + static_cast<double>(i) * 1e-3;
  return v;
}

TEST(Parallel, BackendIsNamed) {
  const std::string backend = parallel_backend();
  EXPECT_TRUE(backend == "tbb" || backend == "threads") << backend;
  EXPECT_GE(hardware_threads(), 1);
}

TEST(Parallel, EveryIndexOnceAndTheSameResultsAtAnyThreadCount) {
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{37}, std::size_t{1000}}) {
    std::vector<double> serial(count);
    for (std::size_t i = 0; i < count; ++i) serial[i] = work_of(i);
    for (const int threads : {1, 2, 0}) {
      SCOPED_TRACE("count " + std::to_string(count) + ", threads " + std::to_string(threads));
      std::vector<double> placed(count, -1.0);
      std::vector<std::atomic<int>> calls(count);
      parallel_for_each_index(count, threads, [&](std::size_t i) {
        placed[i] = work_of(i);
        calls[i].fetch_add(1, std::memory_order_relaxed);
      });
      EXPECT_EQ(placed, serial);
      for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(calls[i].load(), 1) << "index " << i;
    }
  }
}

TEST(Parallel, APoolServesManyCallsWithTheSameResults) {
  for (const int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    ParallelWorkers workers(threads);
    EXPECT_EQ(workers.threads(), threads);
    // Calls of every size, small ones included (count 0 and 1 run on the caller), one after
    // another as a planner's batches are.
    for (std::size_t round = 0; round < 300; ++round) {
      const std::size_t count = round % 23;
      std::vector<double> placed(count, -1.0);
      workers.for_each_index(count, [&](std::size_t i) { placed[i] = work_of(i + round); });
      for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(placed[i], work_of(i + round)) << round << " " << i;
    }
  }
}

TEST(Parallel, ExceptionsReachTheCaller) {
  const auto body = [](std::size_t i) {
    if (i == 17) throw std::runtime_error("index 17");
  };
  for (const int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    EXPECT_THROW(parallel_for_each_index(100, threads, body), std::runtime_error);
    ParallelWorkers workers(threads);
    EXPECT_THROW(workers.for_each_index(100, body), std::runtime_error);
    // The pool still works after a failed call.
    std::vector<int> placed(50, 0);
    workers.for_each_index(placed.size(), [&](std::size_t i) { placed[i] = static_cast<int>(i); });
    for (std::size_t i = 0; i < placed.size(); ++i) ASSERT_EQ(placed[i], static_cast<int>(i));
  }
}

// A campaign runs trials in parallel and each trial has its own pool (the runner and RIT*/BIT*).
TEST(Parallel, PoolsNestInsideParallelTrials) {
  constexpr std::size_t kTrials = 6;
  constexpr std::size_t kItems = 64;
  std::vector<double> sums(kTrials, 0.0);
  parallel_for_each_index(kTrials, 2, [&](std::size_t trial) {
    ParallelWorkers workers(2);
    std::vector<double> items(kItems);
    for (int batch = 0; batch < 20; ++batch)
      workers.for_each_index(kItems, [&](std::size_t i) { items[i] = work_of(trial * 1000 + i + batch); });
    double sum = 0.0;
    for (const double v : items) sum += v;  // in index order, as every caller reduces
    sums[trial] = sum;
  });
  for (std::size_t trial = 0; trial < kTrials; ++trial) {
    double sum = 0.0;
    for (std::size_t i = 0; i < kItems; ++i) sum += work_of(trial * 1000 + i + 19);
    EXPECT_EQ(sums[trial], sum) << "trial " << trial;
  }
}

}  // namespace
}  // namespace ritstar
