#include "core/planners/batch_informed_trees.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "core/evaluation/edge_batcher.hpp"
#include "core/model/error.hpp"
#include "core/model/flat_hash.hpp"
#include "core/model/parallel.hpp"
#include "core/planners/run_context.hpp"
#include "core/search/admissible_set.hpp"
#include "core/search/snapshot_recorder.hpp"

namespace ritstar {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Status = StateStatus;

struct VertexEntry {
  double key;  // g(v) + h(v)
  std::uint32_t id;
  std::uint32_t generation;
};
struct VertexOrder {
  bool operator()(const VertexEntry& a, const VertexEntry& b) const noexcept {
    return a.key > b.key || (a.key == b.key && a.id > b.id);
  }
};

struct EdgeEntry {
  double key;                // g(u) + c_hat(u, x) + h(x): the queue's order
  double key_cost;           // g(u) + c_hat(u, x), BIT*'s tie-break
  // The lower bounds every test that discards the entry compares: bound_cost of the target's
  // cost-to-come through u, bound of a solution through the edge. The key itself in the paper's
  // form; in the admissible form, once CARM orders the queue, key and key_cost weight c_hat by
  // the CARM scale while the bounds stay those of the base metric (Search::expand).
  double bound;
  double bound_cost;
  std::uint32_t source;
  std::uint32_t target;
  std::uint32_t generation;  // of the source when queued
};
struct EdgeOrder {
  bool operator()(const EdgeEntry& a, const EdgeEntry& b) const noexcept {
    if (a.key != b.key) return a.key > b.key;
    if (a.key_cost != b.key_cost) return a.key_cost > b.key_cost;
    if (a.source != b.source) return a.source > b.source;
    return a.target > b.target;
  }
};

// The workspace of one run (the "Data" of a Model/Data split).
class Search : private RunContext {
 public:
  Search(const Problem& problem, const PlannerSettings& settings, std::uint64_t seed,
         const ImprovementCallback& on_improvement)
      : RunContext(problem, settings, seed, on_improvement,
                   settings.bit.informed_set == InformedSetForm::kAdmissible ? RunMetric::kCollisionOrdering
                                                                              : RunMetric::kCollisionAdaptive),
        admissible_(settings.bit.informed_set == InformedSetForm::kAdmissible),
        k_nearest_(settings.bit.connection == NeighbourConnection::kKNearest),
        fallback_sampler_(problem.bounds, problem.start, problem.goal),
        workers_(settings.bit.threads),
        batcher_(evaluator_, workers_, settings.bit.edge_batch, settings.cascade) {}

  PlanResult run();

 private:
  void configure_geometry();
  double heuristic(std::uint32_t a, std::uint32_t b) const noexcept;
  std::uint32_t add_state(const double* x, Status status);
  void update_neighbours();
  void query_new_samples();
  void query_neighbours(std::uint32_t i);
  std::size_t live_states() const noexcept;
  double current_radius() const;
  void sample_batch();
  void prune();
  void expand(std::uint32_t v);
  void process_batch();
  bool is_idle(std::uint32_t v) const noexcept {
    return expand_vertices_[v] == 0 && batch_added_[v] != batch_ &&
           (v >= rev_begin_.size() || rev_begin_[v] == rev_end_[v]);
  }
  // Whether idle entry e is below the frontier, i.e. has been popped (see process_batch).
  bool below_frontier(const VertexEntry& e) const noexcept {
    return e.key < frontier_key_ || (e.key == frontier_key_ && e.id < frontier_id_);
  }
  void advance_frontier(double key, std::uint64_t id) noexcept {
    if (key > frontier_key_ || (key == frontier_key_ && id > frontier_id_)) {
      frontier_key_ = key;
      frontier_id_ = id;
    }
  }
  void count_idle_expansions();
  EdgeEvaluation evaluate_edge(const EdgeEntry& edge, double threshold);
  double edge_threshold(std::uint32_t u, std::uint32_t v) const noexcept {
    // An edge is only useful if it improves both the solution (through v's admissible
    // cost-to-go) and v's cost-to-come.
    return std::min(c_best_ - tree_.cost_to_come(u) - h_hat_[v], tree_.cost_to_come(v) - tree_.cost_to_come(u));
  }
  // A queue entry whose source still has the cost it was queued with.
  bool is_live(const EdgeEntry& e) const noexcept {
    return e.generation == generation_[e.source] && is(e.source, Status::kVertex);
  }
  // BIT*'s tests before an edge is evaluated: its target can still improve (g(u) + c_hat < g(v))
  // and the edge is not known to be in collision.
  bool worth_evaluating(const EdgeEntry& e) const {
    return !is(e.target, Status::kDead) && e.bound_cost < tree_.cost_to_come(e.target) &&
           !invalid_edges_.contains(edge_key(e.source, e.target));
  }
  void requeue(std::uint32_t v);
  void connect(std::uint32_t parent, std::uint32_t child, double edge_cost);
  void carm_update();
  // collision.certify_solutions: a tree edge of a new best path failed the certified check. It
  // is treated as an edge found in collision (invalid, never queued again, its hit recorded for
  // CARM), and its child's subtree leaves the tree as a pruned one does: its states become
  // samples of the next batch, to be reconnected by the search.
  void drop_uncertified_edge(std::uint32_t parent, std::uint32_t child, bool has_hit);
  // The cost whose informed set is sampled: c_best itself in the paper's form, the transverse
  // diameter of the whitened set that contains the base metric's informed set in the admissible
  // form (AdmissibleInformedBound).
  // With refinement (refine != none) the best base cost can be a refined path's, below the
  // tree's: only points that could beat it are worth sampling, so the admissible form builds its
  // set for that cost when the reported metric is the planning metric (otherwise for the tree's).
  double sampled_cost() const {
    if (!admissible_bound_) return c_best_;
    const double best_base = problem_.report_metric == nullptr ? std::min(c_best_, solutions_.best_cost()) : c_best_;
    return admissible_bound_->sampled_cost(best_base);
  }
  const InformedSampler& active_sampler(double cost) const {
    return cost < sampler_.minimum_cost() ? fallback_sampler_ : sampler_;
  }
  // Whether CARM orders the edge queue (admissible form, after CARM's first update): key and
  // bound differ, so a batch no longer ends at the first key >= c_best.
  bool carm_orders() const noexcept {
    return admissible_ && s_.carm.enabled && s_.bit.carm_order_weight > 0.0 && metric_.carm()->active();
  }
  // Whether anything reads CARM's scale, so that its updates are worth their cost: always in the
  // paper's form (s scales every cost), in the admissible form only when it orders the queue
  // (carm_order_weight > 0).
  bool carm_is_read() const noexcept { return !admissible_ || s_.bit.carm_order_weight > 0.0; }
  // The CARM scale at state i as L3 would read it, computed once per CARM update.
  double state_scale(std::uint32_t i);
  CollisionAdaptiveMetric& carm() noexcept { return *metric_.carm(); }

  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    return (static_cast<std::uint64_t>(lo) << 32) | hi;
  }
  const double* x(std::uint32_t i) const noexcept { return tree_.state(i); }
  bool is(std::uint32_t i, Status s) const noexcept { return tree_.status(i) == s; }

