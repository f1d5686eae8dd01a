// The std::thread backend of core/model/parallel.hpp (RITSTAR_PARALLEL_BACKEND=threads), for the
// ThreadSanitizer build: every synchronisation here is a std::atomic, std::mutex or
// std::condition_variable, which TSan sees. It shares the TBB backend's chunking (grain 1: one
// index per claim) and, like it, reduces nothing itself, so results are bit-identical to it.
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/model/parallel.hpp"

namespace ritstar {
namespace {

// One call's indices, claimed one at a time by every thread taking part until none is left.
class IndexRun {
 public:
  IndexRun(std::size_t count, const std::function<void(std::size_t)>& body) : count_(count), body_(body) {}

  void work() noexcept {
    for (;;) {
      const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
      if (i >= count_) return;
      try {
        body_(i);
      } catch (...) {
        // As TBB cancels the rest of its tasks: the first exception stops further claims and is
        // rethrown on the calling thread.
        std::lock_guard lock(error_mutex_);
        if (!error_) error_ = std::current_exception();
        next_.store(count_, std::memory_order_relaxed);
      }
    }
  }

  // Called once every thread has left work().
  void rethrow_if_failed() {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  const std::size_t count_;
  const std::function<void(std::size_t)>& body_;
  std::atomic<std::size_t> next_{0};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace

int hardware_threads() noexcept {
  // The affinity mask, as tbb::info::default_concurrency counts it, so that threads <= 0 means
  // the same number of threads in both backends.
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof(mask), &mask) == 0) return std::max(1, CPU_COUNT(&mask));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

const char* parallel_backend() noexcept {
  return "threads";
}

void parallel_for_each_index(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
  const int concurrency = threads > 0 ? threads : hardware_threads();
  IndexRun run(count, body);
  // The calling thread takes part, as it does in a TBB arena; no more helpers than indices.
  const std::size_t helpers = std::min(static_cast<std::size_t>(concurrency), count);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < helpers; ++t) pool.emplace_back([&run] { run.work(); });
  run.work();
  for (auto& thread : pool) thread.join();
  run.rethrow_if_failed();
}

// threads - 1 helpers that sleep between calls; the calling thread is the last worker.
struct ParallelWorkers::Arena {
  explicit Arena(int helpers) {
    try {
      for (int t = 0; t < helpers; ++t) pool.emplace_back([this] { helper_loop(); });
    } catch (...) {
      stop_and_join();  // no destructor runs for a constructor that throws
      throw;
    }
  }

  ~Arena() { stop_and_join(); }

  void stop_and_join() noexcept {
    {
      std::lock_guard lock(mutex);
      stop = true;
    }
    wake.notify_all();
    for (auto& thread : pool) thread.join();
  }

  void run(IndexRun& job) {
    {
      std::lock_guard lock(mutex);
      current = &job;
      ++generation;
      busy = pool.size();
    }
    wake.notify_all();
    job.work();
    // Every helper must have left this job before it goes out of scope, and before the next
    // call can start: a helper never misses a generation.
    std::unique_lock lock(mutex);
    done.wait(lock, [this] { return busy == 0; });
    current = nullptr;
  }

  void helper_loop() {
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return stop || generation != seen; });
      if (stop) return;
      seen = generation;
      IndexRun* job = current;
      lock.unlock();
      job->work();
      lock.lock();
      if (--busy == 0) done.notify_one();
    }
  }

  std::mutex mutex;
  std::condition_variable wake;
  std::condition_variable done;
  IndexRun* current = nullptr;
  std::uint64_t generation = 0;
  std::size_t busy = 0;
  bool stop = false;
  std::vector<std::thread> pool;
};

ParallelWorkers::ParallelWorkers(int threads) : threads_(threads > 0 ? threads : hardware_threads()) {
  if (threads_ > 1) arena_ = std::make_unique<Arena>(threads_ - 1);
}

ParallelWorkers::~ParallelWorkers() = default;

void ParallelWorkers::for_each_index(std::size_t count, const std::function<void(std::size_t)>& body) {
  if (!arena_ || count < 2) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  IndexRun job(count, body);
  arena_->run(job);
  job.rethrow_if_failed();
}

}  // namespace ritstar
