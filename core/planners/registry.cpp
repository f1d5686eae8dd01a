#include "core/planners/registry.hpp"

#include "core/planners/batch_informed_trees.hpp"
#include "core/planners/informed_rrt_star.hpp"
#include "core/planners/informed_trees/informed_trees.hpp"

namespace ritstar {

const std::vector<PlannerEntry>& core_planners() {
  static const std::vector<PlannerEntry> entries = [] {
    constexpr PlannerFamily kBatch = PlannerFamily::kBatchInformed;
    std::vector<PlannerEntry> list;
    list.push_back({"rit", "RIT*: Riemannian informed trees with cascade and CARM (Algorithms 1-2)", kBatch,
                    PlannerSettings{}, make_batch_informed_trees});
    // BIT* (Gammell et al. 2020) on the shared engine: Euclidean informed set, neighbours and
    // heuristics, each scaled by sqrt(lambda_min) so they stay admissible when G has eigenvalues
    // below 1; BIT*'s radius with OMPL's default rewire factor 1.1; no CARM; the same metric,
    // GL-n edge cost and cascade as RIT* (Sec. V-A).
    PlannerSettings bit_star;
    bit_star.bit.riemannian_sampling = false;
    bit_star.bit.riemannian_neighbours = false;
    bit_star.bit.riemannian_heuristic = false;
    bit_star.radius_factor = 1.1;
    bit_star.carm.enabled = false;
    list.push_back({"bit", "BIT*: batch informed trees (Gammell et al. 2020), Euclidean geometry scaled by sqrt(lambda_min)",
                    kBatch, bit_star, make_batch_informed_trees});
    // The ablation variants of Table V: the same planner with one setting changed.
    PlannerSettings euclidean_sampling;
    euclidean_sampling.bit.riemannian_sampling = false;
    list.push_back({"rit_euclidean_sampling", "RIT* w/o Riemannian sampling (Table V): riemannian_sampling=false",
                    kBatch, euclidean_sampling, make_batch_informed_trees});
    PlannerSettings no_cascade;
    no_cascade.cascade = false;
    list.push_back({"rit_no_cascade", "RIT* w/o cascading (Table V): cascade=false", kBatch, no_cascade,
                    make_batch_informed_trees});
    PlannerSettings no_carm;
    no_carm.carm.enabled = false;
    list.push_back({"rit_no_carm", "RIT* w/o CARM, the base (oracle) metric only (Table V): carm.enabled=false", kBatch,
                    no_carm, make_batch_informed_trees});
    // Informed RRT* (Gammell et al. 2014/2018) with OMPL InformedRRTstar's defaults (the rrt.*
    // settings); Euclidean informed set and heuristics scaled by sqrt(lambda_min); no CARM.
    PlannerSettings rrt;
    rrt.carm.enabled = false;
    list.push_back({"informed_rrt",
                    "Informed RRT* (Gammell et al. 2014/2018), OMPL defaults, Euclidean geometry scaled by sqrt(lambda_min)",
                    PlannerFamily::kInformedRrt, rrt, make_informed_rrt_star});
    // AIT* and EIT* (Strub & Gammell, IJRR 2022) with OMPL's defaults: Euclidean heuristic,
    // informed set and neighbours scaled by sqrt(lambda_min), the shared cascade and GL-n cost,
    // no CARM (Sec. V-A).
    PlannerSettings ait;
    ait.carm.enabled = false;
    list.push_back({"ait", "AIT*: adaptively informed trees (Strub & Gammell 2022), LPA* reverse search with repair",
                    PlannerFamily::kAit, ait, make_ait_star});
    PlannerSettings eit;
    eit.carm.enabled = false;
    list.push_back({"eit", "EIT*: effort informed trees (Strub & Gammell 2022), sparse checks and effort ordering",
                    PlannerFamily::kEit, eit, make_eit_star});
    // APT* (Zhang et al., RA-L 2025) extends FDIT*/EIT*: EIT*'s search with its defaults (the
    // r-disc RGG with eta = 1.001, which the elliptical r-nearest neighbours deform), plus the
    // adaptive batch size and the Coulomb-deformed neighbourhoods (core/planners/informed_trees/apt_star.cpp); no CARM.
    PlannerSettings apt;
    apt.carm.enabled = false;
    apt.eit.use_k_nearest = false;
    list.push_back({"apt", "APT*: adaptively prolated trees (Zhang et al. 2025), EIT* with adaptive batches and "
                    "Coulomb-deformed elliptical neighbours", PlannerFamily::kApt, apt, make_apt_star});
    return list;
  }();
  return entries;
}

const PlannerEntry* find_core_planner(std::string_view name) noexcept {
  for (const auto& entry : core_planners())
    if (entry.name == name) return &entry;
  return nullptr;
}

}  // namespace ritstar