  const bool admissible_;  // InformedSetForm::kAdmissible
  const bool k_nearest_;   // NeighbourConnection::kKNearest: k_ nearest instead of the radius_ ball
  std::optional<AdmissibleInformedBound> admissible_bound_;
  std::vector<double> scale_;             // state_scale() values
  std::vector<int> scale_update_;         // the CARM update scale_[i] belongs to (-1: none yet)
  InformedSampler fallback_sampler_;  // sqrt(lambda_min) I: used when sampler_'s set is empty
  // The set the last batch was drawn from, for the opt-in plot snapshots only (its whitening
  // copied when it is drawn: a CARM update later in the batch changes the sampler's).
  SampledRegion drawn_;
  // index_ (the kit's) holds every live state, kept across batches (update_neighbours):
  // in_index_[i] marks the states in it, indexed_ states have been offered to it, and
  // index_stale_ says that the whitened coordinates changed (CARM), so it must be rebuilt.
  std::vector<std::uint8_t> in_index_;
  std::uint32_t indexed_ = 0;
  bool index_stale_ = true;
  // This batch's neighbourhoods, found once per batch by query_new_samples (Sec. IV-B's radius
  // radius_): each new sample's neighbours among the live states, near_[near_begin_[k],
  // near_begin_[k + 1]) for the k-th new sample (near_slot_[s] = k + 1, 0 for any other state),
  // and, read backwards, each vertex's new-sample neighbours: rev_flat_[rev_begin_[v],
  // rev_end_[v]), the pairs (rev_vertex_, rev_sample_) that name v, latest first (empty ranges
  // outside rev_touched_).
  std::vector<std::uint32_t> near_, near_begin_, near_slot_;
  std::vector<std::uint32_t> rev_begin_, rev_end_, rev_vertex_, rev_sample_, rev_flat_, rev_touched_, touched_;
  std::vector<std::uint8_t> listed_;  // k-nearest expansions: the states neighbours_ holds already

  HeuristicGeometry geometry_;
  MatrixX neighbour_whitening_;
  double neighbour_det_ = 1.0;

  // Per-state attributes beside the tree's, structure-of-arrays, addressed by index.
  std::vector<double> heur_;      // H x per state: c_hat(a, b) = ||H a - H b||
  std::vector<double> whitened_;  // W_nn x per state, the neighbour search's coordinates
  std::vector<double> g_hat_;     // admissible cost-to-come heuristic
  std::vector<double> h_hat_;     // admissible cost-to-go heuristic
  std::vector<std::uint32_t> batch_added_;     // batch in which the state became a sample
  std::vector<std::uint32_t> generation_;      // bumped when a vertex's queue entries go stale
  std::vector<std::uint8_t> expand_vertices_;  // expansion also considers tree vertices (rewiring)
  std::vector<double> expanded_cost_;          // g(v) at v's last expansion in this batch (inf: none)
  std::vector<std::uint8_t> expanded_with_vertices_;  // that expansion also considered vertices
  FlatU64Map<std::uint8_t> invalid_edges_;            // the edges found in collision (values unused)
  std::uint32_t start_id_ = 0;
  std::uint32_t goal_id_ = 1;

  std::priority_queue<VertexEntry, std::vector<VertexEntry>, VertexOrder> vertex_queue_;
  std::priority_queue<EdgeEntry, std::vector<EdgeEntry>, EdgeOrder> edge_queue_;
  std::vector<std::uint32_t> neighbours_;
  std::vector<std::uint32_t> resort_stack_;  // descendants still to requeue after a rewiring

  // Edges prepared ahead of their turn, edge_batch at a time (EdgeBatcher): the queue is still
  // processed one edge at a time, so results are the same at any thread count and batch size.
  ParallelWorkers workers_;
  EdgeBatcher batcher_;
  std::vector<BatchedEdge> lookahead_;
  std::vector<EdgeEntry> popped_;
  std::vector<double> recost_;
  std::vector<Counters> recost_counters_;

