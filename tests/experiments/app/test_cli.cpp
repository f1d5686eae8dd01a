// The command line as a user meets it: bad input gets a message naming the input, exit code 2,
// and no output; good input writes the promised files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <vector>
#include <chrono>
#include <thread>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/model/error.hpp"
#include "experiments/scenes/environment.hpp"
#include "tests/support/binary_runner.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

using test_support::Outcome;
using test_support::slurp;

class Cli : public ::testing::Test {
 protected:
  Outcome run(const std::string& arguments) { return test_support::run_ritstar(arguments); }

  std::string write_scene(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // A valid 2-D scene with one box, into which each test writes its one mistake.
  static std::string scene(const std::string& bounds = "bounds: {lower: [0, 0], upper: [1, 1]}",
                           const std::string& start = "start: [0.1, 0.5]", const std::string& goal = "goal: [0.9, 0.5]",
                           const std::string& metric = "metric: {type: identity}") {
    return bounds + "\n" + start + "\n" + goal + "\n" + metric + "\nobstacles:\n  - box: {min: [0.4, 0.2], max: [0.6, 0.8]}\n";
  }

  // Bad input: exit code 2, a message naming `needle`, and no output directory.
  void expect_rejected(const std::string& arguments, const std::string& needle) {
    const std::string out_dir = (dir_ / "out").string();
    const Outcome o = run(arguments + " --out " + out_dir);
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.err;
    EXPECT_NE(o.err.find("ritstar: error:"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(needle), std::string::npos) << "message should name '" << needle << "': " << o.err;
    EXPECT_FALSE(fs::exists(out_dir)) << arguments;
    EXPECT_EQ(o.out.find("results written"), std::string::npos);
  }

  const test_support::ScratchDir scratch_{"ritstar_cli"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(Cli, EverySubcommandHasHelp) {
  for (const char* command : {"list", "plan", "bench", "merge", "report", "export-ompl", "generate-random-world"}) {
    const Outcome o = run(std::string(command) + " --help");
    EXPECT_EQ(o.exit_code, 0) << command;
    EXPECT_NE(o.out.find("usage: ritstar"), std::string::npos) << command;
  }
  EXPECT_EQ(run("--help").exit_code, 0);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
}

// `--version` names the program as metadata.yaml's `program` line does (version and git revision)
// and the build as its `build` line does, so a user can match a program to a results directory.
TEST_F(Cli, VersionNamesTheRevisionAndBuildThatMetadataRecords) {
  const Outcome o = run("--version");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("ritstar 0.", 0), 0u) << o.out;
  EXPECT_NE(o.out.find(" (git "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\nbuild: "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("parallel="), std::string::npos) << o.out;
  EXPECT_EQ(run("--version extra").exit_code, 2);

  const std::string out_dir = (dir_ / "version").string();
  ASSERT_EQ(
      run("bench --envs random_world_2d --planners bit --trials 1 --max-batches 1 --threads 1 --no-progress --out " +
          out_dir)
          .exit_code,
      0);
  const std::string metadata = slurp(out_dir + "/metadata.yaml");
  const std::string program_line = o.out.substr(0, o.out.find('\n'));
  EXPECT_NE(metadata.find("program: \"" + program_line + "\""), std::string::npos) << metadata << "\n" << o.out;
}

TEST_F(Cli, ListShowsEnvironmentsPlannersAndDefaults) {
  const Outcome o = run("list");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* text : {"random_world_2d", "diagonal_3d", "varying_3d", "rit", "batch_size", "= 100", "carm.sigma",
                           "carm.update_every", "quadrature_nodes", "cache_resolution", "refine.optimize_levels",
                           "refine.shortcut_pairs", "refine.optimize_tolerance", "refine.optimize_max_segment_costs",
                           "refine.hand_back_max"})
    EXPECT_NE(o.out.find(text), std::string::npos) << text;
}

TEST_F(Cli, StartOrGoalInCollisionOrOutOfBounds) {
  expect_rejected("plan --scene " + write_scene("a.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.5, 0.5]")),
                  "start is in collision");
  expect_rejected("plan --scene " + write_scene("b.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                                                "goal: [0.5, 0.5]")),
                  "goal is in collision");
  expect_rejected("plan --scene " + write_scene("c.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [-0.1, 0.5]")),
                  "start is outside the bounds");
  expect_rejected("plan --scene " + write_scene("d.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                                                "goal: [0.9, 1.5]")),
                  "goal is outside the bounds");
}

TEST_F(Cli, MetricThatIsNotSpd) {
  const std::string bounds = "bounds: {lower: [0, 0], upper: [1, 1]}";
  expect_rejected("plan --scene " + write_scene("a.yaml", scene(bounds, "start: [0.1, 0.5]", "goal: [0.9, 0.5]",
                                                                "metric: {type: diagonal, diagonal: [1, -2]}")),
                  "metric");
  expect_rejected("plan --scene " + write_scene("b.yaml", scene(bounds, "start: [0.1, 0.5]", "goal: [0.9, 0.5]",
                                                                "metric: {type: matrix, matrix: [[1, 2], [2, 1]]}")),
                  "not positive definite");
  expect_rejected("plan --scene " + write_scene("c.yaml", scene(bounds, "start: [0.1, 0.5]", "goal: [0.9, 0.5]",
                                                                "metric: {type: matrix, matrix: [[1, 0.5], [0, 1]]}")),
                  "not symmetric");
}

TEST_F(Cli, NanEmptyBoundsAndMalformedOrMissingFiles) {
  expect_rejected("plan --scene " + write_scene("nan.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [.nan, 0.5]")),
                  "start");
  expect_rejected("plan --scene " + write_scene("empty.yaml", scene("bounds: {lower: [0, 0], upper: [1, 0]}")),
                  "bounds are empty");
  expect_rejected("plan --scene " + write_scene("bad.yaml", "bounds: {lower: [0, 0], upper: [1, 1]\nstart: ]"),
                  "malformed YAML");
  expect_rejected("plan --scene " + (dir_ / "missing.yaml").string(), "cannot open file");
  expect_rejected("plan --scene " + write_scene("nostart.yaml", "bounds: {lower: [0, 0], upper: [1, 1]}\ngoal: [0.9, 0.5]\n"),
                  "start: missing");
  expect_rejected("plan --scene " + write_scene("mesh.yaml", scene() + "  - mesh: {file: nowhere.obj}\n"), "nowhere.obj");
}

TEST_F(Cli, BadSettingsEnvironmentsAndPlanners) {
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set batch_size=0", "batch_size");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set carm.sigma=0", "carm.sigma");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set carm.sigma=-1", "carm.sigma");
  expect_rejected("bench --envs nowhere_3d --planners rit --trials 1", "nowhere_3d");
  expect_rejected("bench --envs random_world_2d --planners magic --trials 1", "magic");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set warp_speed=9", "warp_speed");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set batch_size=many", "batch_size");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 0", "--trials");
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --frobnicate 3", "--frobnicate");
  expect_rejected("plan --env random_world_2d --set metric.beta=2 --set metric.warp=1", "metric.warp");
  // Path refinement (issue 12): the mode and its parameters, for every planner.
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --set refine=fast", "refine");
  expect_rejected("plan --env random_world_2d --planner informed_rrt --set refine=Optimize", "refine");
  expect_rejected("bench --envs random_world_2d --planners ait --trials 1 --set refine.shortcut_pairs=-1",
                  "refine.shortcut_pairs");
  expect_rejected("plan --env random_world_2d --set refine=optimize --set refine.optimize_tolerance=-1",
                  "refine.optimize_tolerance");
}

// A key that applies to none of the run's planners would change nothing: refused, naming the
// planners it is a setting of. One that applies to some planner of a campaign is accepted.
TEST_F(Cli, KeysOfNoPlannerOfTheRunAreRefused) {
  expect_rejected(
      "plan --env random_world_2d --planner eit --max-batches 1 --set apt.on_demand_neighbours=true",
      "apt.on_demand_neighbours: applies to none of the planners of this run (eit); it is a setting of apt");
  expect_rejected("plan --env random_world_2d --planner rit --max-batches 1 --set ait.repair_reverse_search=false",
                  "ait.repair_reverse_search");
  expect_rejected(
      "bench --envs random_world_2d --planners rit,bit --trials 1 --max-batches 1 --set eit.use_k_nearest=false",
      "(rit, bit)");
  // APT* fixes EIT*'s k-nearest switch (its graph is the r-disc one).
  expect_rejected("plan --env random_world_2d --planner apt --max-batches 1 --set eit.use_k_nearest=true",
                  "eit.use_k_nearest");
  const Outcome o =
      run("bench --envs random_world_2d --planners rit,ait --trials 1 --max-batches 1 --no-progress "
          "--set ait.repair_reverse_search=false --out " +
          (dir_ / "mixed").string());
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

TEST_F(Cli, PlanWritesPathAndTrace) {
  const std::string out_dir = (dir_ / "plan").string();
  const Outcome o = run("plan --env diagonal_3d --planner rit --seed 3 --max-batches 20 --out " + out_dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("best cost"), std::string::npos);
  const std::string path = slurp(out_dir + "/path.csv");
  EXPECT_EQ(path.rfind("q0,q1,q2\n0.1,0.5,0.5\n", 0), 0u) << path;
  EXPECT_NE(path.find("0.9,0.5,0.5\n"), std::string::npos);
  EXPECT_EQ(slurp(out_dir + "/trace.csv").rfind("t_s,best_cost,iterations,collision_checks\n", 0), 0u);
  EXPECT_NE(slurp(out_dir + "/metadata.yaml").find("carm.alpha: 10"), std::string::npos);
}

TEST_F(Cli, BenchWritesTrialsProgressSummaryAndMetadata) {
  const std::string out_dir = (dir_ / "bench").string();
  const Outcome o = run("bench --envs random_world_2d,varying_3d --planners rit --trials 2 --threads 2 --max-batches 10 --out " +
                        out_dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string trials = slurp(out_dir + "/trials.csv");
  EXPECT_EQ(trials.rfind("env,planner,trial,seed,success,t_init_s,c_init,c_final,batches,wall_s,", 0), 0u);
  int lines = 0;
  for (char c : trials) lines += c == '\n';
  EXPECT_EQ(lines, 5);
  EXPECT_NE(trials.find("varying_3d,rit,1,61,1,"), std::string::npos) << trials;
  EXPECT_EQ(slurp(out_dir + "/progress.csv").rfind("env,planner,trial,t_s,best_cost", 0), 0u);
  EXPECT_NE(slurp(out_dir + "/summary.md").find("| varying_3d | rit | 2 | 100 |"), std::string::npos);
  const std::string meta = slurp(out_dir + "/metadata.yaml");
  for (const char* key : {"program:", "build:", "cpu:", "threads: 2", "base_seed: 60", "label: rit", "    varying_3d:",
                          "max_batches: 10", "carm.sigma: 0.1"})
    EXPECT_NE(meta.find(key), std::string::npos) << key;
  for (const auto& entry : fs::directory_iterator(out_dir)) EXPECT_NE(entry.path().extension(), ".tmp");
}

// trials.csv rows without the timing columns (t_init_s, wall_s, time_*), which may differ.
std::vector<std::string> untimed_trials(const std::string& csv) {
  std::vector<std::string> rows;
  std::stringstream in(csv);
  std::string line, header;
  std::getline(in, header);
  std::vector<std::string> columns;
  std::stringstream h(header);
  std::string c;
  while (std::getline(h, c, ',')) columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string f, kept;
    for (std::size_t i = 0; std::getline(fields, f, ','); ++i)
      if (i < columns.size() && columns[i] != "t_init_s" && columns[i] != "wall_s" && columns[i].rfind("time_", 0) != 0)
        kept += f + ",";
    rows.push_back(kept);
  }
  return rows;
}

std::size_t count_files(const fs::path& dir, const std::string& extension) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == extension;
  return n;
}

TEST_F(Cli, KilledCampaignResumesWithoutDuplicatesOrHalfRows) {
  const std::string flags = "bench --envs diagonal_3d,random_world_2d --planners rit --trials 4 --threads 1 --max-batches 40 --no-progress";
  const fs::path out = dir_ / "campaign";
  // Start the campaign and kill it (SIGKILL: no chance to clean up) once some trials are done.
  const pid_t pid = test_support::start_ritstar(flags + " --out " + out.string());
  ASSERT_GE(pid, 0);
  std::size_t finished = 0;
  for (int wait = 0; wait < 6000 && finished < 2; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    finished = count_files(out / "trials", ".csv");
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  finished = count_files(out / "trials", ".csv");
  ASSERT_GE(finished, 2u);
  ASSERT_LT(finished, 8u) << "the campaign finished before it could be interrupted";
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
  std::map<std::string, std::string> kept;
  for (const auto& entry : fs::directory_iterator(out / "trials"))
    if (entry.path().extension() == ".csv") kept[entry.path().filename().string()] = slurp(entry.path().string());

  const Outcome resumed = run(flags + " --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resuming: " + std::to_string(finished) + " finished trials kept"), std::string::npos) << resumed.out;
  EXPECT_EQ(count_files(out / "trials", ".csv"), 8u);
  EXPECT_EQ(count_files(out / "trials", ".tmp"), 0u);
  for (const auto& [name, text] : kept) EXPECT_EQ(slurp((out / "trials" / name).string()), text) << name;

  // The resumed campaign equals one that was never interrupted (timing columns aside).
  const fs::path fresh = dir_ / "fresh";
  ASSERT_EQ(run(flags + " --out " + fresh.string()).exit_code, 0);
  const auto a = untimed_trials(slurp((out / "trials.csv").string()));
  const auto b = untimed_trials(slurp((fresh / "trials.csv").string()));
  EXPECT_EQ(a.size(), 8u);
  EXPECT_EQ(a, b);
  // Re-running a finished campaign runs nothing and changes nothing.
  const Outcome again = run(flags + " --out " + out.string());
  EXPECT_NE(again.out.find("resuming: 8 finished trials kept, 0 to run"), std::string::npos) << again.out;
  // A different campaign in the same directory is refused.
  const Outcome other = run("bench --envs diagonal_3d --planners rit --trials 5 --max-batches 60 --out " + out.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("different campaign"), std::string::npos) << other.err;
}

TEST_F(Cli, ShardsMergeIntoTheWholeCampaign) {
  const std::string flags = "bench --envs random_world_2d,varying_3d --planners rit --trials 3 --threads 2 --max-batches 10 --no-progress";
  const std::string a = (dir_ / "s1").string(), b = (dir_ / "s2").string(), whole = (dir_ / "whole").string();
  ASSERT_EQ(run(flags + " --shard 1/2 --out " + a).exit_code, 0);
  ASSERT_EQ(run(flags + " --shard 2/2 --out " + b).exit_code, 0);
  ASSERT_EQ(run(flags + " --out " + whole).exit_code, 0);
  EXPECT_EQ(count_files(fs::path(a) / "trials", ".csv") + count_files(fs::path(b) / "trials", ".csv"), 6u);
  const std::string merged = (dir_ / "merged").string();
  const Outcome m = run("merge --out " + merged + " " + a + " " + b);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(untimed_trials(slurp(merged + "/trials.csv")), untimed_trials(slurp(whole + "/trials.csv")));
  // The merged metadata names the programs that ran the shards (here one shard's, edited to stand
  // for an older build), not only the program that merged them.
  const std::string meta_b = slurp(b + "/metadata.yaml");
  const auto program_line = meta_b.find("program: \"");
  ASSERT_NE(program_line, std::string::npos) << meta_b;
  const std::string program = meta_b.substr(program_line + 10, meta_b.find('"', program_line + 10) - program_line - 10);
  // This program's trials carry their phase times in the run clock's seconds; the older build's do not
  // (its metadata lacks the line), and a merge with them says so by leaving the line out.
  const std::string phase_line = "phase_times: run_clock\n";
  EXPECT_NE(slurp(merged + "/metadata.yaml").find(phase_line), std::string::npos) << slurp(merged + "/metadata.yaml");
  std::string older = meta_b.substr(meta_b.find('\n', program_line) + 1);
  ASSERT_NE(older.find(phase_line), std::string::npos) << older;
  older.erase(older.find(phase_line), phase_line.size());
  std::ofstream(b + "/metadata.yaml") << "program: \"ritstar 0.0.9 (git 1234567)\"\n" << older;
  const std::string merged_again = (dir_ / "merged_again").string();
  ASSERT_EQ(run("merge --out " + merged_again + " " + a + " " + b).exit_code, 0);
  EXPECT_NE(slurp(merged_again + "/metadata.yaml").find("program: \"" + program + "; ritstar 0.0.9 (git 1234567)\""),
            std::string::npos)
      << slurp(merged_again + "/metadata.yaml");
  EXPECT_EQ(slurp(merged_again + "/metadata.yaml").find(phase_line), std::string::npos);
  // Resuming the older build's shard keeps its trials, and so does not claim the line either.
  ASSERT_EQ(run(flags + " --shard 2/2 --out " + b).exit_code, 0);
  EXPECT_EQ(slurp(b + "/metadata.yaml").find(phase_line), std::string::npos) << slurp(b + "/metadata.yaml");
  // Overlapping shards and shards of another campaign are refused, with no output.
  const Outcome overlap = run("merge --out " + (dir_ / "m2").string() + " " + a + " " + a);
  EXPECT_EQ(overlap.exit_code, 2);
  EXPECT_NE(overlap.err.find("overlaps"), std::string::npos) << overlap.err;
  EXPECT_FALSE(fs::exists(dir_ / "m2"));
  const std::string other = (dir_ / "other").string();
  ASSERT_EQ(run("bench --envs random_world_2d --planners rit --trials 2 --max-batches 10 --shard 1/2 --out " + other).exit_code, 0);
  const Outcome mixed = run("merge --out " + (dir_ / "m3").string() + " " + a + " " + other);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("different campaign"), std::string::npos) << mixed.err;
  EXPECT_FALSE(fs::exists(dir_ / "m3"));
  expect_rejected("bench --envs random_world_2d --planners rit --trials 1 --shard 3/2", "--shard");
}

