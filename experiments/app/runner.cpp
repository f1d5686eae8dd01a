#include "experiments/app/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>

#include "core/model/error.hpp"
#include "core/model/parallel.hpp"
#include "core/planners/memory_budget.hpp"
#include "core/search/planning_support.hpp"
#include "core/search/snapshot_recorder.hpp"
#include "experiments/app/directory_lock.hpp"
#include "experiments/app/planners.hpp"
#include "core/model/key_value.hpp"
#include "experiments/scenes/text_file.hpp"

namespace ritstar {
namespace fs = std::filesystem;

std::unique_ptr<Environment> load_environment(const std::string& spec, const KeyValues& metric_overrides) {
  const bool is_file = spec.find('/') != std::string::npos || spec.ends_with(".yaml") || spec.ends_with(".yml");
  return is_file ? load_scene_file(spec, metric_overrides) : load_builtin_environment(spec, metric_overrides);
}

namespace {

// The budget flags (`--time-limit`, `--max-batches`, or a config's protocol), checked before any
// work.
void check_budget(std::optional<double> time_limit_s, std::optional<int> max_batches) {
  if (time_limit_s && !(*time_limit_s > 0.0)) throw InputError("--time-limit", "must be positive");
  if (max_batches && *max_batches < 1) throw InputError("--max-batches", "must be at least 1");
}

// The budget set as values on settings resolved from the planner's defaults, the scene's planner
// defaults and the --set overrides: it wins over all of them, except over a campaign variant's
// own `set` (`own`), the most specific layer, which wins over the budget. Both values were
// checked (check_budget), so the settings stay valid.
PlannerSettings with_budget(PlannerSettings settings, std::optional<double> time_limit_s, std::optional<int> max_batches,
                            const KeyValues& own = {}) {
  const auto named = [&own](const char* key) {
    return std::any_of(own.begin(), own.end(), [key](const auto& kv) { return kv.first == key; });
  };
  if (time_limit_s && !named("time_limit")) settings.time_limit_s = *time_limit_s;
  if (max_batches && !named("max_batches")) settings.max_batches = *max_batches;
  return settings;
}

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool enabled) : total_(total), enabled_(enabled && total > 0) {}
  void tick() {
    const std::size_t done = ++done_;
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const double elapsed = clock_.elapsed();
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(total_ - done);
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total_));
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu trials, %.1f s elapsed, ETA %.1f s ", filled,
                 "##############################", width - filled, "", done, total_, elapsed, eta);
    if (done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  RunClock clock_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

std::string file_safe(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return out;
}

// The planner's own thread count: its `threads` setting where it has one (0: all cores, written
// as the count it means, so the scaling plot has a real abscissa), else 1.
int planner_threads(const PlannerSettings& settings, PlannerFamily family) {
  if (family != PlannerFamily::kBatchInformed) return 1;
  return settings.bit.threads > 0 ? settings.bit.threads : hardware_threads();
}

// Refuses settings whose up-front allocations (the metric cache, CARM's grid, a batch) exceed
// the memory limit for `concurrent` runs at once, before any work or output (issue 14). RIT*'s
// family is counted with CARM (the BIT* variants then get a conservative estimate); the OMPL
// bridge keeps no cache.
void check_run_memory(const Environment& env, const PlannerSettings& settings, PlannerFamily family,
                      std::size_t concurrent) {
  if (family == PlannerFamily::kOmpl) return;
  check_memory_demands(run_memory_demands(env.problem, settings, family == PlannerFamily::kBatchInformed,
                                          family != PlannerFamily::kInformedRrt),
                       memory_limit_bytes(settings), concurrent);
}

// The scene for plots: the bounds, the start and the goal, and the boxes (lower corner, upper
// corner; a point is written as both).
std::string scene_csv(const Environment& env) {
  const Problem& p = env.problem;
  const int d = p.dim();
  std::vector<std::string> header = {"kind"};
  for (const char* corner : {"l", "u"})
    for (int i = 0; i < d; ++i) header.push_back(corner + std::to_string(i));
  std::string out = csv_line(header);
  const auto row = [&](const std::string& kind, const double* lower, const double* upper) {
    std::vector<std::string> fields = {kind};
    for (int i = 0; i < d; ++i) fields.push_back(format_number(lower[i]));
    for (int i = 0; i < d; ++i) fields.push_back(format_number(upper[i]));
    out += csv_line(fields);
  };
  row("bounds", p.bounds.lower.data(), p.bounds.upper.data());
  row("start", p.start.data(), p.start.data());
  row("goal", p.goal.data(), p.goal.data());
  for (const auto& box : env.boxes)
    if (static_cast<int>(box.lower.size()) == d) row("box", box.lower.data(), box.upper.data());
  return out;
}

}  // namespace