  // The largest key - bound of an edge queued in this batch (0 unless CARM orders the queue):
  // every entry's bound is at least its key minus this, so once the top key exceeds c_best by
  // more, no entry left can improve the solution (process_batch).
  double order_slack_ = 0.0;
  double c_pruned_ = kInf;       // c_best at the last prune
  bool metric_changed_ = false;  // CARM changed the metric since the last prune
  double radius_ = kInf;
  std::size_t k_ = 0;  // the batch's k (k-nearest form)
  std::uint32_t batch_ = 0;
  std::uint64_t pops_ = 0;
  // The batch's idle vertices (process_batch): their entries, idle_slot_[v] = 1 + v's position
  // there (0 for any other state, kStale once v was rewired before its entry was reached), and
  // the frontier (key, id) below which the merged vertex queue has reached them.
  static constexpr std::uint32_t kStale = std::numeric_limits<std::uint32_t>::max();
  std::vector<VertexEntry> idle_;
  std::vector<std::uint32_t> idle_slot_;
  double frontier_key_ = -kInf;
  std::uint64_t frontier_id_ = 0;
  bool idle_open_ = false;
};

void Search::configure_geometry() {
  // Sec. IV-A/B: the whitening of the informed set and of the neighbour search, from the mean
  // of the current metric on the start-goal segment; Euclidean variants use sqrt(lambda_min) I.
  const MatrixX euclidean = std::sqrt(geometry_.lambda_min) * MatrixX::Identity(d_, d_);
  // The admissible form whitens with the base metric's G_bar, at the start of the run only (CARM
  // never changes its geometry).
  const MatrixX riemannian =
      mean_metric_whitening(problem_, admissible_ ? nullptr : metric_.carm(), s_.bit.mean_metric_points);
  sampler_.set_whitening(s_.bit.riemannian_sampling ? riemannian : euclidean);
  if (admissible_)
    admissible_bound_.emplace(*problem_.metric, problem_.bounds, problem_.start, problem_.goal, sampler_.whitening());
  fallback_sampler_.set_whitening(euclidean);
  neighbour_whitening_ = s_.bit.riemannian_neighbours ? riemannian : euclidean;
  neighbour_det_ = std::abs(neighbour_whitening_.determinant());
  index_stale_ = true;  // every state's neighbour coordinates change
  const std::size_t count = tree_.size();
  whitened_.resize(count * static_cast<std::size_t>(d_));
  for (std::uint32_t i = 0; i < count; ++i)
    Eigen::Map<VectorX>(whitened_.data() + static_cast<std::size_t>(i) * d_, d_) =
        neighbour_whitening_ * Eigen::Map<const VectorX>(x(i), d_);
}

double Search::heuristic(std::uint32_t a, std::uint32_t b) const noexcept {
  return euclidean_distance(heur_.data() + static_cast<std::size_t>(a) * d_,
                            heur_.data() + static_cast<std::size_t>(b) * d_, d_);
}

std::uint32_t Search::add_state(const double* point, Status status) {
  const std::uint32_t id = tree_.add(point, status);
  const Eigen::Map<const VectorX> p(point, d_);
  const VectorX hz = geometry_.matrix * p;
  heur_.insert(heur_.end(), hz.data(), hz.data() + d_);
  const VectorX wz = neighbour_whitening_ * p;
  whitened_.insert(whitened_.end(), wz.data(), wz.data() + d_);
  g_hat_.push_back(0.0);
  h_hat_.push_back(0.0);
  batch_added_.push_back(batch_);
  generation_.push_back(0);
  expand_vertices_.push_back(0);
  scale_.push_back(1.0);
  scale_update_.push_back(-1);
  if (id >= 2) {
    g_hat_[id] = heuristic(start_id_, id);
    h_hat_[id] = heuristic(id, goal_id_);
  }
  return id;
}

void Search::update_neighbours() {
  // index_ holds every live state. It is kept from batch to batch: the states that died since
  // (pruned) leave it, the new ones (this batch's samples) enter it, so a batch costs
  // O(B log n) here rather than a rebuild over all n states. Searches return exact point sets
  // (neighbours.hpp), so the neighbourhoods are the ones a fresh index would give.
  ScopedTimer timer(counters_.time_neighbours_s);
  const std::uint32_t count = tree_.size();
  in_index_.resize(count, 0);
  if (index_stale_) {
    std::vector<std::uint32_t> ids;
    std::vector<double> points;
    ids.reserve(count);
    points.reserve(static_cast<std::size_t>(count) * d_);
    for (std::uint32_t i = 0; i < count; ++i) {
      in_index_[i] = !is(i, Status::kDead);
      if (!in_index_[i]) continue;
      const auto first = whitened_.begin() + static_cast<std::ptrdiff_t>(i) * d_;
      ids.push_back(i);
      points.insert(points.end(), first, first + d_);
    }
    index_.build(points.data(), ids.data(), ids.size(), d_);
    index_stale_ = false;
  } else {
    for (std::uint32_t i = 0; i < indexed_; ++i)
      if (in_index_[i] && is(i, Status::kDead)) {
        index_.remove(i);
        in_index_[i] = 0;
      }
    for (std::uint32_t i = indexed_; i < count; ++i) {
      in_index_[i] = !is(i, Status::kDead);
      if (in_index_[i]) index_.insert(whitened_.data() + static_cast<std::size_t>(i) * d_, i);
    }
  }
  indexed_ = count;
}

