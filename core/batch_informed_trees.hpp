#pragma once
// The batch-informed search of BIT* (Gammell et al. 2020) with the Riemannian replacements of
// RIT* (Algorithm 1): one skeleton, whose policies -- informed-set geometry, neighbour metric and
// radius, heuristic, cascade, CARM -- are settings. RIT* and its ablations are settings of this
// one planner, not copies of it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/neighbours.hpp"
#include "core/planner.hpp"
#include "core/planner_settings.hpp"
#include "core/sampler.hpp"

namespace ritstar {

class BatchInformedTrees final : public Planner {
 public:
  BatchInformedTrees(PlannerSettings settings, std::string name);
  std::string name() const override { return name_; }
  PlanResult solve(const Problem& problem, std::uint64_t seed,
                   const ImprovementCallback& on_improvement = {}) override;
  const PlannerSettings& settings() const noexcept { return settings_; }

 private:
  PlannerSettings settings_;
  std::string name_;
};

}  // namespace ritstar
