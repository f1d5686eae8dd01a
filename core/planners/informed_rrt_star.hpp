#pragma once
// Informed RRT* (Gammell, Srinivasa, Barfoot, IROS 2014; T-RO 2018) on the shared engine: RRT*
// (Karaman & Frazzoli 2011) that, once a solution exists, draws its samples directly from the
// Euclidean informed set (a prolate hyperspheroid) and prunes the tree by it. As a baseline of
// the paper (Sec. V-A) it keeps its Euclidean informed set and neighbourhoods, scaled by
// sqrt(lambda_min) so that they stay admissible under G, and evaluates every edge with the shared
// cascade and the GL-n cost of eq. (9). One iteration per sample; T batches of B samples are
// T * B iterations.
#include <memory>
#include <string>

#include "core/planners/planner.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

// Throws InputError for settings that cannot work (shared ones and the rrt.* fields).
std::unique_ptr<Planner> make_informed_rrt_star(PlannerSettings settings, std::string name);

}  // namespace ritstar
