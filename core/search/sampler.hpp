#pragma once
// Uniform and informed sampling (Sec. IV-A). Both work in whitened coordinates y = W x: for RIT*
// W = L^T with L = chol(G_bar), the mean metric on the start-goal segment; for a Euclidean
// informed set W = sqrt(lambda_min) I. The informed set is
//   { x in bounds : ||W (x - x_s)|| + ||W (x - x_g)|| <= c_best },
// a prolate hyperspheroid in y, sampled directly (Gammell et al.) and mapped back by W^{-1}.
#include "core/model/rng.hpp"
#include "core/model/types.hpp"

namespace ritstar {

class InformedSampler {
 public:
  InformedSampler(const Bounds& bounds, const VectorX& start, const VectorX& goal);

  // Sets W (upper-triangular or diagonal, invertible).
  void set_whitening(const MatrixX& whitening);
  const MatrixX& whitening() const noexcept { return whitening_; }
  double whitening_determinant() const noexcept { return whitening_det_; }

  // Draws one state uniformly from the informed set intersected with the bounds (from the
  // bounds alone while c_best is infinite). Samples outside the bounds are rejected, never
  // clipped. When the hyperspheroid is larger than the box, the box is sampled and points outside
  // the hyperspheroid are rejected instead; both give the same distribution. Returns false if no
  // sample was accepted within max_attempts draws, and at once when the set is empty
  // (c_best < minimum_cost()).
  bool sample(RandomStream& rng, double c_best, double* out, int max_attempts = 100000) const;

  // Lebesgue measure, in whitened coordinates, of the informed set (not intersected with the
  // bounds), of the bounds, and of their minimum: mu_R(I_R) ~ det(G_bar)^{1/2} mu(I) of eq. (8).
  double hyperspheroid_measure(double c_best) const;
  double bounds_measure() const;
  double informed_measure(double c_best) const;

  // ||W (a - b)||.
  double whitened_distance(const double* a, const double* b) const;
  bool in_informed_set(const double* x, double c_best) const;
  // The smallest c_best for which the informed set is non-empty: ||W (x_g - x_s)||.
  double minimum_cost() const noexcept { return c_min_; }

 private:
  bool sample_hyperspheroid(RandomStream& rng, double c_best, double* out) const;

  Bounds bounds_;
  VectorX start_, goal_;
  MatrixX whitening_;
  MatrixX whitening_inverse_;
  double whitening_det_ = 1.0;
  VectorX start_w_, goal_w_, centre_w_;
  MatrixX rotation_;  // maps e_1 to the focal axis in whitened coordinates
  double c_min_ = 0.0;
  int dim_;
};

// Volume of the unit d-ball, zeta_d of eq. (8).
double unit_ball_volume(int d) noexcept;
// Volume of the prolate hyperspheroid with transverse diameter c_best and focal distance c_min.
double prolate_hyperspheroid_volume(int d, double c_best, double c_min) noexcept;
// The connection radius of eq. (8): factor * 2 (1 + 1/d)^{1/d} (measure / zeta_d)^{1/d}
// (log n / n)^{1/d}.
double connection_radius(int d, double measure, std::size_t n, double factor) noexcept;
// The k-nearest form of the same connection rule: ceil(factor k_RGG log n) with
// k_RGG = e (1 + 1/d), the random-geometric-graph bound of BIT*'s k-nearest variant (and OMPL's
// BIT*/AIT*/EIT*); n below 2 counts as 2, and k is at least 1. The count includes the queried
// state itself, as the planners' queries list it.
std::size_t connection_k(int d, std::size_t n, double factor) noexcept;

}  // namespace ritstar
