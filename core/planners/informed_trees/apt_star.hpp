#pragma once
// APT*, Adaptively Prolated Trees (Zhang et al., RA-L 2025, arXiv 2508.19790). APT* extends
// FDIT*/EIT*: it is EIT*'s asymmetric bidirectional search (core/planners/informed_trees/eit_star.cpp) on a graph whose
// extension (core/planners/informed_trees/bidirectional_graph.hpp, RggExtension) adds the paper's two modules: an
// adaptive batch size that follows the hypervolume of the informed set, and elliptical
// r-nearest neighbours, whose r-ball is stretched into a prolate ellipsoid along the virtual
// Coulomb force that valid (attractive) and invalid (repulsive) samples exert on the state, with
// a charge that follows the batch size. Everything else -- the searches, sparse collision
// checking, pruning, edge evaluation (the cascade of Sec. V-A), solution tracking -- is EIT*'s,
// with its Euclidean geometry scaled by sqrt(lambda_min). The planner itself is make_apt_star
// (core/planners/informed_trees/informed_trees.hpp); this header exposes the modules for tests.
#include <cstdint>
#include <memory>

#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "core/planners/settings.hpp"

namespace ritstar {

// The adaptive batch size of APT*'s batch-sizing module: with rho = V(c_best) / V(c_first), the
// informed set's hypervolume relative to the one at the first solution,
//   m = m_min + (m_max - m_min) log(1 + lambda s(rho)) / log(1 + lambda),
//   s(rho) = 1 / (1 + exp(-k (rho - 1/2))),  lambda = (m_min + m_max) / d,
// truncated to an integer and clamped to [m_min, m_max] (the authors' LOG decay, their default).
int apt_batch_size(double volume_ratio, int min_batch, int max_batch, int dim, double sigmoid_steepness) noexcept;

// The charge of the samples for a batch of m samples: a tanh decay from q_max (small batches, a
// small informed set late in the search) to q_min (full batches),
//   q = q_max - (q_max - q_min) (1 + tanh(k (m~ - 1/2))) / 2,  m~ = (m - m_min) / (m_max - m_min).
double apt_charge(int batch, int min_batch, int max_batch, double max_charge, double min_charge,
                  double steepness) noexcept;

// Whether x lies in the prolate ellipsoid centred at `centre` with unit major axis `axis`,
// semi-major axis a and all other semi-axes r: t^2 / a^2 + (|x - c|^2 - t^2) / r^2 <= 1 with
// t = (x - c) . axis.
bool in_prolate_neighbourhood(const double* centre, const double* x, const double* axis, double r, double a,
                              int d) noexcept;

// Adds the Coulomb force of a unit charge at `source` on a unit charge at `at` to `force`:
// sign (source - at) / |source - at|^3 (sign +1 attracts, -1 repels); coincident points add nothing.
void add_coulomb_force(const double* at, const double* source, double sign, double* force, int d) noexcept;

// The two APT* modules as an extension of EIT*'s graph, one per run (exposed for tests).
std::unique_ptr<RggExtension> make_apt_extension(const Problem& problem, const PlannerSettings& settings);

}  // namespace ritstar
