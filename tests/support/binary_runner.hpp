#pragma once
// The one way the tests run the `ritstar` program: the command line, a run that returns its exit
// code, stdout and stderr, a run in the background (to be killed), and scratch directories for
// what it writes. RITSTAR_BINARY is the program's path (tests/CMakeLists.txt defines it for the
// app's tests).
#include <gtest/gtest.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "tests/support/scratch_dir.hpp"

namespace ritstar::test_support {

struct Outcome {
  int exit_code = -1;  // -1: the program did not exit normally (a signal)
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fields of one line of what the program wrote (CSV rows, OMPL log lines; never quoted).
inline std::vector<std::string> split_fields(const std::string& line, char separator = ',') {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, separator)) fields.push_back(field);
  return fields;
}

// `ritstar <arguments>` as a shell command.
inline std::string ritstar_command(const std::string& arguments) {
  return std::string(RITSTAR_BINARY) + " " + arguments;
}

// Runs `ritstar <arguments>` to completion with no input, and returns its exit code and output.
inline Outcome run_ritstar(const std::string& arguments) {
  const ScratchDir capture("ritstar_capture");
  const std::string out = (capture.path() / "stdout.txt").string();
  const std::string err = (capture.path() / "stderr.txt").string();
  const int status = std::system((ritstar_command(arguments) + " > " + out + " 2> " + err + " < /dev/null").c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

// Starts `ritstar <arguments>` in the background, its output discarded, and returns its process id
// (negative when fork failed): the caller waits for it or kills it.
inline pid_t start_ritstar(const std::string& arguments) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command = ritstar_command(arguments) + " > /dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace ritstar::test_support
