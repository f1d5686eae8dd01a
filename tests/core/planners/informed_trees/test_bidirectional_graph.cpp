// The graph AIT*, EIT* and APT* share (core/planners/informed_trees/bidirectional_graph.hpp): its edge
// queue and its random geometric graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "core/planners/settings.hpp"
#include "core/search/planning_support.hpp"
#include "tests/support/box_problems.hpp"

namespace ritstar {
namespace {

// A wall with one gap in the unit square (identity metric): the straight line is blocked.
std::unique_ptr<test_support::BoxProblem> wall_scene() {
  return test_support::make_box_problem(VectorX::Zero(2), VectorX::Ones(2), (VectorX(2) << 0.1, 0.5).finished(),
                                        (VectorX(2) << 0.9, 0.5).finished(), MatrixX::Identity(2, 2),
                                        {{0.45, 0.0, 0.55, 0.8}}, 0.0, "wall");
}

// The edge tables' map (key and value in one slot, linear probing, backward-shift erasure)
// against std::map through insertions, updates, erasures and growth; keys collide in their low
// bits, as edge keys of nearby states do.
TEST(FlatU64Map, MatchesAnOrderedMapThroughInsertionsErasuresAndGrowth) {
  FlatU64Map<std::uint64_t> map;
  std::map<std::uint64_t, std::uint64_t> model;
  std::uint64_t state = 12345;
  for (int step = 0; step < 20000; ++step) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::uint64_t key = ((state >> 40) % 64) << 32 | ((state >> 20) % 512);
    switch ((state >> 8) % 4) {
      case 0:
      case 1: {
        const auto [value, inserted] = map.try_emplace(key, step);
        const auto [it, model_inserted] = model.try_emplace(key, step);
        ASSERT_EQ(inserted, model_inserted) << step;
        ASSERT_EQ(*value, it->second) << step;
        break;
      }
      case 2:
        map[key] += 1;
        model[key] += 1;
        break;
      default:
        ASSERT_EQ(map.erase(key), model.erase(key) == 1) << step;
    }
    ASSERT_EQ(map.size(), model.size()) << step;
  }
  for (std::uint64_t a = 0; a < 64; ++a) {
    for (std::uint64_t b = 0; b < 512; ++b) {
      const std::uint64_t key = a << 32 | b;
      const auto it = model.find(key);
      const std::uint64_t* found = map.find(key);
      ASSERT_EQ(found != nullptr, it != model.end()) << key;
      if (found) {
        EXPECT_EQ(*found, it->second) << key;
      }
    }
  }
  map.clear();
  EXPECT_EQ(map.size(), 0u);
  EXPECT_FALSE(map.contains(0));
}

// splitmix64 (Steele et al. 2014): the queue tests' fixed sequences of operations.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t operator()() noexcept {
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

TEST(EdgeQueue, OrdersByKeyThenEdgeAndUpdatesInPlace) {
  EdgeQueue<std::array<double, 2>> q;
  q.reserve_states(5);
  EXPECT_TRUE(q.insert_or_update(0, 1, {2.0, 0.0}));
  EXPECT_TRUE(q.insert_or_update(3, 1, {1.0, 5.0}));
  EXPECT_TRUE(q.insert_or_update(2, 4, {1.0, 5.0}));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.top().u, 2u);  // equal keys: the smaller source first
  EXPECT_FALSE(q.insert_or_update(0, 1, {0.5, 0.0}));  // an update, not a second entry
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.top().u, 0u);
  EXPECT_EQ(q.count_into(1), 2u);
  ASSERT_NE(q.find(3, 1), nullptr);
  EXPECT_EQ((*q.find(3, 1))[1], 5.0);
  EXPECT_EQ(q.find(1, 3), nullptr);  // directed
  q.erase(3, 1);
  EXPECT_EQ(q.sources_into(1), std::vector<std::uint32_t>{0});
  const auto first = q.pop();
  EXPECT_EQ(first.u, 0u);
  EXPECT_EQ(first.v, 1u);
  EXPECT_EQ(q.count_into(1), 0u);
  EXPECT_EQ(q.pop().v, 4u);
  EXPECT_TRUE(q.empty());
}

