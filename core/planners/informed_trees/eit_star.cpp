#include "core/planners/informed_trees/informed_trees.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "core/model/error.hpp"

namespace ritstar {
namespace {

// Forward key: (effort, lower-bound cost) while the suboptimality factor is infinite (before the
// first solution), (lower-bound cost, effort) once it is 1 (OMPL eitstar::ForwardQueue::
// getFrontIter; efforts are integers held exactly in a double).
using ForwardKey = std::array<double, 2>;
// Reverse key, cost order (non-multiquery EIT*, OMPL ReverseQueue::getCostComparisonOperator):
// [h(s) + c_hat(s, t) + c_hat(x_s, t), h(s) + c_hat(s, t), admissible solution effort].
using ReverseKey = std::array<double, 3>;

constexpr auto every_state = [](std::uint32_t) { return true; };

class EitSearch final : public AsymmetricSearch {
 public:
  static constexpr RggFlavour kFlavour = RggFlavour::kEit;
  using AsymmetricSearch::AsymmetricSearch;

 private:
  // A new batch resets the sparse-check level, restarts the reverse search and starts the
  // forward queue from the start.
  void begin_batch() override;

  // The reverse search, restarted whenever the forward search finds one of its edges invalid.
  bool continue_reverse() const override;
  void reverse_iteration() override;
  // The current reverse search's values; a state outside its tree reads infinite.
  bool member(std::uint32_t x) const noexcept { return rs_[x].member_tag == tag_; }
  bool closed(std::uint32_t x) const noexcept { return rs_[x].closed_tag == tag_; }
  double h(std::uint32_t x) const noexcept { return member(x) ? rs_[x].h : kInf; }
  double effort(std::uint32_t x) const noexcept { return member(x) ? rs_[x].effort : kInf; }
  void close(std::uint32_t x);
  // Collision checks still needed to validate the edge at full resolution (0 once known valid);
  // `mark` is graph_.mark(a, b), which the successor loops have looked up already.
  double checks_to_come(std::uint32_t a, std::uint32_t b) const { return checks_to_come(a, b, graph_.mark(a, b)); }
  double checks_to_come(std::uint32_t a, std::uint32_t b, std::uint64_t mark) const;
  // What the current level's sparse check of (s, t) would do, from the edge's mark: the checks
  // still to come (checks_to_come), the interior states n it tests (none when settled: the edge
  // known valid or invalid, checked at this level already, or too short for a sparse check). The
  // one place that rule lives, for the check itself and for the reverse queue's keys.
  struct SparsePlan {
    double to_come = 0.0;
    std::uint64_t done = 0, full = 0, n = 0;
    bool settled = true;
  };
  SparsePlan sparse_plan(std::uint32_t s, std::uint32_t t, std::uint64_t mark) const;
  // Whether the edge passes the current level's sparse check (performing it if needed); when it
  // does, to_come is set to checks_to_come(s, t) from the lookups the check made anyway.
  bool sparse_valid(std::uint32_t s, std::uint32_t t, double& to_come);

  // The reverse key of (s, t), given c = c_hat(s, t) already computed (by the caller's own test of
  // the edge) and the edge's mark (graph_.mark(s, t)); `settled` tells whether sparse_valid(s, t)
  // would check nothing now (the edge known valid or invalid, or checked at the current level, or
  // too short for a sparse check).
  ReverseKey reverse_key(std::uint32_t s, std::uint32_t t, double c, std::uint64_t mark, bool& settled) const;
  void restart_reverse();

  // The forward search: ordered by effort until the first solution, then by cost.
  bool continue_forward() const override;
  void forward_iteration() override;
  ForwardKey forward_key(std::uint32_t u, std::uint32_t v, std::uint64_t mark) const;
  void fq_put(std::uint32_t u, std::uint32_t v) { fq_put(u, v, graph_.mark(u, v)); }
  void fq_put(std::uint32_t u, std::uint32_t v, std::uint64_t mark);
  EdgeQueue<ForwardKey>::Entry fq_pop();
  void fq_clear();
  void fq_rebuild();
  // The queued edges' least lower-bound cost: the top's first key once the queue is ordered by
  // cost, else the top of the lower-bound queue.
  double fq_min_lower_bound() const noexcept {
    if (!infinite_factor_) return fqueue_.empty() ? kInf : fqueue_.top().key[0];
    return lower_bounds_.empty() ? kInf : lower_bounds_.top().key;
  }