std::string mesh_triangles_csv(const Environment& env) {
  std::string out = "mesh,x0,y0,z0,x1,y1,z1,x2,y2,z2\n";
  for (std::size_t m = 0; m < env.meshes.size(); ++m) {
    const TriangleMesh& mesh = env.meshes[m];
    for (const auto& triangle : mesh.triangles) {
      std::vector<std::string> fields = {std::to_string(m)};
      for (unsigned v : triangle)
        for (float c : mesh.vertices[v]) fields.push_back(format_number(c));
      out += csv_line(fields);
    }
  }
  return out;
}

namespace {

void write_snapshots(const fs::path& dir, const SnapshotRecorder& recorder, const Environment& env) {
  const fs::path sub = dir / "snapshots";
  fs::create_directories(sub);
  const int d = env.problem.dim();
  // c_best is the search's internal cost; sampled_set, sampled_cost and w<ij> are the set the
  // batch's samples were drawn from (SampledRegion), which the tree plot draws.
  std::vector<std::string> header = {"batch", "c_best", "carm_updates", "field_res", "sampled_set", "sampled_cost"};
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) header.emplace_back("w").append(std::to_string(i)).append(std::to_string(j));
  std::string index = csv_line(header);
  for (const SearchSnapshot& s : recorder.snapshots()) {
    const char* kind = s.sampled.kind == SampledSet::kUniform    ? "uniform"
                       : s.sampled.kind == SampledSet::kFallback ? "fallback"
                                                                 : "whitened";
    std::vector<std::string> fields = {std::to_string(s.batch),
                                       format_number(s.c_best),
                                       std::to_string(s.carm_updates),
                                       std::to_string(s.field_res),
                                       kind,
                                       format_number(s.sampled.cost)};
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) fields.push_back(format_number(s.sampled.whitening(i, j)));
    index += csv_line(fields);
    std::vector<std::string> tree_header = {"id", "status", "parent"};
    for (int i = 0; i < d; ++i) tree_header.emplace_back("q").append(std::to_string(i));
    std::string tree = csv_line(tree_header);
    for (std::size_t v = 0; v < s.parent.size(); ++v) {
      const char* status = s.status[v] == StateStatus::kVertex ? "vertex" : s.status[v] == StateStatus::kSample ? "sample" : "dead";
      std::vector<std::string> row = {std::to_string(v), status, std::to_string(s.parent[v])};
      for (int i = 0; i < d; ++i) row.push_back(format_number(s.states[v * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)]));
      tree += csv_line(row);
    }
    write_file_atomically((sub / ("tree_" + std::to_string(s.batch) + ".csv")).string(), tree);
    if (s.field_res > 0) {
      const Bounds& b = env.problem.bounds;
      std::string field = "x,y,scale\n";
      for (int j = 0; j < s.field_res; ++j)
        for (int i = 0; i < s.field_res; ++i) {
          const double x = b.lower[0] + (b.upper[0] - b.lower[0]) * i / (s.field_res - 1);
          const double y = b.lower[1] + (b.upper[1] - b.lower[1]) * j / (s.field_res - 1);
          field += format_number(x) + "," + format_number(y) + "," +
                   format_number(s.scale[static_cast<std::size_t>(j * s.field_res + i)]) + "\n";
        }
      write_file_atomically((sub / ("carm_" + std::to_string(s.batch) + ".csv")).string(), field);
    }
  }
  write_file_atomically((sub / "index.csv").string(), index);
}

