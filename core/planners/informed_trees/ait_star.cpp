#include "core/planners/informed_trees/informed_trees.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "core/model/error.hpp"

namespace ritstar {
namespace {

// AIT*'s forward edge key (ICRA 2020 Sec. IV-B; OMPL AITstar::computeSortKey):
// [g(u) + c_hat(u, v) + h(v), c_hat(u, v) + h(v), g(u)], compared lexicographically.
using ForwardKey = std::array<double, 3>;
// The LPA* key (Koenig et al. 2004): [min(g, rhs) + c_hat(x, x_s), min(g, rhs)].
using ReverseKey = std::array<double, 2>;

class AitSearch final : public AsymmetricSearch {
 public:
  static constexpr RggFlavour kFlavour = RggFlavour::kAit;
  using AsymmetricSearch::AsymmetricSearch;

 private:
  // A new batch restarts LPA* (the graph changed) and the forward queue from the start.
  void begin_batch() override;

  // The reverse search: its cost-to-go estimate of x, its LPA* key and consistency.
  bool continue_reverse() const override;
  void reverse_iteration() override;
  double h(std::uint32_t x) const noexcept { return std::min(rg_[x], rhs_[x]); }
  bool consistent(std::uint32_t x) const noexcept { return rg_[x] == rhs_[x]; }
  ReverseKey reverse_key(std::uint32_t x) const noexcept { return {h(x) + graph_.h_start(x), h(x)}; }
  void requeue(std::uint32_t x, double old_h);
  void recompute(std::uint32_t x);

  // The forward search, ordered by the reverse search's estimates.
  bool continue_forward() const override;
  void forward_iteration() override;
  ForwardKey forward_key(std::uint32_t u, std::uint32_t v) const noexcept;
  void insert_outgoing(std::uint32_t u);

