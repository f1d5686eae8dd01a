#pragma once
// The planners of core's registry (core/planners/registry.hpp) by name, for the planner tests:
// they run each planner with its published defaults and link the planners' wing, not the app.
#include <memory>
#include <stdexcept>
#include <string>

#include "core/planners/registry.hpp"

namespace ritstar::test_support {

inline const PlannerEntry& planner_entry(const std::string& name) {
  const PlannerEntry* entry = find_core_planner(name);
  if (entry == nullptr) throw std::invalid_argument("core has no planner named " + name);
  return *entry;
}

inline std::unique_ptr<Planner> make_planner(const PlannerEntry& entry, const PlannerSettings& settings) {
  return entry.make(settings, entry.name);
}

}  // namespace ritstar::test_support