// Everything that decides a campaign's results, as text: two runs (or shards) belong to the same
// campaign exactly when these texts agree.
struct ResolvedCampaign {
  CampaignSpec spec;
  std::vector<std::vector<std::unique_ptr<Environment>>> envs;  // [env][variant]: metric overrides differ
  // [env][variant]: for `cost_metric: scene` variants, the scene without the variant's own metric
  // overrides, whose metric the reported costs use; null otherwise.
  std::vector<std::vector<std::unique_ptr<Environment>>> cost_envs;
  std::vector<const PlannerSpec*> planners;                      // per variant
  std::vector<std::vector<PlannerSettings>> settings;            // [env][variant]
  std::vector<std::string> job_names;                            // every job of the whole campaign
  std::string identity;                                          // campaign.yaml without the shard line
};

struct Job {
  std::size_t env, variant;
  int trial;
};

std::vector<Job> all_jobs(const CampaignSpec& spec) {
  std::vector<Job> jobs;
  for (std::size_t e = 0; e < spec.envs.size(); ++e)
    for (std::size_t v = 0; v < spec.variants.size(); ++v)
      for (int t = 0; t < spec.trials; ++t) jobs.push_back({e, v, t});
  return jobs;
}

ResolvedCampaign resolve(const CampaignSpec& spec) {
  ResolvedCampaign r;
  r.spec = spec;
  if (spec.envs.empty()) throw InputError("--envs", "name at least one environment");
  if (spec.variants.empty()) throw InputError("--planners", "name at least one planner");
  if (spec.trials < 1) throw InputError("--trials", "must be at least 1");
  const KeyValues common = parse_assignments(spec.set);
  check_budget(spec.time_limit_s, spec.max_batches);
  for (const auto& v : spec.variants) r.planners.push_back(&find_planner(v.planner));
  // Every key must change something: a common one for some planner, a variant's own for its own.
  check_settings_apply(common, r.planners);
  for (std::size_t v = 0; v < spec.variants.size(); ++v)
    check_settings_apply(parse_assignments(spec.variants[v].set), {r.planners[v]});
  std::vector<std::string> env_names(spec.envs.size());
  r.envs.resize(spec.envs.size());
  r.settings.resize(spec.envs.size());
  r.cost_envs.resize(spec.envs.size());
  for (std::size_t e = 0; e < spec.envs.size(); ++e) {
    for (std::size_t v = 0; v < spec.variants.size(); ++v) {
      KeyValues overrides = common;
      const KeyValues own = parse_assignments(spec.variants[v].set);
      overrides.insert(overrides.end(), own.begin(), own.end());
      r.envs[e].push_back(load_environment(spec.envs[e], metric_overrides(overrides)));
      r.cost_envs[e].emplace_back();
      if (spec.variants[v].cost_under_scene_metric) {
        r.cost_envs[e][v] = load_environment(spec.envs[e], metric_overrides(common));
        r.envs[e][v]->problem.report_metric = r.cost_envs[e][v]->metric.get();
      }
      r.settings[e].push_back(with_budget(resolve_settings(*r.planners[v], *r.envs[e][v], overrides), spec.time_limit_s,
                                          spec.max_batches, own));
    }
    env_names[e] = r.envs[e][0]->name;
  }
  std::ostringstream id;
  id << "campaign: \"" << spec.name << "\"\n";
  id << "config: \"" << spec.config_file << "\"\n";
  id << "report: " << spec.report << "\n";
  id << "quick: " << (spec.quick ? "true" : "false") << "\n";
  id << "trials: " << spec.trials << "\n";
  id << "base_seed: " << spec.seed << "\n";
  id << "seeds: \"trial i uses base_seed + i\"\n";
  id << "environments:\n";
  for (std::size_t e = 0; e < spec.envs.size(); ++e) {
    id << "  - name: " << env_names[e] << "\n    source: \"" << r.envs[e][0]->file << "\"\n";
  }
  id << "variants:\n";
  for (std::size_t v = 0; v < spec.variants.size(); ++v) {
    id << "  - label: " << spec.variants[v].label << "\n    planner: " << spec.variants[v].planner << "\n";
    for (std::size_t e = 0; e < spec.envs.size(); ++e) {
      id << "    " << env_names[e] << ":\n";
      id << "      metric: \"" << r.envs[e][v]->metric->describe() << "\"\n";
      if (r.cost_envs[e][v]) id << "      cost_metric: \"" << r.cost_envs[e][v]->metric->describe() << "\"\n";
      for (const auto& [k, val] : settings_to_key_values(r.settings[e][v], r.planners[v]->family))
        id << "      " << k << ": " << val << "\n";
    }
  }
  id << "paper:" << (spec.paper.empty() ? " []" : "") << "\n";
  for (const auto& p : spec.paper)
    id << "  - {env: " << p.env << ", planner: " << p.planner << ", column: " << p.column << ", value: " << format_number(p.value) << "}\n";
  id << "jobs:\n";
  for (const Job& job : all_jobs(spec)) {
    const std::string name = file_safe(env_names[job.env] + "__" + spec.variants[job.variant].label + "__" + std::to_string(job.trial)) + ".csv";
    r.job_names.push_back(name);
    id << "  - " << name << "\n";
  }
  r.identity = id.str();
  return r;
}

