#include "core/planners/informed_trees/apt_star.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model/error.hpp"
#include "core/planners/informed_trees/informed_trees.hpp"
#include "core/search/neighbours.hpp"
#include "core/search/planning_support.hpp"

namespace ritstar {

int apt_batch_size(double volume_ratio, int min_batch, int max_batch, int dim, double sigmoid_steepness) noexcept {
  // The sigmoid centres the decay on half the first solution's hypervolume; the logarithm with
  // lambda = (m_min + m_max) / d keeps batches near m_max until the informed set has shrunk well
  // below that, and decays faster in low dimension where fewer samples cover the set.
  const double lambda = static_cast<double>(min_batch + max_batch) / dim;
  const double smoothed = 1.0 / (1.0 + std::exp(-sigmoid_steepness * (volume_ratio - 0.5)));
  const double decay = std::log1p(lambda * smoothed) / std::log1p(lambda);
  const double m = min_batch + (max_batch - min_batch) * decay;
  if (!(m >= min_batch)) return min_batch;  // also catches NaN
  return std::min(max_batch, static_cast<int>(m));
}

double apt_charge(int batch, int min_batch, int max_batch, double max_charge, double min_charge,
                  double steepness) noexcept {
  // Large batches (a large informed set, early) carry a small charge, so the neighbourhood stays
  // close to BIT*'s ball while the space is explored; small batches (late, a small informed set
  // around a known solution) carry a large charge, so the neighbourhood is drawn out along the
  // force and reaches farther along the directions the valid samples favour.
  const double span = static_cast<double>(max_batch - min_batch);
  const double normalised = span > 0.0 ? (batch - min_batch) / span : 1.0;
  const double step = 0.5 * (1.0 + std::tanh(steepness * (normalised - 0.5)));
  return max_charge - (max_charge - min_charge) * step;
}

bool in_prolate_neighbourhood(const double* centre, const double* x, const double* axis, double r, double a,
                              int d) noexcept {
  double along = 0.0, squared = 0.0;
  for (int i = 0; i < d; ++i) {
    const double delta = x[i] - centre[i];
    along += delta * axis[i];
    squared += delta * delta;
  }
  const double across = std::max(0.0, squared - along * along);
  return along * along / (a * a) + across / (r * r) <= 1.0;
}

void add_coulomb_force(const double* at, const double* source, double sign, double* force, int d) noexcept {
  double squared = 0.0;
  for (int i = 0; i < d; ++i) squared += (source[i] - at[i]) * (source[i] - at[i]);
  if (!(squared > 0.0)) return;
  const double scale = sign / (squared * std::sqrt(squared));
  for (int i = 0; i < d; ++i) force[i] += scale * (source[i] - at[i]);
}

namespace {

// Normalises v in place; returns false (v unchanged) for a zero or non-finite vector.
bool normalise(std::vector<double>& v) noexcept {
  double squared = 0.0;
  for (const double x : v) squared += x * x;
  const double norm = std::sqrt(squared);
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  for (double& x : v) x /= norm;
  return true;
}

// The two APT* modules as an extension of EIT*'s graph; one object per run.
class AptExtension final : public RggExtension {
 public:
  AptExtension(const Problem& problem, const PlannerSettings& settings)
      : s_(settings.apt), d_(problem.dim()), max_batch_(settings.batch_size), batch_(settings.batch_size) {
    force_.resize(static_cast<std::size_t>(d_));
    axis_.resize(static_cast<std::size_t>(d_));
    candidate_.resize(static_cast<std::size_t>(d_));
    goal_direction_.resize(static_cast<std::size_t>(d_));
  }

