// APT* (Zhang et al., RA-L 2025): its two modules on their own -- the adaptive batch size, the
// charge schedule, the prolate neighbourhood and the Coulomb force -- the neighbour selection of
// the extension on EIT*'s graph among obstacles, and the planner against its base (EIT*) (its
// registration: experiments/app/test_planners.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "core/model/error.hpp"
#include "core/model/metric_fields.hpp"
#include "core/planners/informed_trees/apt_star.hpp"
#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "tests/support/box_problems.hpp"
#include "tests/support/planner_registry.hpp"

namespace ritstar {
namespace {

using test_support::make_planner;
using test_support::planner_entry;

TEST(AptBatchSize, FullAtTheFirstSolutionAndDecaysWithTheInformedVolume) {
  // rho = 1: s = 1 / (1 + e^-5), m = 1 + 99 log(1 + 50.5 s) / log(51.5) = 99.85, truncated.
  EXPECT_EQ(apt_batch_size(1.0, 1, 100, 2, 10.0), 99);
  // rho = 0: s = 1 / (1 + e^5) = 0.006693, m = 1 + 99 log(1.33799) / log(51.5) = 8.31.
  EXPECT_EQ(apt_batch_size(0.0, 1, 100, 2, 10.0), 8);
  int previous = 0;
  for (int i = 0; i <= 100; ++i) {
    const int m = apt_batch_size(i / 100.0, 1, 100, 2, 10.0);
    EXPECT_GE(m, previous);
    EXPECT_GE(m, 1);
    EXPECT_LE(m, 100);
    previous = m;
  }
  // Higher dimension, smaller lambda = (m_min + m_max) / d: a deeper decay for a small set.
  EXPECT_LT(apt_batch_size(0.0, 1, 100, 8, 10.0), apt_batch_size(0.0, 1, 100, 2, 10.0));
  EXPECT_EQ(apt_batch_size(std::nan(""), 3, 100, 2, 10.0), 3);
  EXPECT_EQ(apt_batch_size(50.0, 1, 100, 2, 10.0), 100);
}

TEST(AptCharge, TanhDecayFromTheLargestChargeForSmallBatchesToTheSmallestForFullOnes) {
  EXPECT_NEAR(apt_charge(1, 1, 100, 1.9, 0.1, 6.0), 1.9 - 1.8 * 0.5 * (1.0 + std::tanh(-3.0)), 1e-12);
  EXPECT_NEAR(apt_charge(100, 1, 100, 1.9, 0.1, 6.0), 1.9 - 1.8 * 0.5 * (1.0 + std::tanh(3.0)), 1e-12);
  EXPECT_GT(apt_charge(1, 1, 100, 1.9, 0.1, 6.0), 1.89);
  EXPECT_LT(apt_charge(100, 1, 100, 1.9, 0.1, 6.0), 0.11);
  for (int m = 2; m <= 100; ++m) EXPECT_LT(apt_charge(m, 1, 100, 1.9, 0.1, 6.0), apt_charge(m - 1, 1, 100, 1.9, 0.1, 6.0));
}

TEST(AptGeometry, ProlateNeighbourhoodStretchesOnlyAlongItsAxis) {
  const double c[2] = {1.0, 1.0};
  const double axis[2] = {std::sqrt(0.5), std::sqrt(0.5)};
  const double r = 0.2, a = 0.5;
  const auto at = [&](double along, double across) {
    const double x[2] = {c[0] + along * axis[0] - across * axis[1], c[1] + along * axis[1] + across * axis[0]};
    return in_prolate_neighbourhood(c, x, axis, r, a, 2);
  };
  EXPECT_TRUE(at(0.49, 0.0));
  EXPECT_TRUE(at(-0.49, 0.0));
  EXPECT_FALSE(at(0.51, 0.0));
  EXPECT_TRUE(at(0.0, 0.199));
  EXPECT_FALSE(at(0.0, 0.201));
  EXPECT_FALSE(at(0.4, 0.15));  // 0.64 + 0.5625 > 1
  // a = r is the ball.
  const double x[2] = {1.0, 1.0 + 0.19};
  EXPECT_TRUE(in_prolate_neighbourhood(c, x, axis, r, r, 2));
}

TEST(AptGeometry, CoulombForceIsInverseSquareAttractiveOrRepulsive) {
  const double at[3] = {0.0, 0.0, 0.0};
  const double source[3] = {0.0, 2.0, 0.0};
  double f[3] = {0.0, 0.0, 0.0};
  add_coulomb_force(at, source, 1.0, f, 3);
  EXPECT_DOUBLE_EQ(f[1], 0.25);
  EXPECT_EQ(f[0], 0.0);
  add_coulomb_force(at, source, -2.0, f, 3);
  EXPECT_DOUBLE_EQ(f[1], -0.25);
  add_coulomb_force(at, at, 1.0, f, 3);  // coincident: nothing
  EXPECT_DOUBLE_EQ(f[1], -0.25);
}

// A 2-D unit square, identity metric, point robot among axis-aligned boxes.
std::unique_ptr<test_support::BoxProblem> square(double sx, double sy, double gx, double gy,
                                                 const std::vector<test_support::Rect>& boxes) {
  return test_support::make_box_problem(VectorX::Zero(2), VectorX::Ones(2), (VectorX(2) << sx, sy).finished(),
                                        (VectorX(2) << gx, gy).finished(), MatrixX::Identity(2, 2), boxes, 0.0,
                                        "apt test");
}

TEST(AptExtension, BatchSizeFollowsTheInformedVolume) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {});
  PlannerSettings settings;
  auto extension = make_apt_extension(scene->problem, settings);
  InformedSampler sampler(scene->problem.bounds, scene->problem.start, scene->problem.goal);
  EXPECT_EQ(extension->batch_size(sampler, std::numeric_limits<double>::infinity()), 100);
  EXPECT_EQ(extension->batch_size(sampler, 2.0), 99);  // the first solution: rho = 1
  const int late = extension->batch_size(sampler, 0.8001);
  EXPECT_LT(late, 10);  // the informed set has all but vanished
  EXPECT_GE(late, 1);
}

