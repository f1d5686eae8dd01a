#include "core/evaluation/edge_batcher.hpp"

#include <algorithm>

namespace ritstar {

EdgeBatcher::EdgeBatcher(const EdgeEvaluator& evaluator, ParallelWorkers& workers, int edge_batch, bool use_cascade)
    : evaluator_(evaluator),
      workers_(workers),
      threads_(static_cast<std::size_t>(std::max(1, workers.threads()))),
      batch_size_(edge_batch > 0 ? static_cast<std::size_t>(edge_batch) : (threads_ == 1 ? 1 : 8 * threads_)),
      use_cascade_(use_cascade) {}

bool EdgeBatcher::take(std::uint32_t source, std::uint32_t target, std::uint32_t generation, double threshold,
                       double* hit, Counters& counters, EdgeEvaluation& out) {
  const auto found = speculated_.find(directed(source, target));
  if (found == speculated_.end()) return false;
  const Speculated spec = found->second;
  speculated_.erase(found);
  // Within a live entry c_best and g(v) only fall, but g(u) can fall with an ancestor's
  // rewiring, so the threshold is checked rather than assumed.
  if (spec.generation == generation && threshold <= spec.prepared.threshold) {
    out = evaluator_.decide(spec.prepared, threshold, hit, counters);
    return true;
  }
  count_unused_time(spec.prepared, counters);
  return false;
}

EdgeEvaluation EdgeBatcher::evaluate(const std::vector<BatchedEdge>& edges, double* hit, Counters& counters) {
  // The batch goes through the cascade kernels (EdgeEvaluator::prepare_costs) in one contiguous
  // share per worker; an edge's values do not depend on its share or its position in it.
  const std::size_t count = edges.size();
  prepared_.resize(count);
  batch_from_.resize(count);
  batch_to_.resize(count);
  thresholds_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    batch_from_[i] = edges[i].from;
    batch_to_[i] = edges[i].to;
    thresholds_[i] = edges[i].threshold;
  }
  const std::size_t share = (count + threads_ - 1) / threads_;
  workers_.for_each_index((count + share - 1) / share, [&](std::size_t part) {
    const std::size_t begin = part * share;
    evaluator_.prepare_costs(batch_from_.data() + begin, batch_to_.data() + begin, thresholds_.data() + begin,
                             static_cast<int>(std::min(share, count - begin)), use_cascade_, prepared_.data() + begin);
  });
  // The edges that passed L3 are collision-checked in groups of 16 (one Embree packet each for
  // a point robot), the groups split over the workers.
  check_from_.clear();
  check_to_.clear();
  check_edges_.clear();
  for (std::size_t i = 0; i < count; ++i) {
    if (!prepared_[i].needs_collision) continue;
    check_from_.push_back(batch_from_[i]);
    check_to_.push_back(batch_to_[i]);
    check_edges_.push_back(&prepared_[i]);
  }
  constexpr std::size_t kPacket = 16;
  workers_.for_each_index((check_edges_.size() + kPacket - 1) / kPacket, [&](std::size_t group) {
    const std::size_t begin = group * kPacket;
    const int count = static_cast<int>(std::min(kPacket, check_edges_.size() - begin));
    evaluator_.prepare_collisions(check_from_.data() + begin, check_to_.data() + begin, check_edges_.data() + begin,
                                  count);
  });
  for (std::size_t i = 1; i < count; ++i)
    speculated_[directed(edges[i].source, edges[i].target)] = Speculated{edges[i].generation, prepared_[i]};
  return evaluator_.decide(prepared_[0], edges[0].threshold, hit, counters);
}

void EdgeBatcher::discard(Counters& counters) noexcept {
  for (const auto& [key, spec] : speculated_) count_unused_time(spec.prepared, counters);
  speculated_.clear();
}

}  // namespace ritstar
