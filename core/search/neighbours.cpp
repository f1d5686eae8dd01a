#include "core/search/neighbours.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "kernels/simd_distances.hpp"

namespace ritstar {

namespace {

// The kd-tree's buffer is merged into the tree once it holds max(kMinBuffer, n / kBufferFraction)
// points: geometric rebuilds (each after the point count grew by a fixed fraction) keep the
// amortised rebuild cost per insertion at O(log n), and the scanned part of a query at n / 8.
constexpr std::size_t kMinBuffer = 32;
constexpr std::size_t kBufferFraction = 8;
// Removed points stay stored, marked, until max(kMinBuffer, n / kRemovedFraction) of the n stored
// points are marked; then they are dropped and the structure rebuilt: O(log n) amortised per
// removal, and at most a quarter of the points a search visits are dead weight.
constexpr std::size_t kRemovedFraction = 4;
// Smallest capacity of the structure-of-arrays store: below it, regrowing would copy more often
// than the points are worth.
constexpr std::size_t kMinCapacity = 64;
// The scan computes distances a block at a time into a stack buffer that stays in L1 (2 KiB), a
// multiple of every x86-64 vector width so that only a query's last block has a tail.
constexpr std::size_t kScanBlock = 256;

// The approximate distances (the SIMD kernel's fused multiply-adds, nanoflann's incremental box
// distances) and the exact one are sums of d + 1 non-negative rounded terms, so each is within a
// relative (d + 2) * 2^-53 of the true sum, and within twice that of each other: about 2e-15 at
// d = 14. A point is offered for the exact test when its approximate distance is within
// inflate(bound): the relative 1e-9 covers any d below 10^6, the absolute DBL_MIN the absolute
// errors of subnormal squares. It costs nothing measurable: a handful of extra exact tests.
constexpr double kRelativeSlack = 1e-9;
double inflate(double bound) noexcept { return bound + bound * kRelativeSlack + std::numeric_limits<double>::min(); }

using Match = std::pair<std::uint32_t, double>;  // identifier, exact squared distance

// A function object rather than a function, so the heap and sort algorithms inline it.
struct Closer {
  bool operator()(const Match& a, const Match& b) const noexcept {
    return a.second < b.second || (a.second == b.second && a.first < b.first);
  }
};
constexpr Closer closer{};

// From this many matches on, a radius query's matches are sorted by a radix sort instead of
// std::sort: APT*'s stretched neighbourhoods return hundreds of points per query, and sorting
// them was a quarter of its run time (comparisons of random distances mispredict half the time).
constexpr std::size_t kRadixSortMin = 64;

// Sorts matches by (distance, identifier), exactly as std::sort with `closer` does (the order is
// total, so any correct sort gives the same sequence). Only for matches whose distances are
// non-negative and not NaN, as a radius query's are (a sum of squares, kept only when below
// the squared radius). Each distance is rounded to a float, a monotone map (a <= b gives
// float(a) <= float(b)), whose bit patterns, read as unsigned integers, order as the numbers do:
// a stable LSD radix sort by those 32 bits (8 a pass, skipping bytes every match shares) of
// (float bits, position) words, half the passes the double's 64 bits took, puts the matches in
// distance order except within runs of equal floats, and each such run (distances within a float's
// rounding of each other, or equal) is then sorted exactly by `closer`.
void radix_sort_matches(std::vector<Match>& matches, std::vector<Match>& scratch, std::vector<std::uint64_t>& words,
                        std::vector<std::uint64_t>& words_scratch) {
  const std::size_t n = matches.size();
  words.resize(n);
  words_scratch.resize(n);
  std::array<std::array<std::uint32_t, 256>, 4> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(matches[i].second));
    words[i] = (static_cast<std::uint64_t>(bits) << 32) | i;
    for (int b = 0; b < 4; ++b) ++counts[b][(bits >> (8 * b)) & 0xff];
  }
  std::uint64_t* from = words.data();
  std::uint64_t* to = words_scratch.data();
  const auto first_bits = static_cast<std::uint32_t>(words[0] >> 32);
  for (int b = 0; b < 4; ++b) {
    auto& count = counts[b];
    if (count[(first_bits >> (8 * b)) & 0xff] == n) continue;  // every match has this byte
    std::uint32_t offset = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t here = c;
      c = offset;
      offset += here;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto bits = static_cast<std::uint32_t>(from[i] >> 32);
      to[count[(bits >> (8 * b)) & 0xff]++] = from[i];
    }
    std::swap(from, to);
  }
  scratch.resize(n);
  for (std::size_t i = 0; i < n; ++i) scratch[i] = matches[static_cast<std::uint32_t>(from[i])];
  matches.swap(scratch);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && (from[j] >> 32) == (from[i] >> 32)) ++j;
    if (j - i > 1)
      std::sort(matches.begin() + static_cast<std::ptrdiff_t>(i), matches.begin() + static_cast<std::ptrdiff_t>(j),
                closer);
    i = j;
  }
}

