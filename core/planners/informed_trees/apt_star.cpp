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
namespace {

// The prolate ellipsoid's membership test from the projection t on its axis and the squared
// distance s^2: t^2 / a^2 + max(0, s^2 - t^2) / r^2 <= 1. One expression for
// in_prolate_neighbourhood and the fit's cached candidates, so both decide alike bit for bit.
bool prolate_contains(double along, double squared, double r, double a) noexcept {
  const double across = std::max(0.0, squared - along * along);
  return along * along / (a * a) + across / (r * r) <= 1.0;
}

// add_coulomb_force's factor for a source at squared distance s^2 > 0: sign / (s^2 s).
double coulomb_scale(double sign, double squared) noexcept {
  return sign / (squared * std::sqrt(squared));
}

}  // namespace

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
  return prolate_contains(along, squared, r, a);
}

void add_coulomb_force(const double* at, const double* source, double sign, double* force, int d) noexcept {
  double squared = 0.0;
  for (int i = 0; i < d; ++i) squared += (source[i] - at[i]) * (source[i] - at[i]);
  if (!(squared > 0.0)) return;
  const double scale = coulomb_scale(sign, squared);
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

  void on_invalid_sample(const double* z) override { invalid_samples_.insert(invalid_samples_.end(), z, z + d_); }

  void on_batch(const BidirectionalGraph& graph) override {
    // Invalid samples are kept for the whole run (they are the collision outcomes the charges
    // come from); their index is rebuilt once a batch, like the graph's.
    const std::size_t count = invalid_samples_.size() / static_cast<std::size_t>(d_);
    ids_.resize(count);
    for (std::size_t i = 0; i < count; ++i) ids_[i] = static_cast<std::uint32_t>(i);
    invalid_index_.build(invalid_samples_.data(), ids_.data(), count, d_);
    charge_ = apt_charge(batch_, s_.min_batch_size, max_batch_, s_.max_charge, s_.min_charge, s_.charge_steepness);
    r_ = graph.radius();
    a_ = r_ * (1.0 + charge_);  // semi-major axis: the charged force stretches the ball
  }

  // The graph's r-disc query is left to select_neighbours: with the elliptical module on, the
  // ball is read off the larger query the fit makes anyway.
  bool finds_ball() const noexcept override { return true; }
  bool on_demand() const noexcept override { return s_.on_demand_neighbours; }

  void select_neighbours(const BidirectionalGraph& graph, std::uint32_t i, std::vector<std::uint32_t>& found) override {
    const double* z = graph.coordinates(i);
    if (!s_.elliptical_neighbours || !std::isfinite(r_) || i == BidirectionalGraph::kGoal) {
      graph.index().radius_search(z, graph.radius(), found);  // EIT*'s r-disc neighbours
      return;
    }
    // One search per kind reaches the whole ellipsoid (semi-major axis a >= r); the ball and
    // every candidate ellipsoid of the fit are subsets of it, filtered below.
    // Ordered by distance, then id: the force on z is a sum over the region's samples in that
    // order, and its rounding follows it.
    graph.index().radius_search(z, a_, valid_ids_);
    invalid_index_.radius_search(z, a_, invalid_ids_);
    // A sample strictly inside the r-ball lies in every prolate ellipsoid (r, a >= r, any axis):
    // t^2/a^2 + (s^2 - t^2)/r^2 <= s^2/r^2 < 1, whatever the projection t. With a margin of 1e-9
    // of r^2 against the rounding of t and of the test (of order 1e-15), in_prolate_neighbourhood
    // returns true for each of them, so their projections are not computed (in 14-D the ball
    // holds about half of the search's matches).
    const double inner_sq = r_ * r_ * (1.0 - 1e-9);
    valid_.gather(z, valid_ids_, d_, inner_sq, [&graph](std::uint32_t w) { return graph.coordinates(w); });
    invalid_.gather(z, invalid_ids_, d_, inner_sq, [this](std::uint32_t w) { return invalid_point(w); });
    if (!fit_ellipsoid(graph, i, z)) {  // the ball stays: EIT*'s r-disc neighbours
      found.clear();
      for (std::size_t c = 0; c < valid_.size(); ++c)
        if (valid_.squared[c] < r_ * r_) found.push_back(valid_ids_[c]);
      return;
    }
    found.clear();
    valid_.project(axis_.data(), d_);
    for (std::size_t c = 0; c < valid_.size(); ++c)
      if (valid_.in_prolate(c, r_, a_)) found.push_back(valid_ids_[c]);
  }

 private:
  const double* invalid_point(std::uint32_t id) const noexcept {
    return invalid_samples_.data() + static_cast<std::size_t>(id) * d_;
  }

  // The samples a search found around z, with their offsets x - z (row-major, d per candidate)
  // and squared distances, each computed once per query: the fit's passes test every candidate
  // against every ellipsoid it tries. The arithmetic is in_prolate_neighbourhood's and
  // add_coulomb_force's, term for term and in the same order (the squared distance a sum over
  // the axes in axis order, the projection likewise), so a candidate's membership and its force
  // are bit for bit what those functions give.
  struct Candidates {
    std::vector<double> offset, squared, along;
    // The leading candidates (the search's order is by distance) whose squared distance is below
    // gather's inner_sq: inside every ellipsoid of the fit, without a projection.
    std::size_t inner = 0;
    std::size_t size() const noexcept { return squared.size(); }

    template <class Coordinates>
    void gather(const double* z, const std::vector<std::uint32_t>& ids, int d, double inner_sq,
                Coordinates coordinates) {
      const std::size_t n = ids.size();
      offset.resize(n * static_cast<std::size_t>(d));
      squared.resize(n);
      along.resize(n);
      for (std::size_t c = 0; c < n; ++c) {
        const double* x = coordinates(ids[c]);
        double* o = offset.data() + c * static_cast<std::size_t>(d);
        double sum = 0.0;
        for (int k = 0; k < d; ++k) {
          o[k] = x[k] - z[k];
          sum += o[k] * o[k];
        }
        squared[c] = sum;
      }
      inner = 0;
      while (inner < n && squared[inner] < inner_sq) ++inner;
    }
    // along[c] = offset(c) . axis for every candidate past the inner ones.
    void project(const double* axis, int d) noexcept {
      for (std::size_t c = inner; c < size(); ++c) {
        const double* o = offset.data() + c * static_cast<std::size_t>(d);
        double sum = 0.0;
        for (int k = 0; k < d; ++k) sum += o[k] * axis[k];
        along[c] = sum;
      }
    }
    // in_prolate_neighbourhood(z, x, axis, r, a) after project(axis).
    bool in_prolate(std::size_t c, double r, double a) const noexcept {
      return c < inner || prolate_contains(along[c], squared[c], r, a);
    }
    // add_coulomb_force(z, x, sign, force) for candidate c.
    void add_force(std::size_t c, double sign, double* force, int d) const noexcept {
      const double sq = squared[c];
      if (!(sq > 0.0)) return;
      const double scale = coulomb_scale(sign, sq);
      const double* o = offset.data() + c * static_cast<std::size_t>(d);
      for (int k = 0; k < d; ++k) force[k] += scale * o[k];
    }
  };

  // Starts from the r-ball; each pass points the ellipsoid along the unit goal direction plus the
  // unit force of the samples in the current region (the forward search's goal attracts) and
  // keeps the new region unless it holds relatively more invalid samples than the one before,
  // the authors' stopping rule. Returns true, with the axis in axis_, when an ellipsoid was kept.
  bool fit_ellipsoid(const BidirectionalGraph& graph, std::uint32_t i, const double* z) {
    const double* goal = graph.coordinates(BidirectionalGraph::kGoal);
    for (int k = 0; k < d_; ++k) goal_direction_[static_cast<std::size_t>(k)] = goal[k] - z[k];
    if (!normalise(goal_direction_)) return false;
    Region current = evaluate(i, nullptr);
    bool prolate = false;
    for (int pass = 0; pass < s_.force_passes && current.has_force; ++pass) {
      for (std::size_t k = 0; k < candidate_.size(); ++k) candidate_[k] = goal_direction_[k] + force_[k];
      if (!normalise(candidate_)) break;
      const Region next = evaluate(i, candidate_.data());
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

  // The candidates of `set` in the region around z (the open r-ball, as the radius search has
  // it, when axis is null, else the prolate ellipsoid (r, a, axis)), in the search's order.
  // `skip` (a valid state's own id) is left out.
  void members(Candidates& set, const std::vector<std::uint32_t>& ids, const double* axis, std::uint32_t skip,
               std::vector<std::uint32_t>& out) {
    out.clear();
    if (axis) set.project(axis, d_);
    const double r_sq = r_ * r_;
    for (std::size_t c = 0; c < set.size(); ++c) {
      if (ids[c] == skip) continue;
      if (axis ? set.in_prolate(c, r_, a_) : set.squared[c] < r_sq) out.push_back(static_cast<std::uint32_t>(c));
    }
  }

  // The valid states (attractive) and invalid samples (repulsive) in the region around z and the
  // unit Coulomb force they exert on z. Every sample carries the same charge q, so q scales the
  // force but not its direction, and enters through the stretch a = r (1 + q).
  Region evaluate(std::uint32_t i, const double* axis) {
    std::fill(force_.begin(), force_.end(), 0.0);
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    members(valid_, valid_ids_, axis, i, in_region_);
    for (const std::uint32_t c : in_region_) valid_.add_force(c, 1.0, force_.data(), d_);
    const std::size_t valid = in_region_.size();
    members(invalid_, invalid_ids_, axis, kNone, in_region_);
    for (const std::uint32_t c : in_region_) invalid_.add_force(c, -1.0, force_.data(), d_);
    const std::size_t invalid = in_region_.size();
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
  std::vector<double> invalid_samples_;  // invalid samples, neighbour-search coordinates, row-major
  std::vector<std::uint32_t> ids_;
  NeighbourIndex invalid_index_;
  std::vector<double> force_, axis_, candidate_, goal_direction_;
  std::vector<std::uint32_t> valid_ids_, invalid_ids_, in_region_;
  Candidates valid_, invalid_;
};

PlannerSettings apt_settings(PlannerSettings s) {
  // APT* is a baseline on EIT*'s graph: Euclidean informed set, neighbours and heuristic scaled
  // by sqrt(lambda_min) (Sec. V-A), no CARM. Its neighbourhoods deform the r-disc ("elliptical
  // r-nearest neighbours"), so the RGG is EIT*'s r-disc model, unless apt.connection asks for
  // EIT*'s k-nearest one (without the elliptical module, AptSettings::validate).
  s.eit.use_k_nearest = s.apt.connection == NeighbourConnection::kKNearest;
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
