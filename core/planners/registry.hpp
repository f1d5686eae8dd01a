#pragma once
// The planners core builds, by name: each one's family (which settings it reads, family_uses),
// its default settings and its factory. RIT* and its ablations are settings of the one
// batch-informed planner (core/planners/batch_informed_trees.hpp), the baselines keep their
// papers' defaults (Sec. V-A). Settings as key = value text are core/planners/setting_keys.hpp; the
// app (experiments/app/planners.hpp) adds the OMPL bridge's planners to this list.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/planners/planner.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

// Validates the settings (PlannerSettings::validate for the planner's family, and what the
// planner cannot honour, e.g. CARM for a baseline) and builds the planner; throws InputError.
using PlannerFactory = std::unique_ptr<Planner> (*)(PlannerSettings settings, std::string name);

struct PlannerEntry {
  std::string name;
  std::string description;
  PlannerFamily family = PlannerFamily::kBatchInformed;
  PlannerSettings defaults;
  PlannerFactory make = nullptr;
};

// rit, bit, the ablations of Table V (rit_euclidean_sampling, rit_no_cascade, rit_no_carm),
// informed_rrt, ait, eit, apt, in this order.
const std::vector<PlannerEntry>& core_planners();

// The entry named `name`; null when core has no planner of that name.
const PlannerEntry* find_core_planner(std::string_view name) noexcept;

}  // namespace ritstar
