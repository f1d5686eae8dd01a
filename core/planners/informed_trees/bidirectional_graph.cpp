#include "core/planners/informed_trees/bidirectional_graph.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace ritstar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

BidirectionalGraph::BidirectionalGraph(const Problem& problem, const PlannerSettings& settings,
                                       const RggSettings& rgg, std::uint64_t seed,
                                       const ImprovementCallback& on_improvement, RggExtension* extension)
    : RunContext(problem, settings, seed, on_improvement, RunMetric::kBase), rgg_(rgg), extension_(extension) {
  // Sec. V-A: the baselines keep their Euclidean informed sets, neighbour metric and heuristic,
  // scaled by sqrt(lambda_min) so that they stay admissible; the cascade and GL-n cost are shared.
  geometry_ = make_heuristic_geometry(problem, /*riemannian=*/false);
  sampler_.set_whitening(geometry_.matrix);
  build_metric_cache();
  add_state(problem.start.data(), StateStatus::kVertex);
  add_state(problem.goal.data(), StateStatus::kSample);
  tree_.set_root(kStart);
  for (std::uint32_t i = 0; i < 2; ++i) {
    to_start_[i] = c_hat(kStart, i);
    to_goal_[i] = c_hat(i, kGoal);
    start_checks_[i] = full_checks(kStart, i);
  }
  rebuild_neighbours(/*complete=*/true);
}

std::uint32_t BidirectionalGraph::add_state(const double* x, StateStatus status) {
  const std::uint32_t id = tree_.add(x, status);
  const VectorX z = geometry_.matrix * Eigen::Map<const VectorX>(x, d_);
  rows_.insert(rows_.end(), z.data(), z.data() + d_);
  rows_.insert(rows_.end(), x, x + d_);
  to_start_.push_back(0.0);
  to_goal_.push_back(0.0);
  start_checks_.push_back(0);
  neighbours_.emplace_back();
  if (id >= 2) {
    to_start_[id] = c_hat(kStart, id);
    to_goal_[id] = c_hat(id, kGoal);
    start_checks_[id] = full_checks(kStart, id);
  }
  return id;
}

void BidirectionalGraph::sample_batch() {
  // B valid samples from the informed set (uniform in the bounds before a solution); OMPL's
  // addSamples draws until B are valid. Bounded effort: an almost-full space gives a short batch.
  // Under BudgetRule::kSamples the last batch is cut to what is left of T * B.
  const int batch = batch_allowance(extension_ ? extension_->batch_size(sampler_, c_best_) : s_.batch_size);
  const auto on_invalid = [&](const double* point) {
    if (!extension_) return;
    const VectorX z = geometry_.matrix * Eigen::Map<const VectorX>(point, d_);
    extension_->on_invalid_sample(z.data());
  };
  draw_valid_samples(
      batch, [&]() -> const InformedSampler& { return sampler_; }, on_invalid,
      [&](const double* point) { add_state(point, StateStatus::kSample); });
  // Not AIT*'s/EIT*'s (issue 12, refine != none): the refined path's new waypoints join this
  // batch as samples, in addition to the drawn ones.
  for (std::vector<double> point(d_); take_handed_back(point.data());) add_state(point.data(), StateStatus::kSample);
}

void BidirectionalGraph::prune() {
  // A state whose admissible solution estimate c_hat(x_s, x) + c_hat(x, x_g) cannot beat c_best
  // leaves the graph (and both trees); its forward descendants become samples again, to be
  // reconnected by the forward search (OMPL prune(): invalidateForwardBranch).
  if (!rgg_.prune || !std::isfinite(c_best_)) return;
  for (std::uint32_t i = 2; i < size(); ++i) {
    if (!live(i)) continue;
    const double bound = to_start_[i] + to_goal_[i];
    if (rgg_.prune_at_equality ? bound < c_best_ : !(bound > c_best_)) continue;
    ++counters_.pruned_vertices;
    if (in_tree(i)) {
      tree_.disconnect_subtree(i, [&](std::uint32_t v) { tree_.set_status(v, StateStatus::kSample); });
    }
    tree_.set_status(i, StateStatus::kDead);
  }
}

