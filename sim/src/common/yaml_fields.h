#pragma once
// Private helpers for reading YAML files with errors that name the file and the field.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"

namespace grasp::sim::internal {

/// Loads a YAML file; InputError "<file>: <problem>" when missing or malformed.
inline YAML::Node LoadYamlFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": file not found");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": malformed YAML: " + e.what());
  }
}

/// The child `key` of `node` converted to T; InputError naming file and `path.key` otherwise.
template <typename T>
T Field(const YAML::Node& node, const std::string& key, const std::filesystem::path& file,
        const std::string& path) {
  const std::string name = path.empty() ? key : path + "." + key;
  if (!node.IsMap() || !node[key])
    throw InputError(file.string() + ": missing field '" + name + "'");
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file.string() + ": field '" + name + "' has a bad value '" +
                     YAML::Dump(node[key]) + "'");
  }
}

/// Like Field but returns `fallback` when the key is absent.
template <typename T>
T FieldOr(const YAML::Node& node, const std::string& key, const std::filesystem::path& file,
          const std::string& path, const T& fallback) {
  if (!node.IsMap() || !node[key]) return fallback;
  return Field<T>(node, key, file, path);
}

/// A positive finite number field.
inline double PositiveField(const YAML::Node& node, const std::string& key,
                            const std::filesystem::path& file, const std::string& path) {
  const double value = Field<double>(node, key, file, path);
  if (!(value > 0) || !std::isfinite(value)) {
    throw InputError(file.string() + ": field '" + path + "." + key +
                     "' = " + std::to_string(value) + " must be positive");
  }
  return value;
}

}  // namespace grasp::sim::internal
