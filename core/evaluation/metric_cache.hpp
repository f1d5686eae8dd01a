#pragma once
// The metric cache (Sec. IV-C, V-A): G_eff = s G sampled on a res^d grid, multilinear
// interpolation for the L1/L2 estimates, and per-cell bounds that give the deflation factor
// eta_e of the cascade. L3 never reads the cache: it evaluates G (and s) exactly.
#include <array>
#include <functional>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "kernels/interpolation.hpp"

namespace ritstar {

// The deflation eta_e of the cascade (Sec. IV-C). The paper defines it as
// sqrt(lambda_max / lambda_min) over the cells an edge crosses and argues that it is mild and
// tends to 1 as the edge shrinks. For an anisotropic field the eigenvalue ratio is the field's
// anisotropy, which does not shrink with the edge (kappa ~ 18 on the 14-D benchmark gives
// eta ~ 4, and L1/L2 then reject nothing), so the two statements disagree. kDirectional keeps
// the paper's argument with the bounds taken along Delta: every integrand value lies in
// [sqrt(sum_i L_i Delta_i^2), sqrt(sum_i U_i Delta_i^2)] when L_i <= s G_ii <= U_i over the
// cells (MetricField::diagonal_entry_bounds), so eta_e = sqrt(sum U Delta^2 / sum L Delta^2)
// still gives eta_e^{-1} c_hat <= c_R(u, v), and it tends to 1 with the cells. It applies to
// diagonal fields that give entry bounds (the manipulators' diag(M(q))); other fields, and
// kEigenvalues everywhere, use the paper's eigenvalue ratio (or, for a conformal field, the
// conformal factor's, which is the same ratio along every direction). Either way no edge an
// exact evaluation would accept is rejected, so paths and costs are identical; the level that
// rejects an edge, the time, and (for Informed RRT*, which remembers an L3 cost but only a
// bound from L1/L2) how many edges are evaluated may differ.
enum class CascadeDeflation { kDirectional, kEigenvalues };
const char* cascade_deflation_name(CascadeDeflation deflation) noexcept;

class MetricCache {
 public:
  // Samples base (times the CARM scale, when carm is active) at res points per axis over bounds.
  // `stop` (may be null) is asked every few thousand nodes and cells: when it returns true the
  // build gives up and leaves the res = 2 cache instead (complete, its bounds rigorous but loose)
  // and returns false; the run it belongs to is over (its time limit reached during set-up,
  // RunContext::build_metric_cache). Returns true when the cache at res is complete.
  bool build(const MetricField& base, const CollisionAdaptiveMetric* carm, const Bounds& bounds, int res,
             CascadeDeflation deflation = CascadeDeflation::kDirectional, const StopCondition* stop = nullptr);

  // The bytes build() allocates for a field at res points per axis, computed without allocating
  // (a double: 32^6 nodes of 14 values overflow nothing here): the node values (res^d nodes of d
  // or d^2 entries, or the factored sub-grids of a diagonal field) and the per-cell bounds
  // ((res-1)^d cells, 2 doubles each, or 2d with directional deflation, counted whenever it
  // may apply). The estimate the run's memory check refuses settings by (core/planners/memory_budget.hpp).
  static double estimated_bytes(const MetricField& base, int res);

  // Built on demand from our own arrays, so a copied cache never points into the original.
  kernels::RegularGrid grid() const noexcept { return {dim_, res_, lower_.data(), upper_.data()}; }
  int resolution() const noexcept { return res_; }

  // delta^T G~(x) delta with G~ the multilinear interpolation of the node values.
  double quadratic_form(const double* x, const double* delta) const noexcept;

  // With an exact CARM scale, quadratic_form(x, delta) = s(x) * unscaled_quadratic_form(x,
  // delta): the cascade bounds with the unscaled value first (s >= 1) and computes the scales of
  // an edge's three points in one pass (CollisionAdaptiveMetric::l3_scales).
  // quadratic_form for n points at once, structure-of-arrays (coordinate k of point i at
  // points[k * stride + i], of its delta at delta[k * stride + i]), bit for bit the same values.
  // A full diagonal grid without an exact CARM scale (every 2-D/3-D benchmark) goes through the
  // SIMD kernel (kernels::simd::diagonal_grid_quadratic_forms, whose arithmetic is
  // kernels::diagonal_grid_form's); has_simd_forms() says so. Other caches loop over the points.
  void quadratic_forms(const double* points, const double* delta, std::size_t stride, std::size_t n,
                       double* out) const noexcept;
  bool has_simd_forms() const noexcept;

