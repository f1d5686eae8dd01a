#include "core/search/sampler.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "kernels/hyperspheroid.hpp"

namespace ritstar {

double unit_ball_volume(int d) noexcept {
  return std::pow(std::numbers::pi, d / 2.0) / std::tgamma(d / 2.0 + 1.0);
}

double prolate_hyperspheroid_volume(int d, double c_best, double c_min) noexcept {
  if (!std::isfinite(c_best)) return std::numeric_limits<double>::infinity();
  const double transverse = c_best / 2.0;
  const double conjugate_sq = std::max(c_best * c_best - c_min * c_min, 0.0) / 4.0;
  return unit_ball_volume(d) * transverse * std::pow(conjugate_sq, (d - 1) / 2.0);
}

double connection_radius(int d, double measure, std::size_t n, double factor) noexcept {
  const double dd = d;
  const double count = static_cast<double>(n < 2 ? 2 : n);
  const double gamma = 2.0 * std::pow(1.0 + 1.0 / dd, 1.0 / dd) * std::pow(measure / unit_ball_volume(d), 1.0 / dd);
  return factor * gamma * std::pow(std::log(count) / count, 1.0 / dd);
}

std::size_t connection_k(int d, std::size_t n, double factor) noexcept {
  const double count = static_cast<double>(n < 2 ? 2 : n);
  const double k_rgg = std::numbers::e * (1.0 + 1.0 / d);
  const double k = std::ceil(factor * k_rgg * std::log(count));
  return k < 1.0 ? 1 : static_cast<std::size_t>(k);
}

InformedSampler::InformedSampler(const Bounds& bounds, const VectorX& start, const VectorX& goal)
    : bounds_(bounds), start_(start), goal_(goal), dim_(bounds.dim()) {
  set_whitening(MatrixX::Identity(dim_, dim_));
}

void InformedSampler::set_whitening(const MatrixX& whitening) {
  whitening_ = whitening;
  whitening_inverse_ = whitening.inverse();
  whitening_det_ = std::abs(whitening.determinant());
  start_w_ = whitening_ * start_;
  goal_w_ = whitening_ * goal_;
  centre_w_ = 0.5 * (start_w_ + goal_w_);
  const VectorX axis = goal_w_ - start_w_;
  c_min_ = axis.norm();
  // A Householder reflection taking e_1 to the unit focal axis: orthogonal, which is all direct
  // sampling needs (Gammell et al. use the SVD of a_1 e_1^T; any orthogonal map with that first
  // column gives the same distribution).
  rotation_ = MatrixX::Identity(dim_, dim_);
  if (c_min_ > 0.0) {
    const VectorX a = axis / c_min_;
    VectorX w = a;
    w[0] -= 1.0;
    const double norm_sq = w.squaredNorm();
    if (norm_sq > 1e-300) rotation_ -= 2.0 * w * w.transpose() / norm_sq;
  }
}

double InformedSampler::whitened_distance(const double* a, const double* b) const {
  const Eigen::Map<const VectorX> va(a, dim_), vb(b, dim_);
  return (whitening_ * (va - vb)).norm();
}

bool InformedSampler::in_informed_set(const double* x, double c_best) const {
  if (!std::isfinite(c_best)) return true;
  const Eigen::Map<const VectorX> vx(x, dim_);
  const VectorX y = whitening_ * vx;
  return (y - start_w_).norm() + (y - goal_w_).norm() <= c_best;
}

double InformedSampler::hyperspheroid_measure(double c_best) const {
  return prolate_hyperspheroid_volume(dim_, c_best, c_min_);
}

double InformedSampler::bounds_measure() const { return bounds_.volume() * whitening_det_; }

double InformedSampler::informed_measure(double c_best) const {
  return std::min(hyperspheroid_measure(c_best), bounds_measure());
}

bool InformedSampler::sample_hyperspheroid(RandomStream& rng, double c_best, double* out) const {
  // Uniform in the unit ball: a normal direction times U^{1/d}.
  constexpr int kMaxDim = 32;
  double ball[kMaxDim];
  double norm_sq = 0.0;
  for (int i = 0; i < dim_; ++i) {
    ball[i] = rng.normal();
    norm_sq += ball[i] * ball[i];
  }
  const double radius = std::pow(rng.uniform01(), 1.0 / dim_) / std::sqrt(norm_sq);
  for (int i = 0; i < dim_; ++i) ball[i] *= radius;
  double radii[kMaxDim];
  radii[0] = c_best / 2.0;
  const double conjugate = std::sqrt(std::max(c_best * c_best - c_min_ * c_min_, 0.0)) / 2.0;
  for (int i = 1; i < dim_; ++i) radii[i] = conjugate;
  double rotation[kMaxDim * kMaxDim];
  for (int i = 0; i < dim_; ++i)
    for (int j = 0; j < dim_; ++j) rotation[i * dim_ + j] = rotation_(i, j);
  double y[kMaxDim];
  kernels::prolate_hyperspheroid_transform(ball, 1, dim_, rotation, radii, centre_w_.data(), y);
  const Eigen::Map<const VectorX> vy(y, dim_);
  Eigen::Map<VectorX>(out, dim_) = whitening_inverse_ * vy;
  return bounds_.contains(out);
}

bool InformedSampler::sample(RandomStream& rng, double c_best, double* out, int max_attempts) const {
  // An informed set thinner than its foci are apart is empty: nothing to return.
  if (c_best < c_min_) return false;
  const bool box_first = !std::isfinite(c_best) || hyperspheroid_measure(c_best) >= bounds_measure();
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    if (box_first) {
      for (int i = 0; i < dim_; ++i) out[i] = rng.uniform(bounds_.lower[i], bounds_.upper[i]);
      if (in_informed_set(out, c_best)) return true;
    } else if (sample_hyperspheroid(rng, c_best, out)) {
      return true;
    }
  }
  return false;
}

}  // namespace ritstar
