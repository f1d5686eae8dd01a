#pragma once
// The planners the command line knows, the resolution of their settings from key = value text
// (the key table itself is core/planners/setting_keys.hpp, which OMPL's planner parameters share),
// and the factory.
#include <memory>
#include <string>
#include <vector>

#include "core/planners/registry.hpp"
#include "core/planners/setting_keys.hpp"
#include "experiments/scenes/environment.hpp"
#include "core/model/key_value.hpp"

namespace ritstar {

// A planner the command line knows: core's registry entries (core/planners/registry.hpp) and, in
// builds with OMPL, the OMPL bridge's ompl_* planners (family kOmpl).
using PlannerSpec = PlannerEntry;

const std::vector<PlannerSpec>& planner_specs();
// Throws InputError("--planner", ...) for an unknown name.
const PlannerSpec& find_planner(const std::string& name);

// Splits "key=value" strings; throws InputError("--set", ...) when there is no '='.
KeyValues parse_assignments(const std::vector<std::string>& items);

// Refuses a key of `overrides` (metric.* aside, the environment's) that applies to none of
// `planners`: a value that would change nothing is a mistake, such as a key of another planner
// family (`--planner eit --set apt.on_demand_neighbours=true`). InputError("--set key", ...)
// names the planners it would apply to. Unknown keys are refused as apply_setting refuses them.
void check_settings_apply(const KeyValues& overrides, const std::vector<const PlannerSpec*>& planners);

// The settings of `planner` on `env`: the planner's defaults, then the environment file's
// planner defaults, then the overrides (each "key=value"; metric.* keys are the environment's
// and skipped here). Validated.
PlannerSettings resolve_settings(const PlannerSpec& planner, const Environment& env, const KeyValues& overrides);

std::unique_ptr<Planner> make_planner(const PlannerSpec& planner, const PlannerSettings& settings);

// The metric.* entries of overrides (environment settings).
KeyValues metric_overrides(const KeyValues& overrides);

}  // namespace ritstar
