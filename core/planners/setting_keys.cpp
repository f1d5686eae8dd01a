// The settings key table (setting_keys.hpp): one entry per field of the settings aggregates.
#include "core/planners/setting_keys.hpp"

#include <algorithm>
#include <charconv>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/model/error.hpp"

namespace ritstar {
namespace {

struct SettingEntry {
  std::string key;
  std::string description;
  SettingsPart part = SettingsPart::kCommon;  // the aggregate whose field the key sets
  // Families that fix the field themselves whatever it is set to, so that it is none of their
  // settings although they read its aggregate.
  std::vector<PlannerFamily> fixed_by;
  std::function<std::string(const PlannerSettings&)> get;
  std::function<void(PlannerSettings&, const std::string& key, const std::string&)> set;
  // OMPL's range suggestion: "0,1" for a boolean, the names of a choice, empty for numbers.
  std::string range_suggestion;
};

// The aggregate of type Aggregate in a PlannerSettings.
template <class Aggregate>
Aggregate& aggregate_in(PlannerSettings& s) {
  if constexpr (std::is_same_v<Aggregate, CommonSettings>) return s;
  else if constexpr (std::is_same_v<Aggregate, BatchInformedSettings>) return s.bit;
  else if constexpr (std::is_same_v<Aggregate, InformedRrtSettings>) return s.rrt;
  else if constexpr (std::is_same_v<Aggregate, AitSettings>) return s.ait;
  else if constexpr (std::is_same_v<Aggregate, EitSettings>) return s.eit;
  else {
    static_assert(std::is_same_v<Aggregate, AptSettings>, "not an aggregate of PlannerSettings");
    return s.apt;
  }
}

// One field of one aggregate: the part, and the field of a PlannerSettings.
template <class Access>
struct Field {
  SettingsPart part;
  Access access;
};

// The shortest text that reads back as the same double (std::to_chars without a precision), so
// that `ritstar list`, campaign.yaml and every result show 0.1, not 0.10000000000000001, and a
// value written out and read again is the same bits.
std::string format_double(double v) {
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, written.ptr);
}

template <class Access>
SettingEntry number(std::string key, std::string description, Field<Access> field) {
  return {std::move(key), std::move(description), field.part, {},
          [a = field.access](const PlannerSettings& s) { return format_double(a(const_cast<PlannerSettings&>(s))); },
          [a = field.access](PlannerSettings& s, const std::string& k, const std::string& v) { a(s) = parse_setting_number(k, v); },
          ""};
}

template <class Access>
SettingEntry integer(std::string key, std::string description, Field<Access> field) {
  return {std::move(key), std::move(description), field.part, {},
          [a = field.access](const PlannerSettings& s) { return std::to_string(a(const_cast<PlannerSettings&>(s))); },
          [a = field.access](PlannerSettings& s, const std::string& k, const std::string& v) {
            const long value = parse_setting_integer(k, v);
            if (value < -2147483647L || value > 2147483647L) throw InputError("--set " + k, "out of range");
            a(s) = static_cast<int>(value);
          },
          ""};
}

// An enumerated setting: its names in the order the error message lists them ("expected a, b or
// c"); the first name of a value is the one written into results.
template <class Access, class Enum>
SettingEntry choice(std::string key, std::string description, Field<Access> field,
                    std::vector<std::pair<const char*, Enum>> names) {
  std::string expected, range;
  for (std::size_t i = 0; i < names.size(); ++i) {
    expected += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i].first);
    if (i > 0) range += ',';
    range += names[i].first;
  }
  return {std::move(key), std::move(description), field.part, {},
          [a = field.access, names](const PlannerSettings& s) {
            const Enum value = a(const_cast<PlannerSettings&>(s));
            for (const auto& [name, v] : names)
              if (v == value) return std::string(name);
            return std::string("?");
          },
          [a = field.access, names, expected](PlannerSettings& s, const std::string& k, const std::string& v) {
            for (const auto& [name, value] : names) {
              if (v == name) {
                a(s) = value;
                return;
              }
            }
            throw InputError("--set " + k, "expected " + expected + ", got '" + v + "'");
          },
          range};
}