  // The reverse search: an edge-queue search from the goal whose edges cost c_hat and are only
  // sparsely checked; restarted (new tag) with every batch and whenever the forward search finds
  // one of its edges invalid.
  std::uint32_t tag_ = 0;
  // What the searches read of a state, in one record rather than one array each (a successor
  // test and its key read all of them, and every array was a cache miss): the reverse search's
  // values under their tags, and copies of the graph's h_start and start_checks.
  struct ReverseState {
    std::uint32_t member_tag = 0, closed_tag = 0;
    std::int32_t parent = -1;
    // The reverse queue's count of the state's expansions in the current search, valid while it
    // is a member (a state is expanded only as a member, and it stays one until the restart).
    std::uint32_t expansions = 0;
    double h = kInf, effort = kInf;
    double h_start = 0.0;            // graph_.h_start(x)
    std::uint64_t start_checks = 0;  // graph_.start_checks(x)
  };
  std::vector<ReverseState> rs_;
  // The reverse queue: a binary heap of the queued edges in EdgeQueue's order (key, then (s, t)),
  // each item its whole entry plus the expansion of s that queued it, so that pushes and pops
  // touch the heap alone; EdgeQueue's version list and its map of every queued edge were a cache
  // miss on every push and pop, and the search pushes and pops millions of edges a run (it
  // restarts every batch and after every invalid reverse-tree edge, IJRR 2022 Sec. 5). An edge
  // is re-queued (insert_or_update's update) only when its source is expanded again after its h
  // fell, which is rare: the item of an earlier expansion is current unless a later expansion
  // queued the same edge, which repushed_ records for the expansions after the first.
  struct ReverseItem {
    EdgeQueue<ReverseKey, /*IndexTargets=*/false>::Entry entry;
    std::uint32_t expansion;  // of entry.u, counted from 1 within the current reverse search
    // reverse_key's `settled` when queued. It stays true until the restart empties the queue:
    // the level is fixed in between, and an edge's count only grows (or it turns valid/invalid).
    bool settled;
  };
  mutable std::vector<ReverseItem> rheap_;  // rq_drop_stale drops stale items: a cache, not state
  FlatU64Map<std::uint32_t> repushed_;      // directed edge -> latest later expansion that queued it
  std::uint32_t expansion_ = 0;             // the current expansion's number for its source
  // std::push_heap builds a max-heap: the greater item is the later in queue order. A functor,
  // not a function pointer, so that the heap's sifts inline it.
  struct ReverseLater {
    bool operator()(const ReverseItem& a, const ReverseItem& b) const noexcept { return b.entry < a.entry; }
  };
  static std::uint64_t directed(std::uint32_t u, std::uint32_t v) noexcept {
    return (static_cast<std::uint64_t>(u) << 32) | v;
  }
  bool rq_current(const ReverseItem& item) const;
  void rq_drop_stale() const;
  bool rq_empty() const {
    rq_drop_stale();
    return rheap_.empty();
  }
  const EdgeQueue<ReverseKey, false>::Entry& rq_top() const {
    rq_drop_stale();
    return rheap_.front().entry;
  }
  ReverseItem rq_pop();
  void rq_clear();
  // Starts an expansion of s, a member of the search (its edges queued by rq_push until the next).
  void rq_begin_expansion(std::uint32_t s);
  void rq_push(std::uint32_t s, std::uint32_t t, const ReverseKey& key, bool settled);
  // Sparse collision detection: n interior states at i / (n + 1), n_{l+1} = 2 n_l + 1 after each
  // restart caused by an invalid reverse-tree edge, reset with every batch (OMPL EITstar
  // numSparseCollisionChecksCurrentLevel_).
  std::uint64_t level_ = 1;
  // The search count of an edge's mark (graph_.mark, beside its invalid flag): the n of its
  // finest sparse check, or kValidated once the forward search found it valid. A valid edge has
  // no checks to come, and the edge's checks to come take this one lookup, which the invalid-edge
  // test has made already, instead of the valid-edge table's (the edge tables were most of a
  // reverse key's cost). Every edge of the graph that is valid was validated by
  // forward_iteration, which records it here.
  static constexpr std::uint64_t kValidated = BidirectionalGraph::kInvalidEdge - 1;
  static std::uint64_t sparse_done(std::uint64_t mark) noexcept { return mark & ~BidirectionalGraph::kInvalidEdge; }
  std::vector<double> point_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> segments_;

