#include "core/evaluation/carm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/parallel.hpp"
#include "kernels/kde.hpp"

namespace ritstar {

const char* carm_scale_mode_name(CarmScaleMode mode) noexcept {
  switch (mode) {
    case CarmScaleMode::kAutomatic: return "auto";
    case CarmScaleMode::kInterpolated: return "interpolated";
    case CarmScaleMode::kExact: return "exact";
  }
  return "auto";
}

CollisionAdaptiveMetric::CollisionAdaptiveMetric(int dim, const CarmSettings& settings)
    : dim_(dim), settings_(settings), inv_two_sigma_sq_(1.0 / (2.0 * settings.sigma * settings.sigma)) {}

void CollisionAdaptiveMetric::record_collision(const double* point) {
  points_.insert(points_.end(), point, point + dim_);
}

double CollisionAdaptiveMetric::grid_bytes(int dim, int res) {
  const double nodes = std::pow(static_cast<double>(res), dim);
  const double cells = std::pow(static_cast<double>(res - 1), dim);
  const double interpolated = 4.0 * nodes + 2.0 * cells;
  const double exact = 6.0 * cells;
  return std::max(interpolated, exact) * sizeof(double);
}

double CollisionAdaptiveMetric::update(const kernels::RegularGrid& grid, ParallelWorkers* workers,
                                       const StopCondition* stop) {
  // Without collision points there is nothing to learn: the metric stays the base metric.
  if (frozen_ || recorded() == 0) return 0.0;
  const auto given_up = [stop] { return stop != nullptr && (*stop)(); };
  const std::size_t nodes = kernels::grid_node_count(grid);
  const std::size_t cells = kernels::grid_cell_count(grid);
  // The grid and the mode are fixed by the first update (resolved again if it is given up).
  const bool first = updates_ == 0;
  bool exact = exact_;
  if (first) {
    exact = settings_.scale == CarmScaleMode::kExact;
    if (settings_.scale == CarmScaleMode::kAutomatic) {
      for (int k = 0; k < dim_; ++k)
        exact |= (grid.upper[k] - grid.lower[k]) / (grid.res - 1) > settings_.sigma;
    }
  }
  const kernels::RegularGrid grid_ = first ? grid : this->grid();
  // The sums are staged: an update given up part-way leaves the metric as it was (issue 14).
  if (exact) {
    if (first) {
      staged_lower_.assign(cells, 0.0);
      staged_upper_.assign(cells, 0.0);
    } else {
      staged_lower_.assign(cell_sum_lower_.begin(), cell_sum_lower_.end());
      staged_upper_.assign(cell_sum_upper_.begin(), cell_sum_upper_.end());
    }
  } else if (first) {
    staged_node_.assign(nodes, 0.0);
  } else {
    staged_node_.assign(node_sum_.begin(), node_sum_.end());
  }
  // Eq. (13) is a plain sum over collision points, so the unnormalised sums grow by the points
  // recorded since the last update; only the 1/N normalisation is redone.
  const std::size_t n = recorded();
  const std::size_t old = accumulated_;
  const std::size_t fresh = n - old;
  const auto d = static_cast<std::size_t>(dim_);
  std::vector<double> soa(fresh * d);
  for (std::size_t i = 0; i < fresh; ++i)
    for (std::size_t k = 0; k < d; ++k) soa[k * fresh + i] = points_[(old + i) * d + k];
  // In instalments of kStopGrain points, the budget asked between them: each output adds its
  // terms in the points' order either way (kde_accumulate_on_grid), so the sums are the same.
  scratch_.resize(kernels::kde_grid_scratch_size(grid_, std::min(fresh, kStopGrain)));
  for (std::size_t begin = 0; begin < fresh; begin += kStopGrain) {
    if (given_up()) return std::numeric_limits<double>::quiet_NaN();
    kernels::kde_accumulate_on_grid(grid_, soa.data() + begin, fresh, std::min(kStopGrain, fresh - begin),
                                    inv_two_sigma_sq_, exact ? nullptr : staged_node_.data(),
                                    exact ? staged_lower_.data() : nullptr, exact ? staged_upper_.data() : nullptr,
                                    scratch_.data());
  }
  std::vector<double> centres(n * d, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) centres[k * n + i] = points_[i * d + k];
  std::vector<double> before;
  if (exact) {
    // The freeze rule over the centres: S_t(c) = S_{t-1}(c) + (the fresh points' kernels at c),
    // where S_{t-1}(c) of a fresh centre is its sum over the old points.
    staged_centre_.assign(n, 0.0);
    before.assign(n, 0.0);
    const auto per_centre = [&](std::size_t j) {
      double x[32];
      for (std::size_t k = 0; k < d; ++k) x[k] = centres[k * n + j];
      const double from_fresh =
          kernels::kde_sum_skipping_negligible(soa.data(), fresh, fresh, dim_, x, inv_two_sigma_sq_);
      before[j] = j >= old ? kernels::kde_sum_skipping_negligible(centres.data(), n, old, dim_, x, inv_two_sigma_sq_)
                           : centre_sum_[j];
      staged_centre_[j] = before[j] + from_fresh;
    };
    // Fixed chunks of centres, each written by one call: the same sums at any thread count. The
    // chunks go to the workers in rounds, the budget asked between rounds on this thread.
    constexpr std::size_t kChunk = 64;
    constexpr std::size_t kRound = 4 * kStopGrain / kChunk;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    for (std::size_t first_chunk = 0; first_chunk < chunks; first_chunk += kRound) {
      if (given_up()) return std::numeric_limits<double>::quiet_NaN();
      const std::size_t round = std::min(kRound, chunks - first_chunk);
      const auto chunk_body = [&](std::size_t r) {
        const std::size_t c = first_chunk + r;
        for (std::size_t j = c * kChunk; j < std::min(n, (c + 1) * kChunk); ++j) per_centre(j);
      };
      if (workers != nullptr) {
        workers->for_each_index(round, chunk_body);
      } else {
        for (std::size_t r = 0; r < round; ++r) chunk_body(r);
      }
    }
  }
  // Complete: the update commits. What follows is O(n + cells) (and O(cells 2^d) for the
  // interpolated field's cell bounds) and runs to its end.
  if (first) {
    grid_lower_.assign(grid.lower, grid.lower + grid.dim);
    grid_upper_.assign(grid.upper, grid.upper + grid.dim);
    grid_res_ = grid.res;
    exact_ = exact;
  }
  if (exact_) {
    cell_sum_lower_.swap(staged_lower_);
    cell_sum_upper_.swap(staged_upper_);
    centre_sum_.swap(staged_centre_);
  } else {
    node_sum_.swap(staged_node_);
  }
  accumulated_ = n;
  centre_count_ = n;
  centres_soa_.swap(centres);
  centres_single_.resize(centres_soa_.size());
  centres_max_abs_ = 0.0;
  for (std::size_t i = 0; i < centres_soa_.size(); ++i) {
    centres_single_[i] = static_cast<float>(centres_soa_[i]);
    centres_max_abs_ = std::max(centres_max_abs_, std::abs(centres_soa_[i]));
  }

  const double inv_n = 1.0 / static_cast<double>(n);
  const double inv_n_before = old == 0 ? 0.0 : 1.0 / static_cast<double>(old);
  double change = 0.0;
  cell_lower_.assign(cells, 0.0);
  cell_upper_.assign(cells, 0.0);
  if (exact_) {
    for (std::size_t j = 0; j < n; ++j)
      change = std::max(change, std::abs(centre_sum_[j] * inv_n - before[j] * inv_n_before));
    // Bounds of the exact sum over each closed cell.
    for (std::size_t c = 0; c < cells; ++c) {
      cell_lower_[c] = 1.0 + settings_.alpha * cell_sum_lower_[c] * inv_n;
      cell_upper_[c] = 1.0 + settings_.alpha * cell_sum_upper_[c] * inv_n;
    }
  } else {
    node_scale_.resize(nodes);
    node_density_.resize(nodes, 0.0);  // zero before the first update
    for (std::size_t j = 0; j < nodes; ++j) {
      const double density = node_sum_[j] * inv_n;
      change = std::max(change, std::abs(density - node_density_[j]));
      node_density_[j] = density;
      node_scale_[j] = 1.0 + settings_.alpha * density;
    }
    // The interpolated field is a convex combination of its cell's corner values.
    std::vector<int> cell(d, 0);
    std::vector<std::size_t> stride(d);
    std::size_t st = 1;
    for (int k = dim_ - 1; k >= 0; --k) {
      stride[static_cast<std::size_t>(k)] = st;
      st *= static_cast<std::size_t>(grid_.res);
    }
    const int corners = 1 << dim_;
    for (std::size_t c = 0; c < cells; ++c) {
      const std::size_t base = kernels::grid_corner_node(grid_, cell.data());
      double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
      for (int corner = 0; corner < corners; ++corner) {
        std::size_t node = base;
        for (int k = 0; k < dim_; ++k)
          if ((corner >> k) & 1) node += stride[static_cast<std::size_t>(k)];
        lo = std::min(lo, node_scale_[node]);
        hi = std::max(hi, node_scale_[node]);
      }
      cell_lower_[c] = lo;
      cell_upper_[c] = hi;
      for (int k = dim_ - 1; k >= 0; --k) {
        if (++cell[static_cast<std::size_t>(k)] < grid_.res - 1) break;
        cell[static_cast<std::size_t>(k)] = 0;
      }
    }
  }
  ++updates_;
  if (change < settings_.freeze_tolerance) frozen_ = true;
  return change;
}

double CollisionAdaptiveMetric::density(const double* x) const noexcept {
  if (centre_count_ == 0) return 0.0;
  return kernels::kde_sum_skipping_negligible(centres_soa_.data(), centre_count_, centre_count_, dim_, x,
                                              inv_two_sigma_sq_) /
         static_cast<double>(centre_count_);
}

double CollisionAdaptiveMetric::interpolated_scale(const double* x) const noexcept {
  if (updates_ == 0) return 1.0;
  if (exact_) return scale(x);
  constexpr int kMaxCorners = 1 << 16;
  thread_local std::vector<std::size_t> nodes(kMaxCorners);
  thread_local std::vector<double> weights(kMaxCorners);
  const int corners = kernels::multilinear_stencil(grid(), x, nodes.data(), weights.data());
  double s = 0.0;
  for (int c = 0; c < corners; ++c) s += weights[static_cast<std::size_t>(c)] * node_scale_[nodes[static_cast<std::size_t>(c)]];
  return s;
}

void CollisionAdaptiveMetric::l3_scales(const double* points, int m, const double* ball_centre, double ball_radius,
                                        double* out) const noexcept {
  if (!exact_ || centre_count_ == 0) {
    for (int p = 0; p < m; ++p) out[p] = l3_scale(points + static_cast<std::size_t>(p) * static_cast<std::size_t>(dim_));
    return;
  }
  const kernels::KdeSinglePrecisionCopy single{centres_single_.data(), centres_max_abs_};
  kernels::kde_sums_in_ball(centres_soa_.data(), single, centre_count_, centre_count_, dim_, points, m, ball_centre,
                            ball_radius, inv_two_sigma_sq_, out);
  // The same arithmetic as scale(): 1 + alpha * (sum / N).
  const auto n = static_cast<double>(centre_count_);
  for (int p = 0; p < m; ++p) out[p] = 1.0 + settings_.alpha * (out[p] / n);
}

double CollisionAdaptiveMetric::scale(const double* x) const noexcept {
  return 1.0 + settings_.alpha * density(x);
}

}  // namespace ritstar
