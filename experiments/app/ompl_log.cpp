#include "experiments/app/ompl_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "core/model/error.hpp"
#include "experiments/app/results_io.hpp"
#include "experiments/scenes/text_file.hpp"

namespace ritstar {
namespace fs = std::filesystem;
namespace {

// One run property: its OMPL name and type, and the trials.csv column it comes from.
struct RunProperty {
  const char* name;
  const char* type;
  const char* column;
};

// OMPL 1.5's PlannerStatus order: 4 = Timeout, 6 = Exact solution.
constexpr const char* kStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|"
    "Exact solution|Crash|Abort|Infeasible";

}  // namespace

std::vector<std::string> write_ompl_logs(const std::string& dir_text, std::ostream& log) {
  const fs::path dir(dir_text);
  const CsvTable trials = read_csv_file((dir / "trials.csv").string());
  const CsvTable progress = read_csv_file((dir / "progress.csv").string());
  const std::size_t c_env = trials.require("env"), c_planner = trials.require("planner"),
                    c_trial = trials.require("trial"), c_seed = trials.require("seed"),
                    c_success = trials.require("success"), c_wall = trials.require("wall_s");
  const std::vector<RunProperty> properties = {
      {"time", "REAL", "wall_s"},
      {"riemannian cost", "REAL", "c_final"},
      {"initial cost", "REAL", "c_init"},
      {"first solution time", "REAL", "t_init_s"},
      {"graph states", "INTEGER", "vertices"},
      {"collision checks", "INTEGER", "collision_checks"},
      {"edges considered", "INTEGER", "edges_considered"},
      {"iterations", "INTEGER", "batches"},
      {"seed", "INTEGER", "seed"},
  };
  std::vector<std::size_t> property_columns;
  for (const auto& p : properties) property_columns.push_back(trials.require(p.column));
  const std::size_t p_env = progress.require("env"), p_planner = progress.require("planner"),
                    p_trial = progress.require("trial"), p_t = progress.require("t_s"),
                    p_cost = progress.require("best_cost"), p_it = progress.require("iterations");

  // Group rows by environment, then planner, in first-seen order.
  std::vector<std::string> envs;
  std::map<std::string, std::vector<std::string>> planners;
  for (const auto& r : trials.rows) {
    if (std::find(envs.begin(), envs.end(), r[c_env]) == envs.end()) envs.push_back(r[c_env]);
    auto& list = planners[r[c_env]];
    if (std::find(list.begin(), list.end(), r[c_planner]) == list.end()) list.push_back(r[c_planner]);
  }
  std::map<std::string, std::vector<const std::vector<std::string>*>> steps;  // env/planner/trial
  for (const auto& r : progress.rows) steps[r[p_env] + "/" + r[p_planner] + "/" + r[p_trial]].push_back(&r);

  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::string metadata =
      fs::exists(dir / "metadata.yaml") ? read_text_file((dir / "metadata.yaml").string()) : std::string();
  double total = 0.0, time_limit = 0.0;
  for (const auto& r : trials.rows) {
    total += field_number(r[c_wall]);
    time_limit = std::max(time_limit, field_number(r[c_wall]));
  }
  std::vector<std::string> written;
  fs::create_directories(dir / "ompl");
  for (const auto& env : envs) {
    std::ostringstream out;
    out << "ritstar version 0.1.0\n";
    out << "Experiment " << env << "\n";
    out << "0 experiment properties\n";
    out << "Running on " << host << "\n";
    out << "Starting at " << "unknown date\n";
    out << "<<<|\n" << "ritstar results of " << dir_text << " (environment " << env << ")\n" << metadata << "|>>>\n";
    out << "<<<|\n" << cpu_model() << "\n|>>>\n";
    std::string seed = "0";
    int runs = 0;
    for (const auto& r : trials.rows)
      if (r[c_env] == env) {
        if (r[c_trial] == "0") seed = r[c_seed];
        ++runs;
      }
    out << seed << " is the random seed\n";
    out << format_number(time_limit) << " seconds per run\n";
    out << "0 MB per run\n";
    out << format_number(total) << " seconds spent to collect the data\n";
    out << "1 enum type\n" << kStatusEnum << "\n";
    out << planners[env].size() << " planners\n";
    for (const auto& planner : planners[env]) {
      std::vector<const std::vector<std::string>*> rows;
      for (const auto& r : trials.rows)
        if (r[c_env] == env && r[c_planner] == planner) rows.push_back(&r);
      out << "geometric_" << planner << "\n";
      out << "0 common properties\n";
      out << properties.size() + 2 << " properties for each run\n";
      for (const auto& p : properties) out << p.name << " " << p.type << "\n";
      out << "solved BOOLEAN\nstatus ENUM\n";
      out << rows.size() << " runs\n";
      for (const auto* r : rows) {
        for (std::size_t i = 0; i < properties.size(); ++i) out << (*r)[property_columns[i]] << "; ";
        const bool solved = (*r)[c_success] == "1";
        out << (solved ? 1 : 0) << "; " << (solved ? 6 : 4) << "; \n";
      }
      // Progress properties, alphabetically as OMPL writes them.
      out << "3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n";
      out << rows.size() << " runs\n";
      for (const auto* r : rows) {
        for (const auto* s : steps[env + "/" + planner + "/" + (*r)[c_trial]])
          out << (*s)[p_cost] << "," << (*s)[p_it] << "," << (*s)[p_t] << ",;";
        out << "\n";
      }
      out << ".\n";
    }
    const std::string path = (dir / "ompl" / (env + ".log")).string();
    write_file_atomically(path, out.str());
    written.push_back(path);
    log << "wrote " << path << " (" << runs << " runs)\n";
  }
  return written;
}

}  // namespace ritstar
