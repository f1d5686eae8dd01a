#pragma once
// Planner settings: plain aggregates with in-class defaults (the paper's, Sec. V-A). The shared
// part drives every planner (budget, edge cost, cascade, CARM, collision, reporting); each
// baseline's own parameters sit in its own aggregate. Every field is written into every result
// (experiments/app/planners.cpp translates them to key = value).
#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/evaluation/path_cost.hpp"
#include "core/model/validity.hpp"

namespace ritstar {

class SnapshotRecorder;

// Informed RRT* (Gammell et al. 2014/2018), fields owned by core/planners/informed_rrt_star.cpp. The
// defaults are OMPL's InformedRRTstar (its constructor's switches over RRTstar's member defaults).
struct InformedRrtSettings {
  double goal_bias = 0.05;  // RRTstar goalBias_ (OMPL), the probability of steering to the goal
  // Maximum extension; <= 0: 0.2 x the maximum extent (the box diagonal), OMPL's
  // SelfConfig::configurePlannerRange with MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION = 0.2.
  double range = 0.0;
  double rewire_factor = 1.1;  // RRTstar rewireFactor_: k = s k*_RRT or r = s r*_RRT
  bool k_nearest = true;       // RRTstar useKNearest_: k-nearest rewiring instead of the r-disc
  // RRTstar delayCC_: parents are tried cheapest first, so collision checks stop at the first
  // valid candidate; false tries the neighbours in distance order.
  bool delay_collision_checking = true;
  bool informed_sampling = true;  // InformedRRTstar: direct sampling of the informed set
  bool tree_pruning = true;       // InformedRRTstar: prune the tree by the informed set
  double prune_threshold = 0.05;  // RRTstar pruneThreshold_: prune after a >= 5% improvement
  bool pruned_measure = true;     // InformedRRTstar: the r-disc radius uses the informed measure
  bool new_state_rejection = false;      // InformedRRTstar disables it
  bool admissible_cost_to_come = true;   // InformedRRTstar: prune by g_hat + h_hat, not g + h_hat
  int sampling_attempts = 100;           // RRTstar numSampleAttempts_ per informed draw
};
// AIT* (Strub & Gammell 2022), fields owned by core/planners/informed_trees/ait_star.cpp. Defaults are OMPL's AITstar
// (AITstar.h, aitstar/ImplicitGraph.h); the batch size is the shared batch_size (B = 100).
struct AitSettings {
  bool use_k_nearest = true;          // ImplicitGraph useKNearest_: k = ceil(f (e + e/d) log n)
  double rewire_factor = 1.0;         // ImplicitGraph rewireFactor_ (f of k or of the r-disc)
  bool use_graph_pruning = true;      // AITstar isPruningEnabled_
  bool repair_reverse_search = true;  // AITstar repairReverseSearch_: LPA* repair on invalid edges
};
// EIT* (Strub & Gammell 2022), fields owned by core/planners/informed_trees/eit_star.cpp. Defaults are OMPL's EITstar
// (EITstar.h, eitstar/RandomGeometricGraph.h); the batch size is the shared batch_size (B = 100).
struct EitSettings {
  bool use_k_nearest = true;       // RandomGeometricGraph useKNearest_
  double rewire_factor = 1.001;    // RandomGeometricGraph radiusFactor_ (eta of the paper)
  bool use_graph_pruning = true;   // RandomGeometricGraph isPruningEnabled_
  int initial_sparse_checks = 1;   // EITstar initialNumSparseCollisionChecks_ (level 0)
};
// APT* (Zhang et al., RA-L 2025), fields owned by core/planners/informed_trees/apt_star.cpp. Defaults are the authors'
// (OMPL-based APTstar: APTstar.h, aptstar/TotalForce.h, aptstar/AdaptiveBatchSize.cpp); the
// largest batch is the shared batch_size (B = 100). APT* extends EIT*, whose settings (eit.*,
// with the r-disc RGG and eta = 1.001) it uses for everything else.
struct AptSettings {
  // Adaptive batch-sizing module: m in [min_batch_size, batch_size] from the informed set's
  // hypervolume (the LOG decay with a sigmoid-smoothed ratio, the authors' default).
  bool adaptive_batch_size = true;      // APTstar useAdaptiveBatchSize_
  int min_batch_size = 1;               // APTstar minSamples_
  double batch_sigmoid_steepness = 10;  // AdaptiveBatchSize: s(rho) = 1 / (1 + exp(-10 (rho - 0.5)))
  // Elliptical r-nearest-neighbour module: the r-ball stretched to a semi-major axis r (1 + q)
  // along the unit goal direction plus the unit Coulomb force of valid (+) and invalid (-) samples.
  bool elliptical_neighbours = true;
  double max_charge = 1.9;       // TotalForce maxCharges_
  double min_charge = 0.1;       // TotalForce minCharges_
  double charge_steepness = 6.0;  // TotalForce tanh decay, tanh(6 (m~ - 0.5))
  int force_passes = 3;          // RandomGeometricGraph: one force update plus at most two more
};

struct PlannerSettings {
  // Algorithm 1 and Sec. V-A.
  int batch_size = 100;         // B: valid samples per batch
  int max_batches = 200;        // T
  double time_limit_s = 200.0;  // per-run timeout
  // Sec. IV-A: sample the whitened (Riemannian) informed set; false samples the Euclidean
  // informed set scaled by sqrt(lambda_min) (the "w/o Riemannian sampling" ablation).
  bool riemannian_sampling = true;
  int mean_metric_points = 10;  // N_seg, points on the start-goal segment averaged into G_bar
  // Sec. IV-B: neighbours in whitened coordinates with the radius of eq. (8); false: Euclidean
  // coordinates scaled by sqrt(lambda_min), with the Euclidean informed measure.
  bool riemannian_neighbours = true;
  double radius_factor = 1.0;  // multiplies eq. (8)
  // Remark 1: exact sqrt(D^T G D) for a constant base metric, sqrt(lambda_min)||D|| otherwise;
  // false: always sqrt(lambda_min)||D||.
  bool riemannian_heuristic = true;
  // Sec. IV-C.
  bool cascade = true;        // false: every edge straight to L3 (the "w/o cascading" ablation)
  // eta_e of the L1/L2 thresholds (core/evaluation/metric_cache.hpp explains the choice); paths and costs
  // are the same either way, the edge counters and times are not.
  CascadeDeflation cascade_deflation = CascadeDeflation::kDirectional;
  int quadrature_nodes = 10;  // n of GL-n
  int cache_resolution = 32;  // res, grid points per axis of the metric cache
  // Sec. IV-E.
  CarmSettings carm;
  // Table III.
  MotionCheckSettings motion;
  // Reported costs (a posteriori, base metric).
  PathCostSettings report;
  // Threads inside one run (0: all cores). RIT*/BIT* prepare the edges the queue will process
  // next in parallel and decide them one at a time in queue order, and CARM updates split their
  // sums by index, so every result is the same at any value. Campaigns parallelise over trials
  // instead, hence the default of 1.
  int threads = 1;
  // Queued edges RIT*/BIT* prepare together: their cascade runs through the SIMD kernels a
  // batch at a time and their motions are checked in Embree packets, split over the threads,
  // then they are decided one by one in queue order. 0: automatic, one edge at a time at one
  // thread and 8 per thread above (at one thread the look-ahead's speculative work outweighs
  // what the kernels save: BM_EdgeBatch in bench/README.md). Results are identical at any value.
  int edge_batch = 0;
  // Each baseline's own parameters, with its paper's published defaults.
  InformedRrtSettings rrt;
  AitSettings ait;
  EitSettings eit;
  AptSettings apt;
  // Not a setting of the algorithm and never written to results: when set (`ritstar plan
  // --snapshots N`), BIT*/RIT* hand this recorder their tree, informed set and CARM field at the
  // end of each batch (core/search/snapshot_recorder.hpp). Borrowed; null records nothing.
  SnapshotRecorder* snapshots = nullptr;
};

// Throws InputError naming the setting when a value cannot work (B = 0, sigma <= 0, ...).
void validate_settings(const PlannerSettings& settings);

}  // namespace ritstar
