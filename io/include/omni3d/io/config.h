#pragma once
// A checked view of a YAML document. Keys are read by name; every read marks the key as used and
// `check_all_used()` reports the first key nobody read, so a misspelt key is an error with its
// file and line instead of being silently ignored. Range checks name the key too.
//
//   ConfigNode root = ConfigNode::load("scenes/room.yaml");
//   double w = root.at("width").as_double(0.0, 100.0);      // required, 0 <= w <= 100
//   int spp = root.get_or<int>("samples", 16);              // optional with a default
//   for (const ConfigNode& obj : root.at("objects").items()) { ... }
//   root.check_all_used();                                   // unknown keys are errors
//
// Safe to use from several threads at once, also on copies of one node (the variants of a sweep
// read one document): each document has a lock.
//
// yaml-cpp stays behind this interface: nothing outside omni3d_io includes it.
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "omni3d/io/error.h"

namespace omni3d {

class ConfigNode {
 public:
  // Parses a file; a missing file or a YAML syntax error is an InputError naming the file/line.
  static ConfigNode load(const std::filesystem::path& file);
  // Parses text held in memory; `name` stands for the file in messages.
  static ConfigNode parse(const std::string& text, const std::string& name);

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;

  // Map access. `at` throws when the key is missing; `find` returns nullopt.
  ConfigNode at(const std::string& key) const;
  std::optional<ConfigNode> find(const std::string& key) const;
  bool has(const std::string& key) const;      // does not mark the key as used
  std::vector<std::string> keys() const;       // in file order; does not mark them as used
  int key_line(const std::string& key) const;  // line of the key itself (0 when absent)

  // Sequence access.
  std::vector<ConfigNode> items() const;
  size_t size() const;

  // Scalars, with range checks whose errors name the key.
  double as_double(double min = -std::numeric_limits<double>::infinity(),
                   double max = std::numeric_limits<double>::infinity()) const;
  int as_int(int min = std::numeric_limits<int>::min(),
             int max = std::numeric_limits<int>::max()) const;
  std::string as_string() const;
  bool as_bool() const;
  // A sequence of numbers, each in [min, max]; `expected_size` < 0 accepts any length.
  std::vector<double> as_doubles(int expected_size = -1,
                                 double min = -std::numeric_limits<double>::infinity(),
                                 double max = std::numeric_limits<double>::infinity()) const;
  // One of `choices`, else an error listing them.
  std::string as_choice(const std::vector<std::string>& choices) const;

  // Convenience for optional scalar keys: T is double, int, bool or std::string.
  template <typename T>
  T get_or(const std::string& key, const T& fallback) const;

  // Throws an InputError for the first key below this node that was never read.
  void check_all_used() const;
  // Marks this node and everything below it as read (for values consumed whole).
  void mark_all_used() const;
  // The values below this node as written (scalars as their text, null as null, overrides
  // applied, keys sorted): what a report shows and a cache keys on. Marks nothing as read.
  nlohmann::json to_json() const;

  // A copy of this mapping in which each dotted key (relative to it, e.g. "sensor.camera.width")
  // reads as the given node instead: a sweep's variant of a stage's params. Every key must exist
  // here (else an InputError at the replacing node); the replaced values count as read. The
  // replacing nodes keep their own file, line and key path, so errors point at them; check them
  // with their own check_all_used().
  ConfigNode with_overrides(
      const std::vector<std::pair<std::string, ConfigNode>>& dotted_key_values) const;

  // An InputError pointing at this node (file, line, key path).
  InputError error(const std::string& message) const;
  const std::string& file() const;
  int line() const;
  const std::string& key_path() const { return path_; }

 private:
  struct Impl;
  struct Document;
  struct Overrides;
  ConfigNode(std::shared_ptr<Document> doc, std::shared_ptr<Impl> node, std::string path,
             std::shared_ptr<const Overrides> overrides = nullptr);
  // find(), marking the key as read only with `mark_used`.
  std::optional<ConfigNode> child(const std::string& key, bool mark_used) const;

  std::shared_ptr<Document> doc_;
  std::shared_ptr<Impl> node_;
  std::string path_;
  std::shared_ptr<const Overrides> overrides_;  // by full key path; shared with descendants
};

}  // namespace omni3d
