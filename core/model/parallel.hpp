#pragma once
// The engine's only door to TBB. Work is split into fixed chunks and every result lands in a
// slot chosen by index, so the outcome never depends on how many threads ran it.
#include <cstddef>
#include <functional>
#include <memory>

namespace ritstar {

// Number of hardware threads TBB would use by default.
int hardware_threads() noexcept;

// Calls body(i) for i in [0, count) on at most `threads` threads (threads <= 0: all cores).
// Exceptions thrown by body are rethrown on the calling thread.
void parallel_for_each_index(std::size_t count, int threads,
                             const std::function<void(std::size_t)>& body);

// A fixed pool for work inside one planner run (edge batches, CARM updates): the TBB arena is
// created once per run rather than once per batch of edges. With threads <= 1 every body runs
// on the calling thread, in index order, and TBB is not touched.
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
