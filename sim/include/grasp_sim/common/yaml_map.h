#pragma once
/// @file
/// The one reader of the project's YAML files (every config of sim/ and experiments/): a mapping
/// read key by key with errors that name the file and the field, and strict about keys. Every
/// key a loader reads is marked as known; RejectUnknownKeys() then fails on any other key of the
/// mapping, so a misspelt key or a key this version does not know never passes in silence (as in
/// Drake's YAML loader). A loader calls it once it has read a mapping.
///
/// Messages, all InputError (status 2 in the `grasp` program):
///   "<file>: file not found", "<file>: malformed YAML: ...",
///   "<file>: missing field '<path.key>'",
///   "<file>: field '<path.key>' has a bad value '<text>' (expected a number)",
///   "<file>: field '<path.key>' = <value> must be positive",
///   "<file>: unknown key '<path.key>'", "<file>: '<path>' must be a mapping".

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "grasp/common/error.h"

namespace grasp::sim {

/// A YAML mapping of one file at a dotted path ("" for the top level, "physics", "pads[0]").
/// Read a mapping through one object: a copy keeps its own record of the keys read.
class YamlMap {
 public:
  /// Loads `file`, whose top level must be a mapping.
  /// @throws InputError for a missing file, malformed YAML or another top level.
  static YamlMap LoadFile(const std::filesystem::path& file);
  /// Parses `text` (a file's content), named `source` in messages.
  /// @throws InputError for malformed YAML or a top level that is not a mapping.
  static YamlMap Parse(std::string_view text, const std::string& source);

  /// `node` at `path` of `source`. @throws InputError if `node` is not a mapping.
  YamlMap(YAML::Node node, std::string source, std::string path);

  /// True when the mapping holds `key` (does not mark it as read).
  bool Has(const std::string& key) const;

  /// The value of required `key` as T (bool, int, double, std::string, std::vector<double>, ...).
  /// @throws InputError when it is missing or not a T.
  template <typename T>
  T Get(const std::string& key);
  /// The value of `key` as T, or `fallback` when it is absent.
  template <typename T>
  T GetOr(const std::string& key, const T& fallback) {
    return Has(key) ? Get<T>(key) : fallback;
  }
  /// Sets `value` from `key` when present, else leaves it as it is (a default).
  template <typename T>
  void Read(const std::string& key, T& value) {
    if (Has(key)) value = Get<T>(key);
  }
  /// A required finite number > 0.
  double GetPositive(const std::string& key);
  /// A required list of 3 finite numbers.
  Eigen::Vector3d GetVector3(const std::string& key);

  /// The required mapping at `key`.
  YamlMap Map(const std::string& key);
  /// The mapping at `key`, or nullopt when absent.
  std::optional<YamlMap> OptionalMap(const std::string& key);
  /// The required list of mappings at `key` (paths "key[i]"). `non_empty`: a list of none fails.
  std::vector<YamlMap> MapList(const std::string& key, bool non_empty = true);
  /// The raw node at required `key` (for shapes the getters do not cover), marked as read.
  YAML::Node Node(const std::string& key);
  /// Every key of the mapping, in file order, each marked as read (for mappings whose keys are
  /// names, such as materials). @throws InputError for a key that is not a plain scalar.
  std::vector<std::string> Keys();

  /// @throws InputError "<file>: unknown key '<path.key>'" for the first key not read.
  void RejectUnknownKeys() const;

  /// "<path>.<key>" (or "<key>" at the top level), for messages.
  std::string FieldName(const std::string& key) const;
  /// Throws InputError "<file>: field '<path.key>' <problem>".
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  /// The file (or source) this mapping came from.
  const std::string& source() const { return source_; }
  /// The dotted path of this mapping ("" at the top level).
  const std::string& path() const { return path_; }

 private:
  void MarkRead(const std::string& key) { read_.insert(key); }
  template <typename T>
  static const char* TypeName();

  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> read_;
};

template <typename T>
const char* YamlMap::TypeName() {
  if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "a text";
  } else {
    return "a list";
  }
}

template <typename T>
T YamlMap::Get(const std::string& key) {
  MarkRead(key);
  const YAML::Node value = node_[key];
  if (!value) {
    throw InputError(source_ + ": missing field '" + FieldName(key) + "'");
  }
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    YAML::Emitter text;
    text << YAML::Flow << value;
    Fail(key,
         std::string("has a bad value '") + text.c_str() + "' (expected " + TypeName<T>() + ")");
  }
}

}  // namespace grasp::sim