std::string strip_shard(const std::string& campaign) {
  const auto pos = campaign.find("shard: ");
  if (pos != 0) return campaign;
  return campaign.substr(campaign.find('\n') + 1);
}

// The trial file: its first line is the trials.csv row, the rest its progress.csv rows.
std::string trial_file_text(const TrialRecord& record) { return csv_line(trial_row(record)) + progress_rows(record); }

// Where and when a campaign ran: the host (hosts, comma-separated, for merged shards of several)
// and its start in UTC (the earliest, for a resumed campaign and for merged shards). OMPL's logs
// report both ("Running on", "Starting at").
struct RunOrigin {
  std::string host;
  std::string started;
  // The programs that wrote the trials, "; "-separated: a resumed run's earlier program (its
  // metadata.yaml) and this one, or every merged shard's. Empty: this program alone.
  std::string programs;
  // Whether every trial's phase times (time_*_s) are in its run clock's seconds, as this program
  // writes them (RunContext::finish); programs before it left them in wall seconds under
  // clock=thread_cpu too, and their metadata.yaml lacks kPhaseTimesKey. The report's runtime
  // profile reads it.
  bool phase_times_on_run_clock = true;
};

// `programs` with `program` added unless it is already one of them.
std::string with_program(const std::string& programs, const std::string& program) {
  if (program.empty()) return programs;
  std::string rest = programs;
  while (!rest.empty()) {
    const auto end = rest.find("; ");
    if (rest.substr(0, end) == program) return programs;
    rest = end == std::string::npos ? "" : rest.substr(end + 2);
  }
  return programs.empty() ? program : programs + "; " + program;
}

// This run's origin; a directory resumed keeps the start its metadata.yaml already records
// (ISO 8601 UTC times compare as text), and the trials it already holds keep their programs'
// phase clock.
RunOrigin run_origin(const fs::path& dir) {
  RunOrigin origin{host_name(), utc_timestamp(), "", true};
  const std::string earlier = dir.empty() ? "" : metadata_value((dir / "metadata.yaml").string(), "started");
  if (!earlier.empty() && earlier < origin.started) origin.started = earlier;
  if (!dir.empty()) origin.programs = with_program(metadata_value((dir / "metadata.yaml").string(), "program"), program_version());
  std::error_code ec;
  if (!dir.empty() && fs::is_directory(dir / "trials") && !fs::is_empty(dir / "trials", ec) &&
      !phase_times_on_run_clock((dir / "metadata.yaml").string()))
    origin.phase_times_on_run_clock = false;
  return origin;
}

