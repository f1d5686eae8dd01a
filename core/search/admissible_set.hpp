#pragma once
// The admissible informed set of RIT* (issue 12; ../shared/design/admissible-informed-set.md).
//
// Sec. IV-A samples the whitened hyperspheroid E(c) = { x : ||W (x - x_s)|| + ||W (x - x_g)|| <= c },
// W = L^T with G_bar = L L^T the mean metric on the start-goal segment. Under a spatially varying
// G that set is only an approximation of the Riemannian informed set
//   I_R(c) = { x in bounds : d_R(x_s, x) + d_R(x, x_g) < c },
// and it can miss parts of it (experiments/configs/volume_mismatch.yaml). This bound enlarges it
// just enough to contain I_R(c).
//
// Containment. Let mu(x) = lambda_min(W^-T G(x) W^-1). For a path gamma inside a region Omega on
// which mu >= mu_Omega > 0,
//   length_G(gamma) = int sqrt(gamma'^T G gamma') dt >= sqrt(mu_Omega) int ||W gamma'|| dt
//                   >= sqrt(mu_Omega) ||W (b - a)||,
// since straight lines are shortest in whitened coordinates. Every point x of a path of cost
// below c therefore has sqrt(mu_Omega) (||W (x - x_s)|| + ||W (x - x_g)||) < c, so
//   I_R(c) is contained in E(c / sqrt(mu_Omega))  when every improving path stays in Omega.
// Omega = the bounds holds for every path a planner can return. It tightens by iteration: the
// improving paths lie in E_k = E(c / sqrt(mu_k)) intersected with the bounds, so mu_{k+1} = the
// minimum of mu over E_k is again valid; each step only uses a set that contains every
// improving path, so every iterate is a valid bound.
//
// Certified minima. mu is bounded per cell of a regular grid over the bounds from a matrix lower
// bound G_L(cell) <= G(x) (in the Loewner order) for every x in the cell: mu >= lambda_min(W^-T G_L
// W^-1). G_L is diag(lower entries) for a diagonal field with entry bounds
// (MetricField::diagonal_entry_bounds), phi_low G0 for a conformal field phi G0, and lambda_low I
// otherwise (valid for every field, loose by up to its anisotropy). A constant G with W from G
// itself has mu = 1 exactly and E(c) = I_R(c), as the paper says: the bound returns c unchanged.
// A cell counts as reachable from E(c') when a lower bound of f(x) = ||W (x - x_s)|| + ||W (x -
// x_g)|| over it, f(centre) - 2 ||W||_2 r (f is 2 ||W||_2-Lipschitz, r the cell's half
// diagonal), is below c'.
//
// Quadrature. Costs are GL-n values, not exact integrals: a path whose quadrature cost is below c
// has an exact cost below c (1 + kQuadratureSlack) for the smooth metrics of the engine, so that
// is the cost the set is built for.
#include <vector>

#include "core/model/metric.hpp"
#include "core/model/types.hpp"

namespace ritstar {

class AdmissibleInformedBound {
 public:
  static constexpr double kQuadratureSlack = 1e-6;
  // At most about max_cells grid cells (res = floor(max_cells^(1/d)) per axis, at least 1: in 14-D
  // the bounds form one cell).
  AdmissibleInformedBound(const MetricField& metric, const Bounds& bounds, const VectorX& start, const VectorX& goal,
                          const MatrixX& whitening, int max_cells = 4096);

  // The transverse diameter c' of the whitened set E(c') that contains I_R(c) (infinite when no
  // positive lower bound of mu exists: then the bounds are the set). c itself for a constant
  // metric whitened by itself.
  double sampled_cost(double c) const;
  // 1 / sqrt(mu) over the whole bounds: the loosest factor, before any iteration.
  double box_factor() const noexcept { return box_factor_; }
  int cells() const noexcept { return static_cast<int>(cell_mu_.size()); }
  bool exact() const noexcept { return exact_; }

 private:
  // Lower bound of ||W (x - x_s)|| + ||W (x - x_g)|| over cell i.
  double cell_lower_f(std::size_t i) const noexcept { return cell_f_[i]; }

  std::vector<double> cell_mu_;  // certified lower bound of mu per cell
  std::vector<double> cell_f_;   // lower bound of f per cell
  double box_factor_ = 1.0;
  bool exact_ = false;
};

}  // namespace ritstar
