#pragma once
// The settings as key = value text: one key per field of the aggregates of PlannerSettings
// (settings.hpp). Settings stay plain aggregates; this table only translates them, for the command
// line (`--set`, scene files, campaigns), for the results files, where every setting of every run
// is written, and for OMPL's planner parameters (ompl_adapter/rit_star.hpp: ParamSet, which OMPL's
// Benchmark and MoveIt's planner configurations set by name). Each key sets one field of one
// aggregate, and a key applies to a planner when the planner's family reads that aggregate
// (family_uses).
#include <string>
#include <vector>

#include "core/model/key_value.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

struct SettingDescription {
  std::string key;
  std::string description;
  // OMPL's ParamSet range suggestion: "0,1" for a boolean, "a,b,c" for a choice of names, empty
  // for numbers and integers (whose valid ranges each aggregate's validate() checks).
  std::string range_suggestion;
};
// The settings that apply to a planner family (the fields of the aggregates it reads), in the
// table's order.
std::vector<SettingDescription> setting_descriptions(PlannerFamily family);

// Applies one key = value; throws InputError("--set key", ...) for an unknown key or bad value.
// A known key that does not apply to the family is accepted and has no effect (one --set list
// serves a campaign over several planners); the command line refuses a key that applies to none
// of a run's planners (experiments/app/planners.hpp, check_settings_apply).
void apply_setting(PlannerSettings& settings, const std::string& key, const std::string& value);
// Whether `key` applies to the family (its aggregate is one the family reads, and the family does
// not fix it); throws InputError("--set key", ...) for an unknown key.
bool setting_applies(const std::string& key, PlannerFamily family);
// The value of one key as text, in the form settings_to_key_values writes it; throws
// InputError("--set key", ...) for an unknown key.
std::string setting_value(const PlannerSettings& settings, const std::string& key);
// Every setting that applies to the family as key = value, in the table's order.
KeyValues settings_to_key_values(const PlannerSettings& settings, PlannerFamily family);

}  // namespace ritstar
