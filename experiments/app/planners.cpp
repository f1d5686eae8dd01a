#include "experiments/app/planners.hpp"

#include <vector>

#include "core/model/error.hpp"
#include "ompl_adapter/ompl_bridge.hpp"

namespace ritstar {

const std::vector<PlannerSpec>& planner_specs() {
  static const std::vector<PlannerSpec> specs = [] {
    std::vector<PlannerSpec> list = core_planners();
#ifdef RITSTAR_HAVE_OMPL
    // OMPL's own planners on our checker and objective, for validation (ompl_adapter/ompl_bridge.hpp).
    const auto& ompl = ompl_planners();
    list.insert(list.end(), ompl.begin(), ompl.end());
#endif
    return list;
  }();
  return specs;
}

const PlannerSpec& find_planner(const std::string& name) {
  for (const auto& spec : planner_specs())
    if (spec.name == name) return spec;
  // Registered only in builds with OMPL; elsewhere say why rather than "unknown".
  if (is_ompl_planner_name(name)) throw InputError("--planner " + name, std::string(kOmplUnavailable));
  std::string known;
  for (const auto& spec : planner_specs()) known += (known.empty() ? "" : ", ") + spec.name;
  throw InputError("--planner " + name, "unknown planner (known: " + known + ")");
}

KeyValues parse_assignments(const std::vector<std::string>& items) {
  KeyValues out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + item, "expected key=value");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

KeyValues metric_overrides(const KeyValues& overrides) {
  KeyValues out;
  for (const auto& kv : overrides)
    if (kv.first.rfind("metric.", 0) == 0) out.push_back(kv);
  return out;
}

void check_settings_apply(const KeyValues& overrides, const std::vector<const PlannerSpec*>& planners) {
  for (const auto& [key, value] : overrides) {
    if (key.rfind("metric.", 0) == 0) continue;
    bool used = false;
    for (const PlannerSpec* p : planners) used = used || setting_applies(key, p->family);
    if (used) continue;
    std::string run, readers;
    for (const PlannerSpec* p : planners) run += (run.empty() ? "" : ", ") + p->name;
    for (const PlannerSpec& p : planner_specs())
      if (setting_applies(key, p.family)) readers += (readers.empty() ? "" : ", ") + p.name;
    throw InputError("--set " + key, "applies to none of the planners of this run (" + run + ")" +
                                         (readers.empty() ? std::string() : "; it is a setting of " + readers));
  }
}

PlannerSettings resolve_settings(const PlannerSpec& planner, const Environment& env, const KeyValues& overrides) {
  PlannerSettings settings = planner.defaults;
  for (std::size_t i = 0; i < env.planner_settings.size(); ++i) {
    const auto& [k, v] = env.planner_settings[i];
    try {
      apply_setting(settings, k, v);
    } catch (const InputError& e) {
      // The key's place in the scene file (with its line), not the --set the table names.
      throw InputError(
          i < env.planner_setting_places.size() ? env.planner_setting_places[i] : env.file + ": planner." + k,
          e.problem());
    }
  }
  for (const auto& [k, v] : overrides) {
    if (k.rfind("metric.", 0) == 0) continue;
    apply_setting(settings, k, v);
  }
  // Every part, not only the family's: a value given for a setting this planner does not read
  // is still checked (`--planner ait --set threads=-1` is refused, not ignored).
  settings.validate_every_part();
  settings.validate(planner.family);
  return settings;
}

std::unique_ptr<Planner> make_planner(const PlannerSpec& planner, const PlannerSettings& settings) {
  return planner.make(settings, planner.name);
}

}  // namespace ritstar
