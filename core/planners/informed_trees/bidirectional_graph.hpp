#pragma once
// What AIT* and EIT* (Strub & Gammell, IJRR 2022) share: the batch's edge-implicit random
// geometric graph (RGG) over the informed samples, the forward tree grown on it, the lists of
// edges known to be valid or invalid, and the keyed edge queues both searches are ordered by.
// The reverse searches themselves differ (LPA* with repair in AIT*, a restarted edge-queue search
// with sparse collision checking and effort estimates in EIT*) and live in ait_star.cpp and
// eit_star.cpp; APT* (Zhang et al., RA-L 2025) is EIT* on this graph with an RggExtension
// (apt_star.cpp). AsymmetricSearch holds the loop all three share.
//
// Geometry: all are baselines, so the heuristic c_hat(a, b) = sqrt(lambda_min) ||a - b||, the
// informed set and the neighbour search are Euclidean scaled by sqrt(lambda_min) (Sec. V-A; the
// scaling keeps them admissible when G has eigenvalues below 1). Every true edge evaluation goes
// through the shared EdgeEvaluator (cascade, exact GL-n, collision).
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <algorithm>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/model/flat_hash.hpp"
#include "core/planners/planner.hpp"
#include "core/planners/settings.hpp"
#include "core/planners/run_context.hpp"

namespace ritstar {

// How the RGG connects and prunes its states (OMPL aitstar::ImplicitGraph and
// eitstar::RandomGeometricGraph).
enum class RggFlavour { kAit, kEit };
struct RggSettings {
  bool use_k_nearest = true;  // k = ceil(f (e + e/d) log n); false: the r-disc model
  double rewire_factor = 1.0;
  bool prune = true;
  // OMPL's AIT* r-disc radius takes the leading 2 inside the d-th root,
  // f (2 (1 + 1/d) mu / zeta_d log n / n)^{1/d}; EIT*'s is the PRM* form of eq. (8).
  bool rrt_star_radius = false;
  // AIT* prunes a state whose admissible solution estimate reaches c_best (ImplicitGraph
  // canPossiblyImproveSolution), EIT* only one strictly above it (RandomGeometricGraph canBePruned).
  bool prune_at_equality = false;
  // Whether the n of k and of the radius counts the start and the goal (EitSettings explains).
  bool counts_start_and_goal = false;

  // The graph of AIT* or EIT* with a planner's settings (AitSettings, EitSettings).
  template <class Settings>
  static RggSettings from(const Settings& s, RggFlavour flavour) {
    const bool ait = flavour == RggFlavour::kAit;
    bool counts_start_and_goal = false;
    if constexpr (requires { s.rgg_counts_start_and_goal; }) counts_start_and_goal = s.rgg_counts_start_and_goal;
    return {s.use_k_nearest, s.rewire_factor, s.use_graph_pruning, ait, ait, counts_start_and_goal};
  }
};

class BidirectionalGraph;

// What a planner built on EIT*'s graph may change (APT*, Zhang et al. RA-L 2025, extends
// FDIT*/EIT*: core/planners/informed_trees/apt_star.cpp). Without an extension the graph is AIT*'s/EIT*'s unchanged.
// One object serves one run.
class RggExtension {
 public:
  virtual ~RggExtension() = default;
  // Valid samples to draw for the coming batch; c_best is the internal best cost (infinite
  // before a solution), measured by `sampler`'s informed set.
  virtual int batch_size(const InformedSampler& sampler, double c_best) = 0;
  // A drawn state that failed the validity check, in the neighbour-search coordinates.
  virtual void on_invalid_sample(const double* z) = 0;
  // The batch's states are indexed (graph.index()) and its r-disc radius is graph.radius();
  // every state's neighbours are selected next.
  virtual void on_batch(const BidirectionalGraph& graph) = 0;
  // `found` holds state i's r-disc neighbours from graph.index() (by distance, then id, i
  // itself included); the extension may replace them with other live states. The graph then
  // takes the symmetric closure (unless on_demand()). With finds_ball(), found arrives empty instead, and the
  // extension puts those r-disc neighbours (or its own) there itself.
  virtual void select_neighbours(const BidirectionalGraph& graph, std::uint32_t i, std::vector<std::uint32_t>& found) = 0;
  // True for an extension whose own, larger query yields the r-disc neighbours anyway: the graph
  // then skips its query of them.
  virtual bool finds_ball() const noexcept { return false; }
  // True: a state's neighbours are selected when a search first steps from it in a batch, and
  // are its own selection only, without the symmetric closure (OMPL EIT*'s getNeighbors, which
  // queries on first use and caches per batch tag, and which APT*'s authors build on). The
  // closure needs every state's selection, so the eager form selects them all each batch, even
  // where the searches visit a few (APT*'s late batches of a few samples; issue 13). An
  // asymmetric relation: the reverse searches then take i's own selection as its predecessors.
  virtual bool on_demand() const noexcept { return false; }
};
using RggExtensionFactory = std::function<std::unique_ptr<RggExtension>(const Problem&, const PlannerSettings&)>;

enum class ForwardOutcome { kValid, kInvalid, kRejected };
struct ForwardEdge {
  ForwardOutcome outcome = ForwardOutcome::kRejected;
  double cost = 0.0;  // the exact edge cost when valid
};

class BidirectionalGraph : private RunContext {
 public:
  static constexpr std::uint32_t kStart = 0;
  static constexpr std::uint32_t kGoal = 1;