// The extension on EIT*'s graph among obstacles: every state keeps its r-ball (the prolate
// ellipsoid with semi-axes (r (1 + q), r, ..., r) contains it), some reach beyond it along the
// force, and the graph stays symmetric.
TEST(AptExtension, EllipsoidsContainTheBallAndReachFurther) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  PlannerSettings settings = planner_entry("apt").defaults;
  auto extension = make_apt_extension(scene->problem, settings);
  RggSettings rgg;
  rgg.use_k_nearest = false;
  rgg.rewire_factor = settings.eit.rewire_factor;
  BidirectionalGraph graph(scene->problem, settings, rgg, 9, {}, extension.get());
  graph.add_batch();
  graph.add_batch();
  ASSERT_GT(graph.counters().samples_rejected, 0u);  // invalid samples charge the force
  ASSERT_TRUE(std::isfinite(graph.radius()));
  std::size_t beyond = 0;
  std::vector<std::uint32_t> ball;
  for (std::uint32_t i = 0; i < graph.size(); ++i) {
    const auto& list = graph.neighbours(i);
    graph.index().radius_search(graph.coordinates(i), graph.radius(), ball);
    for (const std::uint32_t j : ball) {
      if (j != i) {
        EXPECT_TRUE(std::binary_search(list.begin(), list.end(), j)) << i << " " << j;
      }
    }
    for (const std::uint32_t j : list) {
      EXPECT_NE(j, i);
      const auto& back = graph.neighbours(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i)) << i << " " << j;
      if (std::find(ball.begin(), ball.end(), j) == ball.end()) ++beyond;
    }
  }
  EXPECT_GT(beyond, 0u) << "the ellipsoids reach beyond the ball";

  // Without the elliptical module the neighbourhoods are EIT*'s r-disc exactly.
  settings.apt.elliptical_neighbours = false;
  auto plain = make_apt_extension(scene->problem, settings);
  BidirectionalGraph disc(scene->problem, settings, rgg, 9, {}, plain.get());
  disc.add_batch();
  disc.add_batch();
  for (std::uint32_t i = 0; i < disc.size(); ++i) {
    disc.index().radius_search(disc.coordinates(i), disc.radius(), ball);
    ball.erase(std::remove(ball.begin(), ball.end(), i), ball.end());
    std::sort(ball.begin(), ball.end());
    // The symmetric closure of a symmetric relation is the relation itself.
    EXPECT_EQ(disc.neighbours(i), ball) << i;
  }
}

