#pragma once
// Planner settings: plain aggregates with in-class defaults (the paper's, Sec. V-A). CommonSettings
// drives every planner (budget, edge cost, cascade, CARM, collision, reporting); each planner
// family's own parameters sit in its own aggregate, and PlannerSettings is the common settings plus
// every family's aggregate, so that one value configures any planner (a campaign over several
// planners shares one list of settings). Each aggregate's validate() throws InputError naming the
// setting (its key in core/planners/setting_keys.cpp, which translates them to key = value for the
// command line, the results files and OMPL's planner parameters).
#include <functional>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/evaluation/path_cost.hpp"
#include "core/model/run_clock.hpp"
#include "core/model/validity.hpp"
#include "core/search/path_refinement.hpp"

namespace ritstar {

class SnapshotRecorder;

// A planner family: the planners built by one implementation. kOmpl are the OMPL bridge's
// planners (ompl_adapter/ompl_bridge.hpp), registered by the app, not by core.
enum class PlannerFamily { kBatchInformed, kInformedRrt, kAit, kEit, kApt, kOmpl };

// Whether a planner certifies a path before it reports it (issue 14): every edge of the path
// passes the certified motion check (CollisionMode::kCertified) first, and an edge that fails
// is removed from the planner's graph as an edge found in collision is. kAuto: on exactly when
// the planner's own check is discrete (collision.mode = discrete, the manipulators' Table III
// check), which can pass an edge that clips an obstacle between two checked states; the other
// modes already test the whole motion.
enum class CertifySolutions { kAuto, kOn, kOff };

// The aggregates of PlannerSettings; each aggregate names its own as kPart.
enum class SettingsPart { kCommon, kBatchInformed, kInformedRrt, kAit, kEit, kApt };

// What Sec. V-A's budget of T batches of B samples counts (issue 17, "Equal budgets").
//  kBatches: T batches, the paper's reading and the behaviour before the setting. APT*'s
//    adaptive batches shrink towards min_batch_size once a solution exists, so it draws far
//    fewer samples than BIT* in T batches; Informed RRT* runs T * B iterations.
//  kSamples: T * B valid samples for every planner: the batch planners (RIT*/BIT*, AIT*, EIT*,
//    APT*) draw batches until that many valid samples are drawn, the last batch cut to what is
//    left; Informed RRT* iterates until that many valid new states joined its tree. Refined
//    waypoints handed back (refine) are not drawn samples and do not count. The time limit holds
//    either way. With batches that are always full (RIT*/BIT*/AIT*/EIT* on a space where B valid
//    samples are found) both rules run the same search.
enum class BudgetRule { kBatches, kSamples };

// The settings every planner reads (each one's metadata.yaml lists them all).
struct CommonSettings {
  static constexpr SettingsPart kPart = SettingsPart::kCommon;
  // Algorithm 1 and Sec. V-A.
  int batch_size = 100;         // B: valid samples per batch
  int max_batches = 200;        // T
  double time_limit_s = 200.0;  // per-run timeout
  BudgetRule budget = BudgetRule::kBatches;  // what T counts (BudgetRule)
  // What time_limit_s and the progress and solution times count (core/model/run_clock.hpp): wall
  // time (the paper's) or the run thread's CPU time, for benchmarks on a loaded machine; the
  // per-phase times (time_metric_s, ...) are converted to it (RunContext::finish). thread_cpu
  // needs threads = 1.
  ClockKind clock = ClockKind::kWall;
  // Multiplies eq. (8) (RIT*, BIT*), the RGG radius or k (AIT*, EIT*, APT*, with their rewire_factor)
  // and the rewiring constant s of Informed RRT* (with rrt.rewire_factor).
  double radius_factor = 1.0;
  // Sec. IV-C.
  bool cascade = true;        // false: every edge straight to L3 (the "w/o cascading" ablation)
  // eta_e of the L1/L2 thresholds (core/evaluation/metric_cache.hpp explains the choice); paths and costs
  // are the same either way, the edge counters and times are not.
  CascadeDeflation cascade_deflation = CascadeDeflation::kDirectional;
  // Certified lower bounds of the L3 cost in the cascade (issue 13, not in the paper): 0 the
  // paper's L1/L2 alone; 1 also the whole edge's integrand bound with L1 (free: it comes with
  // eta_e); k >= 2 also the bound over k pieces next (one diag(M(q)) per piece). Only caches
  // with directional deflation have these bounds (the manipulators' diag(M(q))); elsewhere the
  // setting changes nothing. Same paths and costs at every value (EdgeEvaluator::set_bound_segments).
  int cascade_bound_segments = 8;
  int quadrature_nodes = 10;  // n of GL-n
  int cache_resolution = 32;  // res, grid points per axis of the metric cache
  // The memory a run's settings may claim up front (core/planners/memory_budget.hpp), in MiB; 0:
  // half the physical memory. Settings whose allocations exceed it are refused before the run.
  int memory_limit_mb = 0;
  // Sec. IV-E.
  CarmSettings carm;
  // Table III.
  MotionCheckSettings motion;
  CertifySolutions certify_solutions = CertifySolutions::kAuto;
  // The run's last step, the re-check of the reported path under the certified check
  // (PlanResult::path_valid_exact), may run this many seconds past the time limit (or past the
  // run's end, if later); a re-check that cannot finish by then reports the path as unchecked
  // (PlanResult::path_checked) rather than valid. Not part of the planning budget: a run that
  // used all of it would otherwise never have its path checked.
  double path_check_grace_s = 1.0;
  // Whether certify_solutions is on for these settings (kAuto resolved).
  bool certifies_solutions() const noexcept {
    return certify_solutions == CertifySolutions::kOn ||
           (certify_solutions == CertifySolutions::kAuto && motion.mode == CollisionMode::kDiscrete);
  }
  // Reported costs (a posteriori, base metric).
  PathCostSettings report;
  // Path refinement of every new best solution inside the anytime loop (issue 12; not in the
  // paper, whose planners keep refine = none so the tables stay the paper's): core/search/
  // path_refinement.hpp, applied by SolutionTracker::offer_and_refine, timed in time_refine_s.
  RefineSettings refine;
  // The refined path's new waypoints go back to the search as samples (RunContext::
  // take_handed_back); false keeps refinement on the reported path only.
  bool refine_hand_back = true;
  // At most this many of a refined path's new waypoints are handed back, evenly spaced along it
  // (0: all): the optimiser's paths have hundreds, which would swamp a batch of B = 100.
  int refine_hand_back_max = 100;