// A pop or erase leaves the edge's map entry behind (only its version's flag says it is gone),
// and compact() rebuilds the map: against a plain ordered model, through enough pops, updates,
// erasures and re-insertions of popped edges to compact many times, the queue must report the
// same top, size, membership and keys after every operation.
TEST(EdgeQueue, MatchesAnOrderedModelThroughPopsReinsertionsAndCompactions) {
  using Key = std::array<double, 3>;
  using Queue = EdgeQueue<Key, /*IndexTargets=*/false>;
  Queue q;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Key> model;
  const auto model_top = [&] {
    Queue::Entry best{};
    bool any = false;
    for (const auto& [edge, key] : model) {
      const Queue::Entry e{key, edge.first, edge.second};
      if (!any || e < best) best = e;
      any = true;
    }
    return best;
  };
  SplitMix64 next{12345};  // a fixed sequence of operations
  for (int step = 0; step < 40000; ++step) {
    const std::uint64_t r = next();
    const auto u = static_cast<std::uint32_t>(r % 23), v = static_cast<std::uint32_t>((r >> 8) % 23);
    // Few distinct key values, so that ties on the first keys fall back to the entry order.
    const Key key{static_cast<double>((r >> 16) % 7), static_cast<double>((r >> 24) % 3),
                  static_cast<double>((r >> 32) % 5)};
    switch ((r >> 40) % 4) {
      case 0:
      case 1: {
        const bool fresh = model.find({u, v}) == model.end();
        EXPECT_EQ(q.insert_or_update(u, v, key), fresh) << step;
        model[{u, v}] = key;
        break;
      }
      case 2:
        q.erase(u, v);
        model.erase({u, v});
        break;
      default:
        if (!model.empty()) {
          const Queue::Entry expected = model_top();
          const Queue::Entry popped = q.pop();
          EXPECT_EQ(popped.u, expected.u) << step;
          EXPECT_EQ(popped.v, expected.v) << step;
          model.erase({popped.u, popped.v});
        }
    }
    ASSERT_EQ(q.size(), model.size()) << step;
    ASSERT_EQ(q.empty(), model.empty()) << step;
    EXPECT_EQ(q.contains(u, v), model.count({u, v}) == 1) << step;
    const Key* found = q.find(u, v);
    ASSERT_EQ(found != nullptr, model.count({u, v}) == 1) << step;
    if (found) {
      EXPECT_EQ(*found, model.at({u, v})) << step;
    }
    if (!model.empty()) {
      EXPECT_EQ(q.top().u, model_top().u) << step;
      EXPECT_EQ(q.top().v, model_top().v) << step;
    }
  }
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_TRUE(q.insert_or_update(1, 2, {0.0, 0.0, 0.0}));
  EXPECT_EQ(q.size(), 1u);
}

// AIT*'s indexed forward queue pops the same edges as the lazy EdgeQueue: both driven by one
// sequence of insertions, updates (to earlier and later keys), pops and re-insertions of popped
// edges, with few key values so that ties fall back to the entry order, they must agree on the
// top, the size and the sources of the queued edges into each target after every step, and a
// plain ordered model on what is queued; also across clear().
// The indexed heap under AIT*'s queues (core/model/flat_hash.hpp) against an ordered model:
// pushes, re-keys both ways, removals at any position (AIT*'s requeue of a consistent vertex)
// and pops, at two, three and four children a node; ties in the key fall back to the id, so the
// order is total and every arity pops the same sequence.
template <std::size_t kArity>
std::vector<std::uint32_t> indexed_heap_pops() {
  struct Item {
    double key;
    std::uint32_t id;
    bool operator<(const Item& o) const noexcept { return key != o.key ? key < o.key : id < o.id; }
  };
  struct Where {
    std::vector<std::int32_t> position = std::vector<std::int32_t>(64, -1);
    void set(const Item& e, std::size_t i) { position[e.id] = static_cast<std::int32_t>(i); }
    void remove(const Item& e) { position[e.id] = -1; }
  };
  IndexedHeap<Item, Where, kArity> heap;
  std::map<std::uint32_t, double> model;  // id -> key
  std::vector<std::uint32_t> popped;
  SplitMix64 next{4242};
  for (int step = 0; step < 20000; ++step) {
    const auto id = static_cast<std::uint32_t>(next() % 64);
    const double key = static_cast<double>(next() % 16);  // many ties
    const std::int32_t at = heap.handles().position[id];
    switch (next() % 4) {
      case 0:
      case 1:
        if (at >= 0)
          heap.replace(static_cast<std::size_t>(at), Item{key, id});
        else
          heap.push(Item{key, id});
        model[id] = key;
        break;
      case 2:
        if (at >= 0) {
          heap.erase_at(static_cast<std::size_t>(at));
          model.erase(id);
        }
        break;
      default:
        if (!heap.empty()) {
          auto best = model.begin();
          for (auto it = model.begin(); it != model.end(); ++it)
            if (Item{it->second, it->first} < Item{best->second, best->first}) best = it;
          EXPECT_EQ(heap.top().id, best->first) << "step " << step;
          EXPECT_EQ(heap.top().key, best->second) << "step " << step;
          popped.push_back(heap.top().id);
          heap.erase_at(0);
          model.erase(best);
        }
    }
    EXPECT_EQ(heap.size(), model.size());
    for (std::size_t i = 0; i < heap.size(); ++i)
      EXPECT_EQ(heap.handles().position[heap.at(i).id], static_cast<std::int32_t>(i));
  }
  return popped;
}

