#pragma once
// The planners the command line knows, their settings as key = value text, and the factory.
// Settings stay plain aggregates in core/ (core/planners/settings.hpp); this table only translates
// them for the command line and for the results files, where every setting of every run is
// written. Each key sets one field of one aggregate, and a key applies to a planner when the
// planner's family reads that aggregate (family_uses).
#include <memory>
#include <string>
#include <vector>

#include "core/planners/registry.hpp"
#include "experiments/scenes/environment.hpp"
#include "experiments/scenes/key_value.hpp"

namespace ritstar {

// A planner the command line knows: core's registry entries (core/planners/registry.hpp) and, in
// builds with OMPL, the OMPL bridge's ompl_* planners (family kOmpl).
using PlannerSpec = PlannerEntry;

const std::vector<PlannerSpec>& planner_specs();
// Throws InputError("--planner", ...) for an unknown name.
const PlannerSpec& find_planner(const std::string& name);

struct SettingDescription {
  std::string key;
  std::string description;
};
// The settings that apply to a planner family (the fields of the aggregates it reads), in the
// table's order.
std::vector<SettingDescription> setting_descriptions(PlannerFamily family);

// Applies one key = value; throws InputError("--set key", ...) for an unknown key or bad value.
// A known key that does not apply to the family is accepted and has no effect (one --set list
// serves a campaign over several planners).
void apply_setting(PlannerSettings& settings, const std::string& key, const std::string& value);
// Every setting that applies to the family as key = value, in the table's order.
KeyValues settings_to_key_values(const PlannerSettings& settings, PlannerFamily family);

// Splits "key=value" strings; throws InputError("--set", ...) when there is no '='.
KeyValues parse_assignments(const std::vector<std::string>& items);

// The settings of `planner` on `env`: the planner's defaults, then the environment file's
// planner defaults, then the overrides (each "key=value"; metric.* keys are the environment's
// and skipped here). Validated.
PlannerSettings resolve_settings(const PlannerSpec& planner, const Environment& env, const KeyValues& overrides);

std::unique_ptr<Planner> make_planner(const PlannerSpec& planner, const PlannerSettings& settings);

// The metric.* entries of overrides (environment settings).
KeyValues metric_overrides(const KeyValues& overrides);

}  // namespace ritstar
