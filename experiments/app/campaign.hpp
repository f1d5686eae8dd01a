#pragma once
// A campaign: environments x variants (a planner with its own overrides) x trials, from the
// command line or from a config file (experiments/configs/). Results live in a directory with one
// file per finished trial, so an interrupted campaign resumes where it stopped and shards of one
// campaign can be merged.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/scenes/environment.hpp"

namespace ritstar {

struct Variant {
  std::string label;             // the name results carry in their `planner` column
  std::string planner;           // a registered planner
  std::vector<std::string> set;  // its own key=value overrides (metric.* ones reach the scene)
  // `cost_metric: scene`: report costs under the scene's metric without this variant's own
  // metric.* overrides (the oracle), not under the metric it planned with; `run` (default): the
  // metric it planned with.
  bool cost_under_scene_metric = false;
};

struct PaperNumber {
  std::string env, planner, column;  // column: t_init_min, t_init_median, c_init_median, c_final_median, ...
  double value = 0.0;
};

struct CampaignSpec {
  std::string name = "bench";
  std::string description;
  std::string config_file;
  std::string report = "benchmark";  // which report layout `ritstar report` renders
  std::vector<std::string> envs;
  std::vector<Variant> variants;
  int trials = 10;
  std::uint64_t seed = 60;
  std::vector<std::string> set;  // overrides for every variant
  std::optional<double> time_limit_s;
  std::optional<int> max_batches;
  bool quick = false;
  std::vector<PaperNumber> paper;
};

// Reads a config file; with quick, its `quick:` block scales trials and budgets down.
// Throws InputError naming the file and the key.
CampaignSpec load_campaign_config(const std::string& path, bool quick);

struct Shard {
  int index = 1;  // 1-based
  int count = 1;
  bool owns(std::size_t job) const noexcept { return job % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1); }
};
// Parses "i/N" with 1 <= i <= N; throws InputError("--shard", ...).
Shard parse_shard(const std::string& text);

}  // namespace ritstar