  // `extension` (optional, not owned) must outlive the graph.
  BidirectionalGraph(const Problem& problem, const PlannerSettings& settings, const RggSettings& rgg,
                     std::uint64_t seed, const ImprovementCallback& on_improvement,
                     RggExtension* extension = nullptr);

  // --- The graph.
  std::uint32_t size() const noexcept { return tree_.size(); }
  bool live(std::uint32_t i) const noexcept { return tree_.status(i) != StateStatus::kDead; }
  const double* state(std::uint32_t i) const noexcept { return tree_.state(i); }
  // The neighbour-search coordinates H x of state i (c_hat is their Euclidean distance).
  const double* coordinates(std::uint32_t i) const noexcept {
    return rows_.data() + static_cast<std::size_t>(i) * 2 * d_;
  }
  // The current batch's index of the live states and its r-disc radius (infinite for the
  // k-nearest model and the complete first graph).
  const NeighbourIndex& index() const noexcept { return index_; }
  double radius() const noexcept { return radius_; }
  // The admissible edge-cost heuristic sqrt(lambda_min) ||a - b|| (Remark 1, Euclidean form).
  double c_hat(std::uint32_t a, std::uint32_t b) const noexcept;
  double h_start(std::uint32_t i) const noexcept { return to_start_[i]; }  // c_hat(start, i)
  double h_goal(std::uint32_t i) const noexcept { return to_goal_[i]; }    // c_hat(i, goal)
  // The RGG neighbours of a live state (sorted, without itself), symmetric: b is a neighbour of a
  // exactly when a is one of b -- unless the extension selects them on demand
  // (RggExtension::on_demand), when they are i's own selection, made here on first use in a
  // batch. Invalid edges are not filtered here.
  const std::vector<std::uint32_t>& neighbours(std::uint32_t i) {
    select_on_demand(i);
    return neighbours_[i];
  }
  // Each edge's mark: the flag kInvalidEdge once it is known to be in collision, and in the other
  // bits a count the search keeps for it (EIT*'s sparse checks done, or its own validated value;
  // 0 when never set). One table for both, so that the searches' hot paths -- is the edge
  // invalid, how many checks are still to come -- take one lookup, not one in each of two tables
  // of millions of edges (a cache miss each).
  static constexpr std::uint64_t kInvalidEdge = std::uint64_t{1} << 63;
  std::uint64_t mark(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t* m = marks_.find(edge_key(a, b));
    return m ? *m : 0;
  }
  bool invalid(std::uint32_t a, std::uint32_t b) const { return (mark(a, b) & kInvalidEdge) != 0; }
  bool valid(std::uint32_t a, std::uint32_t b) const { return valid_cost_.contains(edge_key(a, b)); }
  void mark_invalid(std::uint32_t a, std::uint32_t b) { marks_[edge_key(a, b)] |= kInvalidEdge; }
  // Sets the search's count of the edge (below kInvalidEdge), keeping its invalid flag.
  void set_search_count(std::uint32_t a, std::uint32_t b, std::uint64_t count) {
    std::uint64_t& m = marks_[edge_key(a, b)];
    m = (m & kInvalidEdge) | count;
  }
  // States a discrete check at full resolution tests on the edge: max(n_c, ceil(|b - a| / l_max))
  // (Table III) -- EIT*'s unit of effort (OMPL's validSegmentCount).
  std::uint64_t full_checks(std::uint32_t a, std::uint32_t b) const noexcept;
  // full_checks(start, i), kept per state: EIT*'s every reverse key asks for it.
  std::uint64_t start_checks(std::uint32_t i) const noexcept { return start_checks_[i]; }
  // Calls f(j) for every state j the searches may step to from i: the RGG neighbours plus the
  // forward tree's parent and children of i (OMPL adds the tree relatives since an edge of an
  // earlier, denser batch need not be in the current RGG), skipping i, the start (no edge
  // improves it), dead states and edges known to be invalid. A relative may be reported twice.
  template <class F>
  void for_each_successor(std::uint32_t i, F&& f) {
    for_each_successor_if(i, [](std::uint32_t) { return true; }, f);
  }
  // The same for the successors j that also pass `wanted(j)`, which is asked before the
  // invalid-edge lookup: the searches discard most successors by their costs alone, and the
  // lookup is a cache miss in a large table. wanted(j) must not change the graph or the search;
  // it may leave a value for f (f(j), if called, follows wanted(j) with no other call between).
  // Each successor is tested once, except a tree relative that is also a neighbour.
  template <class Wanted, class F>
  void for_each_successor_if(std::uint32_t i, Wanted&& wanted, F&& f) {
    for_each_marked_successor_if(i, wanted, [&](std::uint32_t j, std::uint64_t) { f(j); });
  }
  // The same, calling f(j, mark(i, j)) with the mark the invalid-edge test looked up anyway.
  template <class Wanted, class F>
  void for_each_marked_successor_if(std::uint32_t i, Wanted&& wanted, F&& f) {
    visit_marked_successors<false>(i, wanted, f);
  }
  // The same, reporting each successor once: a tree relative that is also an RGG neighbour is
  // skipped the second time (for a caller whose second visit would only repeat the first).
  template <class Wanted, class F>
  void for_each_distinct_marked_successor_if(std::uint32_t i, Wanted&& wanted, F&& f) {
    visit_marked_successors<true>(i, wanted, f);
  }

  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    return (static_cast<std::uint64_t>(lo) << 32) | hi;
  }