std::string machine_metadata(int threads, const RunOrigin& origin) {
  std::ostringstream out;
  out << "program: \"" << (origin.programs.empty() ? program_version() : origin.programs) << "\"\n";
  out << "build: \"" << build_description() << "\"\n";
  out << "cpu: \"" << cpu_model() << "\"\n";
  out << "threads: " << threads << "\n";
  out << "host: \"" << origin.host << "\"\n";
  out << "started: \"" << origin.started << "\"\n";
  out << "peak_resident_kb: " << peak_resident_kb() << "\n";
  if (origin.phase_times_on_run_clock) out << kPhaseTimesKey << ": " << kPhaseTimesOnRunClock << "\n";
  return out.str();
}

// Writes trials.csv, progress.csv, summary.md and metadata.yaml from the trial files present.
BenchOutcome aggregate(const fs::path& dir, const std::vector<std::string>& job_names, const std::string& campaign_text,
                       int threads, const RunOrigin& origin, std::ostream& log) {
  BenchOutcome outcome;
  std::string trials = csv_line(trial_columns()), progress = progress_header();
  for (const std::string& name : job_names) {
    const fs::path file = dir / "trials" / name;
    if (!fs::exists(file)) continue;
    const std::string text = read_text_file(file.string());
    const auto newline = text.find('\n');
    const std::string row = text.substr(0, newline);
    trials += row + "\n";
    progress += text.substr(newline + 1);
    outcome.rows.push_back(split_fields(row));
  }
  const std::string summary = summary_markdown(summarise_rows(outcome.rows));
  write_file_atomically((dir / "trials.csv").string(), trials);
  write_file_atomically((dir / "progress.csv").string(), progress);
  write_file_atomically((dir / "summary.md").string(), "# Benchmark summary\n\n" + summary);
  write_file_atomically((dir / "metadata.yaml").string(), machine_metadata(threads, origin) + campaign_text);
  log << summary;
  return outcome;
}

// Keeps the items of `items` whose name is in `wanted` (all of them when wanted is empty).
template <class Item, class Name>
void select_from_config(const std::vector<std::string>& wanted, const std::string& flag, const std::string& config,
                        std::vector<Item>& items, const Name& name) {
  if (wanted.empty()) return;
  for (const auto& w : wanted) {
    if (std::none_of(items.begin(), items.end(), [&](const Item& item) { return name(item) == w; })) {
      std::string known;
      for (const auto& item : items) known += (known.empty() ? "" : ", ") + name(item);
      throw InputError(flag, "'" + w + "' is not in " + config + " (it has: " + known + ")");
    }
  }
  std::vector<Item> kept;
  for (const auto& item : items)
    if (std::find(wanted.begin(), wanted.end(), name(item)) != wanted.end()) kept.push_back(item);
  items = std::move(kept);
}

}  // namespace