void Search::query_new_samples() {
  // BIT*'s V_old rule: an old vertex has already seen the old samples in earlier batches, so it
  // only connects to this batch's samples (those added now or recycled by prune), within
  // radius_. Rather than a query per old vertex (every vertex, every batch), each new sample is
  // queried once against index_, and the results are read both ways: they are the new sample's
  // own neighbourhood (what its expansions query, index_ being fixed during the batch), and the
  // vertices among them are exactly the old vertices it neighbours. The exact squared distance
  // is symmetric bit for bit ((q_a - p_a)^2 = (p_a - q_a)^2, summed in the same axis order), and
  // expand() only pushes each neighbour into a queue with a total order, so neither the order
  // of a neighbourhood nor which side queried changes the search.
  //
  // The k-nearest form (connection = k_nearest) keeps this one query per new sample. Its
  // relation is not symmetric (a vertex can be among a new sample's k nearest while the sample
  // is not among the vertex's), so the rule has to say from whose side it is read; here it is the
  // new samples': an old vertex's neighbours in a batch are the new samples that list it among
  // their k nearest. That is k-nearest PRM*'s rule, each new sample joined to its k nearest
  // (Karaman & Frazzoli 2011), and costs a query per new sample. OMPL's BIT* reads it from the
  // expanded vertex's side instead (its k nearest among samples and vertices, the new samples
  // among them for an old vertex), which costs a query per vertex and batch, and a new sample is
  // then reached only from the old vertices that list it. A state expanded with everything
  // (a new sample, a rewired or newly connected vertex) lists its own k nearest and also the new
  // samples that list it (expand), so within a batch the graph is the symmetric closure of the
  // k-nearest relation over the pairs with a new sample: the rewiring of an old vertex keeps the
  // edges its new neighbours found. The lists read backwards therefore hold every state a new
  // sample lists, not only the vertices.
  ScopedTimer timer(counters_.time_neighbours_s);
  const std::uint32_t count = tree_.size();
  for (const std::uint32_t v : rev_touched_) rev_begin_[v] = rev_end_[v] = 0;
  for (const std::uint32_t v : touched_) near_slot_[v] = 0;
  touched_.clear();
  rev_touched_.clear();
  rev_begin_.resize(count, 0);
  rev_end_.resize(count, 0);
  near_slot_.resize(count, 0);
  near_.clear();
  near_begin_.assign(1, 0);
  rev_vertex_.clear();
  rev_sample_.clear();
  for (std::uint32_t s = 0; s < count; ++s) {
    if (!is(s, Status::kSample) || batch_added_[s] != batch_) continue;
    query_neighbours(s);
    near_.insert(near_.end(), neighbours_.begin(), neighbours_.end());
    near_begin_.push_back(static_cast<std::uint32_t>(near_.size()));
    near_slot_[s] = static_cast<std::uint32_t>(near_begin_.size() - 1);
    touched_.push_back(s);
    for (const std::uint32_t w : neighbours_) {
      if (k_nearest_ ? w == s : !is(w, Status::kVertex)) continue;
      if (rev_end_[w]++ == 0) rev_touched_.push_back(w);  // rev_end_ counts w's pairs for now
      rev_vertex_.push_back(w);
      rev_sample_.push_back(s);
    }
  }
  // Each vertex's pairs made contiguous, latest first (a counting sort by vertex): expand() reads
  // them as one run instead of chasing a linked list through memory, in the same order.
  std::uint32_t offset = 0;
  for (const std::uint32_t w : rev_touched_) {
    rev_begin_[w] = offset;
    offset += rev_end_[w];
    rev_end_[w] = rev_begin_[w];  // the fill position below, and w's end once filled
  }
  rev_flat_.resize(rev_sample_.size());
  for (std::size_t p = rev_sample_.size(); p-- > 0;) rev_flat_[rev_end_[rev_vertex_[p]]++] = rev_sample_[p];
}

void Search::query_neighbours(std::uint32_t i) {
  // Sec. IV-B's neighbourhood of state i in the neighbour search's coordinates, i included: the
  // open ball of radius_ (eq. 8), or the k_ nearest live states by (distance, id).
  const double* query = whitened_.data() + static_cast<std::size_t>(i) * d_;
  if (k_nearest_)
    index_.knn_search(query, k_, neighbours_);
  else
    index_.radius_search_unordered(query, radius_, neighbours_);
  counters_.neighbours_listed += neighbours_.size();
}

std::size_t Search::live_states() const noexcept {
  std::size_t live = 0;
  for (std::uint32_t i = 0; i < tree_.size(); ++i) live += !is(i, Status::kDead);
  return live;
}

double Search::current_radius() const {
  // Eq. (8) with mu_R(I_R) ~ det(G_bar)^{1/2} mu(I) (Sec. IV-B), where we read mu(I) as the
  // Lebesgue measure of the set the samples are actually drawn from -- the whitened
  // hyperspheroid mapped back, L^{-T} E, capped by the bounds. For RIT* this is the measure of E in
  // whitened coordinates, exact for constant G as the paper states; with Euclidean sampling (the
  // ablation) it is the Euclidean informed set's volume, so the radius still matches the density
  // of the samples. The factor det(W) converts to the neighbour search's coordinates: with
  // Euclidean neighbours (W = sqrt(lambda_min) I) this is BIT*'s radius in the units of the costs.
  const std::size_t live = live_states();
  const double cost = sampled_cost();
  const InformedSampler& sampler = active_sampler(cost);
  const double sampled_volume = sampler.informed_measure(cost) / sampler.whitening_determinant();
  return connection_radius(d_, sampled_volume * neighbour_det_, live, s_.radius_factor);
}

void Search::sample_batch() {
  // Algorithm 1, line 3: B valid samples from the informed set (uniform before a solution).
  // Sec. IV-A's whitened set approximates I_R; under a varying metric it can even exclude the
  // current solution (by Jensen's inequality c_min = sqrt(D^T G_bar D) can exceed the cost of
  // the straight start-goal edge), and then it is empty. We then sample the sqrt(lambda_min)
  // Euclidean informed set, which contains I_R (eq. 15), rather than stall.
  // The admissible form draws from the enlarged set of sampled_cost() (Sec. IV-A's set times the
  // certified factor); it contains I_R, so the fallback is only a guard.
  const double cost = sampled_cost();
  if (s_.snapshots != nullptr) {
    const InformedSampler& drawn_from = active_sampler(cost);
    drawn_.cost = cost;
    drawn_.kind = !std::isfinite(cost)                ? SampledSet::kUniform
                  : &drawn_from == &fallback_sampler_ ? SampledSet::kFallback
                                                      : SampledSet::kWhitened;
    drawn_.whitening = drawn_from.whitening();
  }
  draw_valid_samples(
      batch_allowance(s_.batch_size), cost, [&]() -> const InformedSampler& { return active_sampler(cost); },
      [](const double*) {},
      [&](const double* point) { add_state(point, Status::kSample); });
  // Not the paper's (issue 12, refine != none): the refined path's new waypoints join this batch
  // as samples, in addition to the B drawn ones, so the tree can connect through them.
  for (std::vector<double> point(d_); take_handed_back(point.data());) add_state(point.data(), Status::kSample);
}

