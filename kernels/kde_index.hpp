#pragma once
// A fixed set of KDE centres (CARM's collision points of the last update, eq. 13) indexed for the
// one question the truncated sums ask: which centres lie within a squared distance r2 of x, by the
// very test today's full scan applies (kernels/kde.hpp): the SIMD squared distance
// (kernels/simd_distances.hpp) compared with `<= r2`. The structures below only decide which
// centres are worth that test; every candidate is tested with the same kernel on the same
// coordinates and query, and that kernel's value for a point depends on the point and the query
// alone (each lane runs the same operations in axis order, and the remainder of a batch goes
// through a full-width vector too), not on where the point sits in the batch. So the answer is
// exactly the set the scan keeps, and the indexed sums below add the same terms in the same
// (ascending centre) order: they equal kde_sum_skipping_negligible and kde_sums_in_ball bit for bit.
//
// Measured against the scan (bench/bench_carm.cpp, bench/README.md "CARM sums"), and not used by
// CARM: on the collision points a run records, an L3 edge's reach ball (its half length plus the
// cutoff distance sigma sqrt(92) ~ 0.96) holds about half of them in 14-D (tiago_bimanual_14d), so
// a radius query cannot skip much, and its per-leaf calls, scattered hits and their re-ordering
// cost more than the scan's one streaming pass (3x slower end to end with the kd-tree). What pays
// is in the sums themselves: kernels/kde.cpp skips the (node, centre) pairs that the projections on
// the edge's line rule out. The index is kept as the measured alternative, for point sets that are
// spread more thinly than the collision points of the paper's scenes.
//
// It lives in kernels/, not in core/search's NeighbourIndex, because CARM (core/evaluation) sits
// below core/search, and its leaves must be structure-of-arrays batches for the SIMD test above.
// The centres change only when CARM updates (every K_c batches), so it is built once and static.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ritstar::kernels {

enum class KdeIndexStructure {
  kScan,    // one batch of all centres: today's scan
  kKdTree,  // median splits on the widest axis, leaves of <= 16 centres, incremental box distances
  kGrid,    // uniform grid of occupied cells (side grid_cell), each with the tight box of its centres
};
const char* kde_index_structure_name(KdeIndexStructure structure) noexcept;

// Caller-owned buffers of one query at a time (an index is queried from several threads at once).
struct KdeQueryScratch {
  struct Hit {
    std::uint32_t centre;
    double dist2;
  };
  std::vector<Hit> hits;
  std::vector<double> dist2;
  std::vector<double> near;
  std::vector<std::uint64_t> marks;
  std::vector<double> by_centre;
};

class KdeCentreIndex {
 public:
  // Indexes n centres of dimension d stored structure-of-arrays (coordinate k of centre i at
  // centres[k * stride + i]); the centres are copied. grid_cell is the kGrid cell side (ignored
  // otherwise).
  void build(const double* centres, std::size_t stride, std::size_t n, int d, KdeIndexStructure structure,
             double grid_cell = 1.0);

  std::size_t size() const noexcept { return n_; }
  int dim() const noexcept { return d_; }
  KdeIndexStructure structure() const noexcept { return structure_; }

  // The centres whose SIMD squared distance to x is <= r2, with that distance, in ascending
  // centre order, written to scratch.hits.
  void within(const double* x, double r2, KdeQueryScratch& scratch) const noexcept;

  // Coordinate k of centre i (original numbering).
  double coordinate(std::size_t i, int k) const noexcept {
    return sorted_[static_cast<std::size_t>(k) * n_ + position_[i]];
  }

 private:
  struct Node {
    std::uint32_t begin, end;           // the node's centres: sorted_ positions [begin, end)
    std::uint32_t left = 0, right = 0;  // children (0: a leaf; the root is node 0)
    std::uint32_t axis = 0;             // the split axis
    double left_high = 0.0;             // the largest coordinate on `axis` in the left child
    double right_low = 0.0;             // the smallest in the right child
  };
  void search_tree(std::uint32_t id, double mindist, double* gaps, const double* x, double r2, double limit,
                   KdeQueryScratch& scratch) const noexcept;
  void build_tree();
  void build_grid(double cell);
  void scan(std::uint32_t begin, std::uint32_t end, const double* x, double r2,
            KdeQueryScratch& scratch) const noexcept;
  double box_dist2(const double* box, const double* x, double limit) const noexcept;

  int d_ = 0;
  std::size_t n_ = 0;
  KdeIndexStructure structure_ = KdeIndexStructure::kScan;
  std::vector<double> sorted_;           // centres in the structure's order, SoA with stride n_
  std::vector<std::uint32_t> order_;     // order_[position] = centre
  std::vector<std::uint32_t> position_;  // position_[centre] = position
  std::vector<Node> nodes_;              // kd-tree nodes, or grid cells (left/right unused)
  std::vector<double> boxes_;            // per grid cell (and the tree's root): d lower then d upper bounds
  // Grid: the occupied cells' integer coordinates, d per cell, in lexicographic order.
  std::vector<std::int32_t> cell_coords_;
  std::vector<double> grid_origin_;
  std::vector<std::int32_t> grid_extent_;  // largest occupied cell coordinate per axis
  double grid_cell_ = 1.0;
};

// kde_sum_skipping_negligible over the indexed centres, bit for bit.
double kde_sum_skipping_negligible(const KdeCentreIndex& index, const double* x, double inv_two_sigma_sq,
                                   KdeQueryScratch& scratch) noexcept;

// kde_sums_in_ball over the indexed centres, bit for bit: the centres within the ball's reach of
// its centre come from the index instead of a scan.
void kde_sums_in_ball(const KdeCentreIndex& index, const double* points, int m, const double* ball_centre,
                      double ball_radius, double inv_two_sigma_sq, double* sums, KdeQueryScratch& scratch) noexcept;

}  // namespace ritstar::kernels
