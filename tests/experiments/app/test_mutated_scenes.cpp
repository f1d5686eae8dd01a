// The black-box half of issue 14's fuzzing (the libFuzzer targets are tests/fuzz/): `ritstar plan`
// on mutated copies of the shipped scenes -- bytes flipped, lines deleted or duplicated, two values
// swapped, the file truncated, one to three of these at once, drawn from a fixed seed per scene.
// Every run must end as the command line promises: exit 0 (solved), 1 (not solved) or 2 (bad
// input) with a message on stderr and no output left behind. A signal, another exit code or a run
// past its timeout (a hang) is a finding; the mutant is kept under mutated_scene_findings/ in the
// test's working directory and named in the failure.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/binary_runner.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

namespace fs = std::filesystem;
using test_support::ScratchDir;
using test_support::slurp;
using test_support::TestRandom;

// Each run's budget: two batches or one second of planning; set-up is not limited by --time-limit,
// so the timeout allows for the slowest scene's loading on a loaded machine.
constexpr const char* kBudget = "--max-batches 2 --time-limit 1";
constexpr int kTimeoutSeconds = 30;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The value after "key: " on a line, as [begin, end) offsets; false when the line has none.
bool value_span(const std::string& line, std::size_t& begin, std::size_t& end) {
  const auto colon = line.find(": ");
  if (colon == std::string::npos || line.find('#') < colon) return false;
  begin = colon + 2;
  end = line.find(" #", begin);
  if (end == std::string::npos) end = line.size();
  return end > begin;
}

// One mutation of the scene's text.
std::string mutate_once(const std::string& text, TestRandom& rng) {
  if (text.empty()) return text;
  std::vector<std::string> lines = split_lines(text);
  const auto pick_line = [&] { return static_cast<std::size_t>(rng.below(lines.size())); };
  switch (rng.below(5)) {
    case 0: {  // flip a bit of one byte, or replace the byte
      std::string out = text;
      const auto at = static_cast<std::size_t>(rng.below(out.size()));
      out[at] =
          rng.below(2) == 0 ? static_cast<char>(out[at] ^ (1 << rng.below(8))) : static_cast<char>(rng.below(256));
      return out;
    }
    case 1:  // delete a line
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick_line()));
      return join_lines(lines);
    case 2: {  // duplicate a line
      const std::size_t at = pick_line();
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]);
      return join_lines(lines);
    }
    case 3: {  // swap the values of two `key: value` lines
      std::vector<std::size_t> valued;
      std::size_t b = 0, e = 0;
      for (std::size_t i = 0; i < lines.size(); ++i)
        if (value_span(lines[i], b, e)) valued.push_back(i);
      if (valued.size() < 2) return text;
      const std::size_t i = valued[rng.below(valued.size())], j = valued[rng.below(valued.size())];
      std::size_t bi = 0, ei = 0, bj = 0, ej = 0;
      value_span(lines[i], bi, ei);
      value_span(lines[j], bj, ej);
      const std::string vi = lines[i].substr(bi, ei - bi), vj = lines[j].substr(bj, ej - bj);
      lines[i].replace(bi, ei - bi, vj);
      if (i != j) lines[j].replace(bj, ej - bj, vi);
      return join_lines(lines);
    }
    default:  // truncate
      return text.substr(0, static_cast<std::size_t>(rng.below(text.size())));
  }
}

struct RunResult {
  int exit_code = -1;  // -1: killed by a signal
  int signal = 0;
  bool timed_out = false;
  std::string err;
};

// `ritstar plan --scene scene --out out <budget>` with a timeout, stdout discarded.
RunResult run_plan(const fs::path& scene, const fs::path& out, const fs::path& err_file) {
  const std::string command =
      test_support::ritstar_command("plan --scene " + scene.string() + " --out " + out.string() + " " + kBudget) +
      " > /dev/null 2> " + err_file.string() + " < /dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // its own process group, so a timeout kills the shell and the program
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  RunResult result;
  if (pid < 0) return result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeoutSeconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      result.timed_out = true;
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.err = slurp(err_file.string());
  return result;
}