template <class Access>
SettingEntry boolean(std::string key, std::string description, Field<Access> field) {
  return {std::move(key), std::move(description), field.part, {},
          [a = field.access](const PlannerSettings& s) { return std::string(a(const_cast<PlannerSettings&>(s)) ? "true" : "false"); },
          [a = field.access](PlannerSettings& s, const std::string& k, const std::string& v) { a(s) = parse_setting_bool(k, v); },
          "0,1"};
}

// The field `path` of the aggregate of type `Aggregate`.
#define RITSTAR_FIELD(Aggregate, path) \
  Field{Aggregate::kPart, [](PlannerSettings& s) -> auto& { return aggregate_in<Aggregate>(s).path; }}

SettingEntry fixed_by(SettingEntry entry, std::vector<PlannerFamily> families) {
  entry.fixed_by = std::move(families);
  return entry;
}

// The names of NeighbourConnection, which RIT*/BIT* (connection) and APT* (apt.connection) share.
std::vector<std::pair<const char*, NeighbourConnection>> connection_names() {
  return {{"radius", NeighbourConnection::kRadius}, {"k_nearest", NeighbourConnection::kKNearest}};
}

const std::vector<SettingEntry>& entries() {
  static const std::vector<SettingEntry> table = {
      integer("batch_size", "B, valid samples per batch (Algorithm 1)", RITSTAR_FIELD(CommonSettings, batch_size)),
      integer("max_batches", "T, number of batches (Algorithm 1)", RITSTAR_FIELD(CommonSettings, max_batches)),
      number("time_limit", "per-run timeout in seconds (Sec. V-A)", RITSTAR_FIELD(CommonSettings, time_limit_s)),
      choice("budget",
             "what the budget counts: batches (T batches of up to B samples) or samples (T * B valid samples for "
             "every planner: APT*'s shrinking batches and Informed RRT*'s iterations get the same number)",
             RITSTAR_FIELD(CommonSettings, budget),
             std::vector<std::pair<const char*, BudgetRule>>{{"batches", BudgetRule::kBatches},
                                                             {"samples", BudgetRule::kSamples}}),
      integer("threads", "threads inside one run (0: all cores); results are identical at any value",
              RITSTAR_FIELD(BatchInformedSettings, threads)),
      integer("edge_batch", "queued edges prepared together (SIMD cascade, Embree packets; 0: 1 at one thread, 8 per thread above); results are identical at any value",
              RITSTAR_FIELD(BatchInformedSettings, edge_batch)),
      boolean("resort_descendants",
              "after a rewiring, requeue the rewired vertex's descendants with their lowered keys (OMPL's BIT* "
              "re-sorting); false: they keep their stale keys (the search before the fix)",
              RITSTAR_FIELD(BatchInformedSettings, resort_descendants)),
      boolean("riemannian_sampling", "sample the whitened Riemannian informed set (Sec. IV-A); false: Euclidean",
              RITSTAR_FIELD(BatchInformedSettings, riemannian_sampling)),
      integer("mean_metric_points", "N_seg, points averaged into G_bar (Sec. IV-A)", RITSTAR_FIELD(BatchInformedSettings, mean_metric_points)),
      choice("informed_set",
             "paper (Sec. IV-A as written: whitened set, costs and pruning under G_CARM) or admissible (a set that "
             "provably contains the base metric's informed set, base costs everywhere, CARM at most orders the queue: "
             "carm_order_weight)",
             RITSTAR_FIELD(BatchInformedSettings, informed_set),
             std::vector<std::pair<const char*, InformedSetForm>>{{"paper", InformedSetForm::kPaper},
                                                                  {"admissible", InformedSetForm::kAdmissible}}),
      number("carm_order_weight",
             "informed_set=admissible only: w of the edge queue's order g + (1 + w (s_bar - 1)) c_hat + h_hat, s_bar "
             "CARM's mean scale at the edge's ends (1: as G_CARM weights the paper's keys; 0, the default: G's keys, "
             "CARM's updates skipped); what is discarded stays decided by G",
             RITSTAR_FIELD(BatchInformedSettings, carm_order_weight)),
      boolean("riemannian_neighbours", "neighbours in whitened coordinates with eq. (8) (Sec. IV-B)",
              RITSTAR_FIELD(BatchInformedSettings, riemannian_neighbours)),
      number("radius_factor", "multiplies the connection radius of eq. (8) (and k in the k-nearest form)",
             RITSTAR_FIELD(CommonSettings, radius_factor)),
      choice("connection",
             "RIT*/BIT*'s connection rule: radius (the r-disc of eq. (8), the paper's) or k_nearest (the k nearest "
             "states, k = ceil(k_factor radius_factor e (1 + 1/d) log n))",
             RITSTAR_FIELD(BatchInformedSettings, connection), connection_names()),
      number("k_factor", "f of k = ceil(f radius_factor e (1 + 1/d) log n) under connection = k_nearest",
             RITSTAR_FIELD(BatchInformedSettings, k_factor)),
      boolean("riemannian_heuristic", "Remark 1 heuristic; false: sqrt(lambda_min)||.|| always",
              RITSTAR_FIELD(BatchInformedSettings, riemannian_heuristic)),
      boolean("cascade", "L1/L2 screening before L3 (Sec. IV-C)", RITSTAR_FIELD(CommonSettings, cascade)),
      choice("cascade_deflation",
             "eta_e of the L1/L2 thresholds: directional (bounds along Delta, diagonal fields with entry bounds) or "
             "eigenvalues (the paper's sqrt(lambda_max/lambda_min)); same paths and costs, different edge counters",
             RITSTAR_FIELD(CommonSettings, cascade_deflation),
             std::vector<std::pair<const char*, CascadeDeflation>>{{"directional", CascadeDeflation::kDirectional},
                                                                   {"eigenvalues", CascadeDeflation::kEigenvalues}}),
      integer("cascade_bound_segments",
              "certified L3 cost bounds in the cascade (not in the paper): 0 the paper's L1/L2 only, 1 the edge's "
              "integrand bound with L1, k >= 2 also over k pieces; manipulators only; same paths and costs",
              RITSTAR_FIELD(CommonSettings, cascade_bound_segments)),
      integer("quadrature_nodes", "n of the GL-n edge cost, eq. (9)", RITSTAR_FIELD(CommonSettings, quadrature_nodes)),
      integer("cache_resolution", "res, grid points per axis of the metric cache", RITSTAR_FIELD(CommonSettings, cache_resolution)),
      choice("clock",
             "what time_limit and the progress times count: wall (the paper's) or thread_cpu (the run thread's CPU "
             "time, for benchmarks on a loaded machine; needs threads=1; the phase times are converted to it)",
             RITSTAR_FIELD(CommonSettings, clock),
             std::vector<std::pair<const char*, ClockKind>>{{"wall", ClockKind::kWall},
                                                            {"thread_cpu", ClockKind::kThreadCpu}}),
      integer("memory_limit_mb", "MiB a run's settings may claim up front (0: half the physical memory)",
              RITSTAR_FIELD(CommonSettings, memory_limit_mb)),
      boolean("carm.enabled", "collision-adaptive metric refinement (Sec. IV-E)", RITSTAR_FIELD(CommonSettings, carm.enabled)),
      number("carm.sigma", "KDE bandwidth sigma, eq. (13)", RITSTAR_FIELD(CommonSettings, carm.sigma)),
      number("carm.alpha", "inflation strength alpha, eq. (14)", RITSTAR_FIELD(CommonSettings, carm.alpha)),
      integer("carm.update_every", "K_c, batches between CARM updates", RITSTAR_FIELD(CommonSettings, carm.update_every)),
      number("carm.freeze_tolerance", "eps_0 of the freeze rule (Corollary 1)", RITSTAR_FIELD(CommonSettings, carm.freeze_tolerance)),
      choice("carm.scale",
             "s(x) at L3: auto (interpolated where the cache grid spacing <= sigma, else exact), interpolated, exact",
             RITSTAR_FIELD(CommonSettings, carm.scale),
             std::vector<std::pair<const char*, CarmScaleMode>>{{"auto", CarmScaleMode::kAutomatic},
                                                                {"interpolated", CarmScaleMode::kInterpolated},
                                                                {"exact", CarmScaleMode::kExact}}),
      choice("collision.mode",
             "continuous (exact segment query), certified (continuous with a clearance floor covering rounding; "
             "conservative advancement for manipulators) or discrete (Table III's n_c and l_max)",
             RITSTAR_FIELD(CommonSettings, motion.mode),
             std::vector<std::pair<const char*, CollisionMode>>{{"continuous", CollisionMode::kContinuous},
                                                                {"certified", CollisionMode::kCertified},
                                                                {"discrete", CollisionMode::kDiscrete}}),
      integer("collision.checks_per_edge", "n_c, states checked per edge in discrete mode (Table III)",
              RITSTAR_FIELD(CommonSettings, motion.checks_per_edge)),
      number("collision.max_step", "l_max, largest spacing of checked states in discrete mode (Table III)",
             RITSTAR_FIELD(CommonSettings, motion.max_step)),
      choice("collision.certify_solutions",
             "certify every edge of a path with the certified check before the path is reported; an edge that fails "
             "is removed from the planner's graph and the path is not reported (issue 14): auto (on when collision.mode "
             "= discrete), on, off",
             RITSTAR_FIELD(CommonSettings, certify_solutions),
             std::vector<std::pair<const char*, CertifySolutions>>{{"auto", CertifySolutions::kAuto},
                                                                   {"on", CertifySolutions::kOn},
                                                                   {"off", CertifySolutions::kOff}}),
      number("path_check_grace",
             "seconds past the time limit the final certified re-check of the returned path may take; if it cannot "
             "finish, path_valid_exact is '-' (unchecked)",
             RITSTAR_FIELD(CommonSettings, path_check_grace_s)),
      integer("report.quadrature_nodes", "GL order of the a-posteriori path cost", RITSTAR_FIELD(CommonSettings, report.quadrature_nodes)),
      integer("report.subdivisions", "pieces per segment of the a-posteriori path cost", RITSTAR_FIELD(CommonSettings, report.subdivisions)),
      // Path refinement (issue 12; core/search/path_refinement.hpp): not in the paper, off by default.
      choice("refine",
             "refinement of every new best path inside the anytime loop, under the reported metric (not the paper's; "
             "counts in the time budget): none, shortcut (greedy forward and backward, then random shortcuts, as the "
             "authors' released code) or optimize (shortcut, then a continuous optimiser of the waypoints; the best "
             "paths)",
             RITSTAR_FIELD(CommonSettings, refine.mode),
             std::vector<std::pair<const char*, RefineMode>>{{"none", RefineMode::kNone},
                                                             {"shortcut", RefineMode::kShortcut},
                                                             {"optimize", RefineMode::kOptimize}}),
      integer("refine.shortcut_pairs", "random shortcut pairs i < j - 1 tried per round after the greedy passes",
              RITSTAR_FIELD(CommonSettings, refine.shortcut_pairs)),
      integer("refine.shortcut_rounds", "rounds of random shortcuts; 0: 1 + max(0, d - 3), the authors' rule",
              RITSTAR_FIELD(CommonSettings, refine.shortcut_rounds)),
      number("refine.optimize_tolerance", "optimize stops when a sweep lowers the cost by less than this fraction",
             RITSTAR_FIELD(CommonSettings, refine.optimize_tolerance)),
      integer("refine.optimize_max_sweeps", "most waypoint sweeps of one optimize descent",
              RITSTAR_FIELD(CommonSettings, refine.optimize_max_sweeps)),
      integer("refine.optimize_levels", "most times optimize halves every segment and descends again",
              RITSTAR_FIELD(CommonSettings, refine.optimize_levels)),
      integer("refine.optimize_max_segment_costs",
              "most segment costs one optimize stage evaluates, a work budget (0: no limit)",
              RITSTAR_FIELD(CommonSettings, refine.optimize_max_segment_costs)),
      number("refine.optimize_max_segment",
             "optimize first splits segments longer than this fraction of the bounds' diagonal; <= 0: no split",
             RITSTAR_FIELD(CommonSettings, refine.optimize_max_segment)),
      boolean("refine.hand_back",
              "the refined path's new waypoints go back to the search as samples of its next batch (Informed RRT*: "
              "its next samples)",
              RITSTAR_FIELD(CommonSettings, refine_hand_back)),
      integer("refine.hand_back_max", "most waypoints of one refined path handed back, evenly spaced along it (0: all)",
              RITSTAR_FIELD(CommonSettings, refine_hand_back_max)),
      // Informed RRT* (core/planners/informed_rrt_star.cpp); defaults are OMPL's InformedRRTstar.
      number("rrt.goal_bias", "probability of steering to the goal (OMPL goal_bias)", RITSTAR_FIELD(InformedRrtSettings, goal_bias)),
      number("rrt.range", "maximum extension; 0: 0.2 x the maximum extent (OMPL range)", RITSTAR_FIELD(InformedRrtSettings, range)),
      number("rrt.rewire_factor", "s of k = s k*_RRT / r = s r*_RRT (OMPL rewire_factor)",
             RITSTAR_FIELD(InformedRrtSettings, rewire_factor)),
      boolean("rrt.k_nearest", "k-nearest rewiring; false: r-disc (OMPL use_k_nearest)", RITSTAR_FIELD(InformedRrtSettings, k_nearest)),
      boolean("rrt.delay_collision_checking", "try parents cheapest first (OMPL delay_collision_checking)",
              RITSTAR_FIELD(InformedRrtSettings, delay_collision_checking)),
      boolean("rrt.informed_sampling", "direct informed sampling once a solution exists",
              RITSTAR_FIELD(InformedRrtSettings, informed_sampling)),
      boolean("rrt.tree_pruning", "prune the tree by the informed set (OMPL tree_pruning)",
              RITSTAR_FIELD(InformedRrtSettings, tree_pruning)),
      number("rrt.prune_threshold", "relative improvement that triggers pruning (OMPL prune_threshold)",
             RITSTAR_FIELD(InformedRrtSettings, prune_threshold)),
      boolean("rrt.pruned_measure", "r-disc radius from the informed measure (OMPL pruned_measure)",
              RITSTAR_FIELD(InformedRrtSettings, pruned_measure)),
      boolean("rrt.new_state_rejection", "reject new states outside the informed set (OMPL new_state_rejection)",
              RITSTAR_FIELD(InformedRrtSettings, new_state_rejection)),
      boolean("rrt.admissible_cost_to_come", "prune by g_hat + h_hat; false: g + h_hat (OMPL use_admissible_heuristic)",
              RITSTAR_FIELD(InformedRrtSettings, admissible_cost_to_come)),
      integer("rrt.sampling_attempts", "draws per informed sample (OMPL number_sampling_attempts)",
              RITSTAR_FIELD(InformedRrtSettings, sampling_attempts)),
      // AIT* (core/planners/informed_trees/ait_star.cpp) and EIT* (core/planners/informed_trees/eit_star.cpp); defaults are OMPL's AITstar / EITstar.
      boolean("ait.use_k_nearest", "k-nearest RGG, k = ceil(f (e + e/d) log n); false: r-disc (OMPL use_k_nearest)",
              RITSTAR_FIELD(AitSettings, use_k_nearest)),
      number("ait.rewire_factor", "f of the RGG's k or radius (OMPL rewire_factor)", RITSTAR_FIELD(AitSettings, rewire_factor)),
      boolean("ait.use_graph_pruning", "prune states outside the informed set (OMPL use_graph_pruning)",
              RITSTAR_FIELD(AitSettings, use_graph_pruning)),
      boolean("ait.repair_reverse_search", "LPA* repair of the reverse search on invalid edges (OMPL)",
              RITSTAR_FIELD(AitSettings, repair_reverse_search)),
      // APT* reads EIT*'s settings but sets the RGG's form from apt.connection (apt_settings in
      // apt_star.cpp: its elliptical neighbourhoods deform the r-disc), so this one is not among
      // its settings.
      fixed_by(boolean("eit.use_k_nearest", "k-nearest RGG, k = ceil(f (e + e/d) log n); false: r-disc (OMPL use_k_nearest)",
                       RITSTAR_FIELD(EitSettings, use_k_nearest)),
               {PlannerFamily::kApt}),
      number("eit.rewire_factor", "f (eta) of the RGG's k or radius (OMPL rewire_factor)", RITSTAR_FIELD(EitSettings, rewire_factor)),
      boolean("eit.use_graph_pruning", "prune states outside the informed set (OMPL use_graph_pruning)",
              RITSTAR_FIELD(EitSettings, use_graph_pruning)),
      integer("eit.initial_sparse_checks", "sparse collision checks per reverse edge at level 0, n <- 2n + 1 (OMPL)",
              RITSTAR_FIELD(EitSettings, initial_sparse_checks)),
      boolean("eit.rgg_counts_start_and_goal",
              "n of the RGG's k and radius counts start and goal (OMPL EIT*'s count); false: the samples only (AIT*'s)",
              RITSTAR_FIELD(EitSettings, rgg_counts_start_and_goal)),
      // APT* (core/planners/informed_trees/apt_star.cpp); defaults are the authors' (APTstar, aptstar/*). APT* also takes
      // the eit.* settings above but eit.use_k_nearest, which apt.connection sets.
      choice("apt.connection",
             "radius (EIT*'s r-disc RGG, the authors') or k_nearest (EIT*'s k-nearest RGG; needs "
             "apt.elliptical_neighbours=false)",
             RITSTAR_FIELD(AptSettings, connection), connection_names()),
      boolean("apt.adaptive_batch_size", "batch size from the informed set's hypervolume, in [m_min, B]",
              RITSTAR_FIELD(AptSettings, adaptive_batch_size)),
      integer("apt.min_batch_size", "m_min, the smallest adaptive batch", RITSTAR_FIELD(AptSettings, min_batch_size)),
      number("apt.batch_sigmoid_steepness", "k of the sigmoid 1 / (1 + exp(-k (rho - 1/2))) of the batch decay",
             RITSTAR_FIELD(AptSettings, batch_sigmoid_steepness)),
      boolean("apt.elliptical_neighbours", "r-ball stretched along the Coulomb force; false: EIT*'s r-disc ball",
              RITSTAR_FIELD(AptSettings, elliptical_neighbours)),
      number("apt.max_charge", "q_max, the charge of the smallest batch", RITSTAR_FIELD(AptSettings, max_charge)),
      number("apt.min_charge", "q_min, the charge of a full batch", RITSTAR_FIELD(AptSettings, min_charge)),
      number("apt.charge_steepness", "k of the charge's tanh decay tanh(k (m~ - 1/2))",
             RITSTAR_FIELD(AptSettings, charge_steepness)),
      integer("apt.force_passes", "force-direction updates per state and batch (kept while the invalid ratio falls)",
              RITSTAR_FIELD(AptSettings, force_passes)),
      boolean("apt.on_demand_neighbours",
              "a state's neighbourhood selected on a search's first step from it in a batch, not symmetrised "
              "(OMPL EIT*'s lazy lists); false: all each batch, symmetric closure",
              RITSTAR_FIELD(AptSettings, on_demand_neighbours)),
  };
  return table;
}

