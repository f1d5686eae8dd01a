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

#include "core/search/neighbours.hpp"
#include "core/planners/planner.hpp"
#include "core/planners/settings.hpp"
#include "core/search/sampler.hpp"

namespace ritstar {

// RIT*/BIT* with these settings (validated here: throws InputError naming a setting that cannot
// work).
std::unique_ptr<Planner> make_batch_informed_trees(PlannerSettings settings, std::string name);

}  // namespace ritstar