// The extension's neighbour selection against a reference written from the formulas alone
// (in_prolate_neighbourhood, add_coulomb_force, apt_charge; the fit as apt_star.cpp describes
// it): a wrapper forwards every call to the extension, records what the reference needs (the
// batch size, the invalid samples) and recomputes each state's neighbours on its own. The
// extension's work per query is its own (offsets kept across the fit's passes); the neighbours
// must be the same, and the forces that choose them sum in the same order, so the same sets.
class ReferenceCheckedApt final : public RggExtension {
 public:
  ReferenceCheckedApt(const Problem& problem, const PlannerSettings& settings)
      : inner_(make_apt_extension(problem, settings)),
        s_(settings.apt),
        d_(problem.dim()),
        max_batch_(settings.batch_size) {}

  int batch_size(const InformedSampler& sampler, double c_best) override {
    return batch_ = inner_->batch_size(sampler, c_best);
  }
  void on_invalid_sample(const double* z) override {
    invalid_.insert(invalid_.end(), z, z + d_);
    inner_->on_invalid_sample(z);
  }
  void on_batch(const BidirectionalGraph& graph) override {
    inner_->on_batch(graph);
    r_ = graph.radius();
    a_ = r_ *
         (1.0 + apt_charge(batch_, s_.min_batch_size, max_batch_, s_.max_charge, s_.min_charge, s_.charge_steepness));
  }
  bool finds_ball() const noexcept override { return inner_->finds_ball(); }
  void select_neighbours(const BidirectionalGraph& graph, std::uint32_t i, std::vector<std::uint32_t>& found) override {
    inner_->select_neighbours(graph, i, found);
    std::vector<std::uint32_t> mine = found, expected = reference(graph, i);
    std::sort(mine.begin(), mine.end());
    std::sort(expected.begin(), expected.end());
    ++queries;
    if (mine != expected) ++mismatches;
    if (mine.size() > ball_size_) ++reached_beyond;
  }

  std::size_t queries = 0, mismatches = 0, reached_beyond = 0;