// A campaign is its settings, seeds, trials and environments, not the paths its config and scene
// files were read from: the same config and environments from another checkout (another
// RITSTAR_DATA_DIR) resume the campaign and merge with its shards; campaign.yaml records the
// paths the last run read. A changed setting is still another campaign.
TEST_F(Cli, CampaignsResumeAndMergeFromAnotherCheckout) {
  const std::string text = R"(name: moved
report: benchmark
envs: [random_world_2d]
variants:
  - {label: rit, planner: rit}
protocol: {trials: 4, seed: 60, max_batches: 5, time_limit: 20}
)";
  fs::create_directories(dir_ / "one");
  fs::create_directories(dir_ / "two" / "environments");
  const std::string config_one = (dir_ / "one" / "moved.yaml").string(), config_two = (dir_ / "two" / "moved.yaml").string();
  std::ofstream(config_one) << text;
  std::ofstream(config_two) << text;
  const fs::path builtin = fs::path(RITSTAR_SOURCE_DIR) / "experiments" / "environments";
  fs::copy_file(builtin / "random_world_2d.yaml", dir_ / "two" / "environments" / "random_world_2d.yaml");
  const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string();
  ASSERT_EQ(run("bench --config " + config_one + " --shard 1/2 --no-progress --out " + a).exit_code, 0);
  ASSERT_EQ(setenv("RITSTAR_DATA_DIR", (dir_ / "two" / "environments").c_str(), 1), 0);
  const Outcome second = run("bench --config " + config_two + " --shard 2/2 --no-progress --out " + b);
  const Outcome resumed = run("bench --config " + config_two + " --shard 1/2 --no-progress --out " + a);
  unsetenv("RITSTAR_DATA_DIR");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(slurp(b + "/campaign.yaml").find((dir_ / "two" / "environments" / "random_world_2d.yaml").string()),
            std::string::npos) << slurp(b + "/campaign.yaml");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resuming: 2 finished trials kept, 0 to run"), std::string::npos) << resumed.out;
  EXPECT_NE(slurp(a + "/campaign.yaml").find("config: \"" + config_two + "\""), std::string::npos)
      << slurp(a + "/campaign.yaml");
  const Outcome merged = run("merge --out " + (dir_ / "merged").string() + " " + a + " " + b);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("merged 4 of 4 trials"), std::string::npos) << merged.out;
  // Another setting is another campaign, wherever it is read from.
  std::string changed = text;
  changed.replace(changed.find("max_batches: 5"), 14, "max_batches: 6");
  std::ofstream(config_two) << changed;
  const Outcome other = run("bench --config " + config_two + " --shard 1/2 --no-progress --out " + a);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("different campaign"), std::string::npos) << other.err;
}

