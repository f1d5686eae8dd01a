#include "kernels/kde_index.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>

#include "kernels/kde.hpp"
#include "kernels/simd_distances.hpp"

namespace ritstar::kernels {

namespace {

constexpr std::uint32_t kLeafSize = 16;
// A node or cell is skipped when its box is farther than r2 by this relative margin. The box
// distance is rounded differently from the SIMD distance of the centres inside (each within a
// few ulps times d of the exact value), so the margin only admits boxes that the exact test then
// rejects; it never drops a centre the scan would keep.
constexpr double kPruneMargin = 1e-6;

}  // namespace

const char* kde_index_structure_name(KdeIndexStructure structure) noexcept {
  switch (structure) {
    case KdeIndexStructure::kScan:
      return "scan";
    case KdeIndexStructure::kKdTree:
      return "kdtree";
    case KdeIndexStructure::kGrid:
      return "grid";
  }
  return "scan";
}

void KdeCentreIndex::build(const double* centres, std::size_t stride, std::size_t n, int d, KdeIndexStructure structure,
                           double grid_cell) {
  d_ = d;
  n_ = n;
  structure_ = structure;
  nodes_.clear();
  boxes_.clear();
  cell_coords_.clear();
  const auto dd = static_cast<std::size_t>(d);
  sorted_.assign(n * dd, 0.0);
  for (std::size_t k = 0; k < dd; ++k)
    std::copy(centres + k * stride, centres + k * stride + n, sorted_.begin() + static_cast<std::ptrdiff_t>(k * n));
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  if (n > 0 && structure == KdeIndexStructure::kKdTree) build_tree();
  if (n > 0 && structure == KdeIndexStructure::kGrid) build_grid(grid_cell);
  // sorted_ still holds the original order here: permute it into the structure's.
  if (structure != KdeIndexStructure::kScan) {
    std::vector<double> permuted(n * dd);
    for (std::size_t k = 0; k < dd; ++k)
      for (std::size_t p = 0; p < n; ++p) permuted[k * n + p] = sorted_[k * n + order_[p]];
    sorted_.swap(permuted);
  }
  position_.resize(n);
  for (std::size_t p = 0; p < n; ++p) position_[order_[p]] = static_cast<std::uint32_t>(p);
}

void KdeCentreIndex::build_tree() {
  const auto dd = static_cast<std::size_t>(d_);
  const auto coord = [&](std::uint32_t centre, std::size_t k) { return sorted_[k * n_ + centre]; };
  // Each node splits its centres at the median of the axis along which they spread most; the
  // children's extents on that axis (left_high, right_low) are what the search's incremental
  // box distance needs, and the root's box starts it.
  nodes_.push_back({0, static_cast<std::uint32_t>(n_)});
  boxes_.assign(2 * dd, 0.0);
  std::vector<double> node_box(2 * dd);
  std::vector<std::uint32_t> todo{0};
  while (!todo.empty()) {
    const std::uint32_t id = todo.back();
    todo.pop_back();
    const std::uint32_t begin = nodes_[id].begin, end = nodes_[id].end;
    double* box = id == 0 ? boxes_.data() : node_box.data();
    std::size_t widest = 0;
    double widest_extent = -1.0;
    for (std::size_t k = 0; k < dd; ++k) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::uint32_t p = begin; p < end; ++p) {
        lo = std::min(lo, coord(order_[p], k));
        hi = std::max(hi, coord(order_[p], k));
      }
      box[k] = lo;
      box[dd + k] = hi;
      if (hi - lo > widest_extent) {
        widest_extent = hi - lo;
        widest = k;
      }
    }
    if (end - begin <= kLeafSize || widest_extent <= 0.0) continue;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       const double ca = coord(a, widest), cb = coord(b, widest);
                       return ca < cb || (ca == cb && a < b);
                     });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({begin, mid});
    nodes_.push_back({mid, end});
    nodes_[id].left = left;
    nodes_[id].right = left + 1;
    nodes_[id].axis = static_cast<std::uint32_t>(widest);
    double left_high = -std::numeric_limits<double>::infinity();
    double right_low = std::numeric_limits<double>::infinity();
    for (std::uint32_t p = begin; p < mid; ++p) left_high = std::max(left_high, coord(order_[p], widest));
    for (std::uint32_t p = mid; p < end; ++p) right_low = std::min(right_low, coord(order_[p], widest));
    nodes_[id].left_high = left_high;
    nodes_[id].right_low = right_low;
    todo.push_back(left + 1);
    todo.push_back(left);
  }
}