  // The forward search.
  bool infinite_factor_ = true;  // the suboptimality factor: infinite until the first solution
  EdgeQueue<ForwardKey> fqueue_;
  // The queued edges' lower-bound costs, kept only while the forward queue is ordered by effort.
  EdgeQueue<double, /*IndexTargets=*/false> lower_bounds_;
  std::size_t open_targets_ = 0;        // queued edges whose target the reverse search has not closed
  std::vector<std::uint32_t> stack_;
};

bool EitSearch::rq_current(const ReverseItem& item) const {
  const ReverseState& source = rs_[item.entry.u];
  // A queued edge's source is a member of the current search (rq_begin_expansion).
  if (item.expansion == source.expansions) return true;  // no later expansion of its source queued it again
  const std::uint32_t* again = repushed_.find(directed(item.entry.u, item.entry.v));
  return !(again && *again > item.expansion);
}

void EitSearch::rq_drop_stale() const {
  while (!rheap_.empty() && !rq_current(rheap_.front())) {
    std::pop_heap(rheap_.begin(), rheap_.end(), ReverseLater{});
    rheap_.pop_back();
  }
}

EitSearch::ReverseItem EitSearch::rq_pop() {
  rq_drop_stale();
  std::pop_heap(rheap_.begin(), rheap_.end(), ReverseLater{});
  const ReverseItem item = rheap_.back();
  rheap_.pop_back();
  return item;
}

void EitSearch::rq_clear() {
  rheap_.clear();
  repushed_.clear();
}

void EitSearch::rq_begin_expansion(std::uint32_t s) {
  expansion_ = ++rs_[s].expansions;
}

void EitSearch::rq_push(std::uint32_t s, std::uint32_t t, const ReverseKey& key, bool settled) {
  // EdgeQueue::insert_or_update: a later expansion's item supersedes the earlier one's.
  if (expansion_ > 1) repushed_[directed(s, t)] = expansion_;
  rheap_.push_back(ReverseItem{{key, s, t}, expansion_, settled});
  std::push_heap(rheap_.begin(), rheap_.end(), ReverseLater{});
}

void EitSearch::close(std::uint32_t x) {
  if (closed(x)) return;
  rs_[x].closed_tag = tag_;
  open_targets_ -= fqueue_.count_into(x);
}

double EitSearch::checks_to_come(std::uint32_t a, std::uint32_t b, std::uint64_t mark) const {
  return sparse_plan(a, b, mark).to_come;
}

EitSearch::SparsePlan EitSearch::sparse_plan(std::uint32_t s, std::uint32_t t, std::uint64_t mark) const {
  SparsePlan plan;
  plan.done = sparse_done(mark);
  if (plan.done == kValidated) return plan;  // graph_.valid(s, t): nothing to come, nothing to check
  // OMPL estimateEffort: the full-resolution segment count minus the checks already performed.
  plan.full = graph_.full_checks(s, t);
  plan.to_come = static_cast<double>(plan.full - std::min(plan.done, plan.full));
  plan.n = std::min(level_, plan.full > 0 ? plan.full - 1 : 0);
  plan.settled = (mark & BidirectionalGraph::kInvalidEdge) != 0 || plan.n == 0 || plan.done >= plan.n;
  return plan;
}

bool EitSearch::sparse_valid(std::uint32_t s, std::uint32_t t, double& to_come) {
  // OMPL couldBeValid / isValidAtResolution: the edge is tested at n evenly spaced interior
  // states, midpoints first (bisection order), skipping states a coarser level already tested.
  // A valid edge is never invalid, so the invalid test may come first.
  const std::uint64_t mark = graph_.mark(s, t);
  if (mark & BidirectionalGraph::kInvalidEdge) return false;
  const SparsePlan plan = sparse_plan(s, t, mark);
  to_come = plan.to_come;
  if (plan.settled) return true;
  const std::uint64_t done = plan.done, full = plan.full, n = plan.n;
  const Problem& problem = graph_.problem();
  const int d = problem.dim();
  const double* a = graph_.state(s);
  const double* b = graph_.state(t);
  point_.resize(static_cast<std::size_t>(d));
  auto& segments = segments_;
  segments.assign(1, {1, n});
  Counters& counters = graph_.counters();
  for (std::size_t next = 0; next < segments.size(); ++next) {
    const auto [lo, hi] = segments[next];
    const std::uint64_t mid = (lo + hi) / 2;
    if (lo < mid) segments.emplace_back(lo, mid - 1);
    if (hi > mid) segments.emplace_back(mid + 1, hi);
    if (done > 0 && (mid * (done + 1)) % (n + 1) == 0) continue;  // tested at the coarser level
    const double fraction = static_cast<double>(mid) / static_cast<double>(n + 1);
    for (int i = 0; i < d; ++i) point_[static_cast<std::size_t>(i)] = a[i] + fraction * (b[i] - a[i]);
    bool ok;
    {
      ScopedTimer timer(counters.time_collision_s);
      ok = problem.validity->is_state_valid(point_.data());
    }
    ++counters.collision_checks;
    if (!ok) {
      graph_.mark_invalid(s, t);
      return false;
    }
  }
  graph_.set_search_count(s, t, n);
  to_come = static_cast<double>(full - std::min(n, full));
  return true;
}

ReverseKey EitSearch::reverse_key(std::uint32_t s, std::uint32_t t, double c, std::uint64_t mark, bool& settled) const {
  const double to_target = h(s) + c;
  const SparsePlan plan = sparse_plan(s, t, mark);
  const double to_come = plan.to_come;
  settled = plan.settled;
  // The admissible solution effort adds the fewest checks any path from the start to t needs
  // (OMPL lowerBoundEffortToCome: the start-to-t segment count).
  const double solution_effort = effort(s) + to_come + static_cast<double>(rs_[t].start_checks);
  return {to_target + rs_[t].h_start, to_target, solution_effort};
}

void EitSearch::restart_reverse() {
  // OMPL restartReverseSearch: a new tag empties the reverse tree; the goal is its root again.
  ++tag_;
  rq_clear();
  ReverseState& goal = rs_[kGoal];
  goal.member_tag = tag_;
  goal.expansions = 0;
  goal.parent = -1;
  goal.h = 0.0;
  goal.effort = 0.0;
  open_targets_ = fqueue_.size();  // nothing is closed under the new tag
  rq_begin_expansion(kGoal);
  graph_.for_each_distinct_marked_successor_if(kGoal, every_state, [&](std::uint32_t t, std::uint64_t mark) {
    bool settled;
    const ReverseKey key = reverse_key(kGoal, t, graph_.c_hat(kGoal, t), mark, settled);
    rq_push(kGoal, t, key, settled);
  });
}

void EitSearch::reverse_iteration() {
  const ReverseItem item = rq_pop();
  const std::uint32_t s = item.entry.u, t = item.entry.v;
  // Most pops (about 80 %) discard their edge without any effect: s is closed already (close is a
  // no-op), the edge is no freebie, sparse_valid checks nothing (settled) and the edge does not
  // improve t. That is decided here without the edge tables' lookups: when s has not been
  // expanded since the edge was queued, h(s) has not changed (an improvement of s expands it at
  // once), so h(s) + c_hat(s, t) is the key's second entry, bit for bit. Any other pop takes the
  // full path below.
  const ReverseState& source = rs_[s];
  const bool freebie = member(t) && rs_[t].parent == static_cast<std::int32_t>(s);
  if (item.settled && closed(s) && !freebie && source.expansions == item.expansion && !(item.entry.key[1] < h(t)))
    return;
  close(s);
  const auto expand = [&](bool filter) {
    // OMPL: the target's outgoing edges, except the one back to the source and, with a solution,
    // those that cannot lead to a better one.
    bool any = false;
    // An edge that cannot lower y's cost-to-go now never will (h only decreases within a
    // search), so it is not queued: OMPL would pop it, check it sparsely and then discard it by
    // doesImproveReverseTree. Only collision checks of discarded edges are saved.
    // The test's c_hat(t, y) is kept for the key: the graph asks wanted(y) right before f(y).
    const double h_t = h(t);
    double c_ty = 0.0;
    const auto improves = [&](std::uint32_t y) {
      if (y == s) return false;
      c_ty = graph_.c_hat(t, y);
      return h_t + c_ty < h(y);
    };
    rq_begin_expansion(t);
    graph_.for_each_distinct_marked_successor_if(t, improves, [&](std::uint32_t y, std::uint64_t mark) {
      bool settled;
      const ReverseKey key = reverse_key(t, y, c_ty, mark, settled);
      if (filter && std::isfinite(graph_.c_best()) && graph_.c_best() < key[0]) return;
      rq_push(t, y, key, settled);
      any = true;
    });
    if (!any) close(t);  // nothing to expand: t counts as expanded
  };
  // An edge already in the reverse tree is a freebie.
  if (freebie) {
    expand(false);
    return;
  }
  double to_come;
  if (!sparse_valid(s, t, to_come)) return;
  const double c = graph_.c_hat(s, t);
  if (!(h(s) + c < h(t))) return;  // doesImproveReverseTree
  const double effort_through = effort(s) + to_come;
  const double h_through = h(s) + c;
  ReverseState& target = rs_[t];
  if (!member(t)) {
    target.member_tag = tag_;
    target.expansions = 0;
    target.effort = kInf;
  }
  target.parent = static_cast<std::int32_t>(s);
  target.h = h_through;
  target.effort = std::min(effort_through, target.effort);
  // The forward edges into t are keyed by its new estimates.
  for (const std::uint32_t u : fqueue_.sources_into(t)) fq_put(u, t);
  expand(true);
}

ForwardKey EitSearch::forward_key(std::uint32_t u, std::uint32_t v, std::uint64_t mark) const {
  // OMPL ForwardQueue::lowerBoundCost and estimateEffort. The best cost estimate of OMPL equals
  // the lower bound here (the path-length objective's best estimate is its heuristic), so the
  // estimated-cost order coincides with the lower-bound order.
  const double lb = graph_.g(u) + graph_.c_hat(u, v) + h(v);
  const double eff = checks_to_come(u, v, mark) + effort(v);
  return infinite_factor_ ? ForwardKey{eff, lb} : ForwardKey{lb, eff};
}

void EitSearch::fq_put(std::uint32_t u, std::uint32_t v, std::uint64_t mark) {
  const ForwardKey key = forward_key(u, v, mark);
  if (fqueue_.insert_or_update(u, v, key) && !closed(v)) ++open_targets_;
  if (infinite_factor_) lower_bounds_.insert_or_update(u, v, key[1]);
}

EdgeQueue<ForwardKey>::Entry EitSearch::fq_pop() {
  const auto entry = fqueue_.pop();
  if (infinite_factor_) lower_bounds_.erase(entry.u, entry.v);
  if (!closed(entry.v)) --open_targets_;
  return entry;
}

void EitSearch::fq_clear() {
  fqueue_.clear();
  lower_bounds_.clear();
  open_targets_ = 0;
}

void EitSearch::fq_rebuild() {
  const auto entries = fqueue_.entries();
  fq_clear();
  for (const auto& e : entries) fq_put(e.u, e.v);
}

void EitSearch::forward_iteration() {
  const auto edge = fq_pop();
  const std::uint32_t u = edge.u, v = edge.v;
  // An edge already in the forward tree: expand its target unless it is the goal.
  if (graph_.parent(v) == static_cast<std::int32_t>(u)) {
    if (v != kGoal)
      graph_.for_each_marked_successor_if(v, every_state,
                                          [&](std::uint32_t y, std::uint64_t mark) { fq_put(v, y, mark); });
    return;
  }
  const double g_u = graph_.g(u);
  if (!(g_u + graph_.c_hat(u, v) < graph_.g(v))) return;  // couldImproveForwardTree
  // EIT* only adds a target whose path through the edge, with the reverse search's admissible
  // cost-to-go, beats the solution (doesImproveForwardPath): never one the reverse search missed.
  const double h_v = h(v);
  if (!std::isfinite(h_v)) return;
  // The shared cascade with exactly that requirement as its threshold (Sec. IV-C, V-A).
  const double threshold = std::min(graph_.c_best() - g_u - h_v, graph_.g(v) - g_u);
  const ForwardEdge result = graph_.evaluate(u, v, threshold);
  if (result.outcome == ForwardOutcome::kValid) {
    graph_.set_search_count(u, v, kValidated);  // graph_.valid(u, v) from now on
    graph_.connect(u, v, result.cost);
    if (infinite_factor_ && std::isfinite(graph_.c_best())) {
      // The first solution sets the suboptimality factor to 1 (OMPL updateExactSolution:
      // "empirically, this results in faster convergence"): the forward queue is reordered by cost.
      infinite_factor_ = false;
      fq_rebuild();
    }
    // The descendants' costs changed: their tree edges in the queue are re-keyed (OMPL
    // updateCurrentCostOfChildren + updateIfExists).
    stack_.assign(graph_.tree().children(v).begin(), graph_.tree().children(v).end());
    while (!stack_.empty()) {
      const std::uint32_t w = stack_.back();
      stack_.pop_back();
      const auto p = static_cast<std::uint32_t>(graph_.parent(w));
      if (fqueue_.contains(p, w)) fq_put(p, w);
      for (const std::uint32_t c : graph_.tree().children(w)) stack_.push_back(c);
    }
    if (v != kGoal) {
      graph_.for_each_marked_successor_if(v, every_state, [&](std::uint32_t y, std::uint64_t mark) {
        if (y != u) fq_put(v, y, mark);
      });
    }
  } else if (result.outcome == ForwardOutcome::kInvalid) {
    // An invalid edge of the reverse tree means its heuristic was wrong: the sparse checks get
    // finer, n <- 2 n + 1, and the reverse search restarts (IJRR 2022 Sec. 5; OMPL
    // iterateForwardSearch).
    const bool in_reverse_tree = (member(u) && rs_[u].parent == static_cast<std::int32_t>(v)) ||
                                 (member(v) && rs_[v].parent == static_cast<std::int32_t>(u));
    if (in_reverse_tree) {
      level_ = 2 * level_ + 1;
      restart_reverse();
      fq_rebuild();
    }
  }
}

bool EitSearch::continue_reverse() const {
  // OMPL continueReverseSearch (non-multiquery): the reverse search is suspended when (1) the
  // best forward edge has a closed target and the forward queue's lower bound beats the reverse
  // queue's, (2) no forward edge has an open target, or (3) the suboptimality factor is infinite
  // and the best forward edge's target is in the reverse tree.
  if (rq_empty()) return false;
  if (fqueue_.empty()) return true;
  const auto& best = fqueue_.top();
  const bool suspend_1 = closed(best.v) && fq_min_lower_bound() < rq_top().key[0];
  const bool suspend_2 = open_targets_ == 0;
  const bool suspend_3 = infinite_factor_ && member(best.v);
  return !(suspend_1 || suspend_2 || suspend_3);
}

bool EitSearch::continue_forward() const {
  return !fqueue_.empty() && fq_min_lower_bound() < graph_.c_best();
}

void EitSearch::begin_batch() {
  // OMPL improveApproximation: reset the sparse-check level, restart the reverse search and
  // start the forward queue from the start's edges; the forward tree is kept.
  const std::size_t n = graph_.size();
  for (auto x = static_cast<std::uint32_t>(rs_.size()); x < n; ++x) {
    ReverseState state;
    state.h_start = graph_.h_start(x);
    state.start_checks = graph_.start_checks(x);
    rs_.push_back(state);
  }
  fqueue_.reserve_states(n);
  lower_bounds_.reserve_states(n);
  level_ = static_cast<std::uint64_t>(graph_.settings().eit.initial_sparse_checks);
  restart_reverse();
  fq_clear();
  graph_.for_each_marked_successor_if(kStart, every_state,
                                      [&](std::uint32_t y, std::uint64_t mark) { fq_put(kStart, y, mark); });
}

}  // namespace

std::unique_ptr<Planner> make_extended_eit_star(PlannerSettings settings, std::string name,
                                                RggExtensionFactory extension) {
  settings.validate(PlannerFamily::kEit);
  // Sec. V-A: the baselines do not use CARM.
  if (settings.carm.enabled) throw InputError("carm.enabled", "EIT* does not use CARM (a baseline, Sec. V-A)");
  return std::make_unique<AsymmetricPlanner<EitSearch>>(std::move(settings), std::move(name), std::move(extension));
}

std::unique_ptr<Planner> make_eit_star(PlannerSettings settings, std::string name) {
  return make_extended_eit_star(std::move(settings), std::move(name), {});
}

}  // namespace ritstar
