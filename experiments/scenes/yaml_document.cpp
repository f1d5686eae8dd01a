#include "experiments/scenes/yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "core/model/error.hpp"
#include "core/model/key_value.hpp"
#include "experiments/scenes/text_file.hpp"

namespace ritstar {

struct YamlNode::Impl {
  YAML::Node node;
  std::string source;
};

YamlNode::YamlNode(std::shared_ptr<const Impl> impl, std::string key_path)
    : impl_(std::move(impl)), key_path_(std::move(key_path)) {}
YamlNode::~YamlNode() = default;
YamlNode::YamlNode(const YamlNode&) = default;
YamlNode& YamlNode::operator=(const YamlNode&) = default;

YamlNode YamlNode::parse(const std::string& text, const std::string& source_name) {
  auto impl = std::make_shared<Impl>();
  impl->source = source_name;
  try {
    impl->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, "malformed YAML: " + std::string(e.what()));
  }
  if (!impl->node.IsMap()) throw InputError(source_name, "the document must be a mapping of keys to values");
  return YamlNode(std::move(impl), "");
}

YamlNode YamlNode::load_file(const std::string& path) {
  return parse(read_text_file(path), path);
}

std::string YamlNode::section() const {
  return key_path_.empty() ? impl_->source : impl_->source + ": " + key_path_;
}

const std::string& YamlNode::source() const noexcept { return impl_->source; }

std::string YamlNode::where() const {
  std::string text = section();
  const auto mark = impl_->node.Mark();
  if (mark.line >= 0) text += " (line " + std::to_string(mark.line + 1) + ")";
  return text;
}

bool YamlNode::is_map() const { return impl_->node.IsMap(); }
bool YamlNode::is_sequence() const { return impl_->node.IsSequence(); }
bool YamlNode::is_scalar() const { return impl_->node.IsScalar(); }
bool YamlNode::has(const std::string& key) const { return impl_->node.IsMap() && impl_->node[key].IsDefined(); }

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!impl_->node.IsMap()) throw InputError(where(), "expected a mapping");
  const YAML::Node child = impl_->node[key];
  const std::string child_path = key_path_.empty() ? key : key_path_ + "." + key;
  if (!child.IsDefined() || child.IsNull()) throw InputError(impl_->source + ": " + child_path, "missing");
  auto impl = std::make_shared<Impl>(Impl{child, impl_->source});
  return YamlNode(std::move(impl), child_path);
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!impl_->node.IsSequence()) throw InputError(where(), "expected a list");
  if (index >= impl_->node.size()) throw InputError(where(), "index " + std::to_string(index) + " out of range");
  auto impl = std::make_shared<Impl>(Impl{impl_->node[index], impl_->source});
  return YamlNode(std::move(impl), key_path_ + "[" + std::to_string(index) + "]");
}

std::size_t YamlNode::size() const {
  if (!impl_->node.IsSequence() && !impl_->node.IsMap()) return 0;
  return impl_->node.size();
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!impl_->node.IsMap()) return out;
  for (const auto& item : impl_->node) {
    // A list, a mapping or null as a key (`{[a]: 1}`, `? [a, b]`, `~: 1`) is valid YAML but names
    // nothing: yaml-cpp's own conversion would throw its bad-conversion error, which names
    // neither the file nor the key (found while fuzzing the scene loader, tests/fuzz/).
    if (!item.first.IsScalar()) {
      std::string problem = "expected a name as key";
      if (item.first.Mark().line >= 0) problem += " (line " + std::to_string(item.first.Mark().line + 1) + ")";
      throw InputError(section(), problem + ", got a " + (item.first.IsNull() ? "null" : item.first.IsMap() ? "mapping" : "list"));
    }
    out.push_back(item.first.Scalar());
  }
  return out;
}

void YamlNode::require_known_keys(const std::vector<std::string>& known) const {
  if (!impl_->node.IsMap()) throw InputError(where(), "expected a mapping of keys to values");
  for (const auto& item : impl_->node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string("?");
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string problem = "unknown key '" + key + "'";
    if (item.first.Mark().line >= 0) problem += " (line " + std::to_string(item.first.Mark().line + 1) + ")";
    throw InputError(section(), problem + suggest_known(key, known));
  }
}

std::string YamlNode::as_string() const {
  if (!impl_->node.IsScalar()) throw InputError(where(), "expected a single value");
  return impl_->node.Scalar();
}

// The scalars follow the one rule of core/model/key_value, with the node's place as context.
double YamlNode::as_double() const { return parse_finite_number(where(), as_string()); }

long YamlNode::as_integer() const { return parse_integer(where(), as_string()); }

bool YamlNode::as_bool() const { return parse_bool(where(), as_string()); }

std::vector<double> YamlNode::as_doubles() const {
  if (!impl_->node.IsSequence()) throw InputError(where(), "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < impl_->node.size(); ++i) out.push_back(at(i).as_double());
  return out;
}

std::vector<double> YamlNode::as_doubles(std::size_t count, const std::string& what) const {
  std::vector<double> out = as_doubles();
  if (out.size() != count)
    throw InputError(where(), "expected " + std::to_string(count) + " " + what + ", got " + std::to_string(out.size()));
  return out;
}

}  // namespace ritstar