  // --- Batches. The graph starts as {start, goal}, fully connected (OMPL's first search runs
  // before any sample is drawn, with k = infinity). add_batch draws B valid samples from the
  // informed set, prunes (when enabled) and rebuilds the RGG; it counts one batch.
  void add_batch();

  // --- The forward tree (rooted at the start).
  const StateTree& tree() const noexcept { return tree_; }
  double g(std::uint32_t i) const noexcept { return tree_.cost_to_come(i); }
  std::int32_t parent(std::uint32_t i) const noexcept { return tree_.parent(i); }
  bool in_tree(std::uint32_t i) const noexcept { return tree_.status(i) == StateStatus::kVertex; }
  // The true edge evaluation: a known-valid edge reuses its exact cost, otherwise the shared
  // cascade + GL-n + collision check (only useful if its cost is below `threshold`). Edges found
  // in collision are marked invalid.
  ForwardEdge evaluate(std::uint32_t u, std::uint32_t v, double threshold);
  // Makes u the parent of v and records the solution if the goal improved.
  void connect(std::uint32_t u, std::uint32_t v, double cost);
  double c_best() const noexcept { return c_best_; }

  const Problem& problem() const noexcept { return problem_; }
  const PlannerSettings& settings() const noexcept { return s_; }
  Counters& counters() noexcept { return counters_; }
  const Counters& counters() const noexcept { return counters_; }
  using RunContext::finish;
  using RunContext::time_up;
  // Sec. V-A's budget by its rule (BudgetRule), for the batches drawn so far.
  bool budget_spent() const noexcept { return RunContext::budget_spent(counters_.batches); }

 private:
  template <bool kDistinct, class Wanted, class F>
  void visit_marked_successors(std::uint32_t i, Wanted&& wanted, F&& f);
  // Selects i's neighbours for this batch if they are selected on demand and not yet selected.
  void select_on_demand(std::uint32_t i) {
    if (on_demand_ && selected_in_[i] != neighbour_batch_) select_neighbours_now(i);
  }
  void select_neighbours_now(std::uint32_t i);
  // The extension's selection for state i into found: the r-disc query (radius_) unless the
  // extension finds the ball itself, then RggExtension::select_neighbours.
  void extension_selection(std::uint32_t i, std::vector<std::uint32_t>& found);
  // Appends found's states but i to list, sorted and without repeats.
  static void sorted_without(std::uint32_t i, const std::vector<std::uint32_t>& found,
                             std::vector<std::uint32_t>& list);
  std::uint32_t add_state(const double* x, StateStatus status);
  void sample_batch();
  void prune();
  void rebuild_neighbours(bool complete);
  // rebuild_neighbours' k-nearest update from the kept lists (knn_kept_): the same lists.
  void update_nearest_closure(const std::vector<std::uint32_t>& ids, std::size_t k, std::size_t query_k);
  // The `count` nearest live states of state i into found, and with their squared distances
  // (in the index's order: squared distance, then id) into out.
  void nearest_query(std::uint32_t i, std::size_t count, std::vector<std::uint32_t>& found,
                     std::vector<std::pair<double, std::uint32_t>>& out) const;
  void update_index();

