// Resources and endurance of the `ritstar` program (issue 14): settings whose memory cannot fit
// are refused up front, the time limit holds during a long set-up, large scenes load and plan,
// a campaign killed again and again resumes to the uninterrupted result, and a filesystem that
// fills up mid-campaign ends the run with a clear error and every finished trial whole.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/binary_runner.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

using test_support::Outcome;
using test_support::run_ritstar;
using test_support::slurp;
using test_support::split_fields;


// A trials.csv row (or a trial file's first line) without its timing fields, by the header.
std::string untimed(const std::vector<std::string>& columns, const std::string& row) {
  const auto fields = split_fields(row);
  std::string kept;
  for (std::size_t i = 0; i < fields.size() && i < columns.size(); ++i)
    if (columns[i] != "t_init_s" && columns[i] != "wall_s" && columns[i].rfind("time_", 0) != 0)
      kept += fields[i] + ",";
  return kept + "|" + std::to_string(fields.size());
}

struct Table {
  std::vector<std::string> columns;
  std::vector<std::string> rows;  // as written
  std::string field(std::size_t row, const std::string& column) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == column) return split_fields(rows[row])[i];
    return "";
  }
};

Table read_table(const fs::path& file) {
  Table t;
  std::stringstream in(slurp(file.string()));
  std::string line;
  std::getline(in, line);
  t.columns = split_fields(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(line);
  return t;
}

std::size_t count_files(const fs::path& dir, const std::string& extension) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == extension;
  return n;
}

// The scale and endurance tests run whole campaigns and 10^6-triangle loads: the Release pass of
// CI runs them; under AddressSanitizer (about ten times slower) they would take minutes.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#define SKIP_WHEN_SANITIZED() \
  if (kSanitized) GTEST_SKIP() << "whole campaigns and large loads run in the Release pass only"

class Resources : public ::testing::Test {
 protected:
  // Bad input: exit code 2, a message naming each of `needles`, and no output directory.
  void expect_refused(const std::string& arguments, const std::vector<std::string>& needles) {
    const fs::path out = dir_ / "refused";
    const Outcome o = run_ritstar(arguments + " --out " + out.string());
    EXPECT_EQ(o.exit_code, 2) << arguments << "\n" << o.err;
    for (const std::string& needle : needles)
      EXPECT_NE(o.err.find(needle), std::string::npos) << "message should name '" << needle << "': " << o.err;
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }

  const test_support::ScratchDir scratch_{"ritstar_resources"};
  const fs::path dir_ = scratch_.path();
};

