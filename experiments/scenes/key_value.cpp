#include "experiments/scenes/key_value.hpp"

#include <cmath>
#include <stdexcept>

#include "core/model/error.hpp"

namespace ritstar {

double parse_setting_number(const std::string& key, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument("bad");
    return v;
  } catch (const std::exception&) {
    throw InputError("--set " + key, "expected a finite number, got '" + text + "'");
  }
}

long parse_setting_integer(const std::string& key, const std::string& text) {
  try {
    std::size_t used = 0;
    const long v = std::stol(text, &used);
    if (used != text.size()) throw std::invalid_argument("bad");
    return v;
  } catch (const std::exception&) {
    throw InputError("--set " + key, "expected an integer, got '" + text + "'");
  }
}

bool parse_setting_bool(const std::string& key, const std::string& text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  throw InputError("--set " + key, "expected true or false, got '" + text + "'");
}

}  // namespace ritstar