// The k best matches by (distance, identifier) as a max-heap, so an RRT*'s large k (2^{d+1} e
// (1 + 1/d) log n, several hundred in 3-D) costs O(log k) per candidate instead of nanoflann's
// O(k) insertion sort. Also a nanoflann result set (worstDist, addPoint, full), with kd-tree
// indices mapped to identifiers. worstDist is inflated: nanoflann keeps a leaf point only when
// its distance is strictly below it and prunes by approximate box distances, so an exact bound
// would lose ties at the k-th distance (which go to the smaller identifier) and could lose a
// point to a rounded box distance; offer() then decides exactly.
class KnnHeap {
 public:
  // removed: per stored point, nonzero when it was removed (nullptr when none was).
  KnnHeap(std::size_t k, std::vector<Match>& heap, const std::uint32_t* ids, const std::uint8_t* removed)
      : k_(k), heap_(heap), ids_(ids), removed_(removed) {
    heap_.clear();
  }
  double worstDist() const noexcept {
    return heap_.size() < k_ ? std::numeric_limits<double>::infinity() : inflate(heap_.front().second);
  }
  bool full() const noexcept { return heap_.size() == k_; }
  bool addPoint(double dist_sq, std::uint32_t index) noexcept {
    if (!(removed_ && removed_[index])) offer(Match{ids_[index], dist_sq});
    return true;  // keep searching
  }
  void offer(const Match& m) noexcept {
    if (heap_.size() < k_) {
      heap_.push_back(m);  // capacity reserved by the caller: no allocation here
      std::push_heap(heap_.begin(), heap_.end(), closer);
    } else if (closer(m, heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), closer);
      heap_.back() = m;
      std::push_heap(heap_.begin(), heap_.end(), closer);
    }
  }

 private:
  std::size_t k_;
  std::vector<Match>& heap_;
  const std::uint32_t* ids_;
  const std::uint8_t* removed_;
};

// nanoflann result set of a radius query: visits with the inflated bound (see KnnHeap), keeps
// the points whose exact distance is strictly below radius^2 (nanoflann's own rule).
class RadiusCollector {
 public:
  RadiusCollector(double radius_sq, std::vector<Match>& matches, const std::uint32_t* ids, const std::uint8_t* removed)
      : radius_sq_(radius_sq), bound_(inflate(radius_sq)), matches_(matches), ids_(ids), removed_(removed) {}
  double worstDist() const noexcept { return bound_; }
  bool full() const noexcept { return true; }
  bool addPoint(double dist_sq, std::uint32_t index) {
    if (dist_sq < radius_sq_ && !(removed_ && removed_[index])) matches_.emplace_back(ids_[index], dist_sq);
    return true;
  }

 private:
  double radius_sq_, bound_;
  std::vector<Match>& matches_;
  const std::uint32_t* ids_;
  const std::uint8_t* removed_;
};

}  // namespace

// Under kAutomatic, the kd-tree is used from kd_tree_min_points(d) points on, the SIMD scan below
// that. The values are the measured crossovers of radius queries returning about 20 neighbours
// among uniform points (bench/README.md, "Neighbours: kd-tree vs SIMD scan", CPU time on this
// machine): the scan costs about n d operations, streamed; the kd-tree about log n node visits in
// low d, but in high d a ball holding 20 of the points overlaps most cells, so it visits a large
// share of the leaves, by pointer-chasing, with a much larger cost per point than the scan.
//   d = 2: about even at 250 points, kd-tree ahead from 500       -> 400
//   d = 3: scan ahead up to 500 (by 10-35%), even at 1000, kd-tree from 2000 -> 1000
//   d = 6: scan ahead up to 3000, kd-tree from 5000             -> 4000
//   d = 10: scan ahead at 10^4 (2x), even at 3 10^4, kd-tree ahead at 10^5 (1.5-1.7x) -> 30000
//   d = 14: scan ahead at every measured size up to 10^5 (2-4x) -> never the kd-tree
// d = 1, 4, 5 and 7..9 are not measured (no environment has them): their values interpolate
// geometrically between the measured neighbours; from d = 11 on the scan is kept, since at
// d = 14 its lead does not shrink with n up to 10^5. Only query time is weighed: a kd-tree costs
// 50-250x the scan's copy to build (bench/README.md), but a batch planner queries each point
// of an index it built about once, and with that many queries the totals cross over near the
// same sizes (at d = 6, n = 5000: about 1.5 ms + 5000 x 4.35 us for the kd-tree, 5000 x 5.27 us
// for the scan).
namespace {
std::size_t kd_tree_min_points(int d) noexcept {
  constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();
  constexpr std::size_t kCrossover[] = {0, 400, 400, 1000, 1600, 2500, 4000, 6600, 11000, 18000, 30000};
  if (d < 1 || d > 10) return kNever;
  return kCrossover[d];
}

}  // namespace