TEST_F(Cli, ConfigCampaignAndReport) {
  const std::string config = write_scene("campaign.yaml", R"(name: tiny
description: "a small campaign"
report: benchmark
envs: [random_world_2d, diagonal_3d]
variants:
  - {label: full, planner: rit}
  - {label: sigma_small, planner: rit, set: [carm.sigma=0.05]}
protocol: {trials: 50, seed: 60, max_batches: 200, time_limit: 200}
quick: {trials: 2, max_batches: 8, time_limit: 20}
paper:
  diagonal_3d:
    full: {c_final_median: 2.1608}
)");
  const std::string out = (dir_ / "tiny").string();
  const Outcome o = run("bench --config " + config + " --quick --threads 2 --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string trials = slurp(out + "/trials.csv");
  EXPECT_NE(trials.find("diagonal_3d,sigma_small,1,61,"), std::string::npos) << trials;
  const std::string meta = slurp(out + "/metadata.yaml");
  EXPECT_NE(meta.find("quick: true"), std::string::npos);
  EXPECT_NE(meta.find("carm.sigma: 0.05"), std::string::npos);
  EXPECT_NE(meta.find("max_batches: 8"), std::string::npos);

  const Outcome r = run("report " + out + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(out + "/report/report.md");
  EXPECT_NE(md.find("diagonal_3d c_fin med"), std::string::npos) << md;
  EXPECT_NE(md.find("(paper 2.1608)"), std::string::npos) << md;
  EXPECT_NE(md.find("**"), std::string::npos) << md;  // the best per column is bold
  const std::string tex = slurp(out + "/report/tables.tex");
  EXPECT_NE(tex.find("\\textbf{"), std::string::npos) << tex;
  EXPECT_NE(tex.find("sigma\\_small"), std::string::npos) << tex;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    ASSERT_EQ(run("report " + out).exit_code, 0);
    EXPECT_TRUE(fs::exists(out + "/report/convergence.svg"));
    EXPECT_GT(fs::file_size(out + "/report/convergence.png"), 10000u);
  }
  // The carm layout shows the median beside the mean, so a paper median (Sec. V-E) is printed.
  const std::string carm_config = write_scene("carm_campaign.yaml", R"(name: tiny_carm
report: carm
envs: [random_world_2d]
variants:
  - {label: oracle, planner: rit_no_carm}
protocol: {trials: 2, seed: 60, max_batches: 4, time_limit: 20}
paper:
  random_world_2d:
    oracle: {c_final_median: 0.9135}
)");
  const std::string carm_out = (dir_ / "tiny_carm").string();
  ASSERT_EQ(run("bench --config " + carm_config + " --out " + carm_out).exit_code, 0);
  ASSERT_EQ(run("report " + carm_out + " --no-plots").exit_code, 0);
  const std::string carm_md = slurp(carm_out + "/report/report.md");
  EXPECT_NE(carm_md.find("random_world_2d c_fin med"), std::string::npos) << carm_md;
  EXPECT_NE(carm_md.find("(paper 0.9135)"), std::string::npos) << carm_md;
  // Bad campaigns are refused before anything runs.
  const std::string bad = write_scene("bad.yaml", "envs: [random_world_2d]\nplanners: [rit]\nwarp: 9\n");
  expect_rejected("bench --config " + bad, "warp");
  expect_rejected("bench --config " + (dir_ / "none.yaml").string(), "cannot open file");
  expect_rejected("bench --envs random_world_2d --quick", "--quick");
  // Beside a config, --envs and --planners select from it (by variant label); a name it does not
  // have, and --trials or --seed (which the file sets), are refused rather than ignored.
  const std::string subset = (dir_ / "subset").string();
  const Outcome sub = run("bench --config " + config + " --quick --envs diagonal_3d --planners sigma_small --out " + subset);
  ASSERT_EQ(sub.exit_code, 0) << sub.err;
  const std::string sub_trials = slurp(subset + "/trials.csv");
  EXPECT_NE(sub_trials.find("diagonal_3d,sigma_small,0,60,"), std::string::npos) << sub_trials;
  EXPECT_EQ(sub_trials.find("random_world_2d"), std::string::npos) << sub_trials;
  EXPECT_EQ(sub_trials.find(",full,"), std::string::npos) << sub_trials;
  expect_rejected("bench --config " + config + " --quick --planners rit",
                  "'rit' is not in");
  expect_rejected("bench --config " + config + " --quick --envs varying_3d",
                  "(it has: random_world_2d, diagonal_3d)");
  expect_rejected("bench --config " + config + " --quick --trials 3", "--trials");
  expect_rejected("bench --config " + config + " --quick --seed 7", "--seed");
  const Outcome missing = run("report " + (dir_ / "nothing").string());
  EXPECT_EQ(missing.exit_code, 2);
}

// OMPL's own ompl_benchmark_statistics (Debian package ompl-demos) reads our logs into its
// database, and the rows come back with our costs.
TEST_F(Cli, OmplBenchmarkLogsLoadIntoOmplsDatabase) {
  if (!fs::exists("/usr/bin/ompl_benchmark_statistics")) GTEST_SKIP() << "ompl-demos is not installed";
  const std::string out = (dir_ / "b").string();
  ASSERT_EQ(run("bench --envs random_world_2d,diagonal_3d --planners rit,rit_no_carm --trials 3 --max-batches 10 --no-progress --out " + out).exit_code, 0);
  const Outcome e = run("export-ompl " + out);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string db = (dir_ / "results.db").string();
  const std::string script = (dir_ / "read.py").string();
  std::ofstream(script) << "import sqlite3, sys\n"
                           "c = sqlite3.connect(sys.argv[1]).cursor()\n"
                           "for row in c.execute('SELECT e.name, p.name, r.seed, r.riemannian_cost, r.solved, r.status FROM runs r "
                           "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.name, p.name, r.seed'):\n"
                           "    print(*row)\n"
                           "print('progress', c.execute('SELECT COUNT(*) FROM progress').fetchone()[0])\n";
  const std::string command = "/usr/bin/ompl_benchmark_statistics " + out + "/ompl/random_world_2d.log " + out +
                              "/ompl/diagonal_3d.log -d " + db + " > /dev/null 2>&1 && /usr/bin/python3 " + script + " " + db +
                              " > " + (dir_ / "rows.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << slurp((dir_ / "rows.txt").string());
  const std::string rows = slurp((dir_ / "rows.txt").string());
  int lines = 0;
  for (char c : rows) lines += c == '\n';
  EXPECT_EQ(lines, 13) << rows;  // 2 environments x 2 planners x 3 runs, and the progress count
  // Each run's cost is the one in trials.csv.
  std::stringstream trials(slurp(out + "/trials.csv"));
  std::string line;
  std::getline(trials, line);
  while (std::getline(trials, line)) {
    std::stringstream fields(line);
    std::string env, planner, trial, seed, success, t_init, c_init, c_final;
    std::getline(fields, env, ',');
    std::getline(fields, planner, ',');
    std::getline(fields, trial, ',');
    std::getline(fields, seed, ',');
    std::getline(fields, success, ',');
    std::getline(fields, t_init, ',');
    std::getline(fields, c_init, ',');
    std::getline(fields, c_final, ',');
    const double cost = std::stod(c_final);
    char expected[128];
    std::snprintf(expected, sizeof expected, "%s geometric_%s %s ", env.c_str(), planner.c_str(), seed.c_str());
    const auto at = rows.find(expected);
    ASSERT_NE(at, std::string::npos) << expected << "\n" << rows;
    const double read_back = std::stod(rows.substr(at + std::strlen(expected)));
    EXPECT_NEAR(read_back, cost, 1e-12 * cost) << expected;
  }
  EXPECT_EQ(rows.find("progress 0"), std::string::npos) << rows;
}

// The Slurm job-array script, run as Slurm would run its two tasks, then merged.
TEST_F(Cli, SlurmArrayScriptShardsAndMerges) {
  const std::string config = write_scene("c.yaml", "envs: [random_world_2d]\nplanners: [rit]\nprotocol: {trials: 4, max_batches: 5}\n");
  const std::string out = (dir_ / "slurm").string();
  for (int task = 1; task <= 2; ++task) {
    const std::string command = "cd " + dir_.string() + " && RITSTAR_BIN=" + RITSTAR_BINARY + " SLURM_ARRAY_TASK_ID=" +
                                std::to_string(task) + " SLURM_ARRAY_TASK_COUNT=2 bash " + RITSTAR_SOURCE_DIR +
                                "/experiments/slurm/ritstar_array.sbatch " + config + " " + out + " 2 > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  const Outcome m = run("merge --out " + out + "/merged " + out + "/shard-1 " + out + "/shard-2");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("merged 4 of 4 trials"), std::string::npos) << m.out;
}

TEST_F(Cli, ShippedRandomWorldIsWhatTheGeneratorPrints) {
  const Outcome o = run("generate-random-world --seed 6 --count 30");
  ASSERT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.out, slurp(std::string(RITSTAR_SOURCE_DIR) + "/experiments/environments/random_world_2d.yaml"));
  // 30 rectangles, none too close to the start or the goal.
  auto env = load_builtin_environment("random_world_2d");
  EXPECT_EQ(env->boxes.size(), 30u);
}

TEST_F(Cli, MetricBetaOverrideReachesTheScene) {
  auto env = load_builtin_environment("varying_3d", {{"metric.beta", "2"}});
  EXPECT_NE(env->metric->describe().find("(1 + 2 ||x - c||^2)"), std::string::npos) << env->metric->describe();
  EXPECT_THROW(load_builtin_environment("varying_3d", {{"metric.beta", "-1"}}), InputError);
}

// `plan --snapshots N` (opt-in): the snapshot files the report's tree and CARM plots read, the
// same result as without snapshots (recording only reads the search), and bad uses refused.
TEST_F(Cli, PlanSnapshotsAndTheirPlots) {
  const std::string with = (dir_ / "with").string(), without = (dir_ / "without").string();
  const std::string common = "plan --env random_world_2d --planner rit --seed 61 --max-batches 30 --time-limit 100 ";
  ASSERT_EQ(run(common + "--snapshots 15 --out " + with).exit_code, 0);
  ASSERT_EQ(run(common + "--out " + without).exit_code, 0);
  for (const char* file : {"snapshots/index.csv", "snapshots/tree_1.csv", "snapshots/tree_15.csv", "snapshots/tree_30.csv",
                           "snapshots/carm_30.csv", "scene.csv"})
    EXPECT_TRUE(fs::exists(fs::path(with) / file)) << file;
  EXPECT_FALSE(fs::exists(fs::path(without) / "snapshots"));
  // batch 1, 15 and 30: three snapshots, and CARM (K_c = 15) has updated by batch 30.
  const std::string index = slurp(with + "/snapshots/index.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 4) << index;
  EXPECT_NE(index.find("\n30,"), std::string::npos) << index;
  // The trials row is the same with and without snapshots, timing columns aside.
  const auto untimed = [this](const std::string& dir) {
    std::stringstream in(slurp(dir + "/trials.csv"));
    std::string header, row, out;
    std::getline(in, header);
    std::getline(in, row);
    std::stringstream h(header), r(row);
    std::string column, value;
    while (std::getline(h, column, ',') && std::getline(r, value, ','))
      if (column != "t_init_s" && column != "wall_s" && column.rfind("time_", 0) != 0) out += column + "=" + value + ",";
    return out;
  };
  EXPECT_EQ(untimed(with), untimed(without));
  EXPECT_EQ(slurp(with + "/path.csv"), slurp(without + "/path.csv"));
  // The report draws the tree and the CARM field.
  const Outcome report = run("report " + with);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  for (const char* file : {"tree.svg", "tree.png", "carm_field.svg", "carm_field.png"})
    EXPECT_TRUE(fs::exists(fs::path(with) / "report" / file)) << file << "\n" << slurp(with + "/report/plot.log");
  EXPECT_NE(report.out.find("![tree](tree.svg)"), std::string::npos) << report.out;
  // Bad uses: exit code 2, the flag named, nothing written.
  expect_rejected("plan --env random_world_2d --planner rit --snapshots 0", "--snapshots");
  expect_rejected("plan --env random_world_2d --planner informed_rrt --snapshots 5", "--snapshots");
}

// A robot plan directory: the report draws the path as frames of the sphere model.
TEST_F(Cli, ReportDrawsManipulatorFrames) {
  const std::string out = (dir_ / "ur10").string();
  ASSERT_EQ(run("plan --env ur10_drill_6d --planner rit --max-batches 5 --out " + out).exit_code, 0);
  ASSERT_TRUE(fs::exists(out + "/path.csv"));
  const Outcome report = run("report " + out);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  // Five frames of every sphere, then the plot.
  const std::string spheres = slurp(out + "/report/frames_spheres.csv");
  EXPECT_NE(spheres.find("\n4,1,"), std::string::npos);
  EXPECT_EQ(spheres.find("\n5,"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/report/frames.svg")) << slurp(out + "/report/plot.log");
  EXPECT_TRUE(fs::exists(out + "/report/frames.png"));
  // `ritstar fk` reads the same path.csv: one row per waypoint and end effector.
  const Outcome fk = run("fk --env ur10_drill_6d --path " + out + "/path.csv");
  ASSERT_EQ(fk.exit_code, 0) << fk.err;
  EXPECT_EQ(fk.out.rfind("waypoint,link,x,y,z\n", 0), 0u);
  const std::string path = slurp(out + "/path.csv");
  EXPECT_EQ(std::count(fk.out.begin(), fk.out.end(), '\n') % (std::count(path.begin(), path.end(), '\n') - 1), 1);
}

// trials.csv carries the planner's thread count (the `threads` column); with two thread counts
// the report draws the speed-up curve.
TEST_F(Cli, ThreadsColumnAndScalingPlot) {
  const std::string out = (dir_ / "b").string();
  ASSERT_EQ(run("bench --envs random_world_2d --planners bit --trials 4 --max-batches 3 --no-progress --out " + out).exit_code, 0);
  std::stringstream in(slurp(out + "/trials.csv"));
  std::string header, row, text;
  std::getline(in, header);
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream items(line);
    for (std::string field; std::getline(items, field, ',');) fields.push_back(field);
    return fields;
  };
  const std::vector<std::string> columns = split(header);
  const auto column = std::find(columns.begin(), columns.end(), "threads");
  ASSERT_NE(column, columns.end()) << header;
  const auto k = static_cast<std::size_t>(column - columns.begin());
  text = header + "\n";
  // The planners run on one thread today; relabel half the trials as 2-thread runs to exercise
  // the plot (the numbers are not a measurement).
  for (int i = 0; std::getline(in, row); ++i) {
    std::vector<std::string> fields = split(row);
    ASSERT_GT(fields.size(), k) << row;
    ASSERT_EQ(fields[k], "1") << row;
    if (i % 2) fields[k] = "2";
    for (std::size_t f = 0; f < fields.size(); ++f) text += (f ? "," : "") + fields[f];
    text += "\n";
  }
  std::ofstream(out + "/trials.csv") << text;
  const Outcome report = run("report " + out);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_TRUE(fs::exists(out + "/report/scaling.svg")) << slurp(out + "/report/plot.log");
  EXPECT_TRUE(fs::exists(out + "/report/scaling.png"));
}

// `cost_metric: scene` plans under the variant's metric but reports costs under the scene's own
// (the paper's protocol for the CARM run without a prior): the same search, costed differently.
TEST_F(Cli, CostMetricSceneReportsUnderTheScenesMetric) {
  const std::string config = write_scene("cost.yaml",
                                         "name: cost_metric\nreport: carm\nenvs: [varying_3d]\nvariants:\n"
                                         "  - {label: own, planner: rit_no_carm, set: [metric.type=diagonal]}\n"
                                         "  - {label: scene, planner: rit_no_carm, set: [metric.type=diagonal], cost_metric: scene}\n"
                                         "protocol: {trials: 2, seed: 60, max_batches: 5, time_limit: 100}\n");
  const std::string out = (dir_ / "c").string();
  const Outcome o = run("bench --config " + config + " --no-progress --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::stringstream in(slurp(out + "/trials.csv"));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::vector<std::string>> rows;  // label/trial -> fields
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    std::string x;
    while (std::getline(fields, x, ',')) f.push_back(x);
    rows[f[1] + "/" + f[2]] = f;
  }
  for (const char* trial : {"0", "1"}) {
    const auto& own = rows.at(std::string("own/") + trial);
    const auto& scene = rows.at(std::string("scene/") + trial);
    ASSERT_EQ(own[4], "1");
    ASSERT_EQ(scene[4], "1");
    // Same search (same internal cost), costed under G0 (1 + beta r^2) >= G0: strictly more.
    EXPECT_EQ(own[28], scene[28]) << "c_final_internal";
    EXPECT_GT(std::stod(scene[7]), std::stod(own[7]) * 1.001);
  }
  EXPECT_NE(slurp(out + "/campaign.yaml").find("cost_metric:"), std::string::npos);
  // A misspelt variant key is refused, naming it.
  expect_rejected("bench --config " + write_scene("bad.yaml", "envs: [varying_3d]\nvariants:\n  - {planner: rit, cost_metrc: scene}\n"),
                  "cost_metrc");
}

// Strict inputs (issue 14): a misspelt key, an override that does not apply to the scene's metric
// and an unknown option are refused with the file, the line and the closest valid key.
TEST_F(Cli, MisspeltSceneKeysAreRefusedWithTheirLineAndTheClosestKey) {
  const std::string good = scene();  // obstacles on line 5
  std::string typo = good;
  typo.replace(typo.find("obstacles:"), 10, "obstacle:");
  expect_rejected("plan --scene " + write_scene("obstacle.yaml", typo),
                  "obstacle.yaml: unknown key 'obstacle' (line 5); did you mean 'obstacles'?");
  expect_rejected(
      "plan --scene " + write_scene("metrc.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                                        "goal: [0.9, 0.5]", "metrc: {type: identity}")),
      "unknown key 'metrc' (line 4); did you mean 'metric'?");
  expect_rejected(
      "plan --scene " +
          write_scene("matirx.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                           "goal: [0.9, 0.5]", "metric:\n  type: matrix\n  matirx: [[2, 0], [0, 1]]")),
      "metric: unknown key 'matirx' (line 6); did you mean 'matrix'?");
  expect_rejected("plan --scene " + write_scene("scael.yaml", good + "  - mesh: {file: part.obj, scael: 2}\n"),
                  "obstacles[1].mesh: unknown key 'scael' (line 7); did you mean 'scale'?");
  // A key of another metric type, and one an identity metric (the default type) does not read.
  expect_rejected(
      "plan --scene " +
          write_scene("beta.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                         "goal: [0.9, 0.5]", "metric: {type: diagonal, diagonal: [1, 2], beta: 3}")),
      "metric.beta (line 4): does not apply to a diagonal metric");
  expect_rejected(
      "plan --scene " + write_scene("notype.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                                         "goal: [0.9, 0.5]", "metric: {diagonal: [1, 2]}")),
      "the type defaults to identity");
  // A misspelt --set key is refused with the closest setting.
  expect_rejected("plan --env random_world_2d --set batch_sise=50",
                  "unknown setting 'batch_sise'; did you mean 'batch_size'?");
}

// A shipped robot scene with one piece of its text replaced, its URDF found from the copy.
std::string robot_scene_with(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(std::string(RITSTAR_SOURCE_DIR) + "/experiments/environments/" + name + ".yaml");
  const auto urdf = text.find("../robots/");
  text.replace(urdf, 10, std::string(RITSTAR_SOURCE_DIR) + "/experiments/robots/");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST_F(Cli, MisspeltRobotAndPlannerSectionsAreRefused) {
  expect_rejected(
      "plan --scene " + write_scene("armatrue.yaml", robot_scene_with("ur10_drill_6d", "  armature:", "  armatrue:")),
      "robot: unknown key 'armatrue' (line 15); did you mean 'armature'?");
  // The fuzzed case: without its planner section the 6-D scene would fall back to the 2-D/3-D
  // cache_resolution = 32 (32^6 nodes).
  expect_rejected(
      "plan --scene " + write_scene("planer.yaml", robot_scene_with("ur10_drill_6d", "\nplanner:", "\nplaner:")),
      "unknown key 'planer' (line 22); did you mean 'planner'?");
  expect_rejected(
      "plan --scene " +
          write_scene("setting.yaml", robot_scene_with("ur10_drill_6d", "cache_resolution:", "cache_resolutoin:")),
      "planner.cache_resolutoin (line 26): unknown setting 'cache_resolutoin'; did you mean 'cache_resolution'?");
  expect_rejected("plan --scene " + write_scene("fixed.yaml", robot_scene_with("tiago_bimanual_14d",
                                                                               "torso_lift_joint:", "torso_lift:")),
                  "robot.fixed_joints: unknown key 'torso_lift'");
  expect_rejected(
      "plan --scene " +
          write_scene("bounds.yaml",
                      robot_scene_with("ur10_drill_6d", "\nplanner:", "\nbounds: {lower: [0], upper: [1]}\nplanner:")),
      "bounds (line 22): does not apply to a robot scene");
  expect_rejected("plan --env ur10_drill_6d --set metric.type=identity --set metric.armature=1",
                  "--set metric.armature: does not apply");
  expect_rejected("plan --env ur10_drill_6d --set metric.beta=2", "unknown robot-scene setting 'metric.beta'");
}

TEST_F(Cli, MetricOverridesThatDoNotApplyOrHaveTheWrongLength) {
  expect_rejected("plan --env random_world_2d --set metric.diagonal=1,2",
                  "--set metric.diagonal: does not apply to the scene's identity metric");
  const std::string matrix =
      write_scene("matrix.yaml", scene("bounds: {lower: [0, 0], upper: [1, 1]}", "start: [0.1, 0.5]",
                                       "goal: [0.9, 0.5]", "metric: {type: matrix, matrix: [[2, 0], [0, 1]]}"));
  expect_rejected("plan --scene " + matrix + " --set metric.diagonal=1,2",
                  "--set metric.diagonal: does not apply to the scene's matrix metric");
  expect_rejected("plan --env diagonal_3d --set metric.diagonal=1,2",
                  "--set metric.diagonal: needs 3 entries (one per dimension), got 2");
  expect_rejected("plan --env varying_3d --set metric.center=0.5,0.5", "--set metric.center: needs 3 entries");
  expect_rejected("plan --env diagonal_3d --set metric.beta=3",
                  "--set metric.beta: does not apply to the scene's diagonal metric");
  expect_rejected("plan --env varying_3d --set metric.betta=3", "did you mean 'metric.beta'?");
  // With the type changed, the new type's overrides apply.
  auto env = load_builtin_environment("diagonal_3d", {{"metric.type", "radial"}, {"metric.beta", "3"}});
  EXPECT_NE(env->metric->describe().find("3 ||x - c||^2"), std::string::npos) << env->metric->describe();
}

// The error cites the line of the offending node: the matrix on line 8, not the document's first key.
TEST_F(Cli, NotSpdMatrixIsReportedAtItsOwnLine) {
  const std::string text =
      "# a comment\nbounds: {lower: [0, 0], upper: [1, 1]}\nstart: [0.1, 0.5]\ngoal: [0.9, 0.5]\n"
      "obstacles:\n  - box: {min: [0.4, 0.2], max: [0.6, 0.8]}\nmetric:\n  matrix: [[1, 2], [2, 1]]\n  type: matrix\n";
  expect_rejected("plan --scene " + write_scene("spd.yaml", text),
                  "spd.yaml: metric.matrix (line 8): the matrix is not positive definite");
}

TEST_F(Cli, UnknownOptionWithoutAValueIsNamedAsUnknown) {
  const Outcome o = run("list --bogus");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--bogus: unknown option for `ritstar list`"), std::string::npos) << o.err;
  const Outcome last = run("plan --env random_world_2d --seed");
  EXPECT_EQ(last.exit_code, 2);
  EXPECT_NE(last.err.find("--seed: needs a value"), std::string::npos) << last.err;
}

// A scene with a bad URDF fails on the command line with exit code 2 and a message naming it.
TEST(BadUrdfCli, ExitCodeTwo) {
  const test_support::ScratchDir scratch("ritstar_robots");
  const fs::path& dir = scratch.path();
  std::ofstream(dir / "bad.urdf") << "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
                                     "<parent link='ghost'/><child link='b'/><axis xyz='0 0 1'/>"
                                     "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  std::ofstream(dir / "scene.yaml") << "robot:\n  urdf: bad.urdf\nstart: [0]\ngoal: [0.5]\n";
  const Outcome o =
      test_support::run_ritstar("plan --scene " + (dir / "scene.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_NE(o.exit_code, -1);  // exited, not killed
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("bad.urdf"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("ghost"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace ritstar