void Search::prune() {
  // Eq. (12) in BIT*'s form. d_R is bounded from below by the admissible heuristics g_hat, h_hat
  // (Remark 1), so removing states with g_hat + h_hat >= c_best never discards one that could
  // improve the solution; vertices whose tree cost plus h_hat exceeds c_best (the accumulated L3
  // costs the paper refers to) are disconnected, and returned to the samples when their
  // heuristic value still admits an improvement.
  if (!std::isfinite(c_best_)) return;
  for (std::uint32_t i = 0; i < tree_.size(); ++i) {
    if (i == start_id_ || i == goal_id_ || is(i, Status::kDead)) continue;
    if (is(i, Status::kSample)) {
      if (g_hat_[i] + h_hat_[i] >= c_best_) tree_.set_status(i, Status::kDead);
      continue;
    }
    if (tree_.cost_to_come(i) + h_hat_[i] <= c_best_) continue;
    tree_.disconnect_subtree(i, [&](std::uint32_t v) {
      ++counters_.pruned_vertices;
      if (v == goal_id_ || g_hat_[v] + h_hat_[v] < c_best_) {
        tree_.set_status(v, Status::kSample);  // the goal cannot get here with a consistent heuristic
        batch_added_[v] = batch_;              // recycled samples count as new
      } else {
        tree_.set_status(v, Status::kDead);
      }
    });
  }
  c_pruned_ = c_best_;
  metric_changed_ = false;
}

void Search::expand(std::uint32_t v) {
  expanded_cost_[v] = tree_.cost_to_come(v);
  const bool with_vertices = expand_vertices_[v] != 0;
  expanded_with_vertices_[v] = expand_vertices_[v];
  expand_vertices_[v] = 0;
  // BIT*'s V_old rule: an old vertex has already seen the old samples in earlier batches, so it
  // only queries this batch's samples.
  const bool everything = with_vertices || batch_added_[v] == batch_;
  // The neighbourhoods query_new_samples found (see there; a read, timed there), else a query
  // of index_: a rewired old vertex, or the start in the first batch.
  if (!everything) {
    neighbours_.clear();
    if (v < rev_begin_.size()) neighbours_.assign(rev_flat_.begin() + rev_begin_[v], rev_flat_.begin() + rev_end_[v]);
  } else if (v < near_slot_.size() && near_slot_[v] != 0) {
    const std::uint32_t k = near_slot_[v] - 1;
    neighbours_.assign(near_.begin() + near_begin_[k], near_.begin() + near_begin_[k + 1]);
  } else {
    ScopedTimer timer(counters_.time_neighbours_s);
    query_neighbours(v);
  }
  if (everything && k_nearest_) {
    // The k-nearest form's symmetric closure (query_new_samples): the new samples that list v
    // join its own k nearest, each state once.
    listed_.resize(tree_.size(), 0);
    for (const std::uint32_t w : neighbours_) listed_[w] = 1;
    const std::size_t own = neighbours_.size();
    if (v < rev_begin_.size())
      for (std::uint32_t p = rev_begin_[v]; p < rev_end_[v]; ++p)
        if (!listed_[rev_flat_[p]]) neighbours_.push_back(rev_flat_[p]);
    for (std::size_t j = 0; j < own; ++j) listed_[neighbours_[j]] = 0;
  }
  ++counters_.neighbour_queries;  // neighbourhoods looked up, by a query or from the batch's results
  const double g_v = tree_.cost_to_come(v);
  const bool ordered = carm_orders();
  const double scale_v = ordered ? state_scale(v) : 1.0;
  for (const std::uint32_t w : neighbours_) {
    if (w == v || w == start_id_ || is(w, Status::kDead)) continue;
    const double c_hat = heuristic(v, w);
    const double bound_cost = g_v + c_hat;
    const double bound = bound_cost + h_hat_[w];
    if (!(bound < c_best_)) continue;
    if (is(w, Status::kVertex)) {
      // Rewiring candidates (eq. 11): only from vertices that are new or whose cost fell.
      if (!with_vertices) continue;
      if (tree_.parent(w) == static_cast<std::int32_t>(v) || tree_.parent(v) == static_cast<std::int32_t>(w)) continue;
      if (!(bound_cost < tree_.cost_to_come(w))) continue;
    }
    if (invalid_edges_.contains(edge_key(v, w))) continue;
    if (!ordered) {
      edge_queue_.push(EdgeEntry{bound, bound_cost, bound, bound_cost, v, w, generation_[v]});
      continue;
    }
    // The admissible form's CARM order: c_hat weighted by the trapezoid estimate of the mean
    // scale along the edge, s_bar = (s(v) + s(w)) / 2 >= 1, so edges through regions where
    // collisions were found come later (the role G_CARM plays in the paper's keys, Sec. IV-E)
    // while the bounds above, which decide what is discarded, stay those of G. The weight w
    // (carm_order_weight) scales the excess s_bar - 1; w = 1 is s_bar itself.
    const double mean_scale = 0.5 * (scale_v + state_scale(w));
    const double weight = s_.bit.carm_order_weight;
    const double order_scale = weight == 1.0 ? mean_scale : 1.0 + weight * (mean_scale - 1.0);
    const double order_cost = g_v + order_scale * c_hat;
    const double key = order_cost + h_hat_[w];
    order_slack_ = std::max(order_slack_, key - bound);
    edge_queue_.push(EdgeEntry{key, order_cost, bound, bound_cost, v, w, generation_[v]});
  }
}

