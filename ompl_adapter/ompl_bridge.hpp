#pragma once
// OMPL's own planners on our problems, for validation (experiments/README.md, "Validation against
// OMPL"): OMPL 1.5.2's BIT*, ABIT*, AIT* and Informed RRT* search our space with our validity
// checker, our motion check and our objective -- the GL-n edge cost of eq. (9) under the base
// metric, with the sqrt(lambda_min)-scaled Euclidean heuristic of Remark 1 -- so that our planners
// and OMPL's are timed in one run on the same seeds.
//
// This header is free of OMPL, so that the app includes it in every build. ompl_adapter/ is the
// project's only wing that includes OMPL (this bridge, and RIT* as an OMPL planner in rit_star.hpp)
// and is built only when CMake's RITSTAR_WITH_OMPL is on, which also defines RITSTAR_HAVE_OMPL.
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/planners/planner.hpp"
#include "core/planners/registry.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

// The planner names, known in every build so that a build without OMPL can say why they are
// missing instead of calling them unknown.
inline constexpr std::array<std::string_view, 4> kOmplPlannerNames = {"ompl_bit", "ompl_abit", "ompl_ait",
                                                                       "ompl_informed_rrt"};
inline bool is_ompl_planner_name(std::string_view name) noexcept {
  for (const auto known : kOmplPlannerNames)
    if (known == name) return true;
  return false;
}
// The InputError problem text for an ompl_* name in a build without OMPL.
inline constexpr std::string_view kOmplUnavailable =
    "not available in this build: install libompl-dev (scripts/install-deps.sh) and reconfigure with "
    "-DRITSTAR_WITH_OMPL=ON";

#ifdef RITSTAR_HAVE_OMPL
// One entry per name of kOmplPlannerNames, in that order, of family kOmpl: they read the common
// settings only (CommonSettings; family_uses), with OMPL's published defaults where those
// settings carry them.
const std::vector<PlannerEntry>& ompl_planners();

// A PlannerFactory: throws InputError for an unknown name or for settings the bridge cannot
// honour (CARM, cascade).
std::unique_ptr<Planner> make_ompl_planner(PlannerSettings settings, std::string name);
#endif

}  // namespace ritstar
