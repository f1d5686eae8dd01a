#pragma once
// The text forms of `--set key=value` and of scene and config values that every reader of
// experiments/ shares, so one rule decides what a number is.
#include <string>

namespace ritstar {

// A finite number given as `--set key=text`; throws InputError("--set key", ...) otherwise.
double parse_setting_number(const std::string& key, const std::string& text);
// A whole number given as `--set key=text`; throws InputError("--set key", ...) otherwise.
long parse_setting_integer(const std::string& key, const std::string& text);
// true/1/yes/on or false/0/no/off; throws InputError("--set key", ...) otherwise.
bool parse_setting_bool(const std::string& key, const std::string& text);

}  // namespace ritstar
