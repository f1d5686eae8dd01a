#include "experiments/scenes/text_file.hpp"

#include <fstream>
#include <iterator>

#include "core/model/error.hpp"

namespace ritstar {

std::string read_text_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open file");
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

}  // namespace ritstar
