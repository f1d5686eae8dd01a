#pragma once
// The engine's only door to threads. Work is split into fixed chunks and every result lands in a
// slot chosen by index, so the outcome never depends on how many threads ran it.
//
// Two backends, chosen at configure time (RITSTAR_PARALLEL_BACKEND): oneTBB (parallel_tbb.cpp,
// the default) and plain std::thread (parallel_threads.cpp). Both hand out indices one at a time
// and both leave every reduction to the caller, in index order, so the two give bit-identical
// results. The std::thread backend exists for ThreadSanitizer: Debian's oneTBB is not
// instrumented, so TSan cannot see its synchronisation and reports races through every TBB task.
#include <cstddef>
#include <functional>
#include <memory>

namespace ritstar {

// Number of hardware threads the process may run on (its CPU affinity mask).
int hardware_threads() noexcept;

// "tbb" or "threads": the backend this build was configured with.
const char* parallel_backend() noexcept;

// Calls body(i) for i in [0, count) on at most `threads` threads (threads <= 0: all cores).
// Exceptions thrown by body are rethrown on the calling thread.
void parallel_for_each_index(std::size_t count, int threads,
                             const std::function<void(std::size_t)>& body);

// A fixed pool for work inside one planner run (edge batches, CARM updates): the threads (a TBB
// arena, or std::threads) are created once per run rather than once per batch of edges. With
// threads <= 1 every body runs on the calling thread, in index order, and no thread is started.
class ParallelWorkers {
 public:
  explicit ParallelWorkers(int threads);
  ~ParallelWorkers();
  ParallelWorkers(const ParallelWorkers&) = delete;
  ParallelWorkers& operator=(const ParallelWorkers&) = delete;

  int threads() const noexcept { return threads_; }
  // body(i) for i in [0, count); each index is written by exactly one call, so results placed by
  // index do not depend on the thread count.
  void for_each_index(std::size_t count, const std::function<void(std::size_t)>& body);

 private:
  struct Arena;
  std::unique_ptr<Arena> arena_;
  int threads_;
};

}  // namespace ritstar
