#pragma once
// `ritstar plan` and `ritstar bench`: load, validate everything, run, then write the results.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiments/app/campaign.hpp"
#include "experiments/app/results_io.hpp"

namespace ritstar {

struct Environment;

struct RunOptions {
  std::vector<std::string> envs;      // built-in names or scene-file paths
  std::vector<std::string> planners;
  int trials = 10;
  std::uint64_t seed = 60;            // trial i uses seed + i (the paper's base seed is 60)
  int threads = 0;                    // <= 0: all cores
  std::vector<std::string> set;       // key=value overrides
  std::optional<double> time_limit_s;
  std::optional<int> max_batches;
  std::string out_dir;
  bool show_progress = false;         // a progress bar with ETA on stderr
  bool print_improvements = false;    // `plan`: print the best cost each time it improves
  std::string config;                 // `bench --config FILE`: the campaign comes from the file;
                                      // non-empty envs / planners then select from its
                                      // environments / variant labels
  bool quick = false;                 // with config: the file's quick budget
  std::optional<Shard> shard;         // run only this slice of the campaign
  int snapshots_every = 0;            // `plan --snapshots N`: record the search every N batches
};

// What a campaign run leaves: every trial row of the campaign (or shard) that is finished, in
// job order, as the text fields of trials.csv, and how many ran now or were kept from before.
struct BenchOutcome {
  std::vector<std::vector<std::string>> rows;
  std::size_t ran = 0;
  std::size_t resumed = 0;
};

// Loads an environment given as a built-in name or a path to a scene file.
std::unique_ptr<Environment> load_environment(const std::string& spec, const KeyValues& metric_overrides);

// Runs every (env, variant, trial) and, when out_dir is set, keeps one file per finished trial in
// out_dir/trials/ (written atomically), so the same command re-run after an interrupt runs only
// the missing trials; then writes trials.csv, progress.csv, summary.md and metadata.yaml. All
// input is validated before any work or output; a directory holding a different campaign is
// refused.
BenchOutcome run_bench(const RunOptions& options, std::ostream& log);

// Combines shard directories of one campaign into out_dir; refuses shards of different campaigns
// and shards that hold the same trial.
BenchOutcome merge_shards(const std::string& out_dir, const std::vector<std::string>& shard_dirs, std::ostream& log);

// Plans once and writes path.csv, trace.csv and metadata.yaml to out_dir (when not empty). With
// snapshots_every > 0 (BIT*/RIT* and the planners built on them only) it also writes
// out_dir/snapshots/: index.csv (batch, internal best cost, CARM updates, and the set the batch
// was sampled from: its kind, cost and whitening W), tree_<batch>.csv (every state: id, status,
// parent, q0..) and, in 2-D, carm_<batch>.csv (the scale s(x) on a grid); and out_dir/scene.csv
// (bounds, start, goal, boxes) and out_dir/scene_meshes.csv (mesh_triangles_csv).
TrialRecord run_plan(const RunOptions& options, std::ostream& log);

// The scene's mesh obstacles for plots, one triangle a row in world coordinates:
// mesh (its index in the file's order), x0,y0,z0, x1,y1,z1, x2,y2,z2. A header only without meshes.
std::string mesh_triangles_csv(const Environment& env);

}  // namespace ritstar
