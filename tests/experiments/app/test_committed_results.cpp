// Committed results regenerate (issue 17): `ritstar report` on a copy of a results directory made
// by `ritstar thin` (trials.csv, the thinned progress.csv, campaign.yaml, metadata.yaml) prints
// the same tables as on the original, and every directory under experiments/results/ regenerates
// its committed report/report.md and report/tables.tex from its committed files.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "experiments/app/thin_progress.hpp"
#include "tests/support/binary_runner.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;
using test_support::run_ritstar;
using test_support::slurp;

// report.md without what names the directory (its title) or depends on matplotlib (the plots'
// image links), which differ between a copy reported without plots and its original.
std::string tables_of(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string out, line;
  while (std::getline(in, line))
    if (line.rfind("# Report: ", 0) != 0 && line.rfind("![", 0) != 0) out += line + "\n";
  return out;
}

std::size_t lines_of(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(CommittedResults, AThinnedCopyReportsTheSameTables) {
  const test_support::ScratchDir scratch("ritstar_thin");
  const std::string run = (scratch.path() / "run").string(), copy = (scratch.path() / "copy").string();
  ASSERT_EQ(run_ritstar("bench --envs random_world_2d --planners rit,bit --trials 6 --max-batches 25 --time-limit 1000 "
                        "--threads 2 --no-progress --out " +
                        run)
                .exit_code,
            0);
  const test_support::Outcome thin = run_ritstar("thin " + run + " --out " + copy);
  ASSERT_EQ(thin.exit_code, 0) << thin.err;
  EXPECT_LT(lines_of(slurp(copy + "/progress.csv")), lines_of(slurp(run + "/progress.csv")));
  EXPECT_EQ(slurp(copy + "/trials.csv"), slurp(run + "/trials.csv"));
  for (const std::string& dir : {run, copy}) ASSERT_EQ(run_ritstar("report " + dir + " --no-plots").exit_code, 0);
  EXPECT_EQ(slurp(copy + "/report/tables.tex"), slurp(run + "/report/tables.tex"));
  const std::string report = slurp(run + "/report/report.md");
  EXPECT_NE(report.find("### Anytime"), std::string::npos) << report;
  EXPECT_EQ(tables_of(slurp(copy + "/report/report.md")), tables_of(report));
  // Thinning a thinned file changes nothing; a directory that holds results is not written over.
  EXPECT_EQ(thin_progress_csv(slurp(copy + "/progress.csv")), slurp(copy + "/progress.csv"));
  const test_support::Outcome again = run_ritstar("thin " + run + " --out " + copy);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds results"), std::string::npos) << again.err;
}

TEST(CommittedResults, EveryCommittedReportRegenerates) {
  const fs::path results = fs::path(RITSTAR_SOURCE_DIR) / "experiments" / "results";
  if (!fs::exists(results)) GTEST_SKIP() << "no committed results yet (" << results << ")";
  const test_support::ScratchDir scratch("ritstar_committed");
  // A campaign split by environments is committed as parts: experiments/results/<config>/<part>/.
  std::size_t reported = 0;
  for (const auto& entry : fs::recursive_directory_iterator(results)) {
    const fs::path dir = entry.path();
    if (!entry.is_directory() || !fs::exists(dir / "report" / "tables.tex")) continue;
    ++reported;
    SCOPED_TRACE(dir.string());
    const fs::path copy = scratch.path() / fs::relative(dir, results);
    fs::create_directories(copy);
    for (const char* name : {"trials.csv", "progress.csv", "campaign.yaml", "metadata.yaml", "volume_mismatch.csv"})
      if (fs::exists(dir / name)) fs::copy_file(dir / name, copy / name);
    if (fs::exists(dir / "progress.csv")) {  // committed thinned
      EXPECT_EQ(thin_progress_csv(slurp((dir / "progress.csv").string())), slurp((dir / "progress.csv").string()));
    }
    ASSERT_EQ(run_ritstar("report " + copy.string() + " --no-plots").exit_code, 0);
    EXPECT_EQ(slurp((copy / "report" / "tables.tex").string()), slurp((dir / "report" / "tables.tex").string()));
    EXPECT_EQ(tables_of(slurp((copy / "report" / "report.md").string())),
              tables_of(slurp((dir / "report" / "report.md").string())));
  }
  EXPECT_GT(reported, 0u) << "experiments/results/ holds no reported campaign";
}

}  // namespace
}  // namespace ritstar