void Search::requeue(std::uint32_t v) {
  // v's cost fell: its queued entries (its vertex entry and its outgoing edges) go stale through
  // the generation counter, and it is queued again with its fresh key g(v) + h_hat(v). An idle
  // entry of v that the queue has not reached yet (process_batch) is stale too.
  if (v < idle_slot_.size() && idle_slot_[v] != 0 && idle_slot_[v] != kStale && !below_frontier(idle_[idle_slot_[v] - 1]))
    idle_slot_[v] = kStale;
  ++generation_[v];
  vertex_queue_.push(VertexEntry{tree_.cost_to_come(v) + h_hat_[v], v, generation_[v]});
}

void Search::connect(std::uint32_t parent, std::uint32_t child, double edge_cost) {
  // UpdateAndRewire (eq. 11). The child's cost fell: it is queued again with a fresh key and may
  // now rewire its neighbours.
  const bool rewiring = tree_.connect(parent, child, edge_cost);
  if (rewiring) ++counters_.rewirings;
  expand_vertices_[child] = 1;
  requeue(child);
  if (!rewiring || !s_.bit.resort_descendants) return;
  // Descendant re-sorting. A rewiring lowers the cost of child's whole subtree by the same
  // amount (StateTree::connect propagates it), so the descendants' queue entries were keyed with
  // costs that are now too high. Both queues are cleared once their top key reaches c_best, so
  // left alone a descendant whose true key is below c_best is dropped with its edges to this
  // batch's samples -- for good, since an old vertex only queries the new samples of later
  // batches (BIT*'s V_old rule) -- and one expanded earlier at its higher cost has discarded
  // edges (key >= c_best, or g(u) + c_hat >= g(x)) that may now be useful.
  //
  // OMPL's BIT* (Gammell et al., the SearchQueue with a vertex queue) marks the rewired vertex
  // unsorted and, before the queue would be finished, re-sorts it and all its descendants by
  // depth: an unexpanded one is re-inserted with its new key, an expanded one keeps its place and
  // has its queued outgoing edges re-keyed (it is not expanded again). Our queues are binary heaps
  // of (key, index, generation) entries that cannot be re-keyed in place, so the equivalent is to
  // requeue every descendant: the generation bump makes its old entries stale and its
  // (re-)expansion recreates its edges with up-to-date keys. It queries what it queried (or would
  // have queried) this batch -- this batch's samples for an old vertex, everything for a new one,
  // vertices too if its expansion in this batch considered rewirings -- so the edges OMPL
  // re-keys are exactly the ones recreated, plus those its old key had kept out of the queue.
  // Querying every neighbour instead (old samples too, for edges discarded in earlier batches
  // at the old cost) cost 46% more CPU time than no re-sorting for `rit` on random_world_2d
  // (seed 60, 200 batches, 2.2x the edges considered), this form 4% (experiments/README.md), so
  // it was not kept.
  // The setting resort_descendants = false reproduces the search without it.
  resort_stack_.assign(tree_.children(child).begin(), tree_.children(child).end());
  while (!resort_stack_.empty()) {
    const std::uint32_t v = resort_stack_.back();
    resort_stack_.pop_back();
    expand_vertices_[v] |= expanded_with_vertices_[v];
    requeue(v);
    ++counters_.resorted_vertices;
    for (const std::uint32_t c : tree_.children(v)) resort_stack_.push_back(c);
  }
}

EdgeEvaluation Search::evaluate_edge(const EdgeEntry& edge, double threshold) {
  const std::uint32_t u = edge.source;
  const std::uint32_t v = edge.target;
  EdgeEvaluation prepared_ahead;
  if (batcher_.take(u, v, edge.generation, threshold, hit_.data(), counters_, prepared_ahead)) return prepared_ahead;
  // Prepare this edge together with the next ones the queue would process, as far as they pass
  // the same cheap tests now; the entries go back into the queue unchanged (EdgeOrder is a total
  // order, so the processing order is unaffected).
  const std::size_t lookahead = batcher_.batch_size();
  if (lookahead <= 1) return evaluator_.evaluate(x(u), x(v), threshold, s_.cascade, hit_.data(), counters_);
  lookahead_.assign(1, BatchedEdge{u, v, edge.generation, x(u), x(v), threshold});
  popped_.clear();
  while (lookahead_.size() < lookahead && !edge_queue_.empty()) {
    const EdgeEntry next = edge_queue_.top();
    edge_queue_.pop();
    popped_.push_back(next);
    if (!(next.key < c_best_)) break;  // the batch ends there (or, ordered by CARM, its look-ahead)
    const std::uint32_t a = next.source, b = next.target;
    if (!is_live(next) || !worth_evaluating(next)) continue;
    if (batcher_.holds(a, b)) continue;
    lookahead_.push_back(BatchedEdge{a, b, next.generation, x(a), x(b), edge_threshold(a, b)});
  }
  for (const EdgeEntry& e : popped_) edge_queue_.push(e);
  return batcher_.evaluate(lookahead_, hit_.data(), counters_);
}

