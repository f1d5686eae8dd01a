#include "core/evaluation/metric_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/quadrature.hpp"
#include "kernels/simd_quadrature.hpp"

namespace ritstar {

const char* cascade_deflation_name(CascadeDeflation deflation) noexcept {
  return deflation == CascadeDeflation::kDirectional ? "directional" : "eigenvalues";
}

double MetricCache::estimated_bytes(const MetricField& base, int res) {
  const int d = base.dim();
  const double nodes = std::pow(static_cast<double>(res), d);
  const double cells = std::pow(static_cast<double>(res - 1), d);
  double node_values = nodes * (base.is_diagonal() ? d : d * d);
  if (base.is_diagonal()) {
    std::vector<int> support(static_cast<std::size_t>(d));
    double factored = 0.0;
    bool any_smaller = false;
    for (int i = 0; i < d; ++i) {
      const int count = base.diagonal_support(i, support.data());
      any_smaller |= count < d;
      factored += std::pow(static_cast<double>(res), count);
    }
    if (any_smaller) node_values = factored;
  }
  const bool may_be_directional = base.is_diagonal() && base.conformal_base() == nullptr;
  const double cell_values = cells * (may_be_directional ? 2.0 * d : 2.0);
  return (node_values + cell_values) * sizeof(double);
}

bool MetricCache::build(const MetricField& base, const CollisionAdaptiveMetric* carm, const Bounds& bounds, int res,
                        CascadeDeflation deflation, const StopCondition* stop) {
  // Asked every 4096 nodes or cells: cheap next to as many metric evaluations.
  const auto should_stop = [stop](std::size_t item) { return stop != nullptr && (item & 4095u) == 4095u && (*stop)(); };
  // A stopped build leaves the coarsest complete cache (res = 2: its bounds hold, they are only
  // loose), so that nothing the ending run still reads is half-filled.
  const auto give_up = [&] {
    build(base, carm, bounds, 2, deflation, nullptr);
    return false;
  };
  dim_ = base.dim();
  diagonal_ = base.is_diagonal();
  conformal_ = base.conformal_base() != nullptr;
  lower_.assign(bounds.lower.data(), bounds.lower.data() + dim_);
  upper_.assign(bounds.upper.data(), bounds.upper.data() + dim_);
  res_ = res;
  const kernels::RegularGrid grid_ = grid();
  const bool scaled = carm != nullptr && carm->active();
  values_per_node_ = diagonal_ ? dim_ : dim_ * dim_;
  const std::size_t nodes = kernels::grid_node_count(grid_);
  const std::size_t cells = kernels::grid_cell_count(grid_);
  cell_size_.resize(static_cast<std::size_t>(dim_));
  for (int i = 0; i < dim_; ++i) cell_size_[static_cast<std::size_t>(i)] = (upper_[i] - lower_[i]) / (res - 1);

  std::vector<double> x(static_cast<std::size_t>(dim_)), matrix(static_cast<std::size_t>(dim_ * dim_));
  std::vector<int> index(static_cast<std::size_t>(dim_), 0);
  factored_ = false;
  carm_ = scaled ? carm : nullptr;
  if (diagonal_) {
    factor_support_.assign(static_cast<std::size_t>(dim_), {});
    std::vector<int> support(static_cast<std::size_t>(dim_));
    for (int i = 0; i < dim_; ++i) {
      const int count = base.diagonal_support(i, support.data());
      factor_support_[static_cast<std::size_t>(i)].assign(support.begin(), support.begin() + count);
      factored_ |= count < dim_;
    }
  }
  if (factored_) {
    node_values_.clear();
    node_values_.shrink_to_fit();
    factor_stride_.assign(static_cast<std::size_t>(dim_), {});
    factor_values_.assign(static_cast<std::size_t>(dim_), {});
    for (int i = 0; i < dim_; ++i) {
      const std::vector<int>& axes = factor_support_[static_cast<std::size_t>(i)];
      const int m = static_cast<int>(axes.size());
      std::vector<std::size_t>& stride = factor_stride_[static_cast<std::size_t>(i)];
      stride.assign(static_cast<std::size_t>(m), 1);
      std::size_t count = 1;
      for (int k = m - 1; k >= 0; --k) {
        stride[static_cast<std::size_t>(k)] = count;
        count *= static_cast<std::size_t>(res);
      }
      std::vector<double>& values = factor_values_[static_cast<std::size_t>(i)];
      // Reserved, then grown value by value (as below for the full grid and the cells): the
      // pages are touched as they are filled, between the stop checks, not by one long zero
      // fill of a large grid before the first check.
      values.clear();
      values.reserve(count);
      // The other coordinates do not matter to G_ii; hold them at the lower corner.
      std::vector<int> sub(static_cast<std::size_t>(m), 0);
      for (std::size_t node = 0; node < count; ++node) {
        if (should_stop(node)) return give_up();
        for (int k = 0; k < dim_; ++k) x[static_cast<std::size_t>(k)] = lower_[static_cast<std::size_t>(k)];
        for (int k = 0; k < m; ++k) {
          const std::size_t axis = static_cast<std::size_t>(axes[static_cast<std::size_t>(k)]);
          x[axis] = lower_[axis] + cell_size_[axis] * sub[static_cast<std::size_t>(k)];
        }
        base.evaluate(x.data(), matrix.data());
        values.push_back(matrix[static_cast<std::size_t>(i * dim_ + i)]);
        for (int k = m - 1; k >= 0; --k) {
          if (++sub[static_cast<std::size_t>(k)] < res) break;
          sub[static_cast<std::size_t>(k)] = 0;
        }
      }
    }
  }
  if (!factored_) {
    node_values_.clear();
    node_values_.reserve(nodes * static_cast<std::size_t>(values_per_node_));
  }
  for (std::size_t node = 0; !factored_ && node < nodes; ++node) {
    if (should_stop(node)) return give_up();
    for (int i = 0; i < dim_; ++i) x[static_cast<std::size_t>(i)] = lower_[i] + cell_size_[static_cast<std::size_t>(i)] * index[static_cast<std::size_t>(i)];
    base.evaluate(x.data(), matrix.data());
    // With an exact CARM scale there are no node values of s: quadratic_form multiplies by s(x).
    const double s = scaled && !carm->exact() ? carm->node_scale()[node] : 1.0;
    node_values_.resize((node + 1) * static_cast<std::size_t>(values_per_node_));
    double* out = node_values_.data() + node * static_cast<std::size_t>(values_per_node_);
    if (diagonal_) {
      for (int i = 0; i < dim_; ++i) out[i] = s * matrix[static_cast<std::size_t>(i * dim_ + i)];
    } else {
      for (int i = 0; i < dim_ * dim_; ++i) out[i] = s * matrix[static_cast<std::size_t>(i)];
    }
    for (int i = dim_ - 1; i >= 0; --i) {
      if (++index[static_cast<std::size_t>(i)] < res) break;
      index[static_cast<std::size_t>(i)] = 0;
    }
  }

  std::vector<double> lo(static_cast<std::size_t>(dim_)), hi(static_cast<std::size_t>(dim_));
  // Directional deflation needs entry bounds; a field without them keeps the eigenvalue ratio.
  // Only one of the two kinds of cell bounds is kept: deflation() reads one or the other.
  directional_ = deflation == CascadeDeflation::kDirectional && diagonal_ && !conformal_ &&
                 base.diagonal_entry_bounds(lower_.data(), upper_.data(), lo.data(), hi.data());
  cell_lower_.clear();
  cell_upper_.clear();
  cell_lower_.reserve(directional_ ? 0 : cells);
  cell_upper_.reserve(directional_ ? 0 : cells);
  const auto entries = directional_ ? cells * static_cast<std::size_t>(dim_) : 0;
  cell_entry_lower_.clear();
  cell_entry_upper_.clear();
  cell_entry_lower_.reserve(entries);
  cell_entry_upper_.reserve(entries);
  base_ = directional_ ? &base : nullptr;
  std::fill(index.begin(), index.end(), 0);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    if (should_stop(cell)) return give_up();
    for (int i = 0; i < dim_; ++i) {
      lo[static_cast<std::size_t>(i)] = lower_[i] + cell_size_[static_cast<std::size_t>(i)] * index[static_cast<std::size_t>(i)];
      hi[static_cast<std::size_t>(i)] = lo[static_cast<std::size_t>(i)] + cell_size_[static_cast<std::size_t>(i)];
    }
    const double s_lo = scaled ? carm->cell_scale_lower()[cell] : 1.0;
    const double s_hi = scaled ? carm->cell_scale_upper()[cell] : 1.0;
    if (!directional_) {
      const EigenBounds b = conformal_ ? base.conformal_factor_bounds(lo.data(), hi.data())
                                       : base.eigen_bounds(lo.data(), hi.data());
      cell_lower_.push_back(b.lower * s_lo);
      cell_upper_.push_back(b.upper * s_hi);
    } else {
      cell_entry_lower_.resize((cell + 1) * static_cast<std::size_t>(dim_));
      cell_entry_upper_.resize((cell + 1) * static_cast<std::size_t>(dim_));
      double* entry_lower = cell_entry_lower_.data() + cell * static_cast<std::size_t>(dim_);
      double* entry_upper = cell_entry_upper_.data() + cell * static_cast<std::size_t>(dim_);
      base.diagonal_entry_bounds(lo.data(), hi.data(), entry_lower, entry_upper);
      for (int i = 0; i < dim_; ++i) {
        entry_lower[i] *= s_lo;
        entry_upper[i] *= s_hi;
      }
    }
    for (int i = dim_ - 1; i >= 0; --i) {
      if (++index[static_cast<std::size_t>(i)] < res - 1) break;
      index[static_cast<std::size_t>(i)] = 0;
    }
  }
  return true;
}