  // LPA* over the RGG with edge costs c_hat, rooted at the goal, restarted with every batch (the
  // graph changed) and repaired within a batch.
  std::vector<double> rg_, rhs_;
  std::vector<std::int32_t> rparent_;
  // The LPA* queue of inconsistent vertices, ordered by (key, vertex); position[x] is x's place in
  // the heap or -1.
  struct Queued {
    ReverseKey key;
    std::uint32_t x;
    bool operator<(const Queued& o) const noexcept { return key != o.key ? key < o.key : x < o.x; }
  };
  struct Positions {
    std::vector<std::int32_t> position;
    void set(const Queued& e, std::size_t i) { position[e.x] = static_cast<std::int32_t>(i); }
    void remove(const Queued& e) { position[e.x] = -1; }
  };
  IndexedHeap<Queued, Positions> rqueue_;
  // Indexed: LPA*'s steps re-key the queued edges into every state whose estimate changes, and a
  // lazy queue's stale versions then took a quarter of AIT*'s time at its top (the same pops).
  IndexedEdgeQueue<ForwardKey> fqueue_;
};

void AitSearch::begin_batch() {
  const std::size_t n = graph_.size();
  rg_.assign(n, kInf);
  rhs_.assign(n, kInf);
  rparent_.assign(n, -1);
  rqueue_.clear();
  rqueue_.handles().position.assign(n, -1);
  fqueue_.clear();
  fqueue_.reserve_states(n);
  // LPA* initialisation: rhs(goal) = 0, g(goal) = infinity, the goal in the queue.
  rhs_[kGoal] = 0.0;
  requeue(kGoal, kInf);
  // The forward search starts from the start's outgoing edges; their keys become finite as the
  // reverse search reaches their targets.
  insert_outgoing(kStart);
}

void AitSearch::requeue(std::uint32_t x, double old_h) {
  // UpdateVertex's queue part: inconsistent vertices are queued with their current key.
  const std::int32_t at = rqueue_.handles().position[x];
  if (!consistent(x)) {
    if (at >= 0) rqueue_.replace(static_cast<std::size_t>(at), Queued{reverse_key(x), x});
    else rqueue_.push(Queued{reverse_key(x), x});
  } else if (at >= 0) {
    rqueue_.erase_at(static_cast<std::size_t>(at));
  }
  // The forward queue's edges into x are keyed by h(x); AIT* updates them at once, since whether
  // the reverse search may be suspended depends on the best forward edge (OMPL
  // updateReverseSearchVertex).
  if (h(x) != old_h) {
    for (const std::uint32_t u : fqueue_.sources_into(x)) fqueue_.insert_or_update(u, x, forward_key(u, x));
  }
}

void AitSearch::recompute(std::uint32_t x) {
  // rhs(x) = min over the neighbours y of g(y) + c_hat(y, x): the reverse search's edges cost
  // what the admissible heuristic says, without collision checks; known-invalid edges are gone.
  const double old_h = h(x);
  if (x != kGoal) {
    double best = kInf;
    std::int32_t best_parent = -1;
    graph_.for_each_successor(x, [&](std::uint32_t y) {
      const double c = rg_[y] + graph_.c_hat(y, x);
      if (c < best) {
        best = c;
        best_parent = static_cast<std::int32_t>(y);
      }
    });
    rhs_[x] = best;
    rparent_[x] = best_parent;
  }
  requeue(x, old_h);
}

void AitSearch::reverse_iteration() {
  const std::uint32_t x = rqueue_.top().x;
  rqueue_.erase_at(0);
  const double old_h = h(x);
  if (rg_[x] > rhs_[x]) {
    // Overconsistent: x becomes consistent and may lower its neighbours' rhs (the O(1)-per-edge
    // form of UpdateVertex for a decreased g).
    rg_[x] = rhs_[x];
    const auto lowers = [&](std::uint32_t y) { return y != kGoal && rg_[x] + graph_.c_hat(x, y) < rhs_[y]; };
    graph_.for_each_successor_if(x, lowers, [&](std::uint32_t y) {
      const double old_y = h(y);
      rhs_[y] = rg_[x] + graph_.c_hat(x, y);
      rparent_[y] = static_cast<std::int32_t>(x);
      requeue(y, old_y);
    });
    requeue(x, old_h);
  } else {
    // Underconsistent: g(x) = infinity, and x and every vertex that took its rhs through x
    // recompute theirs.
    rg_[x] = kInf;
    const auto child = [&](std::uint32_t y) { return rparent_[y] == static_cast<std::int32_t>(x); };
    graph_.for_each_successor_if(x, child, [&](std::uint32_t y) { recompute(y); });
    recompute(x);
  }
}

ForwardKey AitSearch::forward_key(std::uint32_t u, std::uint32_t v) const noexcept {
  const double c = graph_.c_hat(u, v);
  const double g_u = graph_.g(u);
  return {g_u + c + h(v), c + h(v), g_u};
}

void AitSearch::insert_outgoing(std::uint32_t u) {
  // OMPL getOutgoingEdges: the RGG neighbours, the forward children and the reverse parent (one
  // of the former, since both searches step over the same neighbour sets here).
  graph_.for_each_successor(u, [&](std::uint32_t v) { fqueue_.insert_or_update(u, v, forward_key(u, v)); });
}

bool AitSearch::continue_reverse() const {
  // ICRA 2020 Alg. 1 / OMPL continueReverseSearch: the reverse search runs while the best forward
  // edge's target is inconsistent or a queued vertex could still lead to a better edge key. Since
  // g(u) >= c_hat(x_s, u), a forward key bounds its target's reverse key from above (triangle
  // inequality), so targets below the reverse queue's top are settled.
  if (rqueue_.empty() || fqueue_.empty()) return false;
  const auto& best = fqueue_.top();
  return !consistent(best.v) || rqueue_.top().key[0] < best.key[0];
}

bool AitSearch::continue_forward() const {
  // The forward search stops when its best edge cannot beat c_best, or when the reverse search
  // reached none of the targets (infinite key): the batch is exhausted (OMPL continueForwardSearch).
  if (fqueue_.empty()) return false;
  const double key = fqueue_.top().key[0];
  return std::isfinite(key) && key < graph_.c_best();
}

void AitSearch::forward_iteration() {
  const auto edge = fqueue_.pop();
  const std::uint32_t u = edge.u, v = edge.v;
  // An edge already in the forward tree needs no evaluation: its target's edges are queued.
  if (graph_.parent(v) == static_cast<std::int32_t>(u)) {
    insert_outgoing(v);
    return;
  }
  const double g_u = graph_.g(u);
  // The edge cannot improve v's cost-to-come even at the heuristic cost.
  if (!(g_u + graph_.c_hat(u, v) < graph_.g(v))) return;
  // The shared cascade (Sec. IV-C, applied to every planner, Sec. V-A): the edge is only of use
  // if it improves v's cost-to-come and, through the a-priori admissible c_hat(v, x_g), could
  // still improve the solution.
  const double threshold = std::min(graph_.c_best() - g_u - graph_.h_goal(v), graph_.g(v) - g_u);
  const ForwardEdge result = graph_.evaluate(u, v, threshold);
  if (result.outcome == ForwardOutcome::kValid) {
    const std::int32_t old_parent = graph_.parent(v);
    graph_.connect(u, v, result.cost);
    // The forward tree's edges belong to the reverse search's graph too (OMPL adds the tree
    // relatives to the neighbour sets), so the endpoints of the changed edges update.
    recompute(v);
    recompute(u);
    if (old_parent >= 0) recompute(static_cast<std::uint32_t>(old_parent));
    insert_outgoing(v);
  } else if (result.outcome == ForwardOutcome::kInvalid && graph_.settings().ait.repair_reverse_search) {
    // The reverse search assumed this edge had cost c_hat; it is gone now. LPA* repairs the
    // heuristic incrementally: both endpoints recompute rhs, and the change propagates through
    // the reverse queue (ICRA 2020 Sec. IV-C; OMPL repairs when the edge is in the reverse tree,
    // which is the only case in which rhs changes).
    recompute(u);
    recompute(v);
  }
}

}  // namespace

std::unique_ptr<Planner> make_ait_star(PlannerSettings settings, std::string name) {
  settings.validate(PlannerFamily::kAit);
  // Sec. V-A: the baselines do not use CARM.
  if (settings.carm.enabled) throw InputError("carm.enabled", "AIT* does not use CARM (a baseline, Sec. V-A)");
  return std::make_unique<AsymmetricPlanner<AitSearch>>(std::move(settings), std::move(name));
}

}  // namespace ritstar