void KdeCentreIndex::build_grid(double cell) {
  const auto dd = static_cast<std::size_t>(d_);
  grid_cell_ = cell;
  grid_origin_.assign(dd, 0.0);
  grid_extent_.assign(dd, 0);
  for (std::size_t k = 0; k < dd; ++k)
    grid_origin_[k] = *std::min_element(sorted_.begin() + static_cast<std::ptrdiff_t>(k * n_),
                                        sorted_.begin() + static_cast<std::ptrdiff_t>((k + 1) * n_));
  std::vector<std::int32_t> coords(n_ * dd);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t k = 0; k < dd; ++k) {
      coords[i * dd + k] = static_cast<std::int32_t>(std::floor((sorted_[k * n_ + i] - grid_origin_[k]) / cell));
      grid_extent_[k] = std::max(grid_extent_[k], coords[i * dd + k]);
    }
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    const std::int32_t* ca = coords.data() + a * dd;
    const std::int32_t* cb = coords.data() + b * dd;
    return std::lexicographical_compare(ca, ca + dd, cb, cb + dd);
  };
  std::stable_sort(order_.begin(), order_.end(), less);
  for (std::uint32_t p = 0; p < n_;) {
    std::uint32_t q = p + 1;
    while (q < n_ && !less(order_[p], order_[q])) ++q;
    nodes_.push_back({p, q});
    const std::int32_t* c = coords.data() + order_[p] * dd;
    cell_coords_.insert(cell_coords_.end(), c, c + dd);
    for (std::size_t k = 0; k < dd; ++k) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::uint32_t r = p; r < q; ++r) {
        lo = std::min(lo, sorted_[k * n_ + order_[r]]);
        hi = std::max(hi, sorted_[k * n_ + order_[r]]);
      }
      boxes_.push_back(lo);
      boxes_.push_back(hi);
    }
    p = q;
  }
  // Boxes were appended as (lo, hi) pairs per axis: regroup to d lower then d upper bounds.
  for (std::size_t c = 0; c < nodes_.size(); ++c) {
    double pairs[64];
    double* box = boxes_.data() + c * 2 * dd;
    std::copy(box, box + 2 * dd, pairs);
    for (std::size_t k = 0; k < dd; ++k) {
      box[k] = pairs[2 * k];
      box[dd + k] = pairs[2 * k + 1];
    }
  }
}

double KdeCentreIndex::box_dist2(const double* box, const double* x, double limit) const noexcept {
  const auto dd = static_cast<std::size_t>(d_);
  double sum = 0.0;
  for (std::size_t k = 0; k < dd; ++k) {
    const double below = box[k] - x[k], above = x[k] - box[dd + k];
    const double gap = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
    sum += gap * gap;
    if (sum > limit) break;
  }
  return sum;
}

void KdeCentreIndex::scan(std::uint32_t begin, std::uint32_t end, const double* x, double r2,
                          KdeQueryScratch& scratch) const noexcept {
  const std::size_t count = end - begin;
  if (scratch.dist2.size() < count) scratch.dist2.resize(count);
  // The scan's kernel on the same coordinates: its value does not depend on the batch position.
  simd::squared_distances(sorted_.data() + begin, n_, count, d_, x, scratch.dist2.data());
  for (std::size_t i = 0; i < count; ++i)
    if (scratch.dist2[i] <= r2) scratch.hits.push_back({order_[begin + i], scratch.dist2[i]});
}

