// The planner registry and its key table (experiments/app/planners.hpp): each planner registered
// with its published defaults, its settings listed and reachable by key for its family only, and
// its settings validated.
#include <gtest/gtest.h>

#include <string>

#include "core/model/error.hpp"
#include "core/planners/informed_rrt_star.hpp"
#include "core/planners/informed_trees/informed_trees.hpp"
#include "experiments/app/planners.hpp"
#include "experiments/scenes/environment.hpp"

namespace ritstar {
namespace {

// The value a planner's settings write for `key` ("<missing>" when its family has no such key).
std::string value(const PlannerSpec& spec, const PlannerSettings& s, const std::string& key) {
  for (const auto& [k, v] : settings_to_key_values(s, spec.family))
    if (k == key) return v;
  return std::string("<missing>");
}

TEST(InformedRrt, RegisteredWithOmplInformedRrtStarDefaults) {
  const PlannerSpec& spec = find_planner("informed_rrt");
  EXPECT_EQ(spec.family, PlannerFamily::kInformedRrt);
  EXPECT_FALSE(spec.defaults.carm.enabled);
  const auto values = settings_to_key_values(spec.defaults, spec.family);
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : values)
      if (k == key) return v;
    return std::string("<missing>");
  };
  EXPECT_EQ(value("rrt.goal_bias"), "0.05");
  EXPECT_EQ(value("rrt.rewire_factor"), "1.1");
  EXPECT_EQ(value("rrt.range"), "0");  // 0.2 x the maximum extent
  EXPECT_EQ(value("rrt.k_nearest"), "true");
  EXPECT_EQ(value("rrt.delay_collision_checking"), "true");
  EXPECT_EQ(value("rrt.informed_sampling"), "true");
  EXPECT_EQ(value("rrt.tree_pruning"), "true");
  EXPECT_EQ(value("rrt.prune_threshold"), "0.05");
  EXPECT_EQ(value("rrt.pruned_measure"), "true");
  EXPECT_EQ(value("rrt.new_state_rejection"), "false");
  EXPECT_EQ(value("rrt.admissible_cost_to_come"), "true");
  EXPECT_EQ(value("rrt.sampling_attempts"), "100");
  // The batch planners do not list these settings.
  for (const auto& d : setting_descriptions(PlannerFamily::kBatchInformed)) EXPECT_NE(d.key.rfind("rrt.", 0), 0u);
  auto planner = make_planner(spec, spec.defaults);
  EXPECT_EQ(planner->name(), "informed_rrt");
}

// Every number is written in the shortest form that reads back as the same double (`ritstar list`,
// campaign.yaml, the results' settings): 0.1, not 0.10000000000000001; the text read back gives
// the same settings.
TEST(Settings, NumbersAreWrittenInTheShortestFormThatReadsBack) {
  const auto env = load_builtin_environment("random_world_2d");
  for (const PlannerSpec& spec : planner_specs()) {
    const KeyValues written = settings_to_key_values(spec.defaults, spec.family);
    for (const auto& [key, text] : written) {
      EXPECT_LE(text.size(), 12u) << spec.name << " " << key << " = " << text;
      if (key == "carm.sigma") {
        EXPECT_EQ(text, "0.1") << spec.name;
      }
    }
    const PlannerSettings read_back = resolve_settings(spec, *env, written);
    EXPECT_EQ(settings_to_key_values(read_back, spec.family), written) << spec.name;
  }
}