NeighbourBackend NeighbourIndex::automatic_backend(int d, std::size_t n) noexcept {
  return n >= kd_tree_min_points(d) ? NeighbourBackend::kKdTree : NeighbourBackend::kBruteForce;
}

struct NeighbourIndex::Impl {
  // The kd-tree's row-major copy of the first tree_count points (its leaves touch one cache line
  // per point instead of d), as a nanoflann dataset.
  struct Rows {
    std::vector<double> points;
    int dim = 0;
    std::size_t kdtree_get_point_count() const { return dim ? points.size() / static_cast<std::size_t>(dim) : 0; }
    double kdtree_get_pt(std::size_t index, std::size_t axis) const {
      return points[index * static_cast<std::size_t>(dim) + axis];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Rows>, Rows, -1, std::uint32_t>;

  NeighbourBackend requested = NeighbourBackend::kAutomatic;
  int dim = 0;
  // Every point, structure-of-arrays: coordinate a of point i at soa[a * stride + i], with
  // stride = capacity, as the SIMD kernel reads it.
  std::vector<double> soa;
  // The same points rounded to float, in the same layout, and a bound on |coordinate| over every
  // point stored since the last assign() (a removal leaves it a bound). A radius query's scan
  // passes over these first (kernels::simd::line_candidates: half the bytes, twice the lanes).
  std::vector<float> soa_single;
  double max_abs = 0.0;
  std::size_t stride = 0;
  std::size_t count = 0;
  std::vector<std::uint32_t> ids;  // ids[i] of point i
  // removed[i] != 0 when point i was removed (empty until the first removal); removed_count of
  // them. slot_of maps an identifier to its point once remove() has been called (mapped).
  std::vector<std::uint8_t> removed;
  std::size_t removed_count = 0;
  bool mapped = false;
  std::unordered_map<std::uint32_t, std::size_t> slot_of;
  // kd-tree backend: the tree over points [0, tree_count); points [tree_count, count) are the
  // buffer, scanned.
  bool tree_active = false;
  Rows rows;
  std::size_t tree_count = 0;
  std::unique_ptr<Tree> tree;
  mutable std::vector<Match> matches;
  mutable std::vector<Match> scratch;  // the radix sort's other buffer
  mutable std::vector<std::uint64_t> sort_words, sort_words_scratch;  // and its (float bits, position) words

  double coordinate(std::size_t i, int a) const noexcept { return soa[static_cast<std::size_t>(a) * stride + i]; }
  void set_coordinate(std::size_t i, int a, double value) noexcept {
    soa[static_cast<std::size_t>(a) * stride + i] = value;
    soa_single[static_cast<std::size_t>(a) * stride + i] = static_cast<float>(value);
    max_abs = std::max(max_abs, std::abs(value));
  }

  // The one distance every backend compares: nanoflann's L2_Simple order (q - p, axis by axis).
  double exact_distance_sq(std::size_t i, const double* query) const noexcept {
    double sum = 0.0;
    for (int a = 0; a < dim; ++a) {
      const double diff = query[a] - coordinate(i, a);
      sum += diff * diff;
    }
    return sum;
  }

  void reserve(std::size_t capacity) {
    if (capacity <= stride) return;
    std::vector<double> grown(capacity * static_cast<std::size_t>(dim));
    std::vector<float> grown_single(capacity * static_cast<std::size_t>(dim));
    for (int a = 0; a < dim; ++a) {
      const auto from = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(a) * stride);
      const auto to = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(a) * capacity);
      std::copy_n(soa.begin() + from, count, grown.begin() + to);
      std::copy_n(soa_single.begin() + from, count, grown_single.begin() + to);
    }
    soa = std::move(grown);
    soa_single = std::move(grown_single);
    stride = capacity;
    ids.reserve(capacity);
  }