  RggSettings rgg_;
  RggExtension* extension_;
  HeuristicGeometry geometry_;

  // Per state a row [H x, x]: c_hat and the neighbour search use the coordinates H x, full_checks
  // the state x (a copy of the tree's). Side by side because the searches ask both of every
  // successor they key, and each separate array was a cache miss per successor.
  std::vector<double> rows_;
  const double* state_copy(std::uint32_t i) const noexcept { return coordinates(i) + d_; }
  std::vector<double> to_start_, to_goal_;
  std::vector<std::uint64_t> start_checks_;
  std::vector<std::vector<std::uint32_t>> neighbours_;
  // index_ (the run context's) holds every live state, kept from batch to batch (dead states
  // removed, new ones inserted: neighbours.hpp) rather than rebuilt; in_index_[i] marks the states
  // in it and indexed_ states have been offered to it.
  std::vector<std::uint8_t> in_index_;
  std::uint32_t indexed_ = 0;
  // Each state's nearest states (itself included) by (squared distance, id): a prefix of its
  // distance order among the live states (every live state not listed comes after the last one
  // listed), of at least k of them when queried; whether the lists were kept at the last rebuild
  // (k-nearest model) and the first state added since, for the incremental update.
  std::vector<std::vector<std::pair<double, std::uint32_t>>> knn_;
  bool knn_kept_ = false;
  std::uint32_t knn_first_new_ = 0;
  // Each live state's own list of the last rebuild (sorted ids, itself excluded) and the states
  // whose own lists hold it (sorted), whose union is neighbours_; kept from batch to batch for the
  // k-nearest model's incremental closure (update_nearest_closure), with the prefix length each
  // list took, whether the state had lists at the last rebuild, and the states whose union is due.
  std::vector<std::vector<std::uint32_t>> own_sorted_, reverse_;
  std::vector<std::uint32_t> taken_;
  std::vector<std::uint8_t> listed_, closure_dirty_;
  double radius_ = 0.0;  // the batch's r-disc radius (infinite for k-nearest or a complete graph)
  // On-demand selection (RggExtension::on_demand): whether this batch's lists are selected on
  // first use, the number of the current rebuild, and per state the rebuild it was selected in.
  bool on_demand_ = false;
  std::uint32_t neighbour_batch_ = 0;
  std::vector<std::uint32_t> selected_in_;
  std::vector<std::uint32_t> on_demand_found_;
  FlatU64Map<std::uint64_t> marks_;  // edge -> its mark (kInvalidEdge flag | search count)
  FlatU64Map<double> valid_cost_;
};

// Inline: the reverse searches ask both for every successor they key (millions a run).
inline double BidirectionalGraph::c_hat(std::uint32_t a, std::uint32_t b) const noexcept {
  return euclidean_distance(coordinates(a), coordinates(b), d_);
}

inline std::uint64_t BidirectionalGraph::full_checks(std::uint32_t a, std::uint32_t b) const noexcept {
  const double* xa = state_copy(a);
  const double* xb = state_copy(b);
  double sum = 0.0;
  for (int i = 0; i < d_; ++i) sum += (xb[i] - xa[i]) * (xb[i] - xa[i]);
  const double steps = std::ceil(std::sqrt(sum) / s_.motion.max_step);
  return std::max(static_cast<std::uint64_t>(s_.motion.checks_per_edge), static_cast<std::uint64_t>(steps));
}