TEST(AitEit, PublishedDefaultsAndValidation) {
  const PlannerSpec& ait = find_planner("ait");
  const PlannerSpec& eit = find_planner("eit");
  EXPECT_EQ(ait.family, PlannerFamily::kAit);
  EXPECT_EQ(eit.family, PlannerFamily::kEit);
  // OMPL AITstar / EITstar defaults; B = 100 (Sec. V-A).
  EXPECT_EQ(ait.defaults.batch_size, 100);
  EXPECT_TRUE(ait.defaults.ait.use_k_nearest);
  EXPECT_EQ(ait.defaults.ait.rewire_factor, 1.0);
  EXPECT_TRUE(ait.defaults.ait.use_graph_pruning);
  EXPECT_TRUE(ait.defaults.ait.repair_reverse_search);
  EXPECT_TRUE(eit.defaults.eit.use_k_nearest);
  EXPECT_EQ(eit.defaults.eit.rewire_factor, 1.001);
  EXPECT_EQ(eit.defaults.eit.initial_sparse_checks, 1);
  EXPECT_FALSE(ait.defaults.carm.enabled);
  EXPECT_FALSE(eit.defaults.carm.enabled);
  // The settings are reachable by key for their family only.
  PlannerSettings s = ait.defaults;
  apply_setting(s, "ait.rewire_factor", "1.5");
  EXPECT_EQ(s.ait.rewire_factor, 1.5);
  bool listed = false;
  for (const auto& d : setting_descriptions(PlannerFamily::kEit)) {
    listed = listed || d.key == "eit.initial_sparse_checks";
    EXPECT_NE(d.key.rfind("ait.", 0), 0u) << d.key;
  }
  EXPECT_TRUE(listed);

  PlannerSettings bad = ait.defaults;
  bad.ait.rewire_factor = 0.0;
  EXPECT_THROW(make_ait_star(bad, "ait"), InputError);
  bad = ait.defaults;
  bad.carm.enabled = true;
  EXPECT_THROW(make_ait_star(bad, "ait"), InputError);
  PlannerSettings bad_eit = eit.defaults;
  bad_eit.eit.initial_sparse_checks = 0;
  EXPECT_THROW(make_eit_star(bad_eit, "eit"), InputError);
  bad_eit = eit.defaults;
  bad_eit.batch_size = 0;
  EXPECT_THROW(make_eit_star(bad_eit, "eit"), InputError);
}

// A bad value is refused for every planner, also one that does not read the setting: one --set
// list serves a campaign over several planners.
TEST(Settings, ABadValueIsRefusedEvenWhereThePlannerIgnoresIt) {
  const auto env = load_builtin_environment("random_world_2d");
  EXPECT_THROW(resolve_settings(find_planner("ait"), *env, {{"threads", "-1"}}), InputError);
  EXPECT_THROW(resolve_settings(find_planner("rit"), *env, {{"rrt.goal_bias", "2"}}), InputError);
  EXPECT_THROW(resolve_settings(find_planner("bit"), *env, {{"apt.min_batch_size", "0"}}), InputError);
  // Valid values for settings the planner does not read are accepted, with no effect.
  const PlannerSettings ok = resolve_settings(find_planner("ait"), *env, {{"threads", "2"}});
  EXPECT_EQ(ok.ait.rewire_factor, find_planner("ait").defaults.ait.rewire_factor);
}

// The connection rule (NeighbourConnection): the r-disc by default, k_nearest by key, written into
// the results of the planners that read it, a bad value refused.
TEST(Settings, ConnectionRuleIsASettingOfEveryBatchPlanner) {
  const auto env = load_builtin_environment("random_world_2d");
  for (const std::string name : {"rit", "bit", "rit_no_carm"}) {
    const PlannerSpec& spec = find_planner(name);
    EXPECT_EQ(spec.defaults.bit.connection, NeighbourConnection::kRadius) << name;
    EXPECT_EQ(value(spec, spec.defaults, "connection"), "radius") << name;
    EXPECT_EQ(value(spec, spec.defaults, "k_factor"), "1") << name;
    const PlannerSettings s = resolve_settings(spec, *env, {{"connection", "k_nearest"}, {"k_factor", "1.5"}});
    EXPECT_EQ(s.bit.connection, NeighbourConnection::kKNearest);
    EXPECT_EQ(value(spec, s, "connection"), "k_nearest");
    EXPECT_EQ(value(spec, s, "k_factor"), "1.5");
  }
  const PlannerSpec& apt = find_planner("apt");
  EXPECT_EQ(value(apt, apt.defaults, "apt.connection"), "radius");
  EXPECT_EQ(value(apt, apt.defaults, "connection"), "<missing>");  // RIT*/BIT*'s key
  const PlannerSettings k = resolve_settings(apt, *env, {{"apt.connection", "k_nearest"}, {"apt.elliptical_neighbours", "false"}});
  EXPECT_EQ(value(apt, k, "apt.connection"), "k_nearest");
  EXPECT_THROW(resolve_settings(apt, *env, {{"apt.connection", "k_nearest"}}), InputError);
  EXPECT_EQ(value(apt, apt.defaults, "apt.on_demand_neighbours"), "false");
  EXPECT_TRUE(resolve_settings(apt, *env, {{"apt.on_demand_neighbours", "true"}}).apt.on_demand_neighbours);
  try {
    resolve_settings(apt, *env,
                     {{"apt.connection", "k_nearest"},
                      {"apt.elliptical_neighbours", "false"},
                      {"apt.on_demand_neighbours", "true"}});
    ADD_FAILURE() << "on-demand lists on the k-nearest graph were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("apt.on_demand_neighbours"), std::string::npos) << e.what();
  }
  // AIT*/EIT* keep OMPL's switch (k-nearest by default).
  EXPECT_EQ(value(find_planner("ait"), find_planner("ait").defaults, "ait.use_k_nearest"), "true");
  EXPECT_EQ(value(find_planner("eit"), find_planner("eit").defaults, "eit.use_k_nearest"), "true");
  EXPECT_THROW(resolve_settings(find_planner("rit"), *env, {{"connection", "knn"}}), InputError);
  EXPECT_THROW(resolve_settings(find_planner("ait"), *env, {{"k_factor", "0"}}), InputError);
}

