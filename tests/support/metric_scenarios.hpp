#pragma once
// Random scenarios for the metric cache and the cascade: a base metric (radial, axis-quadratic,
// bump or factored), optionally CARM with recorded collisions, the cache built on them, and random
// edges that stress the cell walks and the estimates.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/metric_fields.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar::test_support {

// ----------------------------------------------------------------------------------------------
// Random scenarios: a metric, optionally CARM, and a cache built on them
// ----------------------------------------------------------------------------------------------

enum class CarmMode { kNone, kInterpolated, kExact };

struct Scenario {
  int d = 0;
  int res = 0;
  int gl_nodes = 0;
  Bounds bounds;
  std::unique_ptr<MetricField> base;
  std::unique_ptr<CollisionAdaptiveMetric> carm;
  std::unique_ptr<MetricCache> cache;
  std::vector<VectorX> features;  // where the field varies most: centres, bumps, clusters
  std::string description;
};

// The base metric of a scenario: the radial conformal field of the scene format (the required
// case), the non-conformal axis-quadratic field (eigenvalue branch of the deflation), or a
// conformal Gaussian bump (a peaked, non-convex factor on which undeflated estimates overshoot).
enum class MetricKind { kRadial, kAxisQuadratic, kBump, kFactored };

inline std::unique_ptr<Scenario> random_scenario(RandomStream& rng, CarmMode mode, MetricKind kind,
                                          CascadeDeflation deflation = CascadeDeflation::kDirectional) {
  auto s = std::make_unique<Scenario>();
  s->d = 2 + static_cast<int>(rng.below(3));
  s->res = s->d == 2 ? 3 + static_cast<int>(rng.below(14)) : s->d == 3 ? 3 + static_cast<int>(rng.below(6))
                                                                        : 3 + static_cast<int>(rng.below(3));
  s->gl_nodes = 2 + static_cast<int>(rng.below(11));
  s->bounds = random_bounds(rng, s->d);
  const int d = s->d;
  const bool diagonal = rng.below(2) == 0;
  const MatrixX g0 = diagonal ? random_diagonal(rng, d) : random_spd(rng, d);
  VectorX centre(d);
  double mean_span = 0.0;
  for (int i = 0; i < d; ++i) {
    const double span = s->bounds.upper[i] - s->bounds.lower[i];
    mean_span += span / d;
    centre[i] = rng.uniform(s->bounds.lower[i] - 0.5 * span, s->bounds.upper[i] + 0.5 * span);
  }
  s->features.push_back(centre);
  std::string what;
  if (kind == MetricKind::kAxisQuadratic) {
    VectorX b(d);
    for (int i = 0; i < d; ++i) b[i] = rng.uniform(0.0, 5.0);
    s->base = std::make_unique<AxisQuadraticMetric>(g0, b, centre);
    what = " axis-quadratic";
  } else if (kind == MetricKind::kFactored) {
    VectorX g(d), b(d);
    for (int i = 0; i < d; ++i) {
      g[i] = std::exp(rng.uniform(std::log(0.1), std::log(10.0)));
      b[i] = rng.uniform(0.0, 5.0);
    }
    s->base = std::make_unique<TriangularSupportMetric>(g, b, centre, false);
    what = " factored";
  } else if (kind == MetricKind::kBump) {
    const double height = std::exp(rng.uniform(0.0, std::log(50.0))), width = rng.uniform(0.05, 0.5) * mean_span;
    s->base = std::make_unique<BumpMetric>(g0, centre, height, width);
    what = " bump height=" + std::to_string(height) + " width=" + std::to_string(width);
  } else {
    const double beta = rng.uniform(0.0, 5.0);
    s->base = std::make_unique<RadialConformalMetric>(g0, centre, beta);
    what = " radial beta=" + std::to_string(beta);
  }
  s->cache = std::make_unique<MetricCache>();
  s->cache->build(*s->base, nullptr, s->bounds, s->res, deflation);
  s->description = "d=" + std::to_string(d) + " res=" + std::to_string(s->res) + " gl=" + std::to_string(s->gl_nodes) +
                   what + (kind == MetricKind::kFactored ? "" : diagonal ? " diagonal" : " full") + " deflation " +
                   cascade_deflation_name(deflation) + (s->cache->directional() ? " (directional)" : "");
  if (mode != CarmMode::kNone) {
    CarmSettings settings;
    settings.sigma = rng.uniform(0.03, 0.4) * mean_span;
    settings.alpha = rng.uniform(0.0, 30.0);
    settings.freeze_tolerance = 0.0;
    settings.scale = mode == CarmMode::kExact ? CarmScaleMode::kExact : CarmScaleMode::kInterpolated;
    s->carm = std::make_unique<CollisionAdaptiveMetric>(d, settings);
    const int updates = 1 + static_cast<int>(rng.below(3));
    // Collision points: some clustered around a few obstacles, some scattered, a few outside.
    std::vector<VectorX> clusters;
    for (int k = 0; k < 3; ++k) {
      VectorX c = random_vector(rng, d, 0.0, 1.0);
      for (int i = 0; i < d; ++i) c[i] = s->bounds.lower[i] + (s->bounds.upper[i] - s->bounds.lower[i]) * c[i];
      clusters.push_back(c);
      s->features.push_back(c);
    }
    for (int u = 0; u < updates; ++u) {
      const int points = 1 + static_cast<int>(rng.below(40));
      for (int p = 0; p < points; ++p) {
        VectorX x(d);
        const VectorX& cl = clusters[rng.below(clusters.size())];
        const bool scattered = rng.below(3) == 0;
        for (int i = 0; i < d; ++i) {
          const double span = s->bounds.upper[i] - s->bounds.lower[i];
          x[i] = scattered ? rng.uniform(s->bounds.lower[i] - 0.1 * span, s->bounds.upper[i] + 0.1 * span)
                           : cl[i] + settings.sigma * rng.normal();
        }
        s->carm->record_collision(x.data());
      }
      s->carm->update(s->cache->grid());
      s->cache->build(*s->base, s->carm.get(), s->bounds, s->res, deflation);
    }
    s->description += std::string(" carm ") + carm_scale_mode_name(settings.scale) +
                      " sigma=" + std::to_string(settings.sigma) + " alpha=" + std::to_string(settings.alpha) +
                      " points=" + std::to_string(s->carm->recorded());
  }
  return s;
}