void BidirectionalGraph::update_index() {
  // The index follows the live states: those that died since the last batch leave it, the new
  // live ones join it. Its answers are those of an index built over the live states (neighbours.hpp).
  in_index_.resize(size(), 0);
  for (std::uint32_t i = 0; i < indexed_; ++i)
    if (in_index_[i] && !live(i)) {
      index_.remove(i);
      in_index_[i] = 0;
    }
  for (std::uint32_t i = indexed_; i < size(); ++i) {
    in_index_[i] = live(i);
    if (in_index_[i]) index_.insert(coordinates(i), i);
  }
  indexed_ = size();
}

void BidirectionalGraph::rebuild_neighbours(bool complete) {
  ScopedTimer timer(counters_.time_neighbours_s);
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < size(); ++i)
    if (live(i)) ids.push_back(i);
  // n, the number of states the RGG's k and radius scale with, differs between the planners, and
  // each follows its own authors' implementation: OMPL's AIT* (aitstar::ImplicitGraph::addSamples)
  // counts the sampled states in the informed set without the start and goal states, which are no
  // uniform samples; OMPL's EIT* (eitstar::RandomGeometricGraph::addStates) counts every state of
  // the graph, start and goal included, as RIT*/BIT* do (the live states of
  // batch_informed_trees.cpp, OMPL BIT*'s count). Both are the same rule asymptotically (Strub &
  // Gammell's r(q) and k(q) with q samples; two more states change log q / q by O(1/q)). AIT*'s
  // count is EIT*'s default too, the results so far; eit.rgg_counts_start_and_goal = true is OMPL
  // EIT*'s (and APT*'s, built on it).
  const std::size_t fixed_states = rgg_.counts_start_and_goal ? 0 : 2;
  const std::size_t n = ids.size() >= fixed_states ? ids.size() - fixed_states : 0;
  std::size_t k = ids.size();
  double radius = kInf;
  const bool connect_all = complete || n < 2;
  if (!connect_all) {
    if (rgg_.use_k_nearest) {
      // k_RGG = e + e/d (OMPL computeNumberOfNeighbors); the query returns the state itself too,
      // as OMPL's nearestK does, so k - 1 others remain.
      const double k_rgg = std::exp(1.0) + std::exp(1.0) / d_;
      k = static_cast<std::size_t>(std::ceil(rgg_.rewire_factor * s_.radius_factor * k_rgg * std::log(double(n))));
    } else {
      // The r-disc radius over the informed measure in the scaled coordinates (Sec. V-A: the
      // baselines' own Euclidean radii, scaled by sqrt(lambda_min) like the costs).
      radius = connection_radius(d_, sampler_.informed_measure(c_best_), n, rgg_.rewire_factor * s_.radius_factor);
      if (rgg_.rrt_star_radius) radius *= std::pow(2.0, 1.0 / d_) / 2.0;
    }
  }
  radius_ = radius;
  if (indexed_ == 0) index_.build(nullptr, nullptr, 0, d_);
  update_index();
  const bool nearest = !connect_all && rgg_.use_k_nearest;
  // The k-nearest lists are kept from batch to batch after the first k-nearest graph
  // (update_nearest_closure).
  const bool incremental = nearest && knn_kept_;
  const std::size_t query_k = k + k / 2;
  const bool extended = extension_ && !connect_all && !rgg_.use_k_nearest;
  if (extended) extension_->on_batch(*this);
  ++neighbour_batch_;
  on_demand_ = extended && extension_->on_demand();
  if (incremental) {
    update_nearest_closure(ids, k, query_k);
    return;
  }
  for (std::uint32_t i = 0; i < size(); ++i) neighbours_[i].clear();
  if (on_demand_) {
    // The lists are selected on first use (select_neighbours_now); knn_ is the k-nearest
    // model's, which this is not.
    selected_in_.resize(size(), 0);
    knn_kept_ = false;
    knn_.clear();
    knn_first_new_ = size();
    return;
  }
  knn_.resize(size());
  own_sorted_.resize(size());
  reverse_.resize(size());
  taken_.assign(size(), 0);
  listed_.assign(size(), 0);
  for (const std::uint32_t i : ids) {
    own_sorted_[i].clear();
    reverse_[i].clear();
    listed_[i] = 1;
  }
  std::vector<std::uint32_t> found;
  for (std::size_t at = 0; at < ids.size(); ++at) {
    // The budget every 256 states (issue 14): a batch's set-up over 10^5 states outlasts a
    // short limit. Given up, the lists are incomplete, and the run ends at once
    // (AsymmetricSearch::run) without searching them.
    if ((at & 255u) == 255u && time_up()) return;
    const std::uint32_t i = ids[at];
    const double* query = coordinates(i);
    auto& own = knn_[i];
    if (connect_all) {
      found = ids;
    } else if (nearest) {
      // The first k-nearest graph after a complete one: every list is queried
      // (update_nearest_closure keeps them from then on).
      nearest_query(i, query_k, found, own);
      found.clear();
      const std::size_t take = std::min(k, own.size());
      taken_[i] = static_cast<std::uint32_t>(take);
      for (std::size_t m = 0; m < take; ++m) found.push_back(own[m].second);
    } else if (extended) {
      extension_selection(i, found);
    } else {
      index_.radius_search(query, radius, found);
    }
    ++counters_.neighbour_queries;
    auto& mine = own_sorted_[i];
    sorted_without(i, found, mine);
    // Symmetric closure: the reverse searches need predecessors and successors to agree. States
    // are visited in increasing id, so every reverse list is built sorted.
    for (const std::uint32_t j : mine) reverse_[j].push_back(i);
  }
  knn_kept_ = nearest;
  if (!nearest) knn_.clear();
  knn_first_new_ = size();
  for (const std::uint32_t i : ids) {
    auto& list = neighbours_[i];
    std::set_union(own_sorted_[i].begin(), own_sorted_[i].end(), reverse_[i].begin(), reverse_[i].end(),
                   std::back_inserter(list));
  }
}