TEST(IndexedHeap, EveryArityPopsTheOrderedModelsSequence) {
  const std::vector<std::uint32_t> binary = indexed_heap_pops<2>();
  EXPECT_GT(binary.size(), 3000u);
  EXPECT_EQ(indexed_heap_pops<3>(), binary);
  EXPECT_EQ(indexed_heap_pops<4>(), binary);
}

TEST(IndexedEdgeQueue, PopsWhatTheLazyQueueAndAnOrderedModelPop) {
  using Key = std::array<double, 3>;
  EdgeQueue<Key> lazy;
  IndexedEdgeQueue<Key> indexed;
  constexpr std::uint32_t kStates = 19;
  lazy.reserve_states(kStates);
  indexed.reserve_states(kStates);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Key> model;
  SplitMix64 next{987654321};  // a fixed sequence of operations
  const auto sorted = [](std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::size_t pops = 0, updates = 0;
  for (int step = 0; step < 30000; ++step) {
    if (step == 20000) {
      lazy.clear();
      indexed.clear();
      model.clear();
    }
    const std::uint64_t r = next();
    const auto u = static_cast<std::uint32_t>(r % kStates), v = static_cast<std::uint32_t>((r >> 8) % kStates);
    const Key key{static_cast<double>((r >> 16) % 5), static_cast<double>((r >> 24) % 3),
                  static_cast<double>((r >> 32) % 4)};
    if ((r >> 40) % 3 != 0) {
      const bool fresh = model.find({u, v}) == model.end();
      updates += fresh ? 0 : 1;
      EXPECT_EQ(indexed.insert_or_update(u, v, key), fresh) << step;
      EXPECT_EQ(lazy.insert_or_update(u, v, key), fresh) << step;
      model[{u, v}] = key;
    } else if (!model.empty()) {
      const auto a = lazy.pop();
      const auto b = indexed.pop();
      ++pops;
      ASSERT_EQ(a.u, b.u) << step;
      ASSERT_EQ(a.v, b.v) << step;
      EXPECT_EQ(a.key, b.key) << step;
      ASSERT_EQ(model.count({b.u, b.v}), 1u) << step;
      EXPECT_EQ(model.at({b.u, b.v}), b.key) << step;
      for (const auto& [edge, k] : model) EXPECT_FALSE((EdgeQueue<Key>::Entry{k, edge.first, edge.second} < b)) << step;
      model.erase({b.u, b.v});
    }
    ASSERT_EQ(indexed.size(), model.size()) << step;
    ASSERT_EQ(indexed.empty(), model.empty()) << step;
    if (!model.empty()) {
      EXPECT_EQ(indexed.top().u, lazy.top().u) << step;
      EXPECT_EQ(indexed.top().v, lazy.top().v) << step;
    }
    EXPECT_EQ(sorted(indexed.sources_into(v)), sorted(lazy.sources_into(v))) << step;
  }
  EXPECT_GT(pops, 5000u);
  EXPECT_GT(updates, 5000u);
}

// An edge's mark holds the invalid flag and the search's count side by side: setting either
// keeps the other (EIT* reads the checks done of an edge the forward search may have found
// invalid meanwhile).
TEST(BidirectionalGraph, EdgeMarksKeepTheInvalidFlagAndTheSearchCountApart) {
  auto env = wall_scene();
  PlannerSettings s;
  BidirectionalGraph graph(env->problem, s, RggSettings{}, 7, {});
  const std::uint32_t a = BidirectionalGraph::kStart, b = BidirectionalGraph::kGoal;
  EXPECT_EQ(graph.mark(a, b), 0u);
  EXPECT_FALSE(graph.invalid(a, b));
  graph.set_search_count(a, b, 7);
  EXPECT_EQ(graph.mark(b, a), 7u);  // undirected
  EXPECT_FALSE(graph.invalid(a, b));
  graph.mark_invalid(b, a);
  EXPECT_TRUE(graph.invalid(a, b));
  EXPECT_EQ(graph.mark(a, b) & ~BidirectionalGraph::kInvalidEdge, 7u);
  graph.set_search_count(a, b, 15);
  EXPECT_TRUE(graph.invalid(a, b));
  EXPECT_EQ(graph.mark(a, b), BidirectionalGraph::kInvalidEdge | 15u);
}

TEST(BidirectionalGraph, RggIsSymmetricWithOmplsNeighbourCount) {
  auto env = wall_scene();
  PlannerSettings s;
  s.batch_size = 200;
  RggSettings rgg;  // k-nearest, f = 1
  BidirectionalGraph graph(env->problem, s, rgg, 7, {});
  // Before any sample the graph is {start, goal}, connected (OMPL's first search).
  EXPECT_EQ(graph.neighbours(BidirectionalGraph::kStart), std::vector<std::uint32_t>{BidirectionalGraph::kGoal});
  graph.add_batch();
  ASSERT_EQ(graph.counters().samples, 200u);
  ASSERT_EQ(graph.size(), 202u);
  // k = ceil(f (e + e/d) log n) with n = 200 samples; the query returns the state itself too.
  const auto k = static_cast<std::size_t>(std::ceil((std::exp(1.0) + std::exp(1.0) / 2) * std::log(200.0)));
  for (std::uint32_t i = 0; i < graph.size(); ++i) {
    const auto& list = graph.neighbours(i);
    EXPECT_GE(list.size(), k - 1) << i;
    for (const std::uint32_t j : list) {
      EXPECT_NE(j, i);
      const auto& back = graph.neighbours(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i)) << i << " " << j;
    }
  }
  // The heuristic is scaled by sqrt(lambda_min) = 1 here: plain Euclidean distance.
  EXPECT_NEAR(graph.c_hat(BidirectionalGraph::kStart, BidirectionalGraph::kGoal), 0.8, 1e-12);
  EXPECT_EQ(graph.full_checks(BidirectionalGraph::kStart, BidirectionalGraph::kGoal), 16u);  // 0.8 / 0.05
}