void Search::process_batch() {
  // Every vertex is queued (BIT*). Most old vertices are idle: not rewired, and no new sample
  // within radius_ (query_new_samples), so expanding one pushes nothing, whenever it happens. They
  // stay out of the heap, in idle_, in no order; the heap holds the others. The vertex queue of
  // BIT* is the two merged by VertexOrder, and since idle entries never change the search, only
  // how many of them are expanded (the neighbour_queries count) must be tracked: the merged queue
  // pops idle entries in (key, id) order, each as long as it passes the tests the loop below
  // applies to the heap's top (below the heap's next live entry, key <= the best edge key, key <
  // c_best), so the ones popped so far are exactly those below a frontier (key, id) that the loop
  // advances to the least of those three bounds. An idle entry is stale (skipped, not counted)
  // when its vertex was rewired before the frontier reached it (connect). Once the merged top
  // reaches c_best, BIT* clears the queue; an idle top doing so, where the heap keeps its
  // entries, changes nothing: every entry left has a key >= c_best, which only falls, so none
  // is ever expanded, and one at the heap's top ends a vertex phase just as an empty queue does.
  batcher_.discard(counters_);
  vertex_queue_ = {};
  edge_queue_ = {};
  order_slack_ = 0.0;
  idle_.clear();
  idle_slot_.assign(tree_.size(), 0);
  frontier_key_ = -kInf;
  frontier_id_ = 0;
  idle_open_ = true;
  expanded_cost_.assign(tree_.size(), kInf);
  expanded_with_vertices_.assign(tree_.size(), 0);
  for (std::uint32_t v = 0; v < tree_.size(); ++v) {
    if (!is(v, Status::kVertex)) continue;
    ++generation_[v];
    const VertexEntry entry{tree_.cost_to_come(v) + h_hat_[v], v, generation_[v]};
    if (is_idle(v)) {
      idle_.push_back(entry);
      idle_slot_[v] = static_cast<std::uint32_t>(idle_.size());
    } else {
      vertex_queue_.push(entry);
    }
  }
  constexpr std::uint64_t kAboveEveryId = std::uint64_t{1} << 32;
  while (true) {
    // The budget every 64 edges; a caller's stop request (an OMPL planner's termination
    // condition, PlannerSettings::stop_requested) between every two edge evaluations.
    if (((++pops_ & 63u) == 0 || s_.stop_requested) && time_up()) return;
    // Expand vertices while the best vertex could still beat the best edge (BIT*).
    while (true) {
      while (!vertex_queue_.empty() && (vertex_queue_.top().generation != generation_[vertex_queue_.top().id] ||
                                        !is(vertex_queue_.top().id, Status::kVertex)))
        vertex_queue_.pop();  // stale
      const double edge_key = edge_queue_.empty() ? kInf : edge_queue_.top().key;
      if (idle_open_) {
        // The idle entries the merged queue pops before the heap's top (or before leaving).
        double key = c_best_;
        std::uint64_t id = 0;  // key < c_best
        if (edge_key < key) key = edge_key, id = kAboveEveryId;  // key <= the best edge key
        if (!vertex_queue_.empty()) {
          const VertexEntry& top = vertex_queue_.top();
          if (top.key < key || (top.key == key && top.id < id)) key = top.key, id = top.id;
        }
        advance_frontier(key, id);
      }
      if (vertex_queue_.empty()) break;
      const VertexEntry top = vertex_queue_.top();
      if (!edge_queue_.empty() && top.key > edge_queue_.top().key) break;
      if (!(top.key < c_best_)) {
        vertex_queue_ = {};
        idle_open_ = false;
        break;
      }
      vertex_queue_.pop();
      expand(top.id);
    }
    if (edge_queue_.empty()) break;
    const EdgeEntry edge = edge_queue_.top();
    edge_queue_.pop();
    const std::uint32_t u = edge.source;
    const std::uint32_t v = edge.target;
    if (!is_live(edge)) continue;  // stale
    if (!(edge.bound < c_best_)) {
      // Ordered by CARM, a later entry can still have a bound below c_best: skip this one only,
      // until the key passes c_best by more than any entry's key exceeds its bound. Then every
      // entry left has bound >= key - order_slack_ >= this key - order_slack_ > c_best (the
      // margin covers the rounding of key - bound), and c_best only falls, so none would be
      // evaluated; every vertex left has a key above this edge's (the loop above expanded the
      // others) and so above c_best: none would be expanded either. Ending here is the same
      // search as skipping them one by one, without the pops.
      if (carm_orders() && !(edge.key > c_best_ + order_slack_ + 1e-12 * (1.0 + std::abs(edge.key)))) continue;
      // Nothing left in this batch can improve the solution.
      edge_queue_ = {};
      vertex_queue_ = {};
      break;
    }
    if (!worth_evaluating(edge)) continue;
    // Algorithm 1, line 12: the cascade.
    const EdgeEvaluation eval = evaluate_edge(edge, edge_threshold(u, v));
    if (eval.outcome == EdgeOutcome::kInCollision) {
      invalid_edges_.try_emplace(edge_key(u, v), 1);
      if (s_.carm.enabled && eval.has_hit) {  // Algorithm 1, line 15
        carm().record_collision(hit_.data());
        ++counters_.collision_points;
      }
      continue;
    }
    if (eval.outcome != EdgeOutcome::kAccepted) continue;
    connect(u, v, eval.cost);
    offer_if_improved(goal_id_, [this](std::uint32_t parent, std::uint32_t child, bool has_hit) {  // line 14
      drop_uncertified_edge(parent, child, has_hit);
    });
  }
  // The batch ran to its end (not cut by the time limit): count the vertices that could still
  // improve the solution (g + h_hat < c_best) but were never expanded at their current cost.
  // Descendant re-sorting keeps this at zero; without it, descendants of rewired vertices are
  // left here. A diagnostic only: it reads the search.
  // An idle vertex the merged queue passed (below the frontier, its entry live: not requeued
  // since the batch began, so at its current cost) counts as expanded.
  const auto idle_expanded = [&](std::uint32_t v) {
    if (v >= idle_slot_.size() || idle_slot_[v] == 0 || idle_slot_[v] == kStale) return false;
    const VertexEntry& e = idle_[idle_slot_[v] - 1];
    return below_frontier(e) && e.generation == generation_[v];
  };
  for (std::uint32_t v = 0; v < tree_.size(); ++v)
    if (is(v, Status::kVertex) && tree_.cost_to_come(v) + h_hat_[v] < c_best_ &&
        expanded_cost_[v] != tree_.cost_to_come(v) && !idle_expanded(v))
      ++counters_.unexpanded_vertices;
}