BenchOutcome run_bench(const RunOptions& options, std::ostream& log) {
  // The campaign, from the config file or from the flags.
  CampaignSpec spec;
  if (!options.config.empty()) {
    spec = load_campaign_config(options.config, options.quick);
    // Flags given beside --config refine it: --envs and --planners keep a subset, in the file's
    // order, and a name the file does not have is an error rather than silently ignored.
    select_from_config(options.envs, "--envs", options.config, spec.envs,
                       [](const std::string& env) -> const std::string& { return env; });
    select_from_config(options.planners, "--planners", options.config, spec.variants,
                       [](const Variant& v) -> const std::string& { return v.label; });
    for (const auto& s : options.set) spec.set.push_back(s);
    if (options.time_limit_s) spec.time_limit_s = options.time_limit_s;
    if (options.max_batches) spec.max_batches = options.max_batches;
  } else {
    spec.envs = options.envs;
    for (const auto& p : options.planners) spec.variants.push_back({p, p, {}});
    spec.trials = options.trials;
    spec.seed = options.seed;
    spec.set = options.set;
    spec.time_limit_s = options.time_limit_s;
    spec.max_batches = options.max_batches;
  }
  // Validate everything before doing any work or writing anything.
  const ResolvedCampaign campaign = resolve(spec);
  const Shard shard = options.shard.value_or(Shard{});
  const std::string campaign_text =
      (shard.count > 1 ? "shard: " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + "\n" : std::string()) +
      campaign.identity;
  const int threads = options.threads > 0 ? options.threads : hardware_threads();
  const std::size_t concurrent = std::min<std::size_t>(static_cast<std::size_t>(threads), all_jobs(spec).size());
  for (std::size_t e = 0; e < spec.envs.size(); ++e)
    for (std::size_t v = 0; v < spec.variants.size(); ++v)
      check_run_memory(*campaign.envs[e][v], campaign.settings[e][v], campaign.planners[v]->family, concurrent);
  const bool persist = !options.out_dir.empty();
  const fs::path dir(options.out_dir);
  const auto check_results_dir = [&] {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw InputError("--out " + options.out_dir, "exists and is not a directory");
    if (fs::exists(dir / "campaign.yaml")) {
      if (!same_campaign(read_text_file((dir / "campaign.yaml").string()), campaign_text))
        throw InputError("--out " + options.out_dir,
                         "holds results of a different campaign (settings, seeds, trials or shard differ); "
                         "use another directory");
    } else if (fs::exists(dir / "trials")) {
      throw InputError("--out " + options.out_dir, "holds trial files but no campaign.yaml; use another directory");
    }
  };
  // One writer at a time (directory_lock.hpp), held until the results are written. The directory
  // is checked again once locked: another campaign may have written it in between.
  std::optional<DirectoryLock> lock;
  if (persist) {
    check_results_dir();
    fs::create_directories(dir);
    lock.emplace(dir, "--out " + options.out_dir);
    check_results_dir();
  }

  const RunOrigin origin = run_origin(persist ? dir : fs::path());
  const std::vector<Job> jobs = all_jobs(spec);
  std::vector<std::size_t> todo;
  std::size_t resumed = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!shard.owns(j)) continue;
    if (persist && fs::exists(dir / "trials" / campaign.job_names[j])) {
      ++resumed;
      continue;
    }
    todo.push_back(j);
  }
  if (persist) {
    fs::create_directories(dir / "trials");
    write_file_atomically((dir / "campaign.yaml").string(), campaign_text);
    if (resumed > 0) log << "resuming: " << resumed << " finished trials kept, " << todo.size() << " to run\n";
  }

  std::vector<TrialRecord> records(todo.size());
  ProgressBar bar(todo.size(), options.show_progress);
  parallel_for_each_index(todo.size(), threads, [&](std::size_t i) {
    const Job& job = jobs[todo[i]];
    TrialRecord& record = records[i];
    const Environment& env = *campaign.envs[job.env][job.variant];
    record.env = env.name;
    record.planner = spec.variants[job.variant].label;
    record.trial = job.trial;
    record.seed = spec.seed + static_cast<std::uint64_t>(job.trial);
    record.threads = planner_threads(campaign.settings[job.env][job.variant], campaign.planners[job.variant]->family);
    auto planner = make_planner(*campaign.planners[job.variant], campaign.settings[job.env][job.variant]);
    record.result = planner->solve(env.problem, record.seed);
    // One file per finished trial, renamed into place: an interrupt never leaves half a trial.
    if (persist) {
      try {
        write_file_atomically((dir / "trials" / campaign.job_names[todo[i]]).string(), trial_file_text(record));
      } catch (const InputError& e) {
        // A full or read-only filesystem mid-campaign: the trials already renamed into place are
        // whole, and a rerun of the same command resumes from them.
        throw InputError(e.input(), e.problem() + " (the finished trials in " + options.out_dir +
                                        " are kept: make room and rerun the same command to resume)");
      }
    }
    bar.tick();
  });

  BenchOutcome outcome;
  if (persist) {
    // Half-written files of an interrupted run are never read; clear them away.
    for (const auto& entry : fs::directory_iterator(dir / "trials"))
      if (entry.path().extension() == ".tmp") fs::remove(entry.path());
    std::vector<std::string> owned;
    for (std::size_t j = 0; j < jobs.size(); ++j)
      if (shard.owns(j)) owned.push_back(campaign.job_names[j]);
    outcome = aggregate(dir, owned, campaign_text, threads, origin, log);
    log << "results written to " << options.out_dir << "\n";
  } else {
    for (const auto& r : records) outcome.rows.push_back(trial_row(r));
    log << summary_markdown(summarise_rows(outcome.rows));
  }
  outcome.ran = todo.size();
  outcome.resumed = resumed;
  return outcome;
}