// The fuzzed case of issue 14: ur10_drill_6d with the 2-D/3-D default cache_resolution = 32 needs
// 32^6 ~ 10^9 cache nodes; it is refused at once (no allocation, no output) with the setting, the
// size and the largest resolution that fits, for `plan` and for a campaign.
TEST_F(Resources, SettingsWhoseMemoryCannotFitAreRefusedUpFront) {
  expect_refused("plan --env ur10_drill_6d --planner rit --time-limit 3 --set cache_resolution=32",
                 {"cache_resolution = 32", "32^6 nodes in 6-D", " GB", "more than the memory limit", "memory_limit_mb",
                  "the largest cache_resolution that fits is "});
  expect_refused(
      "bench --envs diagonal_3d,ur10_drill_6d --planners bit --trials 2 --max-batches 5 --set cache_resolution=32",
      {"cache_resolution = 32", "the largest cache_resolution that fits is "});
  // The limit is a setting: 1 MiB leaves 3-D caches up to a resolution the message computes.
  // The diagonal_3d cache at res holds res^3 nodes of 3 values and (res-1)^3 cells of 2 (its
  // constant metric is conformal, so each cell keeps two bounds):
  // res = 36 needs 36^3 * 24 + 35^3 * 16 = 1.81 MB, res = 34 needs 34^3 * 24 + 33^3 * 16 =
  // 1.52 MB, res = 30: 0.99 MB, so 30 is the largest under 1 MiB beside a batch of 100 samples.
  expect_refused("plan --env diagonal_3d --planner bit --set memory_limit_mb=1 --set cache_resolution=36",
                 {"cache_resolution = 36", "memory limit of 1.0 MB", "the largest cache_resolution that fits is 30"});
  // A batch of 10^9 samples.
  expect_refused("plan --env random_world_2d --planner rit --set batch_size=1000000000",
                 {"batch_size = 1000000000", "one batch of samples", "the largest batch_size that fits is "});
  expect_refused("plan --env random_world_2d --planner rit --set memory_limit_mb=-1", {"memory_limit_mb", "must be 0"});
  // What fits runs, and its metadata.yaml records the process's peak resident memory.
  const fs::path out = dir_ / "fits";
  const Outcome o = run_ritstar(
      "plan --env diagonal_3d --planner bit --max-batches 3 --set memory_limit_mb=1 "
      "--set cache_resolution=30 --out " +
      out.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string meta = slurp((out / "metadata.yaml").string());
  const auto at = meta.find("peak_resident_kb: ");
  ASSERT_NE(at, std::string::npos) << meta;
  EXPECT_GT(std::stol(meta.substr(at + 18)), 1000) << meta;
  EXPECT_NE(meta.find("memory_limit_mb: 1\n"), std::string::npos) << meta;
}

// A set-up longer than the time limit: the 6-D cache at res = 12 takes several seconds to build
// (12^6 nodes, 11^6 cells of interval bounds on diag(M(q))); with --time-limit 1 the run ends at
// the limit, during the build, with no batch run. The margin (1.5 s) is generous: the build asks
// the clock every 4096 cells, a few milliseconds apart.
TEST_F(Resources, TimeLimitHoldsDuringALongCacheBuild) {
  const fs::path out = dir_ / "limited";
  const Outcome o = run_ritstar(
      "plan --env ur10_drill_6d --planner rit --seed 3 --time-limit 1 "
      "--set cache_resolution=12 --out " +
      out.string());
  ASSERT_EQ(o.exit_code, 1) << o.out << o.err;  // no solution
  const Table t = read_table(out / "trials.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.field(0, "batches"), "0");
  EXPECT_LT(std::stod(t.field(0, "wall_s")), 2.5) << "the run outlasted --time-limit 1 by more than 1.5 s";
  EXPECT_GE(std::stod(t.field(0, "wall_s")), 1.0);
}

// 10^5 boxes in 2-D (a lattice in the upper half, one wall between start and goal below) and a
// closed OBJ sphere of 10^6 triangles in 3-D, generated here: both load and plan.
TEST_F(Resources, HundredThousandBoxesAndAMillionTriangleMeshLoadAndPlan) {
  SKIP_WHEN_SANITIZED();
  {
    std::ofstream scene(dir_ / "boxes.yaml");
    scene << "bounds: {lower: [0, 0], upper: [1, 1]}\nstart: [0.05, 0.1]\ngoal: [0.95, 0.1]\n"
             "metric: {type: identity}\nobstacles:\n  - box: {min: [0.45, 0.0], max: [0.55, 0.3]}\n";
    const int columns = 500, rows = 200;  // 10^5 boxes
    char line[160];
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const double x = (i + 0.5) / columns, y = 0.5 + 0.5 * (j + 0.5) / rows;
        const double hx = 0.3 / columns, hy = 0.15 / rows;
        std::snprintf(line, sizeof line, "  - box: {min: [%.6f, %.6f], max: [%.6f, %.6f]}\n", x - hx, y - hy, x + hx,
                      y + hy);
        scene << line;
      }
  }
  {
    // A UV sphere of radius 0.25 about the centre: 2 S (R - 1) = 10^6 triangles (pole fans included).
    const int rings = 501, segments = 1000;
    const double pi = 3.14159265358979323846, r = 0.25;
    std::ofstream obj(dir_ / "sphere.obj");
    char line[160];
    obj << "v 0.5 0.5 0.75\n";
    for (int i = 1; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        const double theta = pi * i / rings, phi = 2.0 * pi * j / segments;
        std::snprintf(line, sizeof line, "v %.7f %.7f %.7f\n", 0.5 + r * std::sin(theta) * std::cos(phi),
                      0.5 + r * std::sin(theta) * std::sin(phi), 0.5 + r * std::cos(theta));
        obj << line;
      }
    obj << "v 0.5 0.5 0.25\n";
    const long top = 1, bottom = 2 + static_cast<long>(rings - 1) * segments;
    const auto node = [&](int i, int j) { return 2 + static_cast<long>(i - 1) * segments + j % segments; };
    long triangles = 0;
    const auto face = [&](long a, long b, long c) {
      std::snprintf(line, sizeof line, "f %ld %ld %ld\n", a, b, c);
      obj << line;
      ++triangles;
    };
    for (int j = 0; j < segments; ++j) face(top, node(1, j), node(1, j + 1));
    for (int i = 1; i + 1 < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        face(node(i, j), node(i + 1, j), node(i + 1, j + 1));
        face(node(i, j), node(i + 1, j + 1), node(i, j + 1));
      }
    for (int j = 0; j < segments; ++j) face(bottom, node(rings - 1, j + 1), node(rings - 1, j));
    ASSERT_EQ(triangles, 1000000);
    std::ofstream(dir_ / "mesh.yaml") << "bounds: {lower: [0, 0, 0], upper: [1, 1, 1]}\nstart: [0.1, 0.1, 0.1]\n"
                                         "goal: [0.9, 0.9, 0.9]\nmetric: {type: identity}\nobstacles:\n"
                                         "  - mesh: {file: sphere.obj}\n";
  }
  for (const char* scene : {"boxes.yaml", "mesh.yaml"}) {
    const fs::path out = dir_ / (std::string(scene) + ".out");
    const Outcome o = run_ritstar("plan --scene " + (dir_ / scene).string() +
                                  " --planner rit --seed 1 --max-batches 20 --out " + out.string());
    ASSERT_EQ(o.exit_code, 0) << scene << "\n" << o.out << o.err;
    EXPECT_NE(o.out.find("solved:"), std::string::npos) << o.out;
    const Table t = read_table(out / "trials.csv");
    EXPECT_EQ(t.field(0, "path_valid_exact"), "1") << scene;
  }
}

const char* const kCampaign =
    "bench --envs random_world_2d,diagonal_3d --planners rit,bit --trials 5 --threads 2 --max-batches 25 --no-progress";
constexpr std::size_t kCampaignTrials = 20;

// The uninterrupted campaign's trial files, untimed, by name.
std::map<std::string, std::string> untimed_trial_files(const fs::path& dir, const std::vector<std::string>& columns) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(dir / "trials")) {
    if (entry.path().extension() != ".csv") continue;
    const std::string text = slurp(entry.path().string());
    files[entry.path().filename().string()] = untimed(columns, text.substr(0, text.find('\n')));
  }
  return files;
}

