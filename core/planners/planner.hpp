#pragma once
// What every planner offers the runner.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "core/planners/settings.hpp"
#include "core/model/problem.hpp"
#include "core/model/result.hpp"

namespace ritstar {

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Plans once. The planner owns its workspace for the run; `problem` is only read. Throws
  // InputError for settings that cannot work with this problem.
  virtual PlanResult solve(const Problem& problem, std::uint64_t seed,
                           const ImprovementCallback& on_improvement = {}) = 0;
};

// One run of a planner: its workspace lives for this call only (the Data of a Model/Data split).
using SolveFunction = PlanResult (*)(const Problem& problem, const PlannerSettings& settings, std::uint64_t seed,
                                     const ImprovementCallback& on_improvement);

// A Planner that holds a name and validated settings and runs `solve` on them, so each planner is
// a factory function over its own private search class instead of a public class of its own.
std::unique_ptr<Planner> make_function_planner(std::string name, PlannerSettings settings, SolveFunction solve);

// make_function_planner over a search class constructed as Search(problem, settings, seed,
// on_improvement) and run once with run().
template <class Search>
std::unique_ptr<Planner> make_search_planner(std::string name, PlannerSettings settings) {
  return make_function_planner(std::move(name), std::move(settings),
                               [](const Problem& problem, const PlannerSettings& s, std::uint64_t seed,
                                  const ImprovementCallback& on_improvement) {
                                 Search search(problem, s, seed, on_improvement);
                                 return search.run();
                               });
}

}  // namespace ritstar
