#pragma once
// Speculative edge batching for a search that decides its edges one at a time in queue order
// (BIT*'s edge queue, Algorithm 1 line 12): the edges the queue would process next are prepared
// ahead of their turn, edge_batch at a time -- their cascade costs in one contiguous share per
// worker (EdgeEvaluator::prepare_costs), then the collision checks of the survivors in Embree
// packets of 16 (EdgeEvaluator::prepare_collisions) -- and kept until the queue reaches them. The
// queue is still processed one edge at a time and decide() reproduces evaluate() exactly, so
// results are the same at any thread count and batch size. The search picks the edges (it knows
// its queue); the batcher prepares, keeps and decides them.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/evaluation/edge_evaluator.hpp"
#include "core/model/parallel.hpp"
#include "core/model/result.hpp"

namespace ritstar {

// One queue entry of an edge the search will decide.
struct BatchedEdge {
  std::uint32_t source;
  std::uint32_t target;
  std::uint32_t generation;  // the source's when queued: a later entry of the same edge is another edge
  const double* from;        // the states of source and target
  const double* to;
  double threshold;  // the cost the edge must beat now; it can only fall before the edge is decided
};

class EdgeBatcher {
 public:
  // `evaluator` and `workers` are borrowed. edge_batch: the edges prepared together, 0 for
  // automatic (none ahead with one thread, 8 per worker otherwise).
  EdgeBatcher(const EdgeEvaluator& evaluator, ParallelWorkers& workers, int edge_batch, bool use_cascade);

  // How many edges one batch prepares (the first one included); at most 1: no batching.
  std::size_t batch_size() const noexcept { return batch_size_; }

  // When this entry's edge was prepared ahead for it at a threshold no lower than `threshold`,
  // decides it (EdgeEvaluator::decide, the hit and counters as evaluate() would leave them) into
  // `out` and returns true. A prepared edge that no longer applies is dropped, its time counted.
  bool take(std::uint32_t source, std::uint32_t target, std::uint32_t generation, double threshold, double* hit,
            Counters& counters, EdgeEvaluation& out);
  // Whether the directed edge (source, target) is prepared and waiting.
  bool holds(std::uint32_t source, std::uint32_t target) const {
    return speculated_.count(directed(source, target)) != 0;
  }
  // Prepares `edges` together and decides the first at its threshold; the others wait for take().
  EdgeEvaluation evaluate(const std::vector<BatchedEdge>& edges, double* hit, Counters& counters);
  // Drops every prepared edge (the search's queue starts over); work prepared ahead that was never
  // decided still took time, and is counted.
  void discard(Counters& counters) noexcept;

 private:
  static std::uint64_t directed(std::uint32_t source, std::uint32_t target) noexcept {
    return (static_cast<std::uint64_t>(source) << 32) | target;
  }
  static void count_unused_time(const PreparedEdge& prepared, Counters& counters) noexcept {
    counters.time_metric_s += prepared.metric_seconds;
    counters.time_collision_s += prepared.collision_seconds;
  }

  const EdgeEvaluator& evaluator_;
  ParallelWorkers& workers_;
  std::size_t threads_;
  std::size_t batch_size_;
  bool use_cascade_;
  // Keyed by directed (source, target).
  struct Speculated {
    std::uint32_t generation;
    PreparedEdge prepared;
  };
  std::unordered_map<std::uint64_t, Speculated> speculated_;
  std::vector<PreparedEdge> prepared_;
  std::vector<double> thresholds_;
  std::vector<const double*> batch_from_, batch_to_, check_from_, check_to_;
  std::vector<PreparedEdge*> check_edges_;
};

}  // namespace ritstar