  bool scale_is_exact() const noexcept { return carm_ != nullptr && carm_->exact(); }
  double unscaled_quadratic_form(const double* x, const double* delta) const noexcept;
  const CollisionAdaptiveMetric* carm() const noexcept { return carm_; }

  // eta_e = sqrt(B_max / B_min) over the cells the segment u-v crosses, where [B_min, B_max]
  // bound the integrand scale in each cell: for G = phi G0 (conformal to a constant, which
  // covers constant metrics and CARM on them) B is the conformal factor times s, so every
  // integrand value along the edge and every interpolated estimate lies within a factor eta_e
  // of every other; otherwise B is the eigenvalue bound times s, the paper's
  // sqrt(lambda_max / lambda_min), unless directional() (CascadeDeflation above). Either way
  // eta_e^{-1} c_hat <= c_R(u, v) (Sec. IV-C).
  // What a directional deflation learns about an edge besides eta_e, kept for the cascade's
  // certified bounds (EdgeEvaluator::set_bound_segments) so that they do not walk the cells again.
  struct EdgeBounds {
    // A certified lower bound of every integrand value sqrt(Delta^T s G Delta) of the edge, the
    // sqrt(sum_i L_i Delta_i^2) that eta_e divides by (0 where there is none: other caches).
    // Every cached estimate is at most sqrt(sum_i U_i Delta_i^2), so eta_e^{-1} c_hat never
    // exceeds it: a stage that rejects by it rejects every edge L1/L2 reject, and none L3 keeps.
    double integrand_lower = 0.0;
    // The entry bounds over the cells the edge crosses, and their lowest CARM scale.
    std::array<double, 32> cell_lower{};
    std::array<double, 32> cell_upper{};
    double scale_lower = 1.0;
    // G_ii at the centre of the edge's bounding box (its midpoint up to rounding), which the
    // box's own bounds came from, when the field gives values (MetricField::diagonal_values): an
    // anchor for the pieces' staged bound (segment_bound).
    bool has_centre = false;
    std::array<double, 32> centre{};
    std::array<double, 32> centre_values{};
  };
  // With bounds non-null, a directional cache also fills it.
  double deflation(const double* u, const double* v, EdgeBounds* bounds = nullptr) const noexcept;
  // deflation() of a directional cache in its two steps, for a caller that may not need the
  // second (EdgeEvaluator::prepare_cost: the pieces' bound rejects most of a manipulator's edges
  // without the box centre's diag(M(q))). cell_bounds() walks the cells: bounds.cell_lower,
  // cell_upper and scale_lower, and integrand_lower from the cells alone (at most what
  // deflation() gives, rounding included, since each entry is); has_centre false. Returns false
  // (leaving integrand_lower 0) for other caches. finish_deflation() then adds the edge's box
  // and returns eta_e: bounds and the value are then deflation()'s, bit for bit.
  bool cell_bounds(const double* u, const double* v, EdgeBounds& bounds) const noexcept;
  double finish_deflation(const double* u, const double* v, EdgeBounds& bounds) const noexcept;

  // The same certified lower bound for each of `segments` equal pieces of the edge (piece j runs
  // from u + (j/k) Delta to u + ((j+1)/k) Delta), with the entry bounds taken over the piece's own
  // bounding box as well as the cells the edge crosses (`bounds`, from deflation() of the same
  // edge): much tighter than the whole edge's box for a long edge in high dimension (Tiago's 14-D
  // edges, issue 13), at one batched diagonal_entry_bounds_many call (diag(M(q)) at the pieces'
  // centres). Directional caches only: returns false (writing nothing) otherwise. At most
  // kMaxBoundSegments pieces.
  static constexpr int kMaxBoundSegments = 16;
  bool segment_integrand_lower(const double* u, const double* v, const EdgeBounds& bounds, int segments,
                               double* out) const noexcept;
  // sum_j weights[j] b_j (1 - 1e-12) for the pieces' bounds b_j of segment_integrand_lower,
  // written to `out`, in two stages when the field gives its values and the bounds around them
  // (MetricField::diagonal_values): first half of the pieces are evaluated (j = 0, 2, ... from
  // either end, one batched diag(M(q)) for k = 8), and every other piece is bounded from below
  // from its evaluated neighbours and the box centre's values (diagonal_lower_bounds_from). The
  // sum with those lower bounds is at most the full one (each term is, and rounding is
  // monotone), so when it already reaches `threshold` it is returned as it is: every test at a
  // threshold t <= `threshold` decides as the full sum would. Otherwise the rest are evaluated
  // and out is the full sum, bit for bit. Returns false (writing nothing) where
  // segment_integrand_lower does.
  bool segment_bound(const double* u, const double* v, const EdgeBounds& bounds, int segments, const double* weights,
                     double threshold, double& out) const noexcept;