  void append(const double* point, std::uint32_t id) {
    if (count == stride) reserve(std::max(kMinCapacity, 2 * stride));
    for (int a = 0; a < dim; ++a) set_coordinate(count, a, point[a]);
    ids.push_back(id);
    if (!removed.empty()) removed.push_back(0);
    if (mapped) slot_of[id] = count;
    ++count;
  }

  const std::uint8_t* removed_marks() const noexcept { return removed.empty() ? nullptr : removed.data(); }
  bool is_removed(std::size_t i) const noexcept { return !removed.empty() && removed[i] != 0; }

  // Replaces every point by `n` row-major points with identifiers; the tree follows the
  // requested backend.
  void assign(const double* points, const std::uint32_t* point_ids, std::size_t n) {
    drop_tree();
    // Exactly n columns: a batch planner builds and only queries; an insert regrows once.
    stride = std::max(n, kMinCapacity);
    soa.assign(stride * static_cast<std::size_t>(dim), 0.0);
    soa_single.assign(stride * static_cast<std::size_t>(dim), 0.0f);
    max_abs = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < dim; ++a) set_coordinate(i, a, points[i * static_cast<std::size_t>(dim) + a]);
    ids.assign(point_ids, point_ids + n);
    count = n;
    removed.clear();
    removed_count = 0;
    if (mapped) {
      slot_of.clear();
      for (std::size_t i = 0; i < n; ++i) slot_of[ids[i]] = i;
    }
    if (wants_tree()) {
      // The row-major input is the tree's layout already: copy it rather than transpose back.
      rows.dim = dim;
      rows.points.assign(points, points + n * static_cast<std::size_t>(dim));
      tree_count = n;
      rebuild_tree();
    }
  }

  // Drops the removed points: the others keep their order, so results are unchanged.
  void compact() {
    std::vector<double> kept;
    std::vector<std::uint32_t> kept_ids;
    kept.reserve((count - removed_count) * static_cast<std::size_t>(dim));
    kept_ids.reserve(count - removed_count);
    for (std::size_t i = 0; i < count; ++i) {
      if (removed[i]) continue;
      for (int a = 0; a < dim; ++a) kept.push_back(coordinate(i, a));
      kept_ids.push_back(ids[i]);
    }
    assign(kept.data(), kept_ids.data(), kept_ids.size());
  }

  bool wants_tree() const noexcept {
    return requested == NeighbourBackend::kKdTree ||
           (requested == NeighbourBackend::kAutomatic && automatic_backend(dim, count) == NeighbourBackend::kKdTree);
  }

  // Merges the buffer into the tree's rows and rebuilds the tree over all points.
  void rebuild_tree() {
    rows.dim = dim;
    rows.points.reserve(count * static_cast<std::size_t>(dim));
    for (std::size_t i = tree_count; i < count; ++i)
      for (int a = 0; a < dim; ++a) rows.points.push_back(coordinate(i, a));
    tree_count = count;
    tree_active = true;
    tree.reset();
    if (count == 0) return;
    tree = std::make_unique<Tree>(dim, rows, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree->buildIndex();
    store_in_leaf_order();
  }

  // nanoflann's leaves are ranges of its permutation vAcc of the points, so a leaf's points lie
  // scattered in memory and a query misses the cache on nearly every point it tests. The points
  // (rows, the structure-of-arrays copy, identifiers, removal marks) are moved into that order
  // and vAcc made the identity: the tree is the same, and a leaf's points are contiguous. Only
  // the storage order changes, which no result depends on (searches return exact sets, ordered
  // by distance and identifier). O(n d), once per rebuild.
  void store_in_leaf_order() {
    std::vector<std::uint32_t>& order = tree->vAcc;
    const std::size_t n = order.size();
    const auto d = static_cast<std::size_t>(dim);
    std::vector<double> moved_rows(n * d);
    std::vector<std::uint32_t> moved_ids(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::copy_n(rows.points.begin() + static_cast<std::ptrdiff_t>(order[i] * d), d,
                  moved_rows.begin() + static_cast<std::ptrdiff_t>(i * d));
      moved_ids[i] = ids[order[i]];
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t a = 0; a < d; ++a) set_coordinate(i, static_cast<int>(a), moved_rows[i * d + a]);
    if (!removed.empty()) {
      std::vector<std::uint8_t> moved_marks(n);
      for (std::size_t i = 0; i < n; ++i) moved_marks[i] = removed[order[i]];
      std::copy(moved_marks.begin(), moved_marks.end(), removed.begin());
    }
    rows.points.swap(moved_rows);
    std::copy(moved_ids.begin(), moved_ids.end(), ids.begin());
    if (mapped)
      for (std::size_t i = 0; i < n; ++i)
        if (!is_removed(i)) slot_of[ids[i]] = i;
    std::iota(order.begin(), order.end(), std::uint32_t{0});
  }

  void drop_tree() noexcept {
    tree.reset();
    rows.points = {};
    tree_count = 0;
    tree_active = false;
  }

  // Makes the structure agree with the requested backend and the current size.
  void reconcile() {
    if (wants_tree() == tree_active) return;
    if (tree_active)
      drop_tree();
    else
      rebuild_tree();
  }

  // Scans points [first, last): the SIMD kernel's distances select, the exact distance decides.
  // visit(i, exact) is called for every point whose approximate distance is within bound(),
  // re-read after each visit (a k-nearest heap tightens it).
  template <class Bound, class Visit>
  void scan(std::size_t first, std::size_t last, const double* query, Bound bound, Visit visit) const noexcept {
    double approx[kScanBlock];
    for (std::size_t block = first; block < last; block += kScanBlock) {
      const std::size_t len = std::min(kScanBlock, last - block);
      kernels::simd::squared_distances(soa.data() + block, stride, len, dim, query, approx);
      double limit = bound();
      for (std::size_t j = 0; j < len; ++j) {
        if (!(approx[j] <= limit)) continue;
        visit(block + j, exact_distance_sq(block + j, query));
        limit = bound();
      }
    }
  }

  // scan() for a fixed bound, its first pass in single precision: the points the float distances
  // keep, with the bound widened past their rounding (kernels::line_candidates_slack), are
  // visited with their exact distance, in index order. That is every point the exact distance
  // keeps (so the same matches in the same order) and a few more, which it then rejects.
  // Returns false (nothing visited) where the coordinates are too large for single precision.
  template <class Visit>
  bool scan_single(std::size_t first, std::size_t last, const double* query, double bound, Visit visit) const noexcept {
    constexpr int kMaxDim = 64;
    double magnitude = max_abs;
    for (int a = 0; a < dim; ++a) magnitude = std::max(magnitude, std::abs(query[a]));
    if (dim > kMaxDim || !(magnitude <= kernels::kLineCandidatesMaxMagnitude) || !(bound < 1e300)) return false;
    float query_single[kMaxDim], direction[kMaxDim] = {};  // a zero direction: along = 0, across = dist2
    for (int a = 0; a < dim; ++a) query_single[a] = static_cast<float>(query[a]);
    const double widened = (bound + kernels::line_candidates_slack(dim, magnitude, bound)) * (1.0 + 1e-6);
    const auto limit = static_cast<float>(std::min(widened, 1e38));
    std::uint32_t kept[kScanBlock];
    for (std::size_t block = first; block < last; block += kScanBlock) {
      const std::size_t len = std::min(kScanBlock, last - block);
      const std::size_t found = kernels::simd::line_candidates(soa_single.data() + block, stride, len, dim,
                                                               query_single, direction, limit, limit, kept);
      for (std::size_t j = 0; j < found; ++j) visit(block + kept[j], exact_distance_sq(block + kept[j], query));
    }
    return true;
  }

  // The points strictly within radius of query, into matches, unordered.
  void radius_matches(const double* query, double radius) const;

  // Sorts matches (identifier, squared distance) by distance, then identifier, into out;
  // `radius` marks a radius query's matches (see radix_sort_matches).
  void emit_sorted(std::vector<std::uint32_t>& out, bool radius = false) const {
    if (radius && matches.size() >= kRadixSortMin)
      radix_sort_matches(matches, scratch, sort_words, sort_words_scratch);
    else
      std::sort(matches.begin(), matches.end(), closer);
    out.clear();
    out.reserve(matches.size());
    for (const auto& m : matches) out.push_back(m.first);
  }
};