 private:
  // Every live state and invalid sample within a of z, in (distance, id) order, by brute force.
  std::vector<std::pair<double, std::uint32_t>> within(const double* z, std::size_t count,
                                                       const std::function<const double*(std::uint32_t)>& at,
                                                       const std::function<bool(std::uint32_t)>& keep) const {
    std::vector<std::pair<double, std::uint32_t>> out;
    for (std::uint32_t w = 0; w < count; ++w) {
      if (!keep(w)) continue;
      const double* x = at(w);
      double squared = 0.0;
      for (int k = 0; k < d_; ++k) squared += (z[k] - x[k]) * (z[k] - x[k]);
      if (squared < a_ * a_) out.emplace_back(squared, w);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  std::vector<std::uint32_t> reference(const BidirectionalGraph& graph, std::uint32_t i) {
    const double* z = graph.coordinates(i);
    const auto valid = within(
        z, graph.size(), [&graph](std::uint32_t w) { return graph.coordinates(w); },
        [&graph](std::uint32_t w) { return graph.live(w); });
    const auto invalid = within(
        z, invalid_.size() / static_cast<std::size_t>(d_),
        [this](std::uint32_t w) { return invalid_.data() + static_cast<std::size_t>(w) * d_; },
        [](std::uint32_t) { return true; });
    std::vector<std::uint32_t> ball;
    for (const auto& [squared, w] : valid)
      if (squared < r_ * r_) ball.push_back(w);
    ball_size_ = ball.size();
    // The region's force: attractive valid states (i itself left out), repulsive invalid samples.
    const auto region = [&](const double* axis, std::vector<double>& force) {
      std::fill(force.begin(), force.end(), 0.0);
      const auto inside = [&](const double squared, const double* x) {
        return axis ? in_prolate_neighbourhood(z, x, axis, r_, a_, d_) : squared < r_ * r_;
      };
      std::size_t n_valid = 0, n_invalid = 0;
      for (const auto& [squared, w] : valid) {
        if (w == i || !inside(squared, graph.coordinates(w))) continue;
        add_coulomb_force(z, graph.coordinates(w), 1.0, force.data(), d_);
        ++n_valid;
      }
      for (const auto& [squared, w] : invalid) {
        const double* x = invalid_.data() + static_cast<std::size_t>(w) * d_;
        if (!inside(squared, x)) continue;
        add_coulomb_force(z, x, -1.0, force.data(), d_);
        ++n_invalid;
      }
      const double ratio = n_valid == 0 ? std::numeric_limits<double>::infinity()
                                        : static_cast<double>(n_invalid) / static_cast<double>(n_valid);
      double norm = 0.0;
      for (const double f : force) norm += f * f;
      norm = std::sqrt(norm);
      const bool has_force = norm > 0.0 && std::isfinite(norm);
      if (has_force)
        for (double& f : force) f /= norm;
      return std::make_pair(ratio, has_force);
    };
    const double* goal = graph.coordinates(BidirectionalGraph::kGoal);
    std::vector<double> toward(static_cast<std::size_t>(d_)), force(toward.size()), axis, candidate(toward.size());
    double norm = 0.0;
    for (int k = 0; k < d_; ++k) norm += (goal[k] - z[k]) * (goal[k] - z[k]);
    norm = std::sqrt(norm);
    if (!(norm > 0.0)) return ball;
    for (int k = 0; k < d_; ++k) toward[static_cast<std::size_t>(k)] = (goal[k] - z[k]) / norm;
    auto [ratio, has_force] = region(nullptr, force);
    for (int pass = 0; pass < s_.force_passes && has_force; ++pass) {
      double length = 0.0;
      for (std::size_t k = 0; k < candidate.size(); ++k) {
        candidate[k] = toward[k] + force[k];
        length += candidate[k] * candidate[k];
      }
      length = std::sqrt(length);
      if (!(length > 0.0)) break;
      for (double& c : candidate) c /= length;
      std::vector<double> next_force(force.size());
      const auto [next_ratio, next_has_force] = region(candidate.data(), next_force);
      if (next_ratio > ratio) break;
      axis = candidate;
      ratio = next_ratio;
      has_force = next_has_force;
      force = next_force;
    }
    if (axis.empty()) return ball;
    std::vector<std::uint32_t> out;
    for (const auto& [squared, w] : valid)
      if (in_prolate_neighbourhood(z, graph.coordinates(w), axis.data(), r_, a_, d_)) out.push_back(w);
    return out;
  }

  std::unique_ptr<RggExtension> inner_;
  const AptSettings s_;
  const int d_;
  const int max_batch_;
  int batch_ = 0;
  double r_ = 0.0, a_ = 0.0;
  std::size_t ball_size_ = 0;
  std::vector<double> invalid_;
};

// The unit cube in d dimensions with a wall across x0 in [0.4, 0.6] for x1 < 0.7: the invalid
// samples the force repels from, in any dimension. Motions are checked at 64 states.
class WallInCube final : public ValidityChecker {
 public:
  explicit WallInCube(int dim) : dim_(dim), bounds_{VectorX::Zero(dim), VectorX::Ones(dim)} {}
  int dim() const noexcept override { return dim_; }
  bool is_state_valid(const double* x) const noexcept override {
    return bounds_.contains(x) && !(x[0] >= 0.4 && x[0] <= 0.6 && x[1] < 0.7);
  }
  MotionCheck check_motion(const double* a, const double* b, const MotionCheckSettings&,
                           double*) const noexcept override {
    std::vector<double> x(static_cast<std::size_t>(dim_));
    for (int step = 1; step <= 64; ++step) {
      for (int k = 0; k < dim_; ++k) x[static_cast<std::size_t>(k)] = a[k] + (b[k] - a[k]) * step / 64.0;
      if (!is_state_valid(x.data())) return MotionCheck{false, false, static_cast<std::uint32_t>(step)};
    }
    return MotionCheck{true, false, 64};
  }

 private:
  int dim_;
  Bounds bounds_;
};

TEST(AptExtension, NeighboursEqualTheReferenceFitIn2D6DAnd14D) {
  for (const int d : {2, 6, 14}) {
    WallInCube checker(d);
    ConstantMetric metric(MatrixX::Identity(d, d));
    Problem problem;
    problem.name = "apt wall";
    problem.bounds = Bounds{VectorX::Zero(d), VectorX::Ones(d)};
    problem.start = VectorX::Constant(d, 0.5);
    problem.goal = VectorX::Constant(d, 0.5);
    problem.start[0] = 0.1;
    problem.goal[0] = 0.9;
    problem.metric = &metric;
    problem.validity = &checker;
    PlannerSettings settings = planner_entry("apt").defaults;
    if (d > 3) settings.cache_resolution = 3;  // the manipulators' res (Table III)
    ReferenceCheckedApt checked(problem, settings);
    RggSettings rgg;
    rgg.use_k_nearest = false;
    rgg.rewire_factor = settings.eit.rewire_factor;
    BidirectionalGraph graph(problem, settings, rgg, 5, {}, &checked);
    for (int batch = 0; batch < 4; ++batch) graph.add_batch();
    EXPECT_GT(checked.queries, 300u) << d;
    EXPECT_EQ(checked.mismatches, 0u) << d;
    EXPECT_GT(checked.reached_beyond, 0u) << d << ": some ellipsoid reaches beyond the ball";
  }
}

PlanResult run(const std::string& name, const Problem& problem, std::uint64_t seed, int batches,
               void (*tweak)(PlannerSettings&) = nullptr) {
  const PlannerEntry& spec = planner_entry(name);
  PlannerSettings settings = spec.defaults;
  settings.max_batches = batches;
  if (tweak) tweak(settings);
  return make_planner(spec, settings)->solve(problem, seed);
}

TEST(AptStar, WithBothModulesOffItIsItsBaseBitIdentically) {
  // The hooks are inert without the modules: APT* with neither module is EIT* on the r-disc RGG.
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const PlanResult apt = run("apt", scene->problem, 7, 25, [](PlannerSettings& s) {
    s.apt.adaptive_batch_size = false;
    s.apt.elliptical_neighbours = false;
  });
  const PlanResult eit = run("eit", scene->problem, 7, 25, [](PlannerSettings& s) { s.eit.use_k_nearest = false; });
  ASSERT_TRUE(apt.success);
  EXPECT_EQ(apt.final_cost, eit.final_cost);
  EXPECT_EQ(apt.path.waypoints, eit.path.waypoints);
  EXPECT_EQ(apt.counters.edges_considered, eit.counters.edges_considered);
  EXPECT_EQ(apt.counters.collision_checks, eit.counters.collision_checks);
  EXPECT_EQ(apt.counters.samples, eit.counters.samples);
}
TEST(AptStar, AdaptiveBatchesShrinkAfterTheFirstSolution) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const int batches = 40;
  const PlanResult fixed = run("apt", scene->problem, 3, batches, [](PlannerSettings& s) { s.apt.adaptive_batch_size = false; });
  const PlanResult adaptive = run("apt", scene->problem, 3, batches);
  ASSERT_TRUE(adaptive.success);
  EXPECT_EQ(fixed.counters.samples, static_cast<std::uint64_t>(batches) * 100u);
  EXPECT_LT(adaptive.counters.samples, fixed.counters.samples);
  EXPECT_GE(adaptive.counters.samples, static_cast<std::uint64_t>(batches));  // m_min = 1 per batch at least
  EXPECT_EQ(adaptive.counters.batches, static_cast<std::uint64_t>(batches));
}

// apt.on_demand_neighbours: a state's list is selected on first use in a batch and is its own
// selection only. The eager graph over the same states (the same seed draws the same samples;
// no search runs) is the symmetric closure of those selections, so on demand each list is a
// subset of the eager one, and the eager one is the on-demand list plus every state whose
// on-demand list holds i. No selection is made before a list is asked for.
TEST(AptExtension, OnDemandListsAreTheOwnSelectionsWhoseClosureIsTheEagerGraph) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  PlannerSettings settings = planner_entry("apt").defaults;
  RggSettings rgg;
  rgg.use_k_nearest = false;
  rgg.rewire_factor = settings.eit.rewire_factor;
  auto eager_extension = make_apt_extension(scene->problem, settings);
  BidirectionalGraph eager(scene->problem, settings, rgg, 9, {}, eager_extension.get());
  settings.apt.on_demand_neighbours = true;
  auto lazy_extension = make_apt_extension(scene->problem, settings);
  BidirectionalGraph lazy(scene->problem, settings, rgg, 9, {}, lazy_extension.get());
  for (int batch = 1; batch <= 3; ++batch) {
    eager.add_batch();
    const std::uint64_t queries_before = lazy.counters().neighbour_queries;
    lazy.add_batch();
    EXPECT_EQ(lazy.counters().neighbour_queries, queries_before) << "batch " << batch;
    ASSERT_EQ(lazy.size(), eager.size());
    std::vector<std::vector<std::uint32_t>> own(lazy.size());
    for (std::uint32_t i = 0; i < lazy.size(); ++i) {
      ASSERT_EQ(std::vector<double>(lazy.state(i), lazy.state(i) + 2),
                std::vector<double>(eager.state(i), eager.state(i) + 2));
      own[i] = lazy.neighbours(i);
    }
    EXPECT_EQ(lazy.counters().neighbour_queries, queries_before + lazy.size()) << "one selection per state";
    std::size_t one_way = 0;
    for (std::uint32_t i = 0; i < lazy.size(); ++i) {
      std::vector<std::uint32_t> closure = own[i];
      for (std::uint32_t j = 0; j < lazy.size(); ++j)
        if (std::binary_search(own[j].begin(), own[j].end(), i)) closure.push_back(j);
      std::sort(closure.begin(), closure.end());
      closure.erase(std::unique(closure.begin(), closure.end()), closure.end());
      EXPECT_EQ(eager.neighbours(i), closure) << "batch " << batch << " state " << i;
      one_way += closure.size() - own[i].size();
      // Asked again in the same batch: the same list, no new selection.
      EXPECT_EQ(lazy.neighbours(i), own[i]);
    }
    EXPECT_EQ(lazy.counters().neighbour_queries, queries_before + lazy.size());
    if (batch == 3) {
      EXPECT_GT(one_way, 0u) << "the prolate selections are not symmetric";
    }
  }
}

