#pragma once
// Radius and k-nearest neighbours over whitened coordinates (Sec. IV-B). Two structures sit
// behind this one interface, so the planners never see which answers: nanoflann's kd-tree (the
// engine's only nanoflann include is in the .cpp) and a brute-force SIMD scan over
// structure-of-arrays points (kernels/simd_distances.hpp), which wins in high dimension, where a
// kd-tree visits most leaves anyway (issue 6; measurements in bench/README.md, "Neighbours:
// kd-tree vs SIMD scan").
//
// Both backends return the same identifiers in the same order, bit for bit: each compares the
// exact squared distance (the sum over the axes, in axis order, of (q_a - p_a)^2 in double) and
// orders by (distance, identifier); a backend's own arithmetic (the SIMD kernel's fused
// multiply-adds, the kd-tree's incremental box distances) only ever decides which points are
// worth that exact comparison, with a margin that cannot drop one. So the choice of backend is a
// speed decision only, and a planner's output does not depend on it.
//
// Queries use per-index scratch: one index must not be queried from two threads at once.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ritstar {

enum class NeighbourBackend {
  kAutomatic,   // choose by dimension and size (NeighbourIndex::automatic_backend)
  kKdTree,      // nanoflann kd-tree, plus a scanned buffer of points inserted since its last build
  kBruteForce,  // SIMD scan of every point
};

class NeighbourIndex {
 public:
  NeighbourIndex();  // kAutomatic
  explicit NeighbourIndex(NeighbourBackend backend);
  ~NeighbourIndex();
  NeighbourIndex(NeighbourIndex&&) noexcept;
  NeighbourIndex& operator=(NeighbourIndex&&) noexcept;

  // Indexes `count` points of dimension d >= 1 stored row-major; the points are copied. ids[i] is
  // the identifier reported for point i. Throws std::invalid_argument for d < 1.
  void build(const double* points, const std::uint32_t* ids, std::size_t count, int d);

  // Identifiers of the points strictly within Euclidean distance `radius` of query (in the same
  // whitened coordinates), ordered by distance and then by identifier, written to out.
  void radius_search(const double* query, double radius, std::vector<std::uint32_t>& out) const;
  // The same identifiers in no particular order (deterministic: the structure's own), without
  // the sort: for a caller to whom the order does not matter (BIT*'s once-per-batch queries).
  void radius_search_unordered(const double* query, double radius, std::vector<std::uint32_t>& out) const;

  // Incremental use (an RRT grows one vertex at a time): build(nullptr, nullptr, 0, d) starts an
  // empty index of dimension d; insert copies one more point, O(d) amortised (the points live in
  // arrays with geometric spare capacity). With the kd-tree, inserted points go to a buffer that
  // is scanned and merged into the tree once it holds a fixed fraction of the points, so
  // rebuilds cost O(log n) amortised per insertion. Searches see inserted points immediately;
  // build() discards everything inserted before. Throws std::logic_error before any build().
  void insert(const double* point, std::uint32_t id);

  // Removes the point inserted (or built) with identifier id: searches no longer return it.
  // Returns false, changing nothing, when no point in the index has that identifier (also when
  // it was removed already). The point is marked and skipped by the searches; once a quarter of
  // the stored points are marked they are dropped and the structure rebuilt, so a removal costs
  // O(log n) amortised, like an insertion. The first removal builds a map from identifiers to
  // storage, kept up to date by later insertions. A batch planner keeps one index of its live
  // states across batches this way (insert the new samples, remove the pruned ones) instead of
  // rebuilding it every batch.
  bool remove(std::uint32_t id);

  // Identifiers of the min(k, size()) points nearest to query, ordered by distance and then by
  // identifier (so ties at the k-th distance go to the smaller identifier), written to out.
  void knn_search(const double* query, std::size_t k, std::vector<std::uint32_t>& out) const;

  // The points searches can return: inserted (or built) and not removed.
  std::size_t size() const noexcept;

  // The structure as the owner set it; takes effect at once (the points are kept). Results
  // never depend on it, only speed does.
  void set_backend(NeighbourBackend backend);
  NeighbourBackend backend() const noexcept;
  // What queries use now: kKdTree or kBruteForce (under kAutomatic, it follows size()).
  NeighbourBackend active_backend() const noexcept;
  // kAutomatic's choice for n points of dimension d: kKdTree or kBruteForce.
  static NeighbourBackend automatic_backend(int d, std::size_t n) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ritstar