// The admissible form's CARM order weight: 0 by default (G's keys, no CARM updates), a key of
// every batch planner, a negative or non-finite value refused.
TEST(Settings, CarmOrderWeightIsASettingOfEveryBatchPlanner) {
  const auto env = load_builtin_environment("diagonal_3d");
  for (const std::string name : {"rit", "bit", "rit_no_carm"}) {
    const PlannerSpec& spec = find_planner(name);
    EXPECT_EQ(value(spec, spec.defaults, "carm_order_weight"), "0") << name;
    const PlannerSettings s =
        resolve_settings(spec, *env, {{"informed_set", "admissible"}, {"carm_order_weight", "0.5"}});
    EXPECT_EQ(s.bit.carm_order_weight, 0.5);
    EXPECT_EQ(value(spec, s, "carm_order_weight"), "0.5");
  }
  EXPECT_THROW(resolve_settings(find_planner("rit"), *env, {{"carm_order_weight", "-1"}}), InputError);
  EXPECT_THROW(resolve_settings(find_planner("rit"), *env, {{"carm_order_weight", "inf"}}), InputError);
}

TEST(AptStar, IsRegisteredWithItsPublishedDefaults) {
  const PlannerSpec& spec = find_planner("apt");
  EXPECT_EQ(spec.family, PlannerFamily::kApt);
  EXPECT_EQ(make_planner(spec, spec.defaults)->name(), "apt");
  // EIT*'s defaults, with the r-disc RGG the elliptical neighbours deform (eta = 1.001).
  EXPECT_DOUBLE_EQ(spec.defaults.eit.rewire_factor, 1.001);
  EXPECT_FALSE(spec.defaults.eit.use_k_nearest);
  EXPECT_EQ(spec.defaults.eit.initial_sparse_checks, 1);
  EXPECT_DOUBLE_EQ(spec.defaults.radius_factor, 1.0);
  EXPECT_EQ(spec.defaults.batch_size, 100);
  EXPECT_EQ(spec.defaults.apt.min_batch_size, 1);
  EXPECT_DOUBLE_EQ(spec.defaults.apt.max_charge, 1.9);
  EXPECT_DOUBLE_EQ(spec.defaults.apt.min_charge, 0.1);
  EXPECT_FALSE(spec.defaults.carm.enabled);
  // `ritstar list` shows APT*'s own settings and the EIT* ones it inherits.
  bool apt_listed = false, eit_listed = false;
  for (const auto& d : setting_descriptions(PlannerFamily::kApt)) {
    apt_listed = apt_listed || d.key == "apt.max_charge";
    eit_listed = eit_listed || d.key == "eit.initial_sparse_checks";
    EXPECT_NE(d.key, "eit.use_k_nearest");
  }
  EXPECT_TRUE(apt_listed);
  EXPECT_TRUE(eit_listed);
  PlannerSettings bad = spec.defaults;
  bad.apt.min_batch_size = 0;
  EXPECT_THROW(make_planner(spec, bad), InputError);
  bad = spec.defaults;
  bad.apt.min_charge = 2.0;
  EXPECT_THROW(make_planner(spec, bad), InputError);
  bad = spec.defaults;
  bad.eit.initial_sparse_checks = 0;
  EXPECT_THROW(make_planner(spec, bad), InputError);
}

}  // namespace
}  // namespace ritstar