// On demand the search asks for fewer lists than the eager graph selects, its paths stay valid
// under the exact check, and a seed repeats bit for bit.
TEST(AptStar, OnDemandNeighboursSelectFewerListsAndStayCorrect) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const auto on_demand = [](PlannerSettings& s) { s.apt.on_demand_neighbours = true; };
  const PlanResult eager = run("apt", scene->problem, 4, 30);
  const PlanResult lazy = run("apt", scene->problem, 4, 30, on_demand);
  ASSERT_TRUE(lazy.success);
  EXPECT_TRUE(lazy.path_valid_exact);
  EXPECT_LT(lazy.counters.neighbour_queries, eager.counters.neighbour_queries);
  const PlanResult again = run("apt", scene->problem, 4, 30, on_demand);
  EXPECT_EQ(again.final_cost, lazy.final_cost);
  EXPECT_EQ(again.path.waypoints, lazy.path.waypoints);
  EXPECT_EQ(again.counters.edges_considered, lazy.counters.edges_considered);
  EXPECT_EQ(again.counters.neighbour_queries, lazy.counters.neighbour_queries);
}

TEST(AptStar, EllipticalNeighboursChangeTheSearchAndStayCorrect) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const PlanResult ball = run("apt", scene->problem, 4, 30, [](PlannerSettings& s) { s.apt.elliptical_neighbours = false; });
  const PlanResult prolate = run("apt", scene->problem, 4, 30);
  ASSERT_TRUE(prolate.success);
  EXPECT_TRUE(prolate.path_valid_exact);
  EXPECT_NE(ball.counters.edges_considered, prolate.counters.edges_considered);
}

}  // namespace
}  // namespace ritstar