template <bool kDistinct, class Wanted, class F>
void BidirectionalGraph::visit_marked_successors(std::uint32_t i, Wanted&& wanted, F&& f) {
  select_on_demand(i);
  const auto visit_live = [&](std::uint32_t j) {
    if (j == kStart || !wanted(j)) return;
    const std::uint64_t m = mark(i, j);
    if (m & kInvalidEdge) return;
    f(j, m);
  };
  // The RGG neighbours are live: states die only in prune(), which rebuild_neighbours follows,
  // and the lists hold live states only (and never i). The test would be a cache miss each.
  // Selecting another state's list on demand (in f) leaves this one in place.
  const std::vector<std::uint32_t>& near = neighbours_[i];
  for (const std::uint32_t j : near) visit_live(j);
  const auto visit = [&](std::uint32_t j) {
    if (j == i || !live(j)) return;
    if constexpr (kDistinct)
      if (std::binary_search(near.begin(), near.end(), j)) return;  // visited as a neighbour
    visit_live(j);
  };
  if (tree_.parent(i) != StateTree::kNoParent) visit(static_cast<std::uint32_t>(tree_.parent(i)));
  for (const std::uint32_t j : tree_.children(i)) visit(j);
}

// A queue of directed edges (u, v) ordered by a lexicographic key, then by (u, v) so the order is
// total and seeded runs are bit-identical; one entry per edge, so keys can be updated in place
// (OMPL's insertOrUpdate / updateIfExists), and (with IndexTargets) an index of the queued edges
// into each target; a queue nobody asks that of (EIT*'s lower-bound queue) skips
// its upkeep, a push on every insertion and a scan on every erasure.
// A binary heap with lazy deletion: an update appends a new version of the entry and pushes it,
// marking the old version dead, so an update costs one heap push and one map write instead of a
// re-sift of a located entry; dead versions are dropped when they reach the top. The pop order is
// the total order over the current entries, whatever the heap's layout. The heap holds only each
// version's first keys and its place in the version list (16 or 24 bytes): the first keys decide
// almost every comparison, and a tie falls back to the full entry order, so the
// order is exactly Entry's. Whether a version is current is a flag beside it, not a map lookup:
// the searches pop millions of entries a run (EIT* restarts its reverse search every batch and
// after every invalid reverse-tree edge, IJRR 2022 Sec. 5), and the heap was most of their time.
namespace edge_queue_detail {
inline const double* key_begin(const double& k) noexcept { return &k; }
template <std::size_t N>
const double* key_begin(const std::array<double, N>& k) noexcept {
  return k.data();
}
// A directed edge (u, v) as one map key.
inline std::uint64_t directed(std::uint32_t u, std::uint32_t v) noexcept {
  return (static_cast<std::uint64_t>(u) << 32) | v;
}
// Removes one u from a target's list of queued sources (order not kept).
inline void remove_source(std::vector<std::uint32_t>& sources, std::uint32_t u) noexcept {
  for (std::size_t k = 0; k < sources.size(); ++k) {
    if (sources[k] == u) {
      sources[k] = sources.back();
      sources.pop_back();
      return;
    }
  }
}
}  // namespace edge_queue_detail

template <class Key, bool IndexTargets = true>
class EdgeQueue {
 public:
  struct Entry {
    Key key;
    std::uint32_t u, v;
    // Exactly `key != o.key ? key < o.key : (u, v) < (o.u, o.v)` (std::array's lexicographic
    // operators), in one pass over the key instead of two: the heap compares on every sift.
    // Elements neither less nor greater but unequal (NaN) make the keys unequal yet equivalent,
    // so the entries compare false both ways, as with the operators.
    bool operator<(const Entry& o) const noexcept {
      constexpr std::size_t n = sizeof(Key) / sizeof(double);
      const double* a = edge_queue_detail::key_begin(key);
      const double* b = edge_queue_detail::key_begin(o.key);
      bool equal = true;
      for (std::size_t k = 0; k < n; ++k) {
        if (a[k] < b[k]) return true;
        if (b[k] < a[k]) return false;
        equal = equal && a[k] == b[k];
      }
      if (!equal) return false;
      if (u != o.u) return u < o.u;
      return v < o.v;
    }
  };
  static_assert(std::is_same_v<Key, double> || std::is_same_v<Key, std::array<double, sizeof(Key) / sizeof(double)>>,
                "EdgeQueue keys are a double or an array of doubles");

  void clear() {
    if constexpr (IndexTargets)
      for (std::size_t i = 0; i < versions_.size(); ++i)
        if (is_current_[i]) incoming_[versions_[i].v].clear();
    heap_.clear();
    versions_.clear();
    is_current_.clear();
    current_.clear();
    count_ = 0;
  }
  void reserve_states(std::size_t n) {
    if constexpr (IndexTargets)
      if (incoming_.size() < n) incoming_.resize(n);
  }
  bool empty() const noexcept { return count_ == 0; }
  std::size_t size() const noexcept { return count_; }
  const Entry& top() const {
    drop_stale();
    return versions_[heap_.front().version];
  }
  bool contains(std::uint32_t u, std::uint32_t v) const { return current_version(u, v) != nullptr; }
  // The queued key of (u, v), or null.
  const Key* find(std::uint32_t u, std::uint32_t v) const {
    const std::uint32_t* c = current_version(u, v);
    return c ? &versions_[*c].key : nullptr;
  }