std::size_t MetricCache::stored_values() const noexcept {
  std::size_t count = node_values_.size();
  for (const auto& v : factor_values_) count += factored_ ? v.size() : 0;
  return count;
}

std::size_t MetricCache::allocated_values() const noexcept {
  return stored_values() + cell_lower_.size() + cell_upper_.size() + cell_entry_lower_.size() +
         cell_entry_upper_.size();
}

double MetricCache::quadratic_form(const double* x, const double* delta) const noexcept {
  const double q = unscaled_quadratic_form(x, delta);
  // In the interpolated mode the node values of a full grid already carry s.
  const bool scale_now = carm_ != nullptr && (factored_ || carm_->exact());
  return scale_now ? carm_->l3_scale(x) * q : q;
}

double MetricCache::unscaled_quadratic_form(const double* x, const double* delta) const noexcept {
  if (factored_) {
    constexpr int kMaxDim = 32;
    int cell[kMaxDim];
    double local[kMaxDim];
    kernels::grid_locate(grid(), x, cell, local);
    double sum = 0.0;
    for (int i = 0; i < dim_; ++i) {
      const std::vector<int>& axes = factor_support_[static_cast<std::size_t>(i)];
      const std::vector<std::size_t>& stride = factor_stride_[static_cast<std::size_t>(i)];
      const double* values = factor_values_[static_cast<std::size_t>(i)].data();
      const int m = static_cast<int>(axes.size());
      std::size_t base = 0;
      for (int k = 0; k < m; ++k) base += static_cast<std::size_t>(cell[axes[static_cast<std::size_t>(k)]]) * stride[static_cast<std::size_t>(k)];
      double g = 0.0;
      for (int corner = 0; corner < (1 << m); ++corner) {
        std::size_t node = base;
        double w = 1.0;
        for (int k = 0; k < m; ++k) {
          const double t = local[axes[static_cast<std::size_t>(k)]];
          if ((corner >> k) & 1) {
            node += stride[static_cast<std::size_t>(k)];
            w *= t;
          } else {
            w *= 1.0 - t;
          }
        }
        g += w * values[node];
      }
      sum += g * delta[i] * delta[i];
    }
    return sum;
  }
  // The arithmetic the SIMD kernel reproduces bit for bit (quadratic_forms below).
  if (diagonal_) return kernels::diagonal_grid_form(grid(), node_values_.data(), x, delta);
  constexpr int kMaxCorners = 1 << 16;
  thread_local std::vector<std::size_t> nodes(kMaxCorners);
  thread_local std::vector<double> weights(kMaxCorners);
  const int corners = kernels::multilinear_stencil(grid(), x, nodes.data(), weights.data());
  double sum = 0.0;
  for (int c = 0; c < corners; ++c) {
    const double* values = node_values_.data() + nodes[static_cast<std::size_t>(c)] * static_cast<std::size_t>(values_per_node_);
    sum += weights[static_cast<std::size_t>(c)] * kernels::quadratic_form(values, delta, dim_);
  }
  return sum;
}