  // Throws InputError naming the setting when a value cannot work (B = 0, sigma <= 0, ...).
  void validate() const;
};

// Which informed set RIT*/BIT* sample and which costs their search compares (issue 12).
//  kPaper: Sec. IV-A as written: the whitened hyperspheroid of G_bar at the internal c_best, and
//    (with CARM) G_bar, the tree's costs, the queue keys, the cascade thresholds and pruning all
//    under G_CARM = s G. Under a varying G or after a CARM update the set can exclude regions
//    that would improve the base cost, so the search can stall above the optimum.
//  kAdmissible: a sampled set that provably contains the Riemannian informed set of the base
//    metric G at the best base cost (core/search/admissible_set.hpp), and a search whose tree
//    costs, queue-entry tests, cascade thresholds and pruning are all those of G, so nothing that
//    could improve the base cost is discarded; CARM can only reorder the search: with
//    carm_order_weight > 0 it learns s from the collisions and orders the edge queue by
//    s-weighted keys (by default it does not, and the search is the one without CARM). For a
//    constant G without CARM both forms are the same search, bit for bit.
enum class InformedSetForm { kPaper, kAdmissible };

// The connection rule of a batch planner's graph (issue 13, "Neighbours in 14-D").
//  kRadius: the r-disc of eq. (8) (Sec. IV-B), the paper's and every RIT*/BIT*/APT* default.
//  kKNearest: the k-nearest form of the same rule, from the same random-geometric-graph bound as
//    BIT*'s k-nearest variant (Gammell et al.) and OMPL's BIT*, AIT* and EIT*:
//    k = ceil(f e (1 + 1/d) log n), n the live states of the batch. A query lists the k nearest
//    states in the neighbour search's coordinates, itself included (as OMPL's nearestK does),
//    by (distance, id). Eq. (8) puts about 100 states in RIT*'s ball in 14-D; k is about 30 there.
// Where each planner reads it: connection and k_factor (RIT*/BIT*, BatchInformedSettings),
// apt.connection (APT*); AIT* and EIT* keep OMPL's own switch, ait.use_k_nearest and
// eit.use_k_nearest, whose default is already the k-nearest graph.
enum class NeighbourConnection { kRadius, kKNearest };

// RIT* and BIT* (core/planners/batch_informed_trees.cpp): the Riemannian replacements of
// Sec. IV-A/B and Remark 1 (RIT*'s defaults; BIT* and the ablations switch them off) and the
// in-run parallelism.
struct BatchInformedSettings {
  static constexpr SettingsPart kPart = SettingsPart::kBatchInformed;
  // Sec. IV-A: sample the whitened (Riemannian) informed set; false samples the Euclidean
  // informed set scaled by sqrt(lambda_min) (the "w/o Riemannian sampling" ablation).
  bool riemannian_sampling = true;
  int mean_metric_points = 10;  // N_seg, points on the start-goal segment averaged into G_bar
  InformedSetForm informed_set = InformedSetForm::kPaper;
  // How much CARM's scale orders the admissible form's edge queue (issue 12; kAdmissible only,
  // the paper's form ignores it): an edge u -> x is keyed g(u) + (1 + w (s_bar - 1)) c_hat(u, x)
  // + h_hat(x), s_bar = (s(u) + s(x)) / 2 >= 1, while the bounds that discard entries stay G's
  // at any w (Search::expand), so w only reorders. w = 1 weights c_hat by s as G_CARM = s G does
  // in the paper's keys (Sec. IV-E): the paper-faithful order. w = 0 orders by G's keys alone;
  // then nothing reads s, so CARM's updates are skipped (its collision points are still
  // counted) and the search is rit_no_carm's. The default is 0 because no w > 0 paid for itself
  // on the 3-D scenes: at w = 1 and w = 0.2 the median cost after 50 to 300 batches was within
  // 0.5% of w = 0's, either way, while the order away from G's costs evaluated 26-90% more edges
  // and CARM's updates took 6-24% of the run (experiments/README.md, "Answer quality (issue 12)").
  double carm_order_weight = 0.0;
  // Sec. IV-B: neighbours in whitened coordinates with the radius of eq. (8); false: Euclidean
  // coordinates scaled by sqrt(lambda_min), with the Euclidean informed measure.
  bool riemannian_neighbours = true;
  // Sec. IV-B's connection rule (NeighbourConnection), in the same coordinates either way: RIT*'s
  // whitened ones (a k-nearest query ranks by the whitened distance ||W_nn (a - b)||, as the
  // r-disc compares it), BIT*'s sqrt(lambda_min)-scaled Euclidean ones (the same ranking as the
  // plain distance). k = ceil(k_factor radius_factor e (1 + 1/d) log n), n the live states (the
  // samples and vertices in the informed set after pruning, start and goal included: the n of
  // eq. (8) here and OMPL's BIT* count); radius_factor multiplies both forms' constant, as
  // ait/eit.rewire_factor x radius_factor does in AIT*'s and EIT*'s graph, and k_factor is the
  // k-nearest form's own (the role of OMPL BIT*'s rewireFactor; it does nothing under kRadius).
  // Batch by batch, BIT*'s V_old rule reads the k-nearest relation from the new samples' side
  // (Search::query_new_samples explains it).
  NeighbourConnection connection = NeighbourConnection::kRadius;
  double k_factor = 1.0;
  // Remark 1: exact sqrt(D^T G D) for a constant base metric, sqrt(lambda_min)||D|| otherwise;
  // false: always sqrt(lambda_min)||D||.
  bool riemannian_heuristic = true;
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
  // Descendant re-sorting after a rewiring, as OMPL's BIT* does (see Search::connect): the
  // rewired vertex's descendants are requeued with their lowered keys and expanded again (towards
  // what they query in this batch). A fix, on in every mode; false reproduces the search before
  // it (descendants keep stale keys).
  bool resort_descendants = true;