  // Returns true when the edge was not queued before.
  bool insert_or_update(std::uint32_t u, std::uint32_t v, const Key& key) {
    if (versions_.size() == std::numeric_limits<std::uint32_t>::max() ||
        versions_.size() >= 2 * size() + kMinCompaction)
      compact();
    const auto at = static_cast<std::uint32_t>(versions_.size());
    const auto [c, fresh] = current_.try_emplace(directed(u, v), at);
    bool inserted = fresh;
    if (!fresh) {
      if (is_current_[*c])
        is_current_[*c] = 0;
      else
        inserted = true;  // popped or erased since: queued anew
      *c = at;
    }
    if (inserted) {
      ++count_;
      if constexpr (IndexTargets) incoming_[v].push_back(u);
    }
    versions_.push_back(Entry{key, u, v});
    is_current_.push_back(1);
    push(at);
    return inserted;
  }
  void erase(std::uint32_t u, std::uint32_t v) {
    const std::uint32_t* c = current_version(u, v);
    if (c) erase_version(*c, u, v);
  }
  Entry pop() {
    drop_stale();
    const std::uint32_t version = heap_.front().version;
    const Entry e = versions_[version];
    // The top is its edge's current version: erased by that, without erase's map lookup (a
    // cache miss per pop in a table of every edge queued since the last compaction).
    erase_version(version, e.u, e.v);
    return e;
  }
  // The sources of the queued edges into v. Not a copy (this ran once per reverse step): the list
  // stays valid while callers re-key those edges, since insert_or_update of a queued edge and the
  // heap never touch it; only inserting or erasing an edge into v changes it.
  const std::vector<std::uint32_t>& sources_into(std::uint32_t v) const noexcept
    requires IndexTargets
  {
    return incoming_[v];
  }
  std::size_t count_into(std::uint32_t v) const noexcept
    requires IndexTargets
  {
    return incoming_[v].size();
  }
  // Every queued edge, in queue order.
  std::vector<Entry> entries() const {
    std::vector<Entry> all;
    all.reserve(size());
    for (std::size_t i = 0; i < versions_.size(); ++i)
      if (is_current_[i]) all.push_back(versions_[i]);
    std::sort(all.begin(), all.end());
    return all;
  }

