#pragma once
// The asymmetric bidirectional informed-tree planners on the shared engine
// (core/planners/informed_trees/bidirectional_graph.hpp):
// - AIT*, Adaptively Informed Trees (Strub & Gammell, ICRA 2020; IJRR 2022): a lazy reverse
//   search (LPA*, edge costs given by the admissible heuristic, no collision checks) computes
//   cost-to-go estimates from the goal that order the forward search, which evaluates edges for
//   real; every invalid edge it finds in the reverse tree is repaired in the reverse search.
// - EIT*, Effort Informed Trees (Strub & Gammell, IJRR 2022): the reverse search checks its
//   edges sparsely (more at each restart), estimates the effort-to-go (collision checks) besides
//   the cost-to-go, and is restarted when the forward search finds one of its edges invalid; the
//   forward search is ordered by effort until the first solution, then by cost.
// - APT*, Adaptively Prolated Trees (Zhang et al., RA-L 2025): EIT* with a batch size that
//   follows the informed set's volume and r-disc neighbourhoods deformed into prolate ellipsoids
//   by the virtual Coulomb forces of valid and invalid samples (core/planners/informed_trees/apt_star.hpp).
// Each throws InputError for settings it cannot use.
#include <memory>
#include <string>

#include "core/planners/planner.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

std::unique_ptr<Planner> make_ait_star(PlannerSettings settings, std::string name);
std::unique_ptr<Planner> make_eit_star(PlannerSettings settings, std::string name);
std::unique_ptr<Planner> make_apt_star(PlannerSettings settings, std::string name);

}  // namespace ritstar