void KdeCentreIndex::search_tree(std::uint32_t id, double mindist, double* gaps, const double* x, double r2,
                                 double limit, KdeQueryScratch& scratch) const noexcept {
  const Node& node = nodes_[id];
  if (node.left == 0) {
    scan(node.begin, node.end, x, r2, scratch);
    return;
  }
  // The nearer child first with the bound unchanged; the farther one with its gap on the split
  // axis in place of the current one (the distance from x to a box grows by axes, so replacing
  // one axis's term keeps a lower bound of the distance to every centre in the child).
  const double v = x[node.axis];
  const bool left_first = (v - node.left_high) + (v - node.right_low) < 0.0;
  const double cut =
      left_first ? (v < node.right_low ? node.right_low - v : 0.0) : (v > node.left_high ? v - node.left_high : 0.0);
  search_tree(left_first ? node.left : node.right, mindist, gaps, x, r2, limit, scratch);
  const double saved = gaps[node.axis];
  const double other = mindist + cut * cut - saved;
  if (other <= limit) {
    gaps[node.axis] = cut * cut;
    search_tree(left_first ? node.right : node.left, other, gaps, x, r2, limit, scratch);
    gaps[node.axis] = saved;
  }
}

void KdeCentreIndex::within(const double* x, double r2, KdeQueryScratch& scratch) const noexcept {
  scratch.hits.clear();
  if (n_ == 0) return;
  const double limit = r2 * (1.0 + kPruneMargin);
  const auto dd = static_cast<std::size_t>(d_);
  switch (structure_) {
    case KdeIndexStructure::kScan:
      // Chunks bound the distance buffer; the order is the centres' own.
      for (std::size_t begin = 0; begin < n_; begin += 4096)
        scan(static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(std::min(n_, begin + 4096)), x, r2, scratch);
      return;
    case KdeIndexStructure::kKdTree: {
      // gaps[k]^2: the squared distance on axis k from x to the current node's extent.
      double gaps[64];
      double mindist = 0.0;
      for (std::size_t k = 0; k < dd; ++k) {
        const double below = boxes_[k] - x[k], above = x[k] - boxes_[dd + k];
        const double gap = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
        gaps[k] = gap * gap;
        mindist += gaps[k];
      }
      if (mindist <= limit) search_tree(0, mindist, gaps, x, r2, limit, scratch);
      break;
    }
    case KdeIndexStructure::kGrid: {
      // The cells the query's box overlaps: enumerated and looked up when fewer than the occupied
      // cells (low dimension), else every occupied cell is tested (in 14-D the query box spans
      // 3^14 cells or more, most of them empty).
      const double reach = std::sqrt(limit) * (1.0 + kPruneMargin);
      std::int32_t lo[64], hi[64];
      double span = 1.0;
      for (std::size_t k = 0; k < dd; ++k) {
        lo[k] = static_cast<std::int32_t>(std::max(-1.0, std::floor((x[k] - reach - grid_origin_[k]) / grid_cell_)));
        hi[k] = static_cast<std::int32_t>(std::min(static_cast<double>(grid_extent_[k]) + 1.0,
                                                   std::floor((x[k] + reach - grid_origin_[k]) / grid_cell_)));
        lo[k] = std::max(lo[k], 0);
        hi[k] = std::min(hi[k], grid_extent_[k]);
        if (lo[k] > hi[k]) return;
        span *= static_cast<double>(hi[k] - lo[k] + 1);
      }
      const std::size_t cells = nodes_.size();
      const auto visit = [&](std::size_t c) {
        if (box_dist2(boxes_.data() + c * 2 * dd, x, limit) <= limit)
          scan(nodes_[c].begin, nodes_[c].end, x, r2, scratch);
      };
      if (span < static_cast<double>(cells)) {
        std::int32_t at[64];
        std::copy(lo, lo + dd, at);
        for (;;) {
          // Binary search of the lexicographically sorted cell coordinates.
          std::size_t first = 0, count = cells;
          while (count > 0) {
            const std::size_t step = count / 2;
            const std::int32_t* c = cell_coords_.data() + (first + step) * dd;
            if (std::lexicographical_compare(c, c + dd, at, at + dd)) {
              first += step + 1;
              count -= step + 1;
            } else {
              count = step;
            }
          }
          if (first < cells && std::equal(at, at + dd, cell_coords_.data() + first * dd)) visit(first);
          std::size_t k = dd;
          while (k > 0 && at[k - 1] == hi[k - 1]) {
            at[k - 1] = lo[k - 1];
            --k;
          }
          if (k == 0) break;
          ++at[k - 1];
        }
      } else {
        for (std::size_t c = 0; c < cells; ++c) visit(c);
      }
      break;
    }
  }
  std::vector<KdeQueryScratch::Hit>& hits = scratch.hits;
  if (hits.size() * 64 < n_) {
    std::sort(hits.begin(), hits.end(),
              [](const KdeQueryScratch::Hit& a, const KdeQueryScratch::Hit& b) { return a.centre < b.centre; });
    return;
  }
  // Many hits (collision points crowd near the edges that reach L3): ascending order through a
  // bitmap of the centres, O(n / 64 + hits), instead of a sort.
  scratch.marks.assign((n_ + 63) / 64, 0);
  if (scratch.by_centre.size() < n_) scratch.by_centre.resize(n_);
  for (const KdeQueryScratch::Hit& hit : hits) {
    scratch.marks[hit.centre >> 6] |= std::uint64_t{1} << (hit.centre & 63);
    scratch.by_centre[hit.centre] = hit.dist2;
  }
  hits.clear();
  for (std::size_t w = 0; w < scratch.marks.size(); ++w)
    for (std::uint64_t bits = scratch.marks[w]; bits != 0; bits &= bits - 1) {
      const auto centre = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      hits.push_back({centre, scratch.by_centre[centre]});
    }
}