NeighbourIndex::NeighbourIndex() : impl_(std::make_unique<Impl>()) {}
NeighbourIndex::NeighbourIndex(NeighbourBackend backend) : impl_(std::make_unique<Impl>()) {
  impl_->requested = backend;
}
NeighbourIndex::~NeighbourIndex() = default;
NeighbourIndex::NeighbourIndex(NeighbourIndex&&) noexcept = default;
NeighbourIndex& NeighbourIndex::operator=(NeighbourIndex&&) noexcept = default;

void NeighbourIndex::build(const double* points, const std::uint32_t* ids, std::size_t count, int d) {
  if (d < 1) throw std::invalid_argument("NeighbourIndex::build needs a dimension of at least 1");
  Impl& m = *impl_;
  m.dim = d;
  m.mapped = false;
  m.slot_of.clear();
  m.assign(points, ids, count);
}

void NeighbourIndex::insert(const double* point, std::uint32_t id) {
  Impl& m = *impl_;
  if (m.dim <= 0) throw std::logic_error("NeighbourIndex::insert before build() set the dimension");
  m.append(point, id);
  if (!m.tree_active) {
    if (m.wants_tree()) m.rebuild_tree();  // kAutomatic crossing the size threshold
    return;
  }
  if (m.count - m.tree_count >= std::max(kMinBuffer, m.tree_count / kBufferFraction)) m.rebuild_tree();
}

