#pragma once
// Results as OMPL benchmark logs (../shared/reference/ompl-benchmark-log.md), so OMPL's
// ompl_benchmark_statistics and Planner Arena can read them beside OMPL's own planners. One log
// per environment (an OMPL "experiment" is one problem); the Riemannian cost is a run property and
// the best cost a progress property.
#include <iosfwd>
#include <string>
#include <vector>

namespace ritstar {

// Writes DIR/ompl/<env>.log for every environment of a results directory; returns their paths.
std::vector<std::string> write_ompl_logs(const std::string& dir, std::ostream& log);

}  // namespace ritstar
