// The oneTBB backend of core/model/parallel.hpp (RITSTAR_PARALLEL_BACKEND=tbb, the default).
#include "core/model/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace ritstar {

int hardware_threads() noexcept { return tbb::info::default_concurrency(); }

const char* parallel_backend() noexcept { return "tbb"; }

void parallel_for_each_index(std::size_t count, int threads,
                             const std::function<void(std::size_t)>& body) {
  const int concurrency = threads > 0 ? threads : hardware_threads();
  tbb::task_arena arena(concurrency);
  arena.execute([&] {
    // Grain 1 with simple_partitioner: each index is one task, so long trials balance well.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
        },
        tbb::simple_partitioner());
  });
}

struct ParallelWorkers::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

ParallelWorkers::ParallelWorkers(int threads) : threads_(threads > 0 ? threads : hardware_threads()) {
  if (threads_ > 1) arena_ = std::make_unique<Arena>(threads_);
}

ParallelWorkers::~ParallelWorkers() = default;

void ParallelWorkers::for_each_index(std::size_t count, const std::function<void(std::size_t)>& body) {
  if (!arena_ || count < 2) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
        },
        tbb::simple_partitioner());
  });
}

}  // namespace ritstar