bool NeighbourIndex::remove(std::uint32_t id) {
  Impl& m = *impl_;
  if (!m.mapped) {
    m.slot_of.clear();
    m.slot_of.reserve(m.count);
    for (std::size_t i = 0; i < m.count; ++i) m.slot_of[m.ids[i]] = i;
    m.mapped = true;
  }
  const auto found = m.slot_of.find(id);
  if (found == m.slot_of.end()) return false;
  const std::size_t slot = found->second;
  m.slot_of.erase(found);
  if (m.removed.empty()) m.removed.assign(m.count, 0);
  m.removed[slot] = 1;
  ++m.removed_count;
  if (m.removed_count >= std::max(kMinBuffer, m.count / kRemovedFraction)) m.compact();
  return true;
}

void NeighbourIndex::radius_search(const double* query, double radius, std::vector<std::uint32_t>& out) const {
  impl_->radius_matches(query, radius);
  impl_->emit_sorted(out, /*radius=*/true);
}

void NeighbourIndex::radius_search_unordered(const double* query, double radius,
                                             std::vector<std::uint32_t>& out) const {
  const Impl& m = *impl_;
  m.radius_matches(query, radius);
  out.clear();
  out.reserve(m.matches.size());
  for (const auto& match : m.matches) out.push_back(match.first);
}

void NeighbourIndex::Impl::radius_matches(const double* query, double radius) const {
  const Impl& m = *this;
  m.matches.clear();
  const double radius_sq = radius * radius;
  if (m.tree) {
    RadiusCollector collector(radius_sq, m.matches, m.ids.data(), m.removed_marks());
    m.tree->findNeighbors(collector, query, nanoflann::SearchParams(32, 0.0f, false));
  }
  const double bound = inflate(radius_sq);
  const auto keep = [&m, radius_sq](std::size_t i, double dist_sq) {
    if (dist_sq < radius_sq && !m.is_removed(i)) m.matches.emplace_back(m.ids[i], dist_sq);
  };
  if (!m.scan_single(m.tree_count, m.count, query, bound, keep))
    m.scan(
        m.tree_count, m.count, query, [bound] { return bound; }, keep);
}

void NeighbourIndex::knn_search(const double* query, std::size_t k, std::vector<std::uint32_t>& out) const {
  const Impl& m = *impl_;
  const std::size_t kept = std::min(k, m.count - m.removed_count);
  m.matches.reserve(kept);
  KnnHeap best(kept, m.matches, m.ids.data(), m.removed_marks());
  if (kept > 0) {
    if (m.tree) m.tree->findNeighbors(best, query, nanoflann::SearchParams());
    m.scan(
        m.tree_count, m.count, query, [&best] { return best.worstDist(); },
        [&best, &m](std::size_t i, double dist_sq) {
          if (!m.is_removed(i)) best.offer(Match{m.ids[i], dist_sq});
        });
  }
  m.emit_sorted(out);
}

std::size_t NeighbourIndex::size() const noexcept { return impl_->count - impl_->removed_count; }

void NeighbourIndex::set_backend(NeighbourBackend backend) {
  impl_->requested = backend;
  if (impl_->dim > 0) impl_->reconcile();
}

NeighbourBackend NeighbourIndex::backend() const noexcept { return impl_->requested; }

NeighbourBackend NeighbourIndex::active_backend() const noexcept {
  return impl_->tree_active ? NeighbourBackend::kKdTree : NeighbourBackend::kBruteForce;
}

}  // namespace ritstar
