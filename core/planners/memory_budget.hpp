#pragma once
// The memory a run's settings imply, estimated before anything is allocated (issue 14): a
// setting that asks for more than the memory limit is refused with its name, the size and the
// largest value that fits, instead of a std::bad_alloc (or the OOM killer) many seconds into the
// run. Only the allocations a setting fixes up front are counted -- the metric cache (res^d
// nodes), CARM's grid arrays and one batch of samples; what a run grows into (its tree over T
// batches) depends on the run and is not refused.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

// One allocation implied by a setting: its key (as `--set` names it), what it is, its bytes at the
// setting's current value, and how its bytes grow with the value (for the largest one that fits).
struct MemoryDemand {
  std::string setting;
  std::string what;  // "the metric cache of 32^6 nodes", for the message
  long value = 0;
  long minimum = 1;  // the smallest valid value of the setting
  std::function<double(long)> bytes_at;
  double bytes() const { return bytes_at(value); }
};

// The machine's physical memory (sysconf), in bytes.
std::uint64_t physical_memory_bytes();
// memory_limit_mb in bytes, or half the physical memory when it is 0 (the default).
std::uint64_t memory_limit_bytes(const CommonSettings& settings);
// "12.3 GB", "512 MB", "4.0 kB".
std::string format_bytes(double bytes);

// The up-front allocations of one run of a planner on the problem with these settings; `carm`
// when the run keeps a collision-adaptive metric (RIT* and its variants), `batched` when it draws
// batch_size samples at once (every planner but Informed RRT*, which draws one per iteration).
std::vector<MemoryDemand> run_memory_demands(const Problem& problem, const CommonSettings& settings, bool carm,
                                             bool batched);

// Throws InputError naming the first demand that does not fit when `concurrent_runs` runs (a
// campaign's parallel trials) of all the demands together exceed `limit_bytes`: its setting, its
// size, the limit, and the largest value of the setting that fits with the others unchanged.
void check_memory_demands(const std::vector<MemoryDemand>& demands, std::uint64_t limit_bytes,
                          std::size_t concurrent_runs = 1);

}  // namespace ritstar