double kde_sum_skipping_negligible(const KdeCentreIndex& index, const double* x, double inv_two_sigma_sq,
                                   KdeQueryScratch& scratch) noexcept {
  index.within(x, kKdeNegligibleExponent / inv_two_sigma_sq, scratch);
  double sum = 0.0;
  for (const KdeQueryScratch::Hit& hit : scratch.hits) sum += std::exp(-hit.dist2 * inv_two_sigma_sq);
  return sum;
}

void kde_sums_in_ball(const KdeCentreIndex& index, const double* points, int m, const double* ball_centre,
                      double ball_radius, double inv_two_sigma_sq, double* sums, KdeQueryScratch& scratch) noexcept {
  index.within(ball_centre, kde_ball_reach_squared(ball_radius, inv_two_sigma_sq), scratch);
  const std::size_t kept = scratch.hits.size();
  const int d = index.dim();
  for (int p = 0; p < m; ++p) sums[p] = 0.0;
  // The kept centres in ascending order, in chunks, as the scan passes them on.
  constexpr std::size_t kChunk = kKdeBallChunk;
  if (scratch.near.size() < kChunk * static_cast<std::size_t>(d))
    scratch.near.resize(kChunk * static_cast<std::size_t>(d));
  if (scratch.dist2.size() < kChunk) scratch.dist2.resize(kChunk);
  for (std::size_t begin = 0; begin < kept; begin += kChunk) {
    const std::size_t count = std::min(kChunk, kept - begin);
    for (std::size_t i = 0; i < count; ++i) {
      const KdeQueryScratch::Hit& hit = scratch.hits[begin + i];
      for (int k = 0; k < d; ++k)
        scratch.near[static_cast<std::size_t>(k) * kChunk + i] = index.coordinate(hit.centre, k);
      scratch.dist2[i] = hit.dist2;
    }
    kde_add_sums_near_ball(scratch.near.data(), kChunk, count, scratch.dist2.data(), d, points, m, ball_centre,
                           ball_radius, inv_two_sigma_sq, sums);
  }
}

}  // namespace ritstar::kernels
