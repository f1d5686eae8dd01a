#include "core/planners/batch_informed_trees.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_set>
#include <vector>

#include "core/evaluation/edge_batcher.hpp"
#include "core/model/error.hpp"
#include "core/model/parallel.hpp"
#include "core/planners/run_context.hpp"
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
  double key;                // g(u) + c_hat(u, x) + h(x)
  double key_cost;           // g(u) + c_hat(u, x), BIT*'s tie-break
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
      : RunContext(problem, settings, seed, on_improvement, RunMetric::kCollisionAdaptive),
        fallback_sampler_(problem.bounds, problem.start, problem.goal),
        workers_(settings.bit.threads),
        batcher_(evaluator_, workers_, settings.bit.edge_batch, settings.cascade) {}

  PlanResult run();

 private:
  void configure_geometry();
  double heuristic(std::uint32_t a, std::uint32_t b) const noexcept;
  std::uint32_t add_state(const double* x, Status status);
  void rebuild_neighbours();
  double current_radius() const;
  void sample_batch();
  void prune();
  void expand(std::uint32_t v);
  void process_batch();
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
    return !is(e.target, Status::kDead) && e.key_cost < tree_.cost_to_come(e.target) &&
           !invalid_edges_.count(edge_key(e.source, e.target));
  }
  void connect(std::uint32_t parent, std::uint32_t child, double edge_cost);
  void carm_update();
  CollisionAdaptiveMetric& carm() noexcept { return *metric_.carm(); }

  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    return (static_cast<std::uint64_t>(lo) << 32) | hi;
  }
  const double* x(std::uint32_t i) const noexcept { return tree_.state(i); }
  bool is(std::uint32_t i, Status s) const noexcept { return tree_.status(i) == s; }

  InformedSampler fallback_sampler_;  // sqrt(lambda_min) I: used when sampler_'s set is empty
  // index_ (the kit's) holds every live state.
  NeighbourIndex new_index_;  // this batch's samples only: all an old vertex can still connect to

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
  std::unordered_set<std::uint64_t> invalid_edges_;
  std::uint32_t start_id_ = 0;
  std::uint32_t goal_id_ = 1;

  std::priority_queue<VertexEntry, std::vector<VertexEntry>, VertexOrder> vertex_queue_;
  std::priority_queue<EdgeEntry, std::vector<EdgeEntry>, EdgeOrder> edge_queue_;
  std::vector<std::uint32_t> neighbours_;

  // Edges prepared ahead of their turn, edge_batch at a time (EdgeBatcher): the queue is still
  // processed one edge at a time, so results are the same at any thread count and batch size.
  ParallelWorkers workers_;
  EdgeBatcher batcher_;
  std::vector<BatchedEdge> lookahead_;
  std::vector<EdgeEntry> popped_;
  std::vector<double> recost_;
  std::vector<Counters> recost_counters_;

  double c_pruned_ = kInf;       // c_best at the last prune
  bool metric_changed_ = false;  // CARM changed the metric since the last prune
  double radius_ = kInf;
  std::uint32_t batch_ = 0;
  std::uint64_t pops_ = 0;
};

void Search::configure_geometry() {
  // Sec. IV-A/B: the whitening of the informed set and of the neighbour search, from the mean
  // of the current metric on the start-goal segment; Euclidean variants use sqrt(lambda_min) I.
  const MatrixX euclidean = std::sqrt(geometry_.lambda_min) * MatrixX::Identity(d_, d_);
  const MatrixX riemannian = mean_metric_whitening(problem_, metric_.carm(), s_.bit.mean_metric_points);
  sampler_.set_whitening(s_.bit.riemannian_sampling ? riemannian : euclidean);
  fallback_sampler_.set_whitening(euclidean);
  neighbour_whitening_ = s_.bit.riemannian_neighbours ? riemannian : euclidean;
  neighbour_det_ = std::abs(neighbour_whitening_.determinant());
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
  if (id >= 2) {
    g_hat_[id] = heuristic(start_id_, id);
    h_hat_[id] = heuristic(id, goal_id_);
  }
  return id;
}

void Search::rebuild_neighbours() {
  ScopedTimer timer(counters_.time_neighbours_s);
  std::vector<std::uint32_t> ids, new_ids;
  std::vector<double> points, new_points;
  ids.reserve(tree_.size());
  points.reserve(static_cast<std::size_t>(tree_.size()) * d_);
  for (std::uint32_t i = 0; i < tree_.size(); ++i) {
    if (is(i, Status::kDead)) continue;
    const auto first = whitened_.begin() + static_cast<std::ptrdiff_t>(i) * d_;
    ids.push_back(i);
    points.insert(points.end(), first, first + d_);
    if (is(i, Status::kSample) && batch_added_[i] == batch_) {
      new_ids.push_back(i);
      new_points.insert(new_points.end(), first, first + d_);
    }
  }
  index_.build(points.data(), ids.data(), ids.size(), d_);
  new_index_.build(new_points.data(), new_ids.data(), new_ids.size(), d_);
}