void BidirectionalGraph::nearest_query(std::uint32_t i, std::size_t count, std::vector<std::uint32_t>& found,
                                       std::vector<std::pair<double, std::uint32_t>>& out) const {
  index_.knn_search(coordinates(i), count, found);
  out.clear();
  for (const std::uint32_t j : found) out.emplace_back(squared_distance(coordinates(i), coordinates(j), d_), j);
}

void BidirectionalGraph::update_nearest_closure(const std::vector<std::uint32_t>& ids, std::size_t k,
                                                std::size_t query_k) {
  // The k nearest of a state are the first k of its list (knn_), kept from batch to batch
  // instead of queried again for every state each batch (OMPL asks lazily and caches per batch;
  // the queries were most of AIT*'s time). A list stays a prefix of the
  // distance order when states die (they are dropped from it) and when this batch's new states
  // that come before its last entry are merged in (the others come after it). Only a list left
  // with fewer than k states is queried again, for k + k/2, so that the slowly growing k and
  // the pruned states do not force a query every batch. Ties break by (squared distance, id)
  // on both paths, the index's order, so the lists are the full query's.
  //
  // This batch's new states, in an index of their own for the merges.
  NeighbourIndex fresh_index;
  {
    std::vector<double> fresh_points;
    std::vector<std::uint32_t> fresh;
    for (const std::uint32_t i : ids) {
      if (i < knn_first_new_) continue;
      fresh.push_back(i);
      fresh_points.insert(fresh_points.end(), coordinates(i), coordinates(i) + d_);
    }
    fresh_index.build(fresh_points.data(), fresh.data(), fresh.size(), d_);
  }
  const bool any_fresh = fresh_index.size() > 0;
  // The kept k-nearest lists of the last batch, brought up to date, and the symmetric closure
  // changed only where they changed: late in a run a batch's hundred new states enter about a
  // third of the lists, and the closure of every list (sort, transpose, union) was most of the
  // neighbour time of AIT* and EIT*. Each list's prefix of k is compared with the last one by the
  // first position its kept list changed at (a dead state dropped, a new state merged in, a new
  // query), and only a changed one is sorted again and its difference applied to the reverse
  // lists; the states whose own or reverse list changed take the union again. The lists are
  // those of the full rebuild, which every batch of the test KeptNearestListsEqualAFullQueryEveryBatch
  // compares with a brute-force closure.
  const std::size_t n = size();
  knn_.resize(n);
  own_sorted_.resize(n);
  reverse_.resize(n);
  taken_.resize(n, 0);
  listed_.resize(n, 0);
  closure_dirty_.assign(n, 0);
  const auto erase_from = [](std::vector<std::uint32_t>& list, std::uint32_t x) {
    const auto at = std::lower_bound(list.begin(), list.end(), x);
    if (at != list.end() && *at == x) list.erase(at);
  };
  const auto insert_into = [](std::vector<std::uint32_t>& list, std::uint32_t x) {
    const auto at = std::lower_bound(list.begin(), list.end(), x);
    if (at == list.end() || *at != x) list.insert(at, x);
  };
  // The states that died since the last batch leave the reverse lists of the states they listed.
  std::size_t deaths = 0;
  for (std::uint32_t i = 0; i < knn_first_new_; ++i) {
    if (!listed_[i] || live(i)) continue;
    ++deaths;
    for (const std::uint32_t j : own_sorted_[i])
      if (live(j)) {
        erase_from(reverse_[j], i);
        closure_dirty_[j] = 1;
      }
    own_sorted_[i].clear();
    reverse_[i].clear();
    neighbours_[i].clear();
    listed_[i] = 0;
  }
  std::vector<std::uint32_t> found, sorted;
  std::vector<std::pair<double, std::uint32_t>> closer, merged;
  for (std::size_t at = 0; at < ids.size(); ++at) {
    if ((at & 255u) == 255u && time_up()) return;  // the run ends at once (rebuild_neighbours)
    const std::uint32_t i = ids[at];
    const double* query = coordinates(i);
    auto& own = knn_[i];
    // The first position of own that differs from the last batch's list (own.size(): none).
    std::size_t first_change = 0;
    bool reuse = i < knn_first_new_;
    if (reuse) {
      // Only a state listed at the last rebuild can have died since (the lists hold live states
      // then), so without deaths no list is scanned for them (a cache miss per entry).
      const auto dead = deaths == 0
                            ? own.end()
                            : std::find_if(own.begin(), own.end(),
                                           [&](const std::pair<double, std::uint32_t>& e) { return !live(e.second); });
      first_change = static_cast<std::size_t>(dead - own.begin());
      if (dead != own.end())
        own.erase(
            std::remove_if(dead, own.end(), [&](const std::pair<double, std::uint32_t>& e) { return !live(e.second); }),
            own.end());
      const double last = own.back().first;
      if (any_fresh) {
        // The new states strictly before the last entry; one at its distance comes after it,
        // since the new states' ids are larger. The query's radius is a margin wider than
        // sqrt(last); the exact squared distance decides.
        fresh_index.radius_search_unordered(query, std::sqrt(last) * (1.0 + 1e-9) + 1e-300, found);
        closer.clear();
        for (const std::uint32_t j : found) {
          const double dist = squared_distance(query, coordinates(j), d_);
          if (dist < last) closer.emplace_back(dist, j);
        }
        if (!closer.empty()) {
          std::sort(closer.begin(), closer.end());
          first_change = std::min(
              first_change,
              static_cast<std::size_t>(std::lower_bound(own.begin(), own.end(), closer.front()) - own.begin()));
          merged.clear();
          std::merge(own.begin(), own.end(), closer.begin(), closer.end(), std::back_inserter(merged));
          if (merged.size() > query_k) merged.resize(query_k);
          own.swap(merged);
        }
      }
      reuse = own.size() >= k || own.size() == ids.size();
    }
    if (!reuse) {
      nearest_query(i, query_k, found, own);
      first_change = 0;
    }
    ++counters_.neighbour_queries;
    const std::size_t take = std::min(k, own.size());
    const bool changed = first_change < take || take != taken_[i] || !listed_[i];
    taken_[i] = static_cast<std::uint32_t>(take);
    listed_[i] = 1;
    if (!changed) continue;
    found.clear();
    for (std::size_t m = 0; m < take; ++m) found.push_back(own[m].second);
    sorted.clear();
    sorted_without(i, found, sorted);
    // The difference of the old and new sorted lists, applied to the reverse lists.
    const auto& old = own_sorted_[i];
    std::size_t a = 0, b = 0;
    while (a < old.size() || b < sorted.size()) {
      if (b == sorted.size() || (a < old.size() && old[a] < sorted[b])) {
        const std::uint32_t j = old[a++];
        if (live(j)) {
          erase_from(reverse_[j], i);
          closure_dirty_[j] = 1;
        }
      } else if (a == old.size() || sorted[b] < old[a]) {
        const std::uint32_t j = sorted[b++];
        insert_into(reverse_[j], i);
        closure_dirty_[j] = 1;
      } else {
        ++a;
        ++b;
      }
    }
    own_sorted_[i].swap(sorted);
    closure_dirty_[i] = 1;
  }
  knn_first_new_ = size();
  for (const std::uint32_t i : ids) {
    if (!closure_dirty_[i]) continue;
    auto& list = neighbours_[i];
    list.clear();
    std::set_union(own_sorted_[i].begin(), own_sorted_[i].end(), reverse_[i].begin(), reverse_[i].end(),
                   std::back_inserter(list));
  }
}

