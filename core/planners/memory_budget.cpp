#include "core/planners/memory_budget.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/error.hpp"

namespace ritstar {

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t memory_limit_bytes(const CommonSettings& settings) {
  if (settings.memory_limit_mb > 0) return static_cast<std::uint64_t>(settings.memory_limit_mb) << 20;
  return physical_memory_bytes() / 2;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 6) {
    bytes /= 1024.0;
    ++unit;
  }
  char text[64];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, units[unit]);
  return text;
}

std::vector<MemoryDemand> run_memory_demands(const Problem& problem, const CommonSettings& settings, bool carm,
                                             bool batched) {
  const int d = problem.dim();
  const MetricField& base = *problem.metric;
  std::vector<MemoryDemand> demands;
  // The metric cache and, with CARM, its grid arrays on the same res^d grid (Sec. IV-C, IV-E):
  // one setting, one demand.
  const bool with_carm = carm && settings.carm.enabled;
  const std::string grid = std::to_string(settings.cache_resolution) + "^" + std::to_string(d);
  demands.push_back({"cache_resolution",
                     "the metric cache" + std::string(with_carm ? " and CARM's grid" : "") + " (" + grid +
                         " nodes in " + std::to_string(d) + "-D)",
                     settings.cache_resolution, 2, [&base, d, with_carm](long res) {
                       const int r = static_cast<int>(res);
                       return MetricCache::estimated_bytes(base, r) +
                              (with_carm ? CollisionAdaptiveMetric::grid_bytes(d, r) : 0.0);
                     }});
  // One batch of B valid samples: at least the state (d doubles) and the tree's and the queues'
  // per-state bookkeeping (cost-to-come, heuristics, parent, status: 6 words) each.
  if (batched)
    demands.push_back({"batch_size", "one batch of samples", settings.batch_size, 1,
                       [d](long batch) { return static_cast<double>(batch) * (d + 6) * sizeof(double); }});
  return demands;
}

void check_memory_demands(const std::vector<MemoryDemand>& demands, std::uint64_t limit_bytes,
                          std::size_t concurrent_runs) {
  const double runs = static_cast<double>(concurrent_runs < 1 ? 1 : concurrent_runs);
  const double limit = static_cast<double>(limit_bytes);
  double total = 0.0;
  for (const MemoryDemand& demand : demands) total += demand.bytes();
  if (total * runs <= limit) return;
  // The largest demand is the one to name: the others are what stays beside it.
  std::size_t worst = 0;
  for (std::size_t i = 1; i < demands.size(); ++i)
    if (demands[i].bytes() > demands[worst].bytes()) worst = i;
  const MemoryDemand& demand = demands[worst];
  const double others = total - demand.bytes();
  const auto fits = [&](long value) { return (others + demand.bytes_at(value)) * runs <= limit; };
  std::string largest;
  if (!fits(demand.minimum)) {
    largest = "no value of " + demand.setting + " fits beside the other allocations";
  } else {
    long low = demand.minimum, high = demand.value;  // fits(low), !fits(high)
    while (high - low > 1) {
      const long mid = low + (high - low) / 2;
      (fits(mid) ? low : high) = mid;
    }
    largest = "the largest " + demand.setting + " that fits is " + std::to_string(low);
  }
  const std::string parallel =
      concurrent_runs > 1 ? " for each of " + std::to_string(concurrent_runs) + " runs in parallel" : std::string();
  throw InputError(demand.setting + " = " + std::to_string(demand.value),
                   demand.what + " would need " + format_bytes(demand.bytes()) + parallel +
                       (runs > 1.0 || others > 0.01 * demand.bytes() ? " (" + format_bytes(total * runs) + " in all)"
                                                                     : std::string()) +
                       ", more than the memory limit of " + format_bytes(limit) +
                       " (memory_limit_mb; 0, the default, is half the physical memory); " + largest);
}

}  // namespace ritstar
