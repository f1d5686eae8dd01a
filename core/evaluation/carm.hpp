#pragma once
// Collision-Adaptive Riemannian Metric (Sec. IV-E, Algorithm 2): a Gaussian KDE of collision
// points (eq. 13) turned into a conformal scale s(x) = 1 + alpha f(x) of the base metric (eq. 14).
#include <cstddef>
#include <functional>
#include <vector>

#include "kernels/interpolation.hpp"

namespace ritstar {

class ParallelWorkers;

// Asked during a long step whether to give up (the run's time limit is reached, or its caller
// asked it to stop). Asked from the calling thread only.
using StopCondition = std::function<bool()>;

// How L3 (and, through the cache, L1/L2) evaluates s(x).
enum class CarmScaleMode {
  // Interpolated where the cache grid resolves the kernel (node spacing <= sigma on every axis),
  // exact elsewhere. At res = 3 in 6-D/14-D (Sec. V-A) the nodes lie ~1-3 rad apart against
  // sigma = 0.1, so the interpolant of eq. (13) is ~0 away from the nodes: it would silently
  // switch CARM off, and it would cost 2^d corners per lookup.
  kAutomatic,
  // s from the grid nodes by multilinear interpolation: O(2^d) per lookup, and the cascade's
  // cell bounds are the corner extremes.
  kInterpolated,
  // The sum of eq. (13) over every collision point, as the paper's L3 "re-samples G on the fly".
  kExact,
};
const char* carm_scale_mode_name(CarmScaleMode mode) noexcept;

struct CarmSettings {
  bool enabled = true;
  double sigma = 0.1;              // kernel bandwidth (Sec. IV-E)
  double alpha = 10.0;             // inflation strength (Sec. IV-E)
  int update_every = 15;           // K_c, batches between updates (Algorithm 1)
  double freeze_tolerance = 1e-3;  // eps_0 of Corollary 1
  // The paper evaluates G_CARM exactly at L3; the exact KDE costs O(N) per quadrature node and N
  // reaches tens of thousands of collision points in 3-D, so where the cache grid resolves the
  // kernel L3 reads s by interpolation (the base metric G is still evaluated exactly; the
  // cascade's cell bounds cover the interpolated field, so no improving edge is rejected).
  CarmScaleMode scale = CarmScaleMode::kAutomatic;
};

class CollisionAdaptiveMetric {
 public:
  CollisionAdaptiveMetric(int dim, const CarmSettings& settings);

  void record_collision(const double* point);
  std::size_t recorded() const noexcept { return points_.size() / static_cast<std::size_t>(dim_); }

  // Algorithm 2, lines 1-3: the KDE over every collision point recorded so far, bounded per grid
  // cell (and, when s is interpolated, evaluated at the grid nodes). Returns ||f_t - f_{t-1}||_inf
  // over the points where the field is represented: the grid nodes when s is interpolated from
  // them, the collision points (the KDE's centres, where its modes are) when s is exact, since
  // at the nodes of a grid that does not resolve sigma f is ~0 and would freeze at once. When it
  // is below eps_0 the field is frozen (Corollary 1) and later calls do nothing.
  // The per-centre sums of the exact mode are split by index over workers (null: serial).
  // `stop` (may be null) is asked between instalments of the sums (kStopGrain points or centres
  // each), from the calling thread: when it returns true the update is given up and the metric
  // stays exactly the one before it (the sums are staged and committed only once complete), and
  // update returns NaN. The instalments add the same terms in the same order as one pass, so an
  // update that completes is bit for bit the one without `stop`.
  static constexpr std::size_t kStopGrain = 256;
  double update(const kernels::RegularGrid& grid, ParallelWorkers* workers = nullptr,
                const StopCondition* stop = nullptr);

  // The bytes of the per-grid arrays update() allocates on a res^dim grid, computed without
  // allocating: per node the sums, densities and scales of the interpolated mode (3 doubles),
  // per cell the scale bounds and the exact mode's sum bounds (4 doubles), and the staged copy
  // of the sums an update works on until it commits (1 double per node, or 2 per cell); the
  // larger of the two modes' needs, since the mode is resolved at the first update.
  static double grid_bytes(int dim, int res);

  // The mode in use: settings().scale with kAutomatic resolved for the grid of the first update.
  bool exact() const noexcept { return exact_; }

  bool active() const noexcept { return updates_ > 0; }
  bool frozen() const noexcept { return frozen_; }
  int updates() const noexcept { return updates_; }
  std::size_t centres() const noexcept { return centre_count_; }

  // s(x) = 1 + alpha f(x), evaluated exactly from the KDE of the last update (1 before any).
  double scale(const double* x) const noexcept;
  // s at x by multilinear interpolation of its grid-node values (1 before any update; in exact
  // mode there are no node values and this is scale(x)).
  double interpolated_scale(const double* x) const noexcept;
  // The one L3 uses, as exact() says.
  double l3_scale(const double* x) const noexcept { return exact_ ? scale(x) : interpolated_scale(x); }
  // l3_scale at m points (row-major, m x d) all within ball_radius of ball_centre (an edge's
  // quadrature nodes around its midpoint): the same values, computed with one pass over the
  // collision points instead of m (kernels::kde_sums_in_ball).
  void l3_scales(const double* points, int m, const double* ball_centre, double ball_radius, double* out) const noexcept;
  // f(x) itself.
  double density(const double* x) const noexcept;
  // s at the grid nodes (interpolated mode only; empty when exact), and lower/upper bounds of s
  // over each grid cell.
  const std::vector<double>& node_scale() const noexcept { return node_scale_; }
  const std::vector<double>& cell_scale_lower() const noexcept { return cell_lower_; }
  const std::vector<double>& cell_scale_upper() const noexcept { return cell_upper_; }
  const CarmSettings& settings() const noexcept { return settings_; }

 private:
  int dim_;
  CarmSettings settings_;
  double inv_two_sigma_sq_;
  std::vector<double> points_;        // recorded collision points, row-major
  std::vector<double> centres_soa_;   // KDE centres of the last update, coordinate-major
  std::vector<float> centres_single_;  // the same rounded to float: l3_scales' first pass (kernels/kde.hpp)
  double centres_max_abs_ = 0.0;       // the largest |coordinate| of centres_soa_
  std::size_t centre_count_ = 0;
  std::vector<double> node_sum_;        // unnormalised eq. (13) sums at the grid nodes
  std::vector<double> cell_sum_lower_;  // bounds of the sums over cells (exact mode only)
  std::vector<double> cell_sum_upper_;
  std::size_t accumulated_ = 0;         // points already in the sums
  std::vector<double> node_scale_;
  std::vector<double> cell_lower_;
  std::vector<double> cell_upper_;
  std::vector<double> scratch_;
  std::vector<double> grid_lower_, grid_upper_;
  int grid_res_ = 0;
  kernels::RegularGrid grid() const noexcept { return {dim_, grid_res_, grid_lower_.data(), grid_upper_.data()}; }
  std::vector<double> node_density_;  // f at the grid nodes, for the freeze rule (interpolated)
  std::vector<double> centre_sum_;    // unnormalised eq. (13) at each centre (exact mode)
  // The sums an update works on until it commits (update's `stop`), kept for their capacity.
  std::vector<double> staged_node_, staged_lower_, staged_upper_, staged_centre_;
  bool exact_ = false;
  int updates_ = 0;
  bool frozen_ = false;
};

}  // namespace ritstar