void BidirectionalGraph::extension_selection(std::uint32_t i, std::vector<std::uint32_t>& found) {
  if (extension_->finds_ball())
    found.clear();
  else
    index_.radius_search(coordinates(i), radius_, found);
  extension_->select_neighbours(*this, i, found);
}

void BidirectionalGraph::sorted_without(std::uint32_t i, const std::vector<std::uint32_t>& found,
                                        std::vector<std::uint32_t>& list) {
  for (const std::uint32_t j : found)
    if (j != i) list.push_back(j);
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
}

void BidirectionalGraph::select_neighbours_now(std::uint32_t i) {
  selected_in_[i] = neighbour_batch_;
  std::vector<std::uint32_t>& list = neighbours_[i];
  list.clear();
  if (!live(i)) return;
  ScopedTimer timer(counters_.time_neighbours_s);
  extension_selection(i, on_demand_found_);
  ++counters_.neighbour_queries;
  sorted_without(i, on_demand_found_, list);
}

void BidirectionalGraph::add_batch() {
  ++counters_.batches;
  sample_batch();
  prune();
  rebuild_neighbours(/*complete=*/false);
}

ForwardEdge BidirectionalGraph::evaluate(std::uint32_t u, std::uint32_t v, double threshold) {
  ForwardEdge result;
  if (invalid(u, v)) {
    result.outcome = ForwardOutcome::kInvalid;
    return result;
  }
  if (const double* known = valid_cost_.find(edge_key(u, v))) {
    // OMPL whitelists collision-checked edges; their cost is the one computed then.
    result.cost = *known;
    result.outcome = *known < threshold ? ForwardOutcome::kValid : ForwardOutcome::kRejected;
    return result;
  }
  const EdgeEvaluation eval = evaluator_.evaluate(state(u), state(v), threshold, s_.cascade, hit_.data(), counters_);
  if (eval.outcome == EdgeOutcome::kInCollision) {
    mark_invalid(u, v);
    result.outcome = ForwardOutcome::kInvalid;
  } else if (eval.outcome == EdgeOutcome::kAccepted) {
    valid_cost_.try_emplace(edge_key(u, v), eval.cost);
    result.outcome = ForwardOutcome::kValid;
    result.cost = eval.cost;
  }
  return result;
}