double Search::current_radius() const {
  // Eq. (8) with mu_R(I_R) ~ det(G_bar)^{1/2} mu(I) (Sec. IV-B), where we read mu(I) as the
  // Lebesgue measure of the set the samples are actually drawn from -- the whitened
  // hyperspheroid mapped back, L^{-T} E, capped by the bounds. For RIT* this is the measure of E in
  // whitened coordinates, exact for constant G as the paper states; with Euclidean sampling (the
  // ablation) it is the Euclidean informed set's volume, so the radius still matches the density
  // of the samples. The factor det(W) converts to the neighbour search's coordinates: with
  // Euclidean neighbours (W = sqrt(lambda_min) I) this is BIT*'s radius in the units of the costs.
  std::size_t live = 0;
  for (std::uint32_t i = 0; i < tree_.size(); ++i) live += !is(i, Status::kDead);
  const InformedSampler& sampler = c_best_ < sampler_.minimum_cost() ? fallback_sampler_ : sampler_;
  const double sampled_volume = sampler.informed_measure(c_best_) / sampler.whitening_determinant();
  return connection_radius(d_, sampled_volume * neighbour_det_, live, s_.radius_factor);
}

void Search::sample_batch() {
  // Algorithm 1, line 3: B valid samples from the informed set (uniform before a solution).
  // Sec. IV-A's whitened set approximates I_R; under a varying metric it can even exclude the
  // current solution (by Jensen's inequality c_min = sqrt(D^T G_bar D) can exceed the cost of
  // the straight start-goal edge), and then it is empty. We then sample the sqrt(lambda_min)
  // Euclidean informed set, which contains I_R (eq. 15), rather than stall.
  draw_valid_samples(
      s_.batch_size,
      [&]() -> const InformedSampler& { return c_best_ < sampler_.minimum_cost() ? fallback_sampler_ : sampler_; },
      [](const double*) {}, [&](const double* point) { add_state(point, Status::kSample); });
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
  const bool with_vertices = expand_vertices_[v] != 0;
  expand_vertices_[v] = 0;
  // BIT*'s V_old rule: an old vertex has already seen the old samples in earlier batches, so it
  // only queries this batch's samples.
  const bool everything = with_vertices || batch_added_[v] == batch_;
  {
    ScopedTimer timer(counters_.time_neighbours_s);
    const NeighbourIndex& candidates = everything ? index_ : new_index_;
    candidates.radius_search(whitened_.data() + static_cast<std::size_t>(v) * d_, radius_, neighbours_);
  }
  ++counters_.neighbour_queries;
  const double g_v = tree_.cost_to_come(v);
  for (const std::uint32_t w : neighbours_) {
    if (w == v || w == start_id_ || is(w, Status::kDead)) continue;
    const double c_hat = heuristic(v, w);
    const double key_cost = g_v + c_hat;
    const double key = key_cost + h_hat_[w];
    if (!(key < c_best_)) continue;
    if (is(w, Status::kVertex)) {
      // Rewiring candidates (eq. 11): only from vertices that are new or whose cost fell.
      if (!with_vertices) continue;
      if (tree_.parent(w) == static_cast<std::int32_t>(v) || tree_.parent(v) == static_cast<std::int32_t>(w)) continue;
      if (!(key_cost < tree_.cost_to_come(w))) continue;
    }
    if (invalid_edges_.count(edge_key(v, w))) continue;
    edge_queue_.push(EdgeEntry{key, key_cost, v, w, generation_[v]});
  }
}

void Search::connect(std::uint32_t parent, std::uint32_t child, double edge_cost) {
  // UpdateAndRewire (eq. 11). The child's cost fell: it is queued again with a fresh key (its
  // queued edges become stale through the generation counter) and may now rewire its
  // neighbours. Its descendants only take the new costs; their queued entries keep keys that are
  // now upper bounds, which delays them slightly but never discards them.
  if (tree_.connect(parent, child, edge_cost)) ++counters_.rewirings;
  ++generation_[child];
  expand_vertices_[child] = 1;
  vertex_queue_.push(VertexEntry{tree_.cost_to_come(child) + h_hat_[child], child, generation_[child]});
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
    if (!(next.key < c_best_)) break;  // the batch ends there
    const std::uint32_t a = next.source, b = next.target;
    if (!is_live(next) || !worth_evaluating(next)) continue;
    if (batcher_.holds(a, b)) continue;
    lookahead_.push_back(BatchedEdge{a, b, next.generation, x(a), x(b), edge_threshold(a, b)});
  }
  for (const EdgeEntry& e : popped_) edge_queue_.push(e);
  return batcher_.evaluate(lookahead_, hit_.data(), counters_);
}