inline MetricKind kind_for(int trial) {
  switch (trial % 5) {
    case 2: return MetricKind::kBump;
    case 3: return MetricKind::kAxisQuadratic;
    case 4: return MetricKind::kFactored;
    default: return MetricKind::kRadial;
  }
}

// A random edge with both ends in the bounds; the kinds stress cell walks and the estimates:
// generic, short, axis-aligned, ends on grid nodes or on opposite faces of the bounds, and edges
// centred on or starting at a feature of the field (a peak at the midpoint makes L1 overshoot; a
// step from a high to a low region is what a walk that misses cells gets wrong).
inline void random_edge(RandomStream& rng, const Scenario& s, VectorX& u, VectorX& v) {
  const int d = s.d;
  u.resize(d);
  v.resize(d);
  const auto kind = rng.below(7);
  const VectorX& feature = s.features[rng.below(s.features.size())];
  const VectorX direction = random_vector(rng, d, -1.0, 1.0);
  const double reach = std::exp(rng.uniform(std::log(0.02), std::log(1.0)));
  for (int i = 0; i < d; ++i) {
    const double lo = s.bounds.lower[i], hi = s.bounds.upper[i], h = (hi - lo) / (s.res - 1);
    u[i] = rng.uniform(lo, hi);
    v[i] = rng.uniform(lo, hi);
    if (kind == 1) v[i] = std::clamp(u[i] + rng.uniform(-0.6, 0.6) * h, lo, hi);  // short
    if (kind == 2 && i > 0) v[i] = u[i];                                          // axis-aligned
    if (kind == 3) {                                                              // on grid nodes
      u[i] = lo + h * static_cast<double>(rng.below(static_cast<std::uint64_t>(s.res)));
      v[i] = lo + h * static_cast<double>(rng.below(static_cast<std::uint64_t>(s.res)));
    }
    if (kind == 4 && i == 0) {  // from one face of the bounds to the opposite one
      u[i] = lo;
      v[i] = hi;
    }
    if (kind == 5) {  // midpoint at the feature
      u[i] = std::clamp(feature[i] - reach * (hi - lo) * direction[i], lo, hi);
      v[i] = std::clamp(feature[i] + reach * (hi - lo) * direction[i], lo, hi);
    }
    if (kind == 6) {  // from the feature outwards
      u[i] = std::clamp(feature[i], lo, hi);
      v[i] = std::clamp(feature[i] + 2.0 * reach * (hi - lo) * direction[i], lo, hi);
    }
  }
}

}  // namespace ritstar::test_support