 private:
  // Versions are dropped (compact) once they outnumber the current entries twice over, plus
  // this many: O(1) amortised per insertion.
  static constexpr std::size_t kMinCompaction = 4096;
  // The keys an item carries: the first two (EIT*'s forward key before the first solution is
  // an integer effort first, so its first keys tie often).
  static constexpr std::size_t kItemKeys = std::min<std::size_t>(2, sizeof(Key) / sizeof(double));
  struct Item {
    std::array<double, kItemKeys> keys;  // the entry's first keys
    std::uint32_t version;               // its place in versions_
  };
  // std::push_heap builds a max-heap: the greater item is the later in queue order. Exactly
  // `versions_[b] < versions_[a]`: the item's keys decide as they would Entry's first steps,
  // and only when they are all equal (or unordered) do the entries decide.
  struct Later {
    const Entry* versions;
    bool operator()(const Item& a, const Item& b) const noexcept {
      for (std::size_t k = 0; k < kItemKeys; ++k) {
        if (b.keys[k] < a.keys[k]) return true;
        if (a.keys[k] < b.keys[k]) return false;
        if (!(a.keys[k] == b.keys[k])) break;  // unordered: Entry's own rule
      }
      return versions[b.version] < versions[a.version];
    }
  };
  static Item item(const Entry& e, std::uint32_t version) noexcept {
    Item it;
    const double* k = edge_queue_detail::key_begin(e.key);
    for (std::size_t i = 0; i < kItemKeys; ++i) it.keys[i] = k[i];
    it.version = version;
    return it;
  }
  Later later() const noexcept { return Later{versions_.data()}; }
  void erase_version(std::uint32_t version, std::uint32_t u, std::uint32_t v) {
    is_current_[version] = 0;  // its heap item is stale now; the map keeps the entry (see current_)
    --count_;
    if constexpr (IndexTargets) edge_queue_detail::remove_source(incoming_[v], u);
  }
  static std::uint64_t directed(std::uint32_t u, std::uint32_t v) noexcept { return edge_queue_detail::directed(u, v); }
  void push(std::uint32_t version) {
    heap_.push_back(item(versions_[version], version));
    std::push_heap(heap_.begin(), heap_.end(), later());
  }
  void drop_stale() const {
    while (!heap_.empty() && !is_current_[heap_.front().version]) {
      std::pop_heap(heap_.begin(), heap_.end(), later());
      heap_.pop_back();
    }
  }
  // Keeps the current versions only (in their order) and rebuilds the heap over them; the pop
  // order is the entries' total order, so it is unchanged.
  void compact() {
    std::size_t kept = 0;
    current_.clear();  // rebuilt with the kept versions only: entries of popped edges go
    for (std::size_t i = 0; i < versions_.size(); ++i) {
      if (!is_current_[i]) continue;
      versions_[kept] = versions_[i];
      current_.try_emplace(directed(versions_[kept].u, versions_[kept].v), static_cast<std::uint32_t>(kept));
      ++kept;
    }
    versions_.resize(kept);
    is_current_.assign(kept, 1);
    heap_.clear();
    for (std::size_t i = 0; i < kept; ++i) heap_.push_back(item(versions_[i], static_cast<std::uint32_t>(i)));
    std::make_heap(heap_.begin(), heap_.end(), later());
  }
  mutable std::vector<Item> heap_;  // top() drops stale items: a cache, not state
  std::vector<Entry> versions_;     // every version pushed since the last clear or compaction
  // is_current_[i] == 0 once version i was updated or erased: its heap item is stale. Apart from
  // the versions, since the test runs on every pop and a byte per version stays in cache.
  std::vector<std::uint8_t> is_current_;
  // Directed edge -> its latest version since the last clear or compaction; the edge is queued
  // when that version is current. A pop or erase only clears the version's flag and leaves the
  // entry (a hash erase with its backward shift cost as much as the pop; the searches pop
  // millions of edges), so the map also holds the edges popped since, until compact() or
  // clear() rebuilds it. count_ is the number of queued edges.
  FlatU64Map<std::uint32_t> current_;
  std::size_t count_ = 0;
  const std::uint32_t* current_version(std::uint32_t u, std::uint32_t v) const {
    const std::uint32_t* c = current_.find(directed(u, v));
    return c && is_current_[*c] ? c : nullptr;
  }
  std::vector<std::vector<std::uint32_t>> incoming_;
};

// EdgeQueue's order and interface for a search that re-keys most of its queued edges (AIT*'s
// forward queue: every change of a state's LPA* estimate re-keys the edges into it), as an
// IndexedHeap (core/model/flat_hash.hpp): an update re-sifts the edge's one heap entry in place
// instead of pushing a new version, so no stale versions reach the top. The pop order is the same
// total order over the queued entries (Entry's), so a search pops the same edges from either
// queue. Each edge keeps its slot (its heap position) from its first insertion to clear(): a pop
// leaves the map entry, as EdgeQueue's does, and a re-insertion reuses the slot.
template <class Key>
class IndexedEdgeQueue {
 public:
  using Entry = typename EdgeQueue<Key>::Entry;

  void clear() {
    for (const Queued& q : heap_.items()) incoming_[q.entry.v].clear();
    heap_.clear();
    heap_.handles().position.clear();
    slot_of_.clear();
  }
  void reserve_states(std::size_t n) {
    if (incoming_.size() < n) incoming_.resize(n);
  }
  bool empty() const noexcept { return heap_.empty(); }
  std::size_t size() const noexcept { return heap_.size(); }
  const Entry& top() const noexcept { return heap_.top().entry; }

  // Returns true when the edge was not queued before.
  bool insert_or_update(std::uint32_t u, std::uint32_t v, const Key& key) {
    std::vector<std::int32_t>& position = heap_.handles().position;
    const auto [found, fresh] =
        slot_of_.try_emplace(edge_queue_detail::directed(u, v), static_cast<std::uint32_t>(position.size()));
    if (fresh) position.push_back(kNotQueued);
    const Queued queued{Entry{key, u, v}, *found};
    const std::int32_t at = position[queued.slot];
    if (at != kNotQueued) {
      heap_.replace(static_cast<std::size_t>(at), queued);
      return false;
    }
    incoming_[v].push_back(u);
    heap_.push(queued);
    return true;
  }
  Entry pop() {
    const Entry e = heap_.top().entry;
    heap_.erase_at(0);
    edge_queue_detail::remove_source(incoming_[e.v], e.u);
    return e;
  }
  // The sources of the queued edges into v, as EdgeQueue::sources_into (valid while callers
  // re-key those edges: an update never touches the list).
  const std::vector<std::uint32_t>& sources_into(std::uint32_t v) const noexcept { return incoming_[v]; }