  int batch_size(const InformedSampler& sampler, double c_best) override {
    // Before the first solution the informed set is the whole space: full batches. The batch is
    // recomputed only when the solution improves, as the informed set only changes then.
    if (!s_.adaptive_batch_size || !std::isfinite(c_best)) return batch_ = max_batch_;
    if (c_best != last_cost_) {
      last_cost_ = c_best;
      const double volume = sampler.hyperspheroid_measure(c_best);
      if (!(first_volume_ > 0.0)) first_volume_ = volume;
      batch_ = apt_batch_size(volume / first_volume_, s_.min_batch_size, max_batch_, d_, s_.batch_sigmoid_steepness);
    }
    return batch_;
  }

  void on_invalid_sample(const double* z) override { invalid_.insert(invalid_.end(), z, z + d_); }

  void on_batch(const BidirectionalGraph& graph) override {
    // Invalid samples are kept for the whole run (they are the collision outcomes the charges
    // come from); their index is rebuilt once a batch, like the graph's.
    const std::size_t count = invalid_.size() / static_cast<std::size_t>(d_);
    ids_.resize(count);
    for (std::size_t i = 0; i < count; ++i) ids_[i] = static_cast<std::uint32_t>(i);
    invalid_index_.build(invalid_.data(), ids_.data(), count, d_);
    charge_ = apt_charge(batch_, s_.min_batch_size, max_batch_, s_.max_charge, s_.min_charge, s_.charge_steepness);
    r_ = graph.radius();
    a_ = r_ * (1.0 + charge_);  // semi-major axis: the charged force stretches the ball
  }

  // The graph's r-disc query is left to select_neighbours: with the elliptical module on, the
  // ball is read off the larger query the fit makes anyway.
  bool finds_ball() const noexcept override { return true; }

  void select_neighbours(const BidirectionalGraph& graph, std::uint32_t i, std::vector<std::uint32_t>& found) override {
    const double* z = graph.coordinates(i);
    if (!s_.elliptical_neighbours || !std::isfinite(r_) || i == BidirectionalGraph::kGoal) {
      graph.index().radius_search(z, graph.radius(), found);  // EIT*'s r-disc neighbours
      return;
    }
    // One search per kind reaches the whole ellipsoid (semi-major axis a >= r); the ball and
    // every candidate ellipsoid of the fit are subsets of it, filtered below.
    graph.index().radius_search(z, a_, valid_);
    invalid_index_.radius_search(z, a_, invalid_hits_);
    // The r-disc neighbours, as the graph's own query would list them: the index orders by the
    // same exact squared distance that in_region compares (and a < r never holds), so these are
    // the ids within r, in the index's order.
    ball_.clear();
    for (const std::uint32_t w : valid_)
      if (in_region(z, graph.coordinates(w), nullptr)) ball_.push_back(w);
    if (!fit_ellipsoid(graph, i, z)) {  // the ball stays: EIT*'s r-disc neighbours
      found.assign(ball_.begin(), ball_.end());
      return;
    }
    found.clear();
    for (const std::uint32_t w : valid_)
      if (in_prolate_neighbourhood(z, graph.coordinates(w), axis_.data(), r_, a_, d_)) found.push_back(w);
  }

 private:
  const double* invalid_point(std::uint32_t id) const noexcept {
    return invalid_.data() + static_cast<std::size_t>(id) * d_;
  }

  // Starts from the r-ball; each pass points the ellipsoid along the unit goal direction plus the
  // unit force of the samples in the current region (the forward search's goal attracts) and
  // keeps the new region unless it holds relatively more invalid samples than the one before,
  // the authors' stopping rule. Returns true, with the axis in axis_, when an ellipsoid was kept.
  bool fit_ellipsoid(const BidirectionalGraph& graph, std::uint32_t i, const double* z) {
    const double* goal = graph.coordinates(BidirectionalGraph::kGoal);
    for (int k = 0; k < d_; ++k) goal_direction_[static_cast<std::size_t>(k)] = goal[k] - z[k];
    if (!normalise(goal_direction_)) return false;
    Region current = evaluate(graph, i, z, nullptr);
    bool prolate = false;
    for (int pass = 0; pass < s_.force_passes && current.has_force; ++pass) {
      for (std::size_t k = 0; k < candidate_.size(); ++k) candidate_[k] = goal_direction_[k] + force_[k];
      if (!normalise(candidate_)) break;
      const Region next = evaluate(graph, i, z, candidate_.data());
      if (next.ratio > current.ratio) break;
      axis_.swap(candidate_);
      current = next;
      prolate = true;
    }
    return prolate;
  }

