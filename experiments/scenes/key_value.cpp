#include "experiments/scenes/key_value.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/model/error.hpp"

namespace ritstar {

std::vector<std::string> split_fields(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::stringstream in(text);
  std::string field;
  while (std::getline(in, field, separator)) fields.push_back(field);
  return fields;
}

namespace {

// The whole text converted by std::stod or std::stol (`convert`), or nothing when it is not one
// value or out of range.
template <class Value, class Convert>
std::optional<Value> read_whole(const std::string& text, Convert convert) {
  try {
    std::size_t used = 0;
    const Value value = convert(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> read_number(const std::string& text) {
  return read_whole<double>(text, [](const std::string& t, std::size_t* used) { return std::stod(t, used); });
}

std::optional<long> read_integer(const std::string& text) {
  return read_whole<long>(text, [](const std::string& t, std::size_t* used) { return std::stol(t, used); });
}

std::optional<bool> read_bool(const std::string& text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  return std::nullopt;
}

double parse_finite_number(const std::string& where, const std::string& text) {
  const std::optional<double> value = read_number(text);
  if (!value) throw InputError(where, "expected a number, got '" + text + "'");
  if (!std::isfinite(*value)) throw InputError(where, "expected a finite number, got '" + text + "'");
  return *value;
}

long parse_integer(const std::string& where, const std::string& text) {
  const std::optional<long> value = read_integer(text);
  if (!value) throw InputError(where, "expected an integer, got '" + text + "'");
  return *value;
}

bool parse_bool(const std::string& where, const std::string& text) {
  const std::optional<bool> value = read_bool(text);
  if (!value) throw InputError(where, "expected true or false, got '" + text + "'");
  return *value;
}

std::vector<double> parse_number_list(const std::string& where, const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : split_fields(text)) {
    const std::optional<double> value = read_number(item);
    if (!value || !std::isfinite(*value))
      throw InputError(where, "expected finite numbers separated by commas, got '" + text + "'");
    out.push_back(*value);
  }
  return out;
}

double parse_setting_number(const std::string& key, const std::string& text) {
  return parse_finite_number("--set " + key, text);
}

long parse_setting_integer(const std::string& key, const std::string& text) { return parse_integer("--set " + key, text); }

bool parse_setting_bool(const std::string& key, const std::string& text) { return parse_bool("--set " + key, text); }

}  // namespace ritstar