  // Throws InputError naming the setting that cannot work.
  void validate() const;
};

// Informed RRT* (Gammell et al. 2014/2018), fields owned by core/planners/informed_rrt_star.cpp. The
// defaults are OMPL's InformedRRTstar (its constructor's switches over RRTstar's member defaults).
struct InformedRrtSettings {
  static constexpr SettingsPart kPart = SettingsPart::kInformedRrt;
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

  // Throws InputError naming the rrt.* setting that cannot work.
  void validate() const;
};
// AIT* (Strub & Gammell 2022), fields owned by core/planners/informed_trees/ait_star.cpp. Defaults are OMPL's AITstar
// (AITstar.h, aitstar/ImplicitGraph.h); the batch size is the shared batch_size (B = 100).
struct AitSettings {
  static constexpr SettingsPart kPart = SettingsPart::kAit;
  bool use_k_nearest = true;          // ImplicitGraph useKNearest_: k = ceil(f (e + e/d) log n)
  double rewire_factor = 1.0;         // ImplicitGraph rewireFactor_ (f of k or of the r-disc)
  bool use_graph_pruning = true;      // AITstar isPruningEnabled_
  bool repair_reverse_search = true;  // AITstar repairReverseSearch_: LPA* repair on invalid edges

  // Throws InputError naming the ait.* setting that cannot work.
  void validate() const;
};
// EIT* (Strub & Gammell 2022), fields owned by core/planners/informed_trees/eit_star.cpp. Defaults are OMPL's EITstar
// (EITstar.h, eitstar/RandomGeometricGraph.h); the batch size is the shared batch_size (B = 100).
struct EitSettings {
  static constexpr SettingsPart kPart = SettingsPart::kEit;
  bool use_k_nearest = true;       // RandomGeometricGraph useKNearest_
  double rewire_factor = 1.001;    // RandomGeometricGraph radiusFactor_ (eta of the paper)
  bool use_graph_pruning = true;   // RandomGeometricGraph isPruningEnabled_
  int initial_sparse_checks = 1;   // EITstar initialNumSparseCollisionChecks_ (level 0)
  // The n of the RGG's k and r-disc radius. false (the default, the results so far): the sampled
  // states without start and goal, AIT*'s count (OMPL aitstar::ImplicitGraph subtracts them) used
  // for EIT* too; true: every state of the graph, start and goal included, as OMPL's EIT*
  // (eitstar::RandomGeometricGraph::addStates) and RIT*/BIT* count (bidirectional_graph.cpp).
  bool rgg_counts_start_and_goal = false;