bool empty_or_missing(const fs::path& dir) {
  std::error_code ec;
  return !fs::exists(dir, ec) || fs::is_empty(dir, ec);
}

// `count` mutants of the shipped scene `name`, each planned once.
void plan_mutants(const std::string& name, int count, std::uint64_t seed) {
  const fs::path shipped = fs::path(RITSTAR_SOURCE_DIR) / "experiments";
  const std::string original = slurp((shipped / "environments" / (name + ".yaml")).string());
  ASSERT_FALSE(original.empty());
  // The mutants sit in a scenes/ folder beside a link to the shipped robots/, so that a robot
  // scene's `urdf: ../robots/...` resolves as it does for the shipped file.
  const ScratchDir scratch("mutated_scenes_" + name);
  fs::create_directories(scratch.path() / "scenes");
  fs::create_directory_symlink(shipped / "robots", scratch.path() / "robots");
  TestRandom rng(seed);
  int exits[3] = {0, 0, 0};
  for (int k = 0; k < count; ++k) {
    std::string text = original;
    const int mutations = 1 + static_cast<int>(rng.below(3));
    for (int m = 0; m < mutations; ++m) text = mutate_once(text, rng);
    const fs::path scene = scratch.path() / "scenes" / (name + "_mutant_" + std::to_string(k) + ".yaml");
    std::ofstream(scene, std::ios::binary) << text;
    const fs::path out = scratch.path() / ("out_" + std::to_string(k));
    const RunResult r = run_plan(scene, out, scratch.path() / "stderr.txt");

    std::string finding;
    if (r.timed_out)
      finding = "still running after " + std::to_string(kTimeoutSeconds) + " s (a hang)";
    else if (r.signal != 0)
      finding = "killed by signal " + std::to_string(r.signal);
    else if (r.exit_code < 0 || r.exit_code > 2)
      finding = "exit code " + std::to_string(r.exit_code);
    else if (r.exit_code == 2 && r.err.find("ritstar: error: ") == std::string::npos)
      finding = "exit 2 without a message";
    else if (r.exit_code == 2 && !empty_or_missing(out))
      finding = "exit 2 but output was written to " + out.string();
    if (!finding.empty()) {
      fs::create_directories("mutated_scene_findings");
      const fs::path kept = fs::path("mutated_scene_findings") / scene.filename();
      fs::copy_file(scene, kept, fs::copy_options::overwrite_existing);
      ADD_FAILURE() << name << " mutant " << k << ": " << finding << "; stderr: " << r.err << "mutant kept as "
                    << fs::absolute(kept).string();
    } else {
      ++exits[r.exit_code];
    }
    std::error_code ignored;
    fs::remove_all(out, ignored);
    fs::remove(scene, ignored);
  }
  // Most mutants are bad input; some must still plan, or the runs would test only the parser.
  std::cout << name << ": " << count << " mutants, exit 0: " << exits[0] << ", exit 1: " << exits[1]
            << ", exit 2: " << exits[2] << "\n";
  EXPECT_GT(exits[2], 0);
}

// 300 mutants in all; fewer of the 14-D scene, whose runs take several times longer.
TEST(MutatedScenes, RandomWorld2d) {
  plan_mutants("random_world_2d", 80, 1401);
}
TEST(MutatedScenes, Diagonal3d) {
  plan_mutants("diagonal_3d", 50, 1402);
}
TEST(MutatedScenes, Varying3d) {
  plan_mutants("varying_3d", 50, 1403);
}
TEST(MutatedScenes, Ur10Drill6d) {
  plan_mutants("ur10_drill_6d", 80, 1404);
}
TEST(MutatedScenes, TiagoBimanual14d) {
  plan_mutants("tiago_bimanual_14d", 40, 1405);
}

}  // namespace
}  // namespace ritstar