// The k-nearest lists are kept from batch to batch (merged with the new states, pruned states
// dropped, queried again only when short): after every batch, including batches that prune
// after a solution, the graph must be the symmetric closure of a full k-nearest query over the
// live states, ties by (squared distance, id).
TEST(BidirectionalGraph, KeptNearestListsEqualAFullQueryEveryBatch) {
  auto env = wall_scene();
  PlannerSettings s;
  s.batch_size = 60;
  RggSettings rgg;  // k-nearest, f = 1
  BidirectionalGraph graph(env->problem, s, rgg, 11, {});
  std::size_t pruned_batches = 0;
  for (int batch = 0; batch < 12; ++batch) {
    if (batch == 4) graph.connect(BidirectionalGraph::kStart, BidirectionalGraph::kGoal, 1.3);  // a solution: pruning
    if (batch == 8) graph.connect(BidirectionalGraph::kStart, BidirectionalGraph::kGoal, 0.95);
    const auto pruned_before = graph.counters().pruned_vertices;
    graph.add_batch();
    if (graph.counters().pruned_vertices > pruned_before) ++pruned_batches;
    std::vector<std::uint32_t> live;
    for (std::uint32_t i = 0; i < graph.size(); ++i)
      if (graph.live(i)) live.push_back(i);
    const double n = static_cast<double>(live.size() - 2);
    const auto k = static_cast<std::size_t>(std::ceil((std::exp(1.0) + std::exp(1.0) / 2) * std::log(n)));
    std::vector<std::vector<std::uint32_t>> expected(graph.size());
    for (const std::uint32_t i : live) {
      std::vector<std::pair<double, std::uint32_t>> order;
      for (const std::uint32_t j : live)
        order.emplace_back(squared_distance(graph.coordinates(i), graph.coordinates(j), 2), j);
      std::sort(order.begin(), order.end());
      for (std::size_t m = 0; m < std::min(k, order.size()); ++m) {
        const std::uint32_t j = order[m].second;
        if (j == i) continue;
        expected[i].push_back(j);
        expected[j].push_back(i);
      }
    }
    for (const std::uint32_t i : live) {
      auto& e = expected[i];
      std::sort(e.begin(), e.end());
      e.erase(std::unique(e.begin(), e.end()), e.end());
      EXPECT_EQ(graph.neighbours(i), e) << "batch " << batch << " state " << i;
    }
  }
  EXPECT_GE(pruned_batches, 2u);  // the kept lists lost states
}

}  // namespace
}  // namespace ritstar
