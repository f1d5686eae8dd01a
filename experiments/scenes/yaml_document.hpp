#pragma once
// A small read-only view of a YAML document: the project's only door to yaml-cpp. Every accessor
// that can fail throws InputError naming the file, the key path and the line.
#include <memory>
#include <string>
#include <vector>

namespace ritstar {

class YamlNode {
 public:
  // Parses a file; throws InputError(path, ...) when it is missing or malformed.
  static YamlNode load_file(const std::string& path);
  static YamlNode parse(const std::string& text, const std::string& source_name);

  ~YamlNode();
  YamlNode(const YamlNode&);
  YamlNode& operator=(const YamlNode&);

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool has(const std::string& key) const;
  // A child of a map; throws when missing.
  YamlNode operator[](const std::string& key) const;
  // An element of a sequence.
  YamlNode at(std::size_t index) const;
  std::size_t size() const;
  // The keys of a mapping, in the file's order (none for another node); throws InputError for a
  // key that is not a single value.
  std::vector<std::string> keys() const;
  // Strict sections: every section reader names the keys it reads, next to the code that reads
  // them, so a misspelt key is refused instead of silently ignored. Throws InputError("file:
  // key.path", "unknown key 'k' (line N); did you mean 'x'?") for the first key not in `known`
  // (the line of the key itself), and "expected a mapping" when the node is not a map.
  void require_known_keys(const std::vector<std::string>& known) const;

  std::string as_string() const;
  // The rules of core/model/key_value.hpp, with where() in the message.
  double as_double() const;      // finite numbers only
  long as_integer() const;
  bool as_bool() const;          // true/1/yes/on, false/0/no/off
  std::vector<double> as_doubles() const;  // a sequence of finite numbers
  // A sequence of exactly `count` finite numbers; the message calls them `what` ("coordinates").
  std::vector<double> as_doubles(std::size_t count, const std::string& what) const;

  // "file: key.path (line N)" for messages.
  std::string where() const;
  // "file: key.path" (no line): the section a message is about when the line is that of a key.
  std::string section() const;
  // The file (or source name) the document came from.
  const std::string& source() const noexcept;
  const std::string& path() const noexcept { return key_path_; }

 private:
  struct Impl;
  YamlNode(std::shared_ptr<const Impl> impl, std::string key_path);
  std::shared_ptr<const Impl> impl_;  // parse-time only, never on a hot path
  std::string key_path_;
};

}  // namespace ritstar