  bool conformal() const noexcept { return conformal_; }
  // True when deflation() bounds along Delta (CascadeDeflation::kDirectional took effect).
  bool directional() const noexcept { return directional_; }
  // True when the diagonal entries are stored on their own sub-grids (see build()).
  bool factored() const noexcept { return factored_; }
  // Doubles held for the node values (the memory the res^d grid would otherwise take).
  std::size_t stored_values() const noexcept;
  // Doubles held in all of the cache's arrays (node values and cell bounds): what
  // estimated_bytes() predicts, for its test.
  std::size_t allocated_values() const noexcept;

 private:
  // Calls visit(cell index) for every cell the segment u-v crosses.
  template <class Visit>
  void walk_cells(const double* u, const double* v, const Visit& visit) const noexcept;
  // Directional: lower[i] <= s G_ii <= upper[i] over the cells u-v crosses, and the cells' lowest
  // CARM scale (1 without CARM).
  void crossed_entry_bounds(const double* u, const double* v, double* lower, double* upper,
                            double& scale_lower) const noexcept;
  // The pieces of segment_integrand_lower: piece j's box (widened by a hair) in lo/hi + j d.
  void segment_boxes(const double* u, const double* v, int segments, double* lo, double* hi) const noexcept;
  // Delta as the pieces' bounds take it: its largest |component| and Delta / that (computed once
  // per edge; the same values as computed per piece).
  struct ScaledDelta {
    double longest = 0.0;
    std::array<double, 32> scaled{};
  };
  ScaledDelta scaled_delta(const double* u, const double* v) const noexcept;
  // sqrt(sum_i max(cell_lower_i, scale_lower entry_lower_i) Delta_i^2), the integrand bound of a
  // piece from its entry bounds (null: the cells' alone).
  double piece_integrand_lower(const ScaledDelta& delta, const EdgeBounds& bounds,
                               const double* entry_lower) const noexcept;

  int dim_ = 0;
  bool diagonal_ = false;
  bool conformal_ = false;
  std::vector<double> lower_, upper_;
  int res_ = 0;
  int values_per_node_ = 0;
  std::vector<double> node_values_;  // per node: d (diagonal) or d*d entries of s G
  std::vector<double> cell_lower_;   // B_min per cell
  std::vector<double> cell_upper_;   // B_max per cell
  bool directional_ = false;
  std::vector<double> cell_entry_lower_;  // directional: L_i per cell (cell * d + i), s included
  std::vector<double> cell_entry_upper_;  // directional: U_i per cell
  const MetricField* base_ = nullptr;     // directional: borrowed, for bounds over an edge's own box
  std::vector<double> cell_size_;
  // Factored storage (diagonal fields whose entry i depends on few coordinates S_i): entry i on
  // the res^|S_i| grid of S_i. Multilinear interpolation of a function that ignores an axis is
  // the interpolation over the other axes (the weights along that axis sum to one), so this is
  // exactly the full grid's interpolant of G; under CARM the estimate is s(x) G~(x) with s the
  // scale L3 uses (interpolated, or exact: CarmScaleMode), whose values still lie in each
  // cell's [B_min, B_max]: G~ is a convex combination of node values within the cell's eigenvalue
  // bounds, and CARM's cell bounds cover the s of its mode.
  bool factored_ = false;
  const CollisionAdaptiveMetric* carm_ = nullptr;  // borrowed, when active
  std::vector<std::vector<int>> factor_support_;
  std::vector<std::vector<std::size_t>> factor_stride_;
  std::vector<std::vector<double>> factor_values_;
};

}  // namespace ritstar