// SIGKILL at five seeded random moments in a row, each on the run that resumed the last: every
// kill leaves only whole trial files, every resume keeps them, and the end is every trial once
// with the uninterrupted campaign's non-timing rows.
TEST_F(Resources, CampaignKilledFiveTimesResumesToTheUninterruptedResult) {
  SKIP_WHEN_SANITIZED();
  const fs::path fresh = dir_ / "fresh", out = dir_ / "killed";
  const auto started = std::chrono::steady_clock::now();
  const Outcome reference = run_ritstar(std::string(kCampaign) + " --out " + fresh.string());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const Table expected = read_table(fresh / "trials.csv");
  ASSERT_EQ(expected.rows.size(), kCampaignTrials);
  const auto expected_files = untimed_trial_files(fresh, expected.columns);

  // Kill moments drawn from a fixed seed, as fractions of the uninterrupted campaign's wall time
  // (so that they fall inside the campaign on a fast or a loaded machine alike).
  test_support::TestRandom random(14);
  std::vector<std::size_t> finished_after_kill;
  for (int kill_round = 0; kill_round < 5; ++kill_round) {
    const double delay = wall * random.uniform(0.03, 0.3);
    const pid_t pid = test_support::start_ritstar(std::string(kCampaign) + " --out " + out.string());
    ASSERT_GE(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    // Every trial file present is whole: the uninterrupted run's row (timing aside), all fields.
    std::size_t finished = 0;
    if (fs::exists(out / "trials"))
      for (const auto& [name, row] : untimed_trial_files(out, expected.columns)) {
        ++finished;
        ASSERT_TRUE(expected_files.count(name)) << name;
        EXPECT_EQ(row, expected_files.at(name)) << "kill " << kill_round << ": torn or different trial file " << name;
      }
    finished_after_kill.push_back(finished);
    if (kill_round > 0) {
      EXPECT_GE(finished, finished_after_kill[kill_round - 1]) << "a resume lost finished trials";
    }
  }
  const Outcome resumed = run_ritstar(std::string(kCampaign) + " --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  std::string progress;
  for (std::size_t n : finished_after_kill) progress += std::to_string(n) + " ";
  const Table got = read_table(out / "trials.csv");
  ASSERT_EQ(got.rows.size(), kCampaignTrials) << "finished after each kill: " << progress;
  std::set<std::string> trials;
  for (std::size_t i = 0; i < got.rows.size(); ++i) {
    EXPECT_TRUE(trials.insert(got.field(i, "env") + "/" + got.field(i, "planner") + "/" + got.field(i, "trial")).second)
        << "trial twice: " << got.rows[i];
    EXPECT_EQ(untimed(got.columns, got.rows[i]), untimed(expected.columns, expected.rows[i])) << "row " << i;
  }
  EXPECT_EQ(count_files(out / "trials", ".tmp"), 0u);
  EXPECT_EQ(count_files(out, ".tmp"), 0u);
  // At least one kill fell mid-campaign with trials done (the point of the test).
  EXPECT_TRUE(std::any_of(finished_after_kill.begin(), finished_after_kill.end(),
                          [](std::size_t n) { return n > 0 && n < kCampaignTrials; }))
      << "finished after each kill: " << progress;
}

// The output directory's filesystem fills up mid-campaign (CI runs as root, so chmod would not
// stop a write: a 4 MiB tmpfs is mounted and filled once some trials are done). The run ends with
// exit code 2 and a message naming the file and ENOSPC, and every trial it finished is whole.
TEST_F(Resources, FullFilesystemMidCampaignEndsWithAClearErrorAndWholeTrials) {
  SKIP_WHEN_SANITIZED();
  const fs::path mount_point = dir_ / "small_fs";
  fs::create_directories(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=4m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); needs root with CAP_SYS_ADMIN";
  struct Unmount {
    fs::path path;
    ~Unmount() { ::umount2(path.c_str(), MNT_DETACH); }
  } unmount{mount_point};

  const std::string flags =
      "bench --envs random_world_2d,diagonal_3d --planners rit,bit --trials 6 --threads 1 --max-batches 25 "
      "--no-progress";
  const fs::path out = mount_point / "campaign";
  const fs::path err = dir_ / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command =
        test_support::ritstar_command(flags + " --out " + out.string()) + " > /dev/null 2> " + err.string();
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GE(pid, 0);
  for (int wait = 0; wait < 6000 && count_files(out / "trials", ".csv") < 3; ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // Fill the filesystem: write until ENOSPC.
  {
    const int fd = ::open((mount_point / "filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    const std::vector<char> block(4096, 'x');
    while (::write(fd, block.data(), block.size()) > 0) {
    }
    ::close(fd);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string message = slurp(err.string());
  ASSERT_TRUE(WIFEXITED(status));
  const std::size_t finished = count_files(out / "trials", ".csv");
  ASSERT_LT(finished, 24u) << "the campaign finished before the filesystem filled up";
  EXPECT_EQ(WEXITSTATUS(status), 2) << message;
  EXPECT_NE(message.find("ritstar: error: "), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  EXPECT_NE(message.find("rerun the same command to resume"), std::string::npos) << message;
  EXPECT_EQ(count_files(out / "trials", ".tmp"), 0u);

  // Every finished trial is whole: the same as in an uninterrupted run of the campaign.
  const fs::path fresh = dir_ / "fresh";
  ASSERT_EQ(run_ritstar(flags + " --out " + fresh.string()).exit_code, 0);
  const Table expected = read_table(fresh / "trials.csv");
  const auto expected_files = untimed_trial_files(fresh, expected.columns);
  std::size_t checked = 0;
  for (const auto& [name, row] : untimed_trial_files(out, expected.columns)) {
    EXPECT_EQ(row, expected_files.at(name)) << name;
    ++checked;
  }
  EXPECT_GE(checked, 3u);
  // With room again, the same command resumes and completes the campaign.
  fs::remove(mount_point / "filler");
  const Outcome resumed = run_ritstar(flags + " --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_table(out / "trials.csv").rows.size(), 24u);
}

}  // namespace
}  // namespace ritstar
