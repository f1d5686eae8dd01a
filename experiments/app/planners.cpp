#include "experiments/app/planners.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "experiments/app/ompl_bridge.hpp"

#include "core/planners/batch_informed_trees.hpp"
#include "core/model/error.hpp"
#include "core/planners/informed_rrt_star.hpp"
#include "core/planners/informed_trees/informed_trees.hpp"

namespace ritstar {
namespace {

struct SettingEntry {
  std::string key;
  std::string description;
  std::vector<PlannerFamily> families;  // empty: every family
  std::function<std::string(const PlannerSettings&)> get;
  std::function<void(PlannerSettings&, const std::string& key, const std::string&)> set;
};

std::string format_double(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

template <class Member>
SettingEntry number(std::string key, std::string description, Member member) {
  return {std::move(key), std::move(description), {},
          [member](const PlannerSettings& s) { return format_double(member(const_cast<PlannerSettings&>(s))); },
          [member](PlannerSettings& s, const std::string& k, const std::string& v) { member(s) = parse_setting_number(k, v); }};
}

template <class Member>
SettingEntry integer(std::string key, std::string description, Member member) {
  return {std::move(key), std::move(description), {},
          [member](const PlannerSettings& s) { return std::to_string(member(const_cast<PlannerSettings&>(s))); },
          [member](PlannerSettings& s, const std::string& k, const std::string& v) {
            const long value = parse_setting_integer(k, v);
            if (value < -2147483647L || value > 2147483647L) throw InputError("--set " + k, "out of range");
            member(s) = static_cast<int>(value);
          }};
}

template <class Member>
SettingEntry boolean(std::string key, std::string description, Member member) {
  return {std::move(key), std::move(description), {},
          [member](const PlannerSettings& s) { return std::string(member(const_cast<PlannerSettings&>(s)) ? "true" : "false"); },
          [member](PlannerSettings& s, const std::string& k, const std::string& v) { member(s) = parse_setting_bool(k, v); }};
}

#define RITSTAR_FIELD(path) [](PlannerSettings& s) -> auto& { return s.path; }

SettingEntry only(SettingEntry entry, std::vector<PlannerFamily> families) {
  entry.families = std::move(families);
  return entry;
}

constexpr PlannerFamily kBatch = PlannerFamily::kBatchInformed;

const std::vector<SettingEntry>& entries() {
  static const std::vector<SettingEntry> table = {
      integer("batch_size", "B, valid samples per batch (Algorithm 1)", RITSTAR_FIELD(batch_size)),
      integer("max_batches", "T, number of batches (Algorithm 1)", RITSTAR_FIELD(max_batches)),
      number("time_limit", "per-run timeout in seconds (Sec. V-A)", RITSTAR_FIELD(time_limit_s)),
      only(integer("threads", "threads inside one run (0: all cores); results are identical at any value",
                    RITSTAR_FIELD(threads)), {kBatch}),
      only(integer("edge_batch", "queued edges prepared together (SIMD cascade, Embree packets; 0: 1 at one thread, 8 per thread above); results are identical at any value",
                    RITSTAR_FIELD(edge_batch)), {kBatch}),
      only(boolean("riemannian_sampling", "sample the whitened Riemannian informed set (Sec. IV-A); false: Euclidean",
              RITSTAR_FIELD(riemannian_sampling)), {kBatch}),
      only(integer("mean_metric_points", "N_seg, points averaged into G_bar (Sec. IV-A)", RITSTAR_FIELD(mean_metric_points)), {kBatch}),
      only(boolean("riemannian_neighbours", "neighbours in whitened coordinates with eq. (8) (Sec. IV-B)",
              RITSTAR_FIELD(riemannian_neighbours)), {kBatch}),
      number("radius_factor", "multiplies the connection radius of eq. (8)", RITSTAR_FIELD(radius_factor)),
      only(boolean("riemannian_heuristic", "Remark 1 heuristic; false: sqrt(lambda_min)||.|| always",
              RITSTAR_FIELD(riemannian_heuristic)), {kBatch}),
      boolean("cascade", "L1/L2 screening before L3 (Sec. IV-C)", RITSTAR_FIELD(cascade)),
      {"cascade_deflation",
       "eta_e of the L1/L2 thresholds: directional (bounds along Delta, diagonal fields with entry bounds) or "
       "eigenvalues (the paper's sqrt(lambda_max/lambda_min)); same paths and costs, different edge counters",
       {},
       [](const PlannerSettings& s) { return std::string(cascade_deflation_name(s.cascade_deflation)); },
       [](PlannerSettings& s, const std::string& k, const std::string& v) {
         if (v == "directional") s.cascade_deflation = CascadeDeflation::kDirectional;
         else if (v == "eigenvalues") s.cascade_deflation = CascadeDeflation::kEigenvalues;
         else throw InputError("--set " + k, "expected directional or eigenvalues, got '" + v + "'");
       }},
      integer("quadrature_nodes", "n of the GL-n edge cost, eq. (9)", RITSTAR_FIELD(quadrature_nodes)),
      integer("cache_resolution", "res, grid points per axis of the metric cache", RITSTAR_FIELD(cache_resolution)),
      boolean("carm.enabled", "collision-adaptive metric refinement (Sec. IV-E)", RITSTAR_FIELD(carm.enabled)),
      number("carm.sigma", "KDE bandwidth sigma, eq. (13)", RITSTAR_FIELD(carm.sigma)),
      number("carm.alpha", "inflation strength alpha, eq. (14)", RITSTAR_FIELD(carm.alpha)),
      integer("carm.update_every", "K_c, batches between CARM updates", RITSTAR_FIELD(carm.update_every)),
      number("carm.freeze_tolerance", "eps_0 of the freeze rule (Corollary 1)", RITSTAR_FIELD(carm.freeze_tolerance)),
      {"carm.scale", "s(x) at L3: auto (interpolated where the cache grid spacing <= sigma, else exact), interpolated, exact", {},
       [](const PlannerSettings& s) { return std::string(carm_scale_mode_name(s.carm.scale)); },
       [](PlannerSettings& s, const std::string& k, const std::string& v) {
         if (v == "auto") s.carm.scale = CarmScaleMode::kAutomatic;
         else if (v == "interpolated") s.carm.scale = CarmScaleMode::kInterpolated;
         else if (v == "exact") s.carm.scale = CarmScaleMode::kExact;
         else throw InputError("--set " + k, "expected auto, interpolated or exact, got '" + v + "'");
       }},
      {"collision.mode", "continuous (exact segment query) or discrete (Table III's n_c and l_max)", {},
       [](const PlannerSettings& s) {
         return std::string(s.motion.mode == CollisionMode::kContinuous ? "continuous" : "discrete");
       },
       [](PlannerSettings& s, const std::string& k, const std::string& v) {
         if (v == "continuous") s.motion.mode = CollisionMode::kContinuous;
         else if (v == "discrete") s.motion.mode = CollisionMode::kDiscrete;
         else throw InputError("--set " + k, "expected continuous or discrete, got '" + v + "'");
       }},
      integer("collision.checks_per_edge", "n_c, states checked per edge in discrete mode (Table III)",
              RITSTAR_FIELD(motion.checks_per_edge)),
      number("collision.max_step", "l_max, largest spacing of checked states in discrete mode (Table III)",
             RITSTAR_FIELD(motion.max_step)),
      integer("report.quadrature_nodes", "GL order of the a-posteriori path cost", RITSTAR_FIELD(report.quadrature_nodes)),
      integer("report.subdivisions", "pieces per segment of the a-posteriori path cost", RITSTAR_FIELD(report.subdivisions)),
      // Informed RRT* (core/planners/informed_rrt_star.cpp); defaults are OMPL's InformedRRTstar.
      only(number("rrt.goal_bias", "probability of steering to the goal (OMPL goal_bias)", RITSTAR_FIELD(rrt.goal_bias)),
           {PlannerFamily::kInformedRrt}),
      only(number("rrt.range", "maximum extension; 0: 0.2 x the maximum extent (OMPL range)", RITSTAR_FIELD(rrt.range)),
           {PlannerFamily::kInformedRrt}),
      only(number("rrt.rewire_factor", "s of k = s k*_RRT / r = s r*_RRT (OMPL rewire_factor)",
                  RITSTAR_FIELD(rrt.rewire_factor)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.k_nearest", "k-nearest rewiring; false: r-disc (OMPL use_k_nearest)", RITSTAR_FIELD(rrt.k_nearest)),
           {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.delay_collision_checking", "try parents cheapest first (OMPL delay_collision_checking)",
                   RITSTAR_FIELD(rrt.delay_collision_checking)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.informed_sampling", "direct informed sampling once a solution exists",
                   RITSTAR_FIELD(rrt.informed_sampling)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.tree_pruning", "prune the tree by the informed set (OMPL tree_pruning)",
                   RITSTAR_FIELD(rrt.tree_pruning)), {PlannerFamily::kInformedRrt}),
      only(number("rrt.prune_threshold", "relative improvement that triggers pruning (OMPL prune_threshold)",
                  RITSTAR_FIELD(rrt.prune_threshold)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.pruned_measure", "r-disc radius from the informed measure (OMPL pruned_measure)",
                   RITSTAR_FIELD(rrt.pruned_measure)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.new_state_rejection", "reject new states outside the informed set (OMPL new_state_rejection)",
                   RITSTAR_FIELD(rrt.new_state_rejection)), {PlannerFamily::kInformedRrt}),
      only(boolean("rrt.admissible_cost_to_come", "prune by g_hat + h_hat; false: g + h_hat (OMPL use_admissible_heuristic)",
                   RITSTAR_FIELD(rrt.admissible_cost_to_come)), {PlannerFamily::kInformedRrt}),
      only(integer("rrt.sampling_attempts", "draws per informed sample (OMPL number_sampling_attempts)",
                   RITSTAR_FIELD(rrt.sampling_attempts)), {PlannerFamily::kInformedRrt}),
      // AIT* (core/planners/informed_trees/ait_star.cpp) and EIT* (core/planners/informed_trees/eit_star.cpp); defaults are OMPL's AITstar / EITstar.
      only(boolean("ait.use_k_nearest", "k-nearest RGG, k = ceil(f (e + e/d) log n); false: r-disc (OMPL use_k_nearest)",
                   RITSTAR_FIELD(ait.use_k_nearest)), {PlannerFamily::kAit}),
      only(number("ait.rewire_factor", "f of the RGG's k or radius (OMPL rewire_factor)", RITSTAR_FIELD(ait.rewire_factor)),
           {PlannerFamily::kAit}),
      only(boolean("ait.use_graph_pruning", "prune states outside the informed set (OMPL use_graph_pruning)",
                   RITSTAR_FIELD(ait.use_graph_pruning)), {PlannerFamily::kAit}),
      only(boolean("ait.repair_reverse_search", "LPA* repair of the reverse search on invalid edges (OMPL)",
                   RITSTAR_FIELD(ait.repair_reverse_search)), {PlannerFamily::kAit}),
      only(boolean("eit.use_k_nearest", "k-nearest RGG, k = ceil(f (e + e/d) log n); false: r-disc (OMPL use_k_nearest)",
                   RITSTAR_FIELD(eit.use_k_nearest)), {PlannerFamily::kEit}),
      only(number("eit.rewire_factor", "f (eta) of the RGG's k or radius (OMPL rewire_factor)", RITSTAR_FIELD(eit.rewire_factor)),
           {PlannerFamily::kEit, PlannerFamily::kApt}),
      only(boolean("eit.use_graph_pruning", "prune states outside the informed set (OMPL use_graph_pruning)",
                   RITSTAR_FIELD(eit.use_graph_pruning)), {PlannerFamily::kEit, PlannerFamily::kApt}),
      only(integer("eit.initial_sparse_checks", "sparse collision checks per reverse edge at level 0, n <- 2n + 1 (OMPL)",
                   RITSTAR_FIELD(eit.initial_sparse_checks)), {PlannerFamily::kEit, PlannerFamily::kApt}),
      // APT* (core/planners/informed_trees/apt_star.cpp); defaults are the authors' (APTstar, aptstar/*). APT* also takes
      // the eit.* settings above but eit.use_k_nearest (its neighbourhoods deform the r-disc).
      only(boolean("apt.adaptive_batch_size", "batch size from the informed set's hypervolume, in [m_min, B]",
                   RITSTAR_FIELD(apt.adaptive_batch_size)), {PlannerFamily::kApt}),
      only(integer("apt.min_batch_size", "m_min, the smallest adaptive batch", RITSTAR_FIELD(apt.min_batch_size)),
           {PlannerFamily::kApt}),
      only(number("apt.batch_sigmoid_steepness", "k of the sigmoid 1 / (1 + exp(-k (rho - 1/2))) of the batch decay",
                  RITSTAR_FIELD(apt.batch_sigmoid_steepness)), {PlannerFamily::kApt}),
      only(boolean("apt.elliptical_neighbours", "r-ball stretched along the Coulomb force; false: EIT*'s r-disc ball",
                   RITSTAR_FIELD(apt.elliptical_neighbours)), {PlannerFamily::kApt}),
      only(number("apt.max_charge", "q_max, the charge of the smallest batch", RITSTAR_FIELD(apt.max_charge)),
           {PlannerFamily::kApt}),
      only(number("apt.min_charge", "q_min, the charge of a full batch", RITSTAR_FIELD(apt.min_charge)),
           {PlannerFamily::kApt}),
      only(number("apt.charge_steepness", "k of the charge's tanh decay tanh(k (m~ - 1/2))",
                  RITSTAR_FIELD(apt.charge_steepness)), {PlannerFamily::kApt}),
      only(integer("apt.force_passes", "force-direction updates per state and batch (kept while the invalid ratio falls)",
                   RITSTAR_FIELD(apt.force_passes)), {PlannerFamily::kApt}),
  };
  return table;
}

#undef RITSTAR_FIELD

}  // namespace

const std::vector<PlannerSpec>& planner_specs() {
  static const std::vector<PlannerSpec> specs = [] {
    std::vector<PlannerSpec> list;
    list.push_back({"rit", "RIT*: Riemannian informed trees with cascade and CARM (Algorithms 1-2)", kBatch, PlannerSettings{}});
    // BIT* (Gammell et al. 2020) on the shared engine: Euclidean informed set, neighbours and
    // heuristics, each scaled by sqrt(lambda_min) so they stay admissible when G has eigenvalues
    // below 1; BIT*'s radius with OMPL's default rewire factor 1.1; no CARM; the same metric,
    // GL-n edge cost and cascade as RIT* (Sec. V-A).
    PlannerSettings bit;
    bit.riemannian_sampling = false;
    bit.riemannian_neighbours = false;
    bit.riemannian_heuristic = false;
    bit.radius_factor = 1.1;
    bit.carm.enabled = false;
    list.push_back({"bit", "BIT*: batch informed trees (Gammell et al. 2020), Euclidean geometry scaled by sqrt(lambda_min)",
                    kBatch, bit});
    // The ablation variants of Table V: the same planner with one setting changed.
    PlannerSettings euclidean_sampling;
    euclidean_sampling.riemannian_sampling = false;
    list.push_back({"rit_euclidean_sampling", "RIT* w/o Riemannian sampling (Table V): riemannian_sampling=false",
                    kBatch, euclidean_sampling});
    PlannerSettings no_cascade;
    no_cascade.cascade = false;
    list.push_back({"rit_no_cascade", "RIT* w/o cascading (Table V): cascade=false", kBatch, no_cascade});
    PlannerSettings no_carm;
    no_carm.carm.enabled = false;
    list.push_back({"rit_no_carm", "RIT* w/o CARM, the base (oracle) metric only (Table V): carm.enabled=false", kBatch,
                    no_carm});
    // Informed RRT* (Gammell et al. 2014/2018) with OMPL InformedRRTstar's defaults (the rrt.*
    // settings); Euclidean informed set and heuristics scaled by sqrt(lambda_min); no CARM.
    PlannerSettings rrt;
    rrt.carm.enabled = false;
    list.push_back({"informed_rrt",
                    "Informed RRT* (Gammell et al. 2014/2018), OMPL defaults, Euclidean geometry scaled by sqrt(lambda_min)",
                    PlannerFamily::kInformedRrt, rrt});
    // AIT* and EIT* (Strub & Gammell, IJRR 2022) with OMPL's defaults: Euclidean heuristic,
    // informed set and neighbours scaled by sqrt(lambda_min), the shared cascade and GL-n cost,
    // no CARM (Sec. V-A).
    PlannerSettings ait;
    ait.carm.enabled = false;
    list.push_back({"ait", "AIT*: adaptively informed trees (Strub & Gammell 2022), LPA* reverse search with repair",
                    PlannerFamily::kAit, ait});
    PlannerSettings eit;
    eit.carm.enabled = false;
    list.push_back({"eit", "EIT*: effort informed trees (Strub & Gammell 2022), sparse checks and effort ordering",
                    PlannerFamily::kEit, eit});
    // APT* (Zhang et al., RA-L 2025) extends FDIT*/EIT*: EIT*'s search with its defaults (the
    // r-disc RGG with eta = 1.001, which the elliptical r-nearest neighbours deform), plus the
    // adaptive batch size and the Coulomb-deformed neighbourhoods (core/planners/informed_trees/apt_star.cpp); no CARM.
    PlannerSettings apt;
    apt.carm.enabled = false;
    apt.eit.use_k_nearest = false;
    list.push_back({"apt", "APT*: adaptively prolated trees (Zhang et al. 2025), EIT* with adaptive batches and "
                    "Coulomb-deformed elliptical neighbours", PlannerFamily::kApt, apt});
#ifdef RITSTAR_HAVE_OMPL
    // OMPL's own planners on our checker and objective, for validation (experiments/app/ompl_bridge.hpp).
    for (const auto& ompl : ompl_planners())
      list.push_back({ompl.name, ompl.description, PlannerFamily::kOmpl, ompl.defaults});
#endif
    return list;
  }();
  return specs;
}

const PlannerSpec& find_planner(const std::string& name) {
  for (const auto& spec : planner_specs())
    if (spec.name == name) return spec;
  // Registered only in builds with OMPL; elsewhere say why rather than "unknown".
  if (is_ompl_planner_name(name)) throw InputError("--planner " + name, std::string(kOmplUnavailable));
  std::string known;
  for (const auto& spec : planner_specs()) known += (known.empty() ? "" : ", ") + spec.name;
  throw InputError("--planner " + name, "unknown planner (known: " + known + ")");
}

bool applies(const SettingEntry& e, PlannerFamily family) {
  return e.families.empty() || std::find(e.families.begin(), e.families.end(), family) != e.families.end();
}

std::vector<SettingDescription> setting_descriptions(PlannerFamily family) {
  std::vector<SettingDescription> out;
  for (const auto& e : entries())
    if (applies(e, family)) out.push_back({e.key, e.description});
  return out;
}

void apply_setting(PlannerSettings& settings, const std::string& key, const std::string& value) {
  for (const auto& e : entries()) {
    if (e.key == key) {
      e.set(settings, key, value);
      return;
    }
  }
  throw InputError("--set " + key, "unknown setting (see `ritstar list`)");
}

KeyValues settings_to_key_values(const PlannerSettings& settings, PlannerFamily family) {
  KeyValues out;
  for (const auto& e : entries())
    if (applies(e, family)) out.emplace_back(e.key, e.get(settings));
  return out;
}

KeyValues parse_assignments(const std::vector<std::string>& items) {
  KeyValues out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + item, "expected key=value");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

KeyValues metric_overrides(const KeyValues& overrides) {
  KeyValues out;
  for (const auto& kv : overrides)
    if (kv.first.rfind("metric.", 0) == 0) out.push_back(kv);
  return out;
}

PlannerSettings resolve_settings(const PlannerSpec& planner, const Environment& env, const KeyValues& overrides) {
  PlannerSettings settings = planner.defaults;
  for (const auto& [k, v] : env.planner_settings) {
    try {
      apply_setting(settings, k, v);
    } catch (const InputError& e) {
      throw InputError(env.file + ": planner." + k, e.problem());
    }
  }
  for (const auto& [k, v] : overrides) {
    if (k.rfind("metric.", 0) == 0) continue;
    apply_setting(settings, k, v);
  }
  validate_settings(settings);
  if (planner.family == PlannerFamily::kInformedRrt) validate_informed_rrt_settings(settings.rrt);
  return settings;
}

std::unique_ptr<Planner> make_planner(const PlannerSpec& planner, const PlannerSettings& settings) {
  switch (planner.family) {
    case PlannerFamily::kAit:
      return make_ait_star(settings, planner.name);
    case PlannerFamily::kApt:
      return make_apt_star(settings, planner.name);
    case PlannerFamily::kEit:
      return make_eit_star(settings, planner.name);
    case PlannerFamily::kBatchInformed:
      return make_batch_informed_trees(settings, planner.name);
    case PlannerFamily::kInformedRrt:
      return make_informed_rrt_star(settings, planner.name);
    case PlannerFamily::kOmpl:
#ifdef RITSTAR_HAVE_OMPL
      return make_ompl_planner(planner.name, settings);
#else
      throw InputError("--planner " + planner.name, std::string(kOmplUnavailable));
#endif
    default:
      break;
  }
  throw InputError("--planner " + planner.name, "this planner is not available in this build");
}

}  // namespace ritstar