  // Throws InputError naming the eit.* setting that cannot work.
  void validate() const;
};
// APT* (Zhang et al., RA-L 2025), fields owned by core/planners/informed_trees/apt_star.cpp. Defaults are the authors'
// (OMPL-based APTstar: APTstar.h, aptstar/TotalForce.h, aptstar/AdaptiveBatchSize.cpp); the
// largest batch is the shared batch_size (B = 100). APT* extends EIT*, whose settings (eit.*,
// with the r-disc RGG and eta = 1.001) it uses for everything else.
struct AptSettings {
  static constexpr SettingsPart kPart = SettingsPart::kApt;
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
  // false: every state's neighbourhood is selected each batch and the graph takes the symmetric
  // closure (the form the campaigns ran). true: a state's neighbourhood is selected when a
  // search first steps from it in a batch, and is its own selection only (OMPL EIT*'s
  // getNeighbors, cached per batch tag, which the authors' APT* builds on). Not results-identical:
  // the relation is no longer symmetric. Needs connection = radius (the k-nearest graph has no
  // extension to select with).
  bool on_demand_neighbours = false;
  // kRadius: EIT*'s r-disc RGG, the authors' (their neighbourhoods deform it). kKNearest: EIT*'s
  // k-nearest RGG (eit.use_k_nearest's graph: k = ceil(eit.rewire_factor radius_factor (e + e/d)
  // log n), n the samples without start and goal, OMPL's EIT* count), made symmetric by its
  // closure; the elliptical module stretches an r-ball, which that graph has not, so it must be
  // off (elliptical_neighbours = false), while the adaptive batches stay.
  NeighbourConnection connection = NeighbourConnection::kRadius;