#undef RITSTAR_FIELD


// The one rule: a key applies to the planners whose family reads its aggregate.
bool applies(const SettingEntry& e, PlannerFamily family) {
  return family_uses(family, e.part) && std::find(e.fixed_by.begin(), e.fixed_by.end(), family) == e.fixed_by.end();
}

// The entry of `key`; throws InputError("--set key", ...) naming the closest known key.
const SettingEntry& find_entry(const std::string& key) {
  for (const auto& e : entries())
    if (e.key == key) return e;
  std::vector<std::string> keys;
  for (const auto& e : entries()) keys.push_back(e.key);
  const auto closest = closest_known(key, keys);
  throw InputError("--set " + key, "unknown setting '" + key + "'" +
                                       (closest ? "; did you mean '" + *closest + "'?" : "") + " (see `ritstar list`)");
}

}  // namespace

std::vector<SettingDescription> setting_descriptions(PlannerFamily family) {
  std::vector<SettingDescription> out;
  for (const auto& e : entries())
    if (applies(e, family)) out.push_back({e.key, e.description, e.range_suggestion});
  return out;
}

void apply_setting(PlannerSettings& settings, const std::string& key, const std::string& value) {
  find_entry(key).set(settings, key, value);
}

bool setting_applies(const std::string& key, PlannerFamily family) {
  return applies(find_entry(key), family);
}

std::string setting_value(const PlannerSettings& settings, const std::string& key) {
  return find_entry(key).get(settings);
}

KeyValues settings_to_key_values(const PlannerSettings& settings, PlannerFamily family) {
  KeyValues out;
  for (const auto& e : entries())
    if (applies(e, family)) out.emplace_back(e.key, e.get(settings));
  return out;
}

}  // namespace ritstar