BenchOutcome merge_shards(const std::string& out_dir, const std::vector<std::string>& shard_dirs, std::ostream& log) {
  if (shard_dirs.empty()) throw InputError("ritstar merge", "name at least one shard directory");
  std::string identity;
  std::vector<std::string> job_names;
  std::map<std::string, std::string> owner;  // trial file -> shard directory
  std::vector<std::string> hosts;
  RunOrigin origin;
  for (const auto& shard_dir : shard_dirs) {
    const fs::path campaign_file = fs::path(shard_dir) / "campaign.yaml";
    if (!fs::exists(campaign_file)) throw InputError(shard_dir, "has no campaign.yaml (not a results directory)");
    const std::string text = strip_shard(read_text_file(campaign_file.string()));
    if (identity.empty()) {
      identity = text;
      std::stringstream in(text.substr(text.find("jobs:\n") + 6));
      std::string line;
      while (std::getline(in, line))
        if (line.rfind("  - ", 0) == 0) job_names.push_back(line.substr(4));
    } else if (!same_campaign(text, identity)) {
      throw InputError(shard_dir, "belongs to a different campaign than " + shard_dirs.front() + " (settings, seeds or trials differ)");
    }
    const std::string metadata = (fs::path(shard_dir) / "metadata.yaml").string();
    const std::string host = metadata_value(metadata, "host"), started = metadata_value(metadata, "started");
    // The merged metadata names the programs that ran the trials, not the one that merged them.
    origin.programs = with_program(origin.programs, metadata_value(metadata, "program"));
    if (!phase_times_on_run_clock(metadata)) origin.phase_times_on_run_clock = false;
    if (!host.empty() && std::find(hosts.begin(), hosts.end(), host) == hosts.end()) hosts.push_back(host);
    if (!started.empty() && (origin.started.empty() || started < origin.started)) origin.started = started;
    if (!fs::exists(fs::path(shard_dir) / "trials")) continue;
    for (const auto& entry : fs::directory_iterator(fs::path(shard_dir) / "trials")) {
      if (entry.path().extension() != ".csv") continue;
      const std::string name = entry.path().filename().string();
      const auto [it, inserted] = owner.emplace(name, shard_dir);
      if (!inserted) throw InputError(shard_dir, "overlaps " + it->second + ": both hold trial " + name);
    }
  }
  std::sort(hosts.begin(), hosts.end());
  for (const auto& host : hosts) origin.host += (origin.host.empty() ? "" : ",") + host;
  if (origin.host.empty()) origin.host = "unknown";
  if (origin.started.empty()) origin.started = "unknown date";
  const fs::path dir(out_dir);
  if (fs::exists(dir / "campaign.yaml") || fs::exists(dir / "trials"))
    throw InputError(out_dir, "already holds results; merge into a new directory");
  // No shard may be written while it is merged, nor the merged directory by two merges at once.
  std::vector<std::unique_ptr<DirectoryLock>> shard_locks;
  for (const auto& shard_dir : shard_dirs) shard_locks.push_back(std::make_unique<DirectoryLock>(shard_dir, shard_dir));
  fs::create_directories(dir);
  const DirectoryLock lock(dir, "--out " + out_dir);
  if (fs::exists(dir / "campaign.yaml") || fs::exists(dir / "trials"))
    throw InputError(out_dir, "already holds results; merge into a new directory");
  fs::create_directories(dir / "trials");
  for (const auto& [name, shard_dir] : owner)
    fs::copy_file(fs::path(shard_dir) / "trials" / name, dir / "trials" / name);
  write_file_atomically((dir / "campaign.yaml").string(), identity);
  BenchOutcome outcome = aggregate(dir, job_names, identity, hardware_threads(), origin, log);
  log << "merged " << owner.size() << " of " << job_names.size() << " trials into " << out_dir << "\n";
  return outcome;
}