  // Throws InputError naming the apt.* setting that cannot work; the adaptive batches lie in
  // [min_batch_size, max_batch_size], the shared batch_size.
  void validate(int max_batch_size) const;
};

// Whether the family's planners read that aggregate: every family reads the common settings and
// its own; APT* extends EIT* and reads EIT*'s too; the OMPL bridge reads the common settings
// only. The one rule for which settings apply to a planner (and are written into its results).
constexpr bool family_uses(PlannerFamily family, SettingsPart part) noexcept {
  switch (part) {
    case SettingsPart::kCommon:
      return true;
    case SettingsPart::kBatchInformed:
      return family == PlannerFamily::kBatchInformed;
    case SettingsPart::kInformedRrt:
      return family == PlannerFamily::kInformedRrt;
    case SettingsPart::kAit:
      return family == PlannerFamily::kAit;
    case SettingsPart::kEit:
      return family == PlannerFamily::kEit || family == PlannerFamily::kApt;
    case SettingsPart::kApt:
      return family == PlannerFamily::kApt;
  }
  return false;
}

// The common settings plus each family's aggregate: what the registry and the app pass around.
// The common part is the base, so the settings every planner shares read the same everywhere
// (settings.batch_size) and a user of the common settings alone (the OMPL bridge) takes a
// CommonSettings; a family's own settings read as settings.bit.*, settings.rrt.*, ...
struct PlannerSettings : CommonSettings {
  BatchInformedSettings bit;  // RIT*, BIT* and the rit_* ablations
  // Each baseline's own parameters, with its paper's published defaults.
  InformedRrtSettings rrt;
  AitSettings ait;
  EitSettings eit;
  AptSettings apt;
  // Not a setting of the algorithm and never written to results: when set (`ritstar plan
  // --snapshots N`), BIT*/RIT* hand this recorder their tree, informed set and CARM field at the
  // end of each batch (core/search/snapshot_recorder.hpp). Borrowed; null records nothing.
  SnapshotRecorder* snapshots = nullptr;
  // Not a setting either: when set, the run stops at the first call that returns true, as at its
  // time limit. Every planner polls it with its budget; RIT*/BIT* also between every two edge
  // evaluations (an OMPL planner's termination condition, ompl_adapter/rit_star.hpp). It must be
  // cheap and must not throw.
  std::function<bool()> stop_requested;

  // Validates the aggregates the family uses (family_uses), the common settings first; throws
  // InputError naming the setting. The aggregates it does not use are not read, so their values
  // do not matter. Hides CommonSettings::validate(), which checks the common part alone.
  void validate(PlannerFamily family) const;
  // Validates every aggregate, also those no planner of the family reads: where one list of
  // key = value settings serves several planners (a campaign, `--set`), a bad value must be
  // refused even for the planners that ignore it, not pass unseen.
  void validate_every_part() const;
};

}  // namespace ritstar
