#pragma once
// Result files: trials.csv, progress.csv, summary.md, metadata.yaml, path.csv, trace.csv. Every
// file is written to a temporary name and renamed into place, so a reader never sees half a file.
#include <string>
#include <vector>

#include "core/model/result.hpp"
#include "experiments/scenes/environment.hpp"

namespace ritstar {

struct TrialRecord {
  std::string env;
  std::string planner;
  int trial = 0;
  std::uint64_t seed = 0;
  PlanResult result;
  // Threads the planner itself ran on (its `threads` setting where it has one, else 1) -- not the
  // campaign's trial-level parallelism (`bench --threads`). The last column of trials.csv, read by
  // the report's speed-up plot.
  int threads = 1;
};

// Columns of trials.csv; the timing columns are the ones that may differ between two runs of the
// same seed.
const std::vector<std::string>& trial_columns();
bool is_timing_column(const std::string& column);
std::vector<std::string> trial_row(const TrialRecord& record);

void write_file_atomically(const std::string& path, const std::string& content);
std::string trials_csv(const std::vector<TrialRecord>& records);
std::string progress_csv(const std::vector<TrialRecord>& records);

struct SummaryRow {
  std::string env, planner;
  int trials = 0, successes = 0;
  double t_init_min = 0, t_init_median = 0, c_init_median = 0, c_final_median = 0;
};
std::vector<SummaryRow> summarise(const std::vector<TrialRecord>& records);
// The same from trials.csv rows (text fields in trial_columns() order).
std::vector<SummaryRow> summarise_rows(const std::vector<std::vector<std::string>>& rows);
// The paper's benchmark-table columns (Table IV) as a Markdown table.
std::string summary_markdown(const std::vector<SummaryRow>& rows);

std::string path_csv(const Path& path);
std::string trace_csv(const PlanResult& result);

double median(std::vector<double> values);
std::string format_number(double value);  // shortest round-trip text; "nan", "inf"

// Build and machine facts for metadata files.
std::string program_version();
std::string build_description();
std::string cpu_model();

}  // namespace ritstar
