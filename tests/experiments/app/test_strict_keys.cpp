// Strict inputs (issue 14): every key of every shipped scene and config is one its reader knows,
// so renaming any of them (appending 'x') must be refused, naming the renamed key. The loaders run
// in-process (parse and validate, no planning), so the whole sweep takes about a second; the
// command line turns the same InputError into exit code 2 (tests/experiments/app/test_cli.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/model/error.hpp"
#include "experiments/app/campaign.hpp"
#include "experiments/app/planners.hpp"
#include "experiments/app/volume_mismatch.hpp"
#include "experiments/scenes/environment.hpp"
#include "experiments/scenes/yaml_document.hpp"
#include "tests/support/scratch_dir.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

// The offsets of the mapping keys of a YAML text as the shipped files write them: a plain word
// (letters, digits, '_', '.') at the start of a line's content or after '{', ',' or "- ",
// followed by ':' and a space or the end of the line. Comments and quoted strings are skipped.
std::vector<std::pair<std::size_t, std::size_t>> key_spans(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  const auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(text[i - 1])))) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      for (++i; i < text.size() && text[i] != c; ++i)
        if (c == '"' && text[i] == '\\') ++i;
      ++i;
    } else if (word_char(c) && (i == 0 || std::string(" \t\n{,").find(text[i - 1]) != std::string::npos)) {
      std::size_t end = i;
      while (end < text.size() && word_char(text[end])) ++end;
      if (end < text.size() && text[end] == ':' &&
          (end + 1 == text.size() || text[end + 1] == ' ' || text[end + 1] == '\n'))
        spans.emplace_back(i, end);
      i = end;
    } else {
      ++i;
    }
  }
  return spans;
}

// The number of mapping keys in a document, as the wrapper sees them.
std::size_t count_keys(const YamlNode& node) {
  std::size_t n = 0;
  if (node.is_map()) {
    for (const std::string& key : node.keys()) n += 1 + count_keys(node[key]);
  } else if (node.is_sequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) n += count_keys(node.at(i));
  }
  return n;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> shipped_in(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}
std::vector<fs::path> shipped(const std::string& folder) {
  return shipped_in(fs::path(RITSTAR_SOURCE_DIR) / folder);
}

// Loads and validates a scene as a run does (the file, then the planner defaults it sets).
void load_scene(const std::string& path) {
  const auto env = load_scene_file(path);
  resolve_settings(find_planner("rit"), *env, {});
}

void load_config(const std::string& path) {
  if (is_volume_mismatch_config(path))
    load_volume_mismatch_config(path, false);
  else
    load_campaign_config(path, false);
}

// Every key of `file` renamed in turn, in a copy in `dir` (relative file names made absolute):
// `load` must throw an InputError that names the renamed key.
void expect_every_key_refused(const fs::path& file, const fs::path& dir, void (*load)(const std::string&)) {
  std::string text = read_text(file);
  const std::string robots = "../robots/";
  for (std::size_t at = text.find(robots); at != std::string::npos; at = text.find(robots, at))
    text.replace(at, robots.size(), (file.parent_path().parent_path() / "robots").string() + "/");
  const fs::path copy = dir / file.filename();
  std::ofstream(copy) << text;
  ASSERT_NO_THROW(load(copy.string())) << file;  // the shipped file itself loads
  const auto spans = key_spans(text);
  ASSERT_EQ(spans.size(), count_keys(YamlNode::parse(text, file.string()))) << file << ": the scan missed keys";
  for (const auto& [begin, end] : spans) {
    const std::string renamed = text.substr(begin, end - begin) + "x";
    std::ofstream(copy) << text.substr(0, begin) << renamed << text.substr(end);
    try {
      load(copy.string());
      ADD_FAILURE() << file << ": renaming a key to '" << renamed << "' was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("'" + renamed + "'"), std::string::npos) << file << ": " << message;
      EXPECT_NE(message.find(copy.string()), std::string::npos) << "the message names the file: " << message;
    }
  }
}

TEST(StrictKeys, EveryKeyOfEveryShippedSceneIsRead) {
  const test_support::ScratchDir dir("ritstar_strict");
  const auto scenes = shipped("experiments/environments");
  ASSERT_GE(scenes.size(), 5u);
  for (const fs::path& scene : scenes) expect_every_key_refused(scene, dir.path(), load_scene);
}

// The examples' scenes refer to files beside them (MoveIt scenes, a URDF and its meshes): each
// example folder is copied whole, and its scenes renamed in place.
TEST(StrictKeys, EveryKeyOfEveryExampleSceneIsRead) {
  const test_support::ScratchDir dir("ritstar_strict");
  int checked = 0;
  for (const char* example : {"moveit", "mesh_arm"}) {
    const fs::path copy = dir.path() / example;
    fs::copy(fs::path(RITSTAR_SOURCE_DIR) / "experiments" / "examples" / example, copy, fs::copy_options::recursive);
    for (const fs::path& scene : shipped_in(copy)) expect_every_key_refused(scene, copy, load_scene), ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(StrictKeys, EveryKeyOfEveryShippedConfigIsRead) {
  const test_support::ScratchDir dir("ritstar_strict");
  const auto configs = shipped("experiments/configs");
  ASSERT_GE(configs.size(), 9u);
  for (const fs::path& config : configs) expect_every_key_refused(config, dir.path(), load_config);
}

}  // namespace
}  // namespace ritstar