bool MetricCache::has_simd_forms() const noexcept {
  return diagonal_ && !factored_ && dim_ <= kernels::kMaxDiagonalGridDim && !(carm_ != nullptr && carm_->exact());
}

void MetricCache::quadratic_forms(const double* points, const double* delta, std::size_t stride, std::size_t n,
                                  double* out) const noexcept {
  if (has_simd_forms()) {
    kernels::simd::diagonal_grid_quadratic_forms(grid(), node_values_.data(), points, delta, stride, n, out);
    return;
  }
  constexpr int kMaxDim = 32;
  double x[kMaxDim], dl[kMaxDim];
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < dim_; ++k) {
      x[k] = points[static_cast<std::size_t>(k) * stride + i];
      dl[k] = delta[static_cast<std::size_t>(k) * stride + i];
    }
    out[i] = quadratic_form(x, dl);
  }
}

template <class Visit>
void MetricCache::walk_cells(const double* u, const double* v, const Visit& visit) const noexcept {
  // A d-dimensional DDA. When the segment passes exactly through a cell edge or corner the walk
  // may also visit a neighbouring cell, which only makes the bound more conservative.
  constexpr int kMaxDim = 32;
  int cell[kMaxDim];
  double local[kMaxDim];
  double t_next[kMaxDim];
  double t_step[kMaxDim];
  int step[kMaxDim];
  const kernels::RegularGrid grid_ = grid();
  kernels::grid_locate(grid_, u, cell, local);
  const int cells_per_axis = grid_.res - 1;
  for (int i = 0; i < dim_; ++i) {
    const double delta = v[i] - u[i];
    const double h = cell_size_[static_cast<std::size_t>(i)];
    if (delta > 0.0) {
      step[i] = 1;
      t_step[i] = h / delta;
      t_next[i] = (1.0 - local[i]) * h / delta;
    } else if (delta < 0.0) {
      step[i] = -1;
      t_step[i] = -h / delta;
      t_next[i] = local[i] * h / -delta;
    } else {
      step[i] = 0;
      t_step[i] = std::numeric_limits<double>::infinity();
      t_next[i] = std::numeric_limits<double>::infinity();
    }
  }
  for (int guard = 0; guard < 1 << 20; ++guard) {
    visit(kernels::grid_cell_index(grid_, cell));
    int axis = 0;
    for (int i = 1; i < dim_; ++i)
      if (t_next[i] < t_next[axis]) axis = i;
    if (!(t_next[axis] <= 1.0)) break;
    const int next = cell[axis] + step[axis];
    if (next < 0 || next >= cells_per_axis) break;
    cell[axis] = next;
    t_next[axis] += t_step[axis];
  }
}

