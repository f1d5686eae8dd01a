#pragma once
// What every fuzz target of tests/fuzz/ shares: the one rule that tells an expected outcome from a
// finding. Bad input must end in our InputError (the command line turns it into a message naming
// the input and exit 2); anything else that escapes a loader -- another exception (std::bad_alloc,
// a yaml-cpp or urdfdom exception, a std::out_of_range from our own code), a crash, a sanitizer
// report, a hang -- is a finding. An escaping exception is reported with its type and message and
// then aborts, so that libFuzzer (and the replay driver, tests/fuzz/replay_main.cpp) records the
// input as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "core/model/error.hpp"

namespace ritstar::fuzz {

inline std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs load(); an InputError is the expected answer to bad input, everything else aborts.
template <class Load>
int expect_only_input_errors(Load&& load) {
  try {
    load();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: an exception other than ritstar::InputError escaped: %s: %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: a non-standard exception escaped\n");
    std::abort();
  }
  return 0;
}

}  // namespace ritstar::fuzz