void BidirectionalGraph::connect(std::uint32_t u, std::uint32_t v, double cost) {
  if (tree_.connect(u, v, cost)) ++counters_.rewirings;
  // The goal's cost-to-come is infinite until it joins the tree. With collision.certify_solutions
  // a tree edge of the new path that fails the certified check is invalid from then on (never
  // evaluated or searched through again), and its child's subtree leaves the forward tree as a
  // pruned one does (its states are samples again, for the forward search to reconnect). The
  // reverse search's heuristic, which took the edge at c_hat, stays a lower bound without it.
  offer_if_improved(kGoal, [this](std::uint32_t parent, std::uint32_t child, bool) {
    mark_invalid(parent, child);
    tree_.disconnect_subtree(child, [&](std::uint32_t w) { tree_.set_status(w, StateStatus::kSample); });
  });
}

PlanResult AsymmetricSearch::run() {
  begin_batch();
  for (std::uint64_t iteration = 0;; ++iteration) {
    if ((iteration & 63u) == 0 && graph_.time_up()) break;
    if (continue_reverse()) {
      reverse_iteration();
    } else if (continue_forward()) {
      forward_iteration();
    } else {
      if (graph_.budget_spent() || graph_.time_up()) break;  // T batches, or T * B samples
      graph_.add_batch();
      if (graph_.time_up()) break;  // a set-up given up leaves no graph to search
      begin_batch();
    }
  }
  return graph_.finish();
}

}  // namespace ritstar