void MetricCache::crossed_entry_bounds(const double* u, const double* v, double* lower, double* upper,
                                       double& scale_lower) const noexcept {
  for (int i = 0; i < dim_; ++i) {
    lower[i] = std::numeric_limits<double>::infinity();
    upper[i] = 0.0;
  }
  scale_lower = std::numeric_limits<double>::infinity();
  walk_cells(u, v, [&](std::size_t index) {
    const double* entry_lower = cell_entry_lower_.data() + index * static_cast<std::size_t>(dim_);
    const double* entry_upper = cell_entry_upper_.data() + index * static_cast<std::size_t>(dim_);
    for (int i = 0; i < dim_; ++i) {
      lower[i] = std::min(lower[i], entry_lower[i]);
      upper[i] = std::max(upper[i], entry_upper[i]);
    }
    scale_lower = std::min(scale_lower, carm_ != nullptr ? carm_->cell_scale_lower()[index] : 1.0);
  });
}

double MetricCache::deflation(const double* u, const double* v, EdgeBounds* bounds) const noexcept {
  if (directional_) {
    EdgeBounds local;
    EdgeBounds& edge = bounds != nullptr ? *bounds : local;
    cell_bounds(u, v, edge);
    return finish_deflation(u, v, edge);
  }
  if (bounds != nullptr) {
    bounds->integrand_lower = 0.0;
    bounds->has_centre = false;
  }
  double b_min = std::numeric_limits<double>::infinity();
  double b_max = 0.0;
  walk_cells(u, v, [&](std::size_t index) {
    b_min = std::min(b_min, cell_lower_[index]);
    b_max = std::max(b_max, cell_upper_[index]);
  });
  if (!(b_min > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(b_max / b_min);
}

namespace {
// sqrt(sum_i lower_i Delta_i^2) with Delta scaled to a largest component of 1 first (the squares
// of a very short edge's components would otherwise underflow); 0 when the sum is not positive
// or the edge has zero length. `high` gets the same sum over `upper` (may be null).
double directional_sum(const double* u, const double* v, int dim, const double* lower, const double* upper,
                       double* low_out, double* high_out) noexcept {
  double longest = 0.0;
  for (int i = 0; i < dim; ++i) longest = std::max(longest, std::abs(v[i] - u[i]));
  double low = 0.0, high = 0.0;
  if (longest > 0.0) {
    for (int i = 0; i < dim; ++i) {
      const double scaled = (v[i] - u[i]) / longest;
      low += lower[i] * scaled * scaled;
      if (upper != nullptr) high += upper[i] * scaled * scaled;
    }
  }
  if (low_out != nullptr) *low_out = low;
  if (high_out != nullptr) *high_out = high;
  return longest;
}
}  // namespace

bool MetricCache::cell_bounds(const double* u, const double* v, EdgeBounds& bounds) const noexcept {
  bounds.integrand_lower = 0.0;
  bounds.has_centre = false;
  if (!directional_) return false;
  crossed_entry_bounds(u, v, bounds.cell_lower.data(), bounds.cell_upper.data(), bounds.scale_lower);
  double low = 0.0;
  const double longest = directional_sum(u, v, dim_, bounds.cell_lower.data(), nullptr, &low, nullptr);
  if (longest > 0.0 && low > 0.0) bounds.integrand_lower = std::sqrt(low) * longest;
  return true;
}

double MetricCache::finish_deflation(const double* u, const double* v, EdgeBounds& bounds) const noexcept {
  // Sec. IV-C's argument along Delta (CascadeDeflation::kDirectional): L_i and U_i bound
  // s G_ii over every cell crossed, hence every integrand value of the edge and every cached
  // estimate lies in [sum L_i Delta_i^2, sum U_i Delta_i^2]. The integrand's lower side may
  // also use the bounds over the edge's own bounding box, much smaller than a res = 3 cell
  // (the larger of the two lower bounds is a lower bound); the upper side may not, because the
  // cached estimates interpolate node values at the cells' corners, outside that box.
  constexpr int kMaxDim = 32;
  double lower[kMaxDim];
  std::copy(bounds.cell_lower.begin(), bounds.cell_lower.begin() + dim_, lower);
  const double scale_lower = bounds.scale_lower;
  bounds.integrand_lower = 0.0;
  bounds.has_centre = false;
  double box_lo[kMaxDim], box_hi[kMaxDim], box_lower[kMaxDim], box_upper[kMaxDim];
  for (int i = 0; i < dim_; ++i) {
    box_lo[i] = std::min(u[i], v[i]);
    box_hi[i] = std::max(u[i], v[i]);
  }
  // diagonal_entry_bounds(box) as its two steps where the field has them, so that the centre's
  // values are kept (the same bounds: the same centre, values and arithmetic).
  double centre[kMaxDim], centre_values[kMaxDim];
  for (int i = 0; i < dim_; ++i) centre[i] = 0.5 * (box_lo[i] + box_hi[i]);
  const bool valued = base_->diagonal_values(centre, 1, centre_values) &&
                      base_->diagonal_entry_bounds_around(centre_values, box_lo, box_hi, box_lower, box_upper);
  if (valued) {
    bounds.has_centre = true;
    std::copy(centre, centre + dim_, bounds.centre.begin());
    std::copy(centre_values, centre_values + dim_, bounds.centre_values.begin());
  }
  if (valued || base_->diagonal_entry_bounds(box_lo, box_hi, box_lower, box_upper))
    for (int i = 0; i < dim_; ++i) lower[i] = std::max(lower[i], scale_lower * box_lower[i]);
  double low = 0.0, high = 0.0;
  const double longest = directional_sum(u, v, dim_, lower, bounds.cell_upper.data(), &low, &high);
  if (!(longest > 0.0)) return 1.0;  // a zero-length edge: every estimate is exactly 0
  if (low > 0.0) bounds.integrand_lower = std::sqrt(low) * longest;
  if (!(low > 0.0) || !(high > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(high / low);
}

void MetricCache::segment_boxes(const double* u, const double* v, int segments, double* lo, double* hi) const noexcept {
  const auto d = static_cast<std::size_t>(dim_);
  for (int j = 0; j < segments; ++j) {
    const double t0 = static_cast<double>(j) / segments;
    const double t1 = static_cast<double>(j + 1) / segments;
    for (int i = 0; i < dim_; ++i) {
      const double delta = v[i] - u[i];
      const double a = u[i] + t0 * delta;
      const double b = u[i] + t1 * delta;
      // Widened by a hair, so that a quadrature node u + t Delta of the piece, rounded, still
      // lies in the box the bound covers.
      const double pad = 1e-12 * (std::abs(delta) + std::abs(u[i]) + std::abs(v[i]));
      lo[static_cast<std::size_t>(j) * d + static_cast<std::size_t>(i)] = std::min(a, b) - pad;
      hi[static_cast<std::size_t>(j) * d + static_cast<std::size_t>(i)] = std::max(a, b) + pad;
    }
  }
}

MetricCache::ScaledDelta MetricCache::scaled_delta(const double* u, const double* v) const noexcept {
  ScaledDelta out;
  for (int i = 0; i < dim_; ++i) out.longest = std::max(out.longest, std::abs(v[i] - u[i]));
  if (out.longest > 0.0)
    for (int i = 0; i < dim_; ++i) out.scaled[static_cast<std::size_t>(i)] = (v[i] - u[i]) / out.longest;
  return out;
}

double MetricCache::piece_integrand_lower(const ScaledDelta& delta, const EdgeBounds& bounds,
                                          const double* entry_lower) const noexcept {
  if (!(delta.longest > 0.0)) return 0.0;
  double low = 0.0;
  for (int i = 0; i < dim_; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const double cell = bounds.cell_lower[at];
    const double entry = entry_lower != nullptr ? std::max(cell, bounds.scale_lower * entry_lower[i]) : cell;
    low += entry * delta.scaled[at] * delta.scaled[at];
  }
  return low > 0.0 ? std::sqrt(low) * delta.longest : 0.0;
}

bool MetricCache::segment_integrand_lower(const double* u, const double* v, const EdgeBounds& bounds, int segments,
                                          double* out) const noexcept {
  if (!directional_ || segments < 1 || segments > kMaxBoundSegments) return false;
  constexpr int kMaxDim = 32;
  // Every piece's box first, then their entry bounds in one call (one batched diag(M(q))).
  const auto d = static_cast<std::size_t>(dim_);
  double lo[kMaxBoundSegments * kMaxDim], hi[kMaxBoundSegments * kMaxDim];
  double piece_lower[kMaxBoundSegments * kMaxDim], piece_upper[kMaxBoundSegments * kMaxDim];
  segment_boxes(u, v, segments, lo, hi);
  const bool boxed = base_->diagonal_entry_bounds_many(lo, hi, segments, piece_lower, piece_upper);
  const ScaledDelta delta = scaled_delta(u, v);
  for (int j = 0; j < segments; ++j)
    out[j] = piece_integrand_lower(delta, bounds, boxed ? piece_lower + static_cast<std::size_t>(j) * d : nullptr);
  return true;
}

bool MetricCache::segment_bound(const double* u, const double* v, const EdgeBounds& bounds, int segments,
                                const double* weights, double threshold, double& out) const noexcept {
  if (!directional_ || segments < 1 || segments > kMaxBoundSegments) return false;
  constexpr int kMaxDim = 32;
  const auto d = static_cast<std::size_t>(dim_);
  const auto row = [d](int j) { return static_cast<std::size_t>(j) * d; };
  double lo[kMaxBoundSegments * kMaxDim], hi[kMaxBoundSegments * kMaxDim];
  double centres[kMaxBoundSegments * kMaxDim], values[kMaxBoundSegments * kMaxDim];
  double entry_lower[kMaxBoundSegments * kMaxDim], entry_upper[kMaxDim];
  segment_boxes(u, v, segments, lo, hi);
  const ScaledDelta delta = scaled_delta(u, v);
  // The first stage: pieces 0, 2, 4, ... counted from the nearer end (symmetric, so that both
  // ends' pieces are evaluated).
  const auto first_stage = [segments](int j) { return (2 * j < segments ? j : segments - 1 - j) % 2 == 0; };
  int order[kMaxBoundSegments];
  int first = 0;
  for (int j = 0; j < segments; ++j)
    if (first_stage(j)) order[first++] = j;
  int count = first;
  for (int j = 0; j < segments; ++j)
    if (!first_stage(j)) order[count++] = j;
  // Piece j's values are at centres + row(j), its entry bounds at entry_lower + row(j); the
  // centres are diagonal_entry_bounds_many's.
  for (int j = 0; j < segments; ++j)
    for (std::size_t i = 0; i < d; ++i) centres[row(j) + i] = 0.5 * (lo[row(j) + i] + hi[row(j) + i]);
  const auto evaluate = [&](int begin, int end) {
    double batch[kMaxBoundSegments * kMaxDim], batch_values[kMaxBoundSegments * kMaxDim];
    for (int k = begin; k < end; ++k) std::copy(centres + row(order[k]), centres + row(order[k]) + d, batch + row(k - begin));
    if (!base_->diagonal_values(batch, end - begin, batch_values)) return false;
    for (int k = begin; k < end; ++k) {
      const int j = order[k];
      std::copy(batch_values + row(k - begin), batch_values + row(k - begin) + d, values + row(j));
      base_->diagonal_entry_bounds_around(values + row(j), lo + row(j), hi + row(j), entry_lower + row(j), entry_upper);
    }
    return true;
  };
  if (!evaluate(0, first)) {
    // A field without values: every piece at once, as segment_integrand_lower.
    double lower[kMaxBoundSegments];
    if (!segment_integrand_lower(u, v, bounds, segments, lower)) return false;
    double sum = 0.0;
    for (int j = 0; j < segments; ++j) sum += weights[j] * lower[j];
    out = sum * (1.0 - 1e-12);
    return true;
  }
  if (first < segments) {
    // Lower bounds of the other pieces' entries, from each evaluated neighbour and the box
    // centre: the largest is still a lower bound of what the piece's own evaluation gives.
    double partial = 0.0;
    for (int j = 0; j < segments; ++j) {
      if (first_stage(j)) {
        partial += weights[j] * piece_integrand_lower(delta, bounds, entry_lower + row(j));
        continue;
      }
      double best[kMaxDim], from[kMaxDim];
      for (std::size_t i = 0; i < d; ++i) best[i] = 0.0;
      const auto take = [&](const double* anchor, const double* anchor_values) {
        if (!base_->diagonal_lower_bounds_from(anchor, anchor_values, lo + row(j), hi + row(j), from)) return;
        for (std::size_t i = 0; i < d; ++i) best[i] = std::max(best[i], from[i]);
      };
      if (j > 0 && first_stage(j - 1)) take(centres + row(j - 1), values + row(j - 1));
      if (j + 1 < segments && first_stage(j + 1)) take(centres + row(j + 1), values + row(j + 1));
      if (bounds.has_centre) take(bounds.centre.data(), bounds.centre_values.data());
      partial += weights[j] * piece_integrand_lower(delta, bounds, best);
    }
    if (partial * (1.0 - 1e-12) >= threshold) {
      out = partial * (1.0 - 1e-12);
      return true;
    }
    if (!evaluate(first, segments)) return false;
  }
  // Every piece evaluated: segment_integrand_lower's values, summed as EdgeEvaluator did.
  double sum = 0.0;
  for (int j = 0; j < segments; ++j) sum += weights[j] * piece_integrand_lower(delta, bounds, entry_lower + row(j));
  out = sum * (1.0 - 1e-12);
  return true;
}

}  // namespace ritstar