void Search::process_batch() {
  batcher_.discard(counters_);
  vertex_queue_ = {};
  edge_queue_ = {};
  for (std::uint32_t v = 0; v < tree_.size(); ++v) {
    if (!is(v, Status::kVertex)) continue;
    ++generation_[v];
    vertex_queue_.push(VertexEntry{tree_.cost_to_come(v) + h_hat_[v], v, generation_[v]});
  }
  while (true) {
    if ((++pops_ & 63u) == 0 && time_up()) return;
    // Expand vertices while the best vertex could still beat the best edge (BIT*).
    while (!vertex_queue_.empty()) {
      const VertexEntry top = vertex_queue_.top();
      if (top.generation != generation_[top.id] || !is(top.id, Status::kVertex)) {
        vertex_queue_.pop();
        continue;
      }
      if (!edge_queue_.empty() && top.key > edge_queue_.top().key) break;
      if (!(top.key < c_best_)) {
        vertex_queue_ = {};
        break;
      }
      vertex_queue_.pop();
      expand(top.id);
    }
    if (edge_queue_.empty()) return;
    const EdgeEntry edge = edge_queue_.top();
    edge_queue_.pop();
    const std::uint32_t u = edge.source;
    const std::uint32_t v = edge.target;
    if (!is_live(edge)) continue;  // stale
    if (!(edge.key < c_best_)) {
      // Nothing left in this batch can improve the solution.
      edge_queue_ = {};
      vertex_queue_ = {};
      return;
    }
    if (!worth_evaluating(edge)) continue;
    // Algorithm 1, line 12: the cascade.
    const EdgeEvaluation eval = evaluate_edge(edge, edge_threshold(u, v));
    if (eval.outcome == EdgeOutcome::kInCollision) {
      invalid_edges_.insert(edge_key(u, v));
      if (s_.carm.enabled && eval.has_hit) {  // Algorithm 1, line 15
        carm().record_collision(hit_.data());
        ++counters_.collision_points;
      }
      continue;
    }
    if (eval.outcome != EdgeOutcome::kAccepted) continue;
    connect(u, v, eval.cost);
    offer_if_improved(goal_id_);  // Algorithm 1, line 14
  }
}

void Search::carm_update() {
  // Algorithm 2: KDE, scale field, refined metric; then the cache, the informed set (G_bar and
  // the whitening) and the tree follow: every tree edge is re-costed exactly under G_CARM so that
  // c_best, pruning and new edges refer to one metric, and the next batch prunes.
  ScopedTimer timer(counters_.time_carm_s);
  metric_.update_carm(&workers_);
  ++counters_.carm_updates;
  configure_geometry();
  // The edge costs are independent: computed by child index over the workers, each with its own
  // timing counters, added in index order.
  recost_.assign(tree_.size(), 0.0);
  recost_counters_.assign(tree_.size(), Counters{});
  workers_.for_each_index(tree_.size(), [&](std::size_t i) {
    const auto child = static_cast<std::uint32_t>(i);
    const std::int32_t parent = tree_.parent(child);
    if (parent != StateTree::kNoParent)
      recost_[i] = evaluator_.exact_cost(x(static_cast<std::uint32_t>(parent)), x(child), recost_counters_[i]);
  });
  for (const Counters& c : recost_counters_) counters_.time_metric_s += c.time_metric_s;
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

  for (batch_ = 1; batch_ <= static_cast<std::uint32_t>(s_.max_batches); ++batch_) {
    if (time_up()) break;
    ++counters_.batches;
    if (c_best_ < c_pruned_ || metric_changed_) prune();  // line 5
    sample_batch();                                        // line 3
    rebuild_neighbours();
    radius_ = current_radius();  // line 6, eq. (8)
    process_batch();             // lines 7-15
    if (stopped_) break;
    if (s_.carm.enabled && batch_ % static_cast<std::uint32_t>(s_.carm.update_every) == 0 && carm().recorded() > 0 &&
        !carm().frozen()) {
      carm_update();  // line 16
    }
    // Opt-in plot snapshots (off by default); they only read the search.
    if (s_.snapshots != nullptr) s_.snapshots->record(batch_, c_best_, tree_, carm(), sampler_.whitening(), problem_.bounds);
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
