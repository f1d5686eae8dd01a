#pragma once
// The joint-space inertia metric of the manipulator environments (Sec. V-A): G(q) = diag(M(q))
// by default, the paper's choice for RIT* ("a diagonal approximation of the metric ... L3
// re-samples G(q) on the fly"), or the full M(q) as a setting. M(q) includes the reflected motor
// inertia (armature) of each joint on its diagonal, as MuJoCo's joint armature does.
#include <memory>
#include <string>

#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "geometry/robot_kinematics.hpp"

namespace ritstar {

enum class InertiaMetricKind { kDiagonal, kFull };

class InertiaMetric final : public MetricField {
 public:
  // Borrows the tree, which must outlive the metric.
  InertiaMetric(const KinematicTree& tree, InertiaMetricKind kind, std::string robot_name);

  void evaluate(const double* q, double* out) const noexcept override;
  double quadratic_form(const double* q, const double* delta) const noexcept override;
  // Diagonal kind: diag(M) of all configurations at once (KinematicTree::mass_diagonals), then
  // quadratic_form's sum per configuration. Full kind: quadratic_form one by one.
  void quadratic_forms(const double* q, int count, const double* delta, double* out) const noexcept override;
  bool is_diagonal() const noexcept override { return kind_ == InertiaMetricKind::kDiagonal; }
  int diagonal_support(int i, int* coordinates) const noexcept override;
  // Diagonal kind: G_ii = M_ii over the box lies in [max(floor_i, M_ii(c) - sum_j L_ij h_j),
  // min(ceiling_i, M_ii(c) + sum_j L_ij h_j)] (c the centre, h the half-widths; the mean value
  // theorem with the Lipschitz bounds L_ij of KinematicTree), and the eigenvalues of a diagonal
  // matrix are its entries. Full kind: lambda_min(M) >= lambda_min(diag(armature)) because the
  // rigid-body part is positive semidefinite, and lambda_max(M) <= trace(M) <= the sum of the
  // diagonal upper bounds. Both are rigorous; the full kind's are loose (it only weakens the
  // cascade's L1/L2 rejections, never their validity).
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override;
  // The diagonal kind's entries, from diagonal_bounds with eigen_bounds' safety margin.
  bool diagonal_entry_bounds(const double* lo, const double* hi, double* lower, double* upper) const override;
  // The boxes' centres through one KinematicTree::mass_diagonals call, then the same arithmetic.
  bool diagonal_entry_bounds_many(const double* lo, const double* hi, int count, double* lower,
                                  double* upper) const override;
  std::string describe() const override;

  InertiaMetricKind kind() const noexcept { return kind_; }
  const KinematicTree& tree() const noexcept { return tree_; }

 private:
  void diagonal_bounds(const double* lo, const double* hi, double* lower, double* upper) const;
  // diagonal_bounds' arithmetic around a given diag(M) at the box's centre.
  void diagonal_bounds_around(const double* centre_diagonal, const double* lo, const double* hi, double* lower,
                              double* upper) const noexcept;

  const KinematicTree& tree_;
  InertiaMetricKind kind_;
  std::string robot_name_;
};

// kappa = max over `samples` configurations drawn uniformly in the bounds (RandomStream(seed,
// kEnvironmentGeneration)) of lambda_max(G) / lambda_min(G): the paper's "reported kappa is the
// maximum over 10^4 grid samples" (Sec. V), with random instead of grid samples.
double measured_condition_number(const MetricField& metric, const Bounds& bounds, int samples, std::uint64_t seed = 1);

}  // namespace ritstar