  struct Region {
    double ratio;    // invalid samples per valid state; infinite without another valid state
    bool has_force;  // the unit force is in force_
  };

  // Whether x lies in the region around z: the open r-ball (as the radius search has it) when
  // axis is null, else the prolate ellipsoid (r, a, axis).
  bool in_region(const double* z, const double* x, const double* axis) const noexcept {
    if (axis) return in_prolate_neighbourhood(z, x, axis, r_, a_, d_);
    double squared = 0.0;
    for (int k = 0; k < d_; ++k) squared += (z[k] - x[k]) * (z[k] - x[k]);
    return squared < r_ * r_;
  }

  // The valid states (attractive) and invalid samples (repulsive) in the region around z and the
  // unit Coulomb force they exert on z. Every sample carries the same charge q, so q scales the
  // force but not its direction, and enters through the stretch a = r (1 + q).
  Region evaluate(const BidirectionalGraph& graph, std::uint32_t i, const double* z, const double* axis) {
    std::fill(force_.begin(), force_.end(), 0.0);
    std::size_t valid = 0, invalid = 0;
    // The ball's states are ball_, in valid_'s order; only they pass in_region without an axis.
    for (const std::uint32_t w : axis ? valid_ : ball_) {
      const double* x = graph.coordinates(w);
      if (w == i || !in_region(z, x, axis)) continue;
      add_coulomb_force(z, x, 1.0, force_.data(), d_);
      ++valid;
    }
    for (const std::uint32_t w : invalid_hits_) {
      const double* x = invalid_point(w);
      if (!in_region(z, x, axis)) continue;
      add_coulomb_force(z, x, -1.0, force_.data(), d_);
      ++invalid;
    }
    const double ratio = valid == 0 ? std::numeric_limits<double>::infinity()
                                    : static_cast<double>(invalid) / static_cast<double>(valid);
    return {ratio, normalise(force_)};
  }

  const AptSettings s_;
  const int d_;
  const int max_batch_;
  int batch_;
  double last_cost_ = std::numeric_limits<double>::infinity();
  double first_volume_ = 0.0;
  double charge_ = 0.0;
  double r_ = std::numeric_limits<double>::infinity();
  double a_ = std::numeric_limits<double>::infinity();
  std::vector<double> invalid_;  // invalid samples, neighbour-search coordinates, row-major
  std::vector<std::uint32_t> ids_;
  NeighbourIndex invalid_index_;
  std::vector<double> force_, axis_, candidate_, goal_direction_;
  std::vector<std::uint32_t> valid_, invalid_hits_, ball_;
};

PlannerSettings apt_settings(PlannerSettings s) {
  // APT* is a baseline on EIT*'s graph: Euclidean informed set, neighbours and heuristic scaled
  // by sqrt(lambda_min) (Sec. V-A), no CARM. Its neighbourhoods deform the r-disc ("elliptical
  // r-nearest neighbours"), so the RGG is EIT*'s r-disc model, never k-nearest.
  s.eit.use_k_nearest = false;
  s.carm.enabled = false;
  s.apt.validate(s.batch_size);
  return s;
}

}  // namespace

std::unique_ptr<RggExtension> make_apt_extension(const Problem& problem, const PlannerSettings& settings) {
  return std::make_unique<AptExtension>(problem, settings);
}

std::unique_ptr<Planner> make_apt_star(PlannerSettings settings, std::string name) {
  return make_extended_eit_star(apt_settings(std::move(settings)), std::move(name), make_apt_extension);
}

}  // namespace ritstar