 private:
  static constexpr std::int32_t kNotQueued = -1;
  // A queued edge and its slot: the slot (kept from the edge's first insertion to clear()) holds
  // the edge's place in the heap, or kNotQueued.
  struct Queued {
    Entry entry;
    std::uint32_t slot;
    bool operator<(const Queued& o) const noexcept { return entry < o.entry; }
  };
  struct Positions {
    std::vector<std::int32_t> position;  // per slot
    void set(const Queued& q, std::size_t i) { position[q.slot] = static_cast<std::int32_t>(i); }
    void remove(const Queued& q) { position[q.slot] = kNotQueued; }
  };
  IndexedHeap<Queued, Positions> heap_;
  FlatU64Map<std::uint32_t> slot_of_;  // directed edge -> its slot
  std::vector<std::vector<std::uint32_t>> incoming_;
};

// What one run of AIT*, EIT* or APT* is given (AsymmetricPlanner builds it for each solve).
struct SearchRun {
  const Problem& problem;
  const PlannerSettings& settings;
  std::uint64_t seed;
  const ImprovementCallback& on_improvement;
  RggExtension* extension;  // null: the graph unchanged
  RggFlavour flavour;       // whose graph: the search's kFlavour
};

// The shape AIT* and EIT* share: a search owns the batch's graph and implements five steps that
// run() drives (OMPL AITstar::iterate, EITstar::iterate): a reverse step while the reverse
// search must continue, else a forward step while the forward search can still improve the
// solution, else the next batch -- until T batches or the time limit. The first search runs on
// {start, goal} before any sample, so a free straight line is found at once.
class AsymmetricSearch {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr std::uint32_t kStart = BidirectionalGraph::kStart;
  static constexpr std::uint32_t kGoal = BidirectionalGraph::kGoal;

  // The graph of run.flavour (AIT*'s or EIT*'s) with that planner's settings. A search class
  // inherits this constructor and names its flavour as kFlavour.
  explicit AsymmetricSearch(const SearchRun& run)
      : graph_(run.problem, run.settings,
               run.flavour == RggFlavour::kAit ? RggSettings::from(run.settings.ait, run.flavour)
                                               : RggSettings::from(run.settings.eit, run.flavour),
               run.seed, run.on_improvement, run.extension) {}
  virtual ~AsymmetricSearch() = default;
  AsymmetricSearch(const AsymmetricSearch&) = delete;
  AsymmetricSearch& operator=(const AsymmetricSearch&) = delete;
  PlanResult run();

 protected:
  // A new batch's graph (or the first, {start, goal}) is ready.
  virtual void begin_batch() = 0;
  virtual bool continue_reverse() const = 0;
  virtual void reverse_iteration() = 0;
  virtual bool continue_forward() const = 0;
  virtual void forward_iteration() = 0;

  BidirectionalGraph graph_;
};

// The Planner of AIT*, EIT* and APT*: one Search (an AsymmetricSearch constructed from a
// SearchRun) per solve. The search classes stay private to their .cpp files, which expose
// factories (core/planners/informed_trees/informed_trees.hpp).
template <class Search>
class AsymmetricPlanner final : public Planner {
 public:
  AsymmetricPlanner(PlannerSettings settings, std::string name, RggExtensionFactory extension = {})
      : settings_(std::move(settings)), name_(std::move(name)), extension_(std::move(extension)) {}
  std::string name() const override { return name_; }
  PlanResult solve(const Problem& problem, std::uint64_t seed,
                   const ImprovementCallback& on_improvement = {}) override {
    const std::unique_ptr<RggExtension> extension = extension_ ? extension_(problem, settings_) : nullptr;
    Search search(SearchRun{problem, settings_, seed, on_improvement, extension.get(), Search::kFlavour});
    return search.run();
  }

 private:
  PlannerSettings settings_;
  std::string name_;
  RggExtensionFactory extension_;
};

// EIT* whose graph carries `extension` (core/planners/informed_trees/eit_star.cpp): the base APT* builds on. Throws
// InputError for settings EIT* cannot use.
std::unique_ptr<Planner> make_extended_eit_star(PlannerSettings settings, std::string name,
                                                RggExtensionFactory extension);

}  // namespace ritstar