TrialRecord run_plan(const RunOptions& options, std::ostream& log) {
  if (options.envs.size() != 1) throw InputError("--env", "name exactly one environment or scene file");
  if (options.planners.size() != 1) throw InputError("--planner", "name exactly one planner");
  const KeyValues overrides = parse_assignments(options.set);
  check_budget(options.time_limit_s, options.max_batches);
  const PlannerSpec& spec = find_planner(options.planners[0]);
  check_settings_apply(overrides, {&spec});
  auto env = load_environment(options.envs[0], metric_overrides(overrides));
  PlannerSettings settings = with_budget(resolve_settings(spec, *env, overrides), options.time_limit_s, options.max_batches);
  std::optional<SnapshotRecorder> recorder;
  if (options.snapshots_every > 0) {
    if (spec.family != PlannerFamily::kBatchInformed && spec.family != PlannerFamily::kApt)
      throw InputError("--snapshots", "only the batch-informed planners (rit, bit, the rit_* ablations, apt) record "
                                      "snapshots, not " + spec.name);
    if (options.out_dir.empty()) throw InputError("--snapshots", "needs --out DIR to write them to");
    recorder.emplace(options.snapshots_every);
    settings.snapshots = &*recorder;
  }
  if (!options.out_dir.empty()) {
    std::error_code ec;
    if (fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec))
      throw InputError("--out " + options.out_dir, "exists and is not a directory");
  }
  check_run_memory(*env, settings, spec.family, 1);
  // One writer at a time (directory_lock.hpp), as bench and merge: a directory that exists is
  // locked before planning, so that a plan into one another process is writing is refused at once;
  // a new one (bad input leaves none behind) once it is made, before the files are written.
  std::optional<DirectoryLock> lock;
  std::error_code exists_error;
  if (!options.out_dir.empty() && fs::is_directory(options.out_dir, exists_error))
    lock.emplace(options.out_dir, "--out " + options.out_dir);
  auto planner = make_planner(spec, settings);
  TrialRecord record{env->name, spec.name, 0, options.seed, {}, planner_threads(settings, spec.family)};
  ImprovementCallback print;
  if (options.print_improvements) {
    print = [&log](const ProgressPoint& p) {
      log << "t = " << format_number(p.time_s) << " s  batch " << p.iterations << "  best cost "
          << format_number(p.best_cost) << "\n";
    };
  }
  record.result = planner->solve(env->problem, options.seed, print);
  const PlanResult& r = record.result;
  if (r.success) {
    log << "solved: initial cost " << format_number(r.initial_cost) << " after " << format_number(r.time_to_first_s)
        << " s, final cost " << format_number(r.final_cost) << ", " << r.path.size() << " waypoints, "
        << r.counters.batches << " batches in " << format_number(r.wall_s) << " s\n";
  } else {
    log << "no solution after " << r.counters.batches << " batches (" << format_number(r.wall_s) << " s)\n";
  }
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    if (!lock) lock.emplace(options.out_dir, "--out " + options.out_dir);
    const fs::path dir(options.out_dir);
    if (r.success) write_file_atomically((dir / "path.csv").string(), path_csv(r.path));
    write_file_atomically((dir / "trace.csv").string(), trace_csv(r));
    std::ostringstream meta;
    meta << machine_metadata(1, run_origin({})) << "seed: " << options.seed << "\nenvironment: " << env->name
         << "\nsource: \"" << env->file << "\"\nmetric: \"" << env->metric->describe() << "\"\nplanner: " << spec.name
         << "\nsettings:\n";
    for (const auto& [k, v] : settings_to_key_values(settings, spec.family)) meta << "  " << k << ": " << v << "\n";
    write_file_atomically((dir / "metadata.yaml").string(), meta.str());
    write_file_atomically((dir / "trials.csv").string(), trials_csv({record}));
    write_file_atomically((dir / "scene.csv").string(), scene_csv(*env));
    write_file_atomically((dir / "scene_meshes.csv").string(), mesh_triangles_csv(*env));
    if (recorder) write_snapshots(dir, *recorder, *env);
    log << "results written to " << options.out_dir << "\n";
  }
  return record;
}

}  // namespace ritstar
