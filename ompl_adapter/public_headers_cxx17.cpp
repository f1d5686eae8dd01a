// Compiled as C++17 (ompl_adapter/CMakeLists.txt): the public headers of the installed package,
// the ones an OMPL or MoveIt user includes, must not need C++20.
#include "core/model/metric_fields.hpp"
#include "core/planners/settings.hpp"
#include "ompl_adapter/riemannian_objective.hpp"
#include "ompl_adapter/rit_star.hpp"
