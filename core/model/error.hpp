#pragma once
// Errors thrown at the API boundary for bad input. The command line turns them into a message
// naming the input and exit code 2.
#include <stdexcept>
#include <string>

namespace ritstar {

class InputError : public std::runtime_error {
 public:
  InputError(std::string input, std::string problem)
      : std::runtime_error(input + ": " + problem), input_(std::move(input)), problem_(std::move(problem)) {}
  const std::string& input() const noexcept { return input_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string input_;
  std::string problem_;
};

}  // namespace ritstar