double Search::state_scale(std::uint32_t i) {
  const int update = metric_.carm()->updates();
  if (scale_update_[i] != update) {
    scale_[i] = metric_.carm()->l3_scale(x(i));
    scale_update_[i] = update;
  }
  return scale_[i];
}

void Search::count_idle_expansions() {
  // The idle entries the merged vertex queue expanded (process_batch): below the frontier and
  // not stale. Their expansions found no neighbours; they count as neighbourhoods looked up.
  for (const VertexEntry& e : idle_)
    if (idle_slot_[e.id] != kStale && below_frontier(e)) ++counters_.neighbour_queries;
  idle_.clear();
}

void Search::drop_uncertified_edge(std::uint32_t parent, std::uint32_t child, bool has_hit) {
  invalid_edges_.try_emplace(edge_key(parent, child), 1);
  if (s_.carm.enabled && has_hit) {  // Algorithm 1, line 15, as for an edge found in collision
    carm().record_collision(hit_.data());
    ++counters_.collision_points;
  }
  tree_.disconnect_subtree(child, [&](std::uint32_t v) {
    tree_.set_status(v, Status::kSample);
    // New samples of the next batch: this batch's neighbourhoods were found without them.
    batch_added_[v] = batch_ + 1;
  });
}

void Search::carm_update() {
  // Algorithm 2: KDE, scale field, refined metric; then the cache, the informed set (G_bar and
  // the whitening) and the tree follow: every tree edge is re-costed exactly under G_CARM so that
  // c_best, pruning and new edges refer to one metric, and the next batch prunes.
  ScopedTimer timer(counters_.time_carm_s);
  // Given up when the time limit passes (issue 14): the metric is then the one before, and the
  // run ends with the tree, its costs and c_best as they were.
  if (!update_carm(&workers_)) return;
  ++counters_.carm_updates;
  // The admissible form keeps G's costs and geometry: s only orders the queue (state_scale).
  if (admissible_) return;
  configure_geometry();
  // The edge costs are independent: computed by child index over the workers, each with its own
  // timing counters, added in index order. In rounds, the budget asked between them: a
  // re-costing given up leaves every tree cost and c_best under the metric before the update
  // (none is applied), and the run ends there.
  recost_.assign(tree_.size(), 0.0);
  recost_counters_.assign(tree_.size(), Counters{});
  constexpr std::size_t kRound = 1024;
  bool complete = true;
  for (std::size_t first = 0; first < tree_.size(); first += kRound) {
    if (past_time_limit()) {
      complete = false;
      break;
    }
    workers_.for_each_index(std::min<std::size_t>(kRound, tree_.size() - first), [&](std::size_t r) {
      const std::size_t i = first + r;
      const auto child = static_cast<std::uint32_t>(i);
      const std::int32_t parent = tree_.parent(child);
      if (parent != StateTree::kNoParent)
        recost_[i] = evaluator_.exact_cost(x(static_cast<std::uint32_t>(parent)), x(child), recost_counters_[i]);
    });
  }
  for (const Counters& c : recost_counters_) counters_.time_metric_s += c.time_metric_s;
  if (!complete) {
    time_up();  // latches the stop
    return;
  }
  tree_.recost(start_id_, [&](std::uint32_t, std::uint32_t child) { return recost_[child]; });
  c_best_ = is(goal_id_, Status::kVertex) ? tree_.cost_to_come(goal_id_) : kInf;
  metric_changed_ = true;
}

PlanResult Search::run() {
  geometry_ = make_heuristic_geometry(problem_, s_.bit.riemannian_heuristic);
  build_metric_cache();
  configure_geometry();

  // Algorithm 1, line 1: the tree holds the start; the goal waits among the samples (BIT*),
  // both belonging to the first batch.
  batch_ = 1;
  start_id_ = add_state(problem_.start.data(), Status::kVertex);
  goal_id_ = add_state(problem_.goal.data(), Status::kSample);
  tree_.set_root(start_id_);
  g_hat_[goal_id_] = h_hat_[start_id_] = heuristic(start_id_, goal_id_);

  for (batch_ = 1; !budget_spent(batch_ - 1); ++batch_) {  // T batches, or T * B samples (BudgetRule)
    if (time_up()) break;
    ++counters_.batches;
    if (c_best_ < c_pruned_ || metric_changed_) prune();  // line 5
    sample_batch();                                        // line 3
    update_neighbours();
    // Line 6: eq. (8)'s radius, or its k-nearest form's k (NeighbourConnection).
    if (k_nearest_)
      k_ = connection_k(d_, live_states(), s_.bit.k_factor * s_.radius_factor);
    else
      radius_ = current_radius();
    query_new_samples();
    process_batch();             // lines 7-15
    count_idle_expansions();
    if (stopped_) {
      // A recorder of the last tree (an OMPL planner's getPlannerData) wants the interrupted one.
      if (s_.snapshots != nullptr && s_.snapshots->keeps_last_only())
        s_.snapshots->record(batch_, c_best_, tree_, carm(), drawn_, problem_.bounds);
      break;
    }
    if (s_.carm.enabled && carm_is_read() && batch_ % static_cast<std::uint32_t>(s_.carm.update_every) == 0 &&
        carm().recorded() > 0 && !carm().frozen()) {
      carm_update();  // line 16
    }
    // Opt-in plot snapshots (off by default); they only read the search.
    if (s_.snapshots != nullptr) s_.snapshots->record(batch_, c_best_, tree_, carm(), drawn_, problem_.bounds);
  }
  batcher_.discard(counters_);
  return finish();
}

}  // namespace

std::unique_ptr<Planner> make_batch_informed_trees(PlannerSettings settings, std::string name) {
  settings.validate(PlannerFamily::kBatchInformed);
  return make_search_planner<Search>(std::move(name), std::move(settings));
}

}  // namespace ritstar
