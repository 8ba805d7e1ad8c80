#include "grasp_sim/common/yaml_map.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace grasp::sim {

YamlMap YamlMap::LoadFile(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": file not found");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": malformed YAML: " + e.what());
  }
  return YamlMap(root, file.string(), "");
}

YamlMap YamlMap::Parse(std::string_view text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": malformed YAML: " + e.what());
  }
  return YamlMap(root, source, "");
}

YamlMap::YamlMap(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw InputError(source_ + ": '" + (path_.empty() ? std::string("top level") : path_) +
                     "' must be a mapping");
  }
}

bool YamlMap::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::string YamlMap::FieldName(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& problem) const {
  throw InputError(source_ + ": field '" + FieldName(key) + "' " + problem);
}

double YamlMap::GetPositive(const std::string& key) {
  const double value = Get<double>(key);
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream text;
    text << "= " << value << " must be positive";
    Fail(key, text.str());
  }
  return value;
}

Eigen::Vector3d YamlMap::GetVector3(const std::string& key) {
  const auto v = Get<std::vector<double>>(key);
  if (v.size() != 3) Fail(key, "needs a list of 3 numbers, got " + std::to_string(v.size()));
  for (const double x : v) {
    if (!std::isfinite(x)) Fail(key, "holds a value that is not finite");
  }
  return {v[0], v[1], v[2]};
}

YamlMap YamlMap::Map(const std::string& key) {
  const YAML::Node child = Node(key);
  return YamlMap(child, source_, FieldName(key));
}

std::optional<YamlMap> YamlMap::OptionalMap(const std::string& key) {
  MarkRead(key);
  if (!Has(key)) return std::nullopt;
  return Map(key);
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key, bool non_empty) {
  const YAML::Node list = Node(key);
  if (!list.IsSequence()) Fail(key, "must be a list");
  if (non_empty && list.size() == 0) Fail(key, "must be a non-empty list");
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.emplace_back(list[i], source_, FieldName(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

YAML::Node YamlMap::Node(const std::string& key) {
  MarkRead(key);
  const YAML::Node child = node_[key];
  if (!child) throw InputError(source_ + ": missing field '" + FieldName(key) + "'");
  return child;
}

std::vector<std::string> YamlMap::Keys() {
  std::vector<std::string> keys;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      throw InputError(source_ + ": '" + (path_.empty() ? std::string("top level") : path_) +
                       "' has a key that is not a plain name");
    }
    keys.push_back(entry.first.Scalar());
    MarkRead(keys.back());
  }
  return keys;
}

void YamlMap::RejectUnknownKeys() const {
  for (const auto& entry : node_) {
    // A complex key ("? [a, b]: 1") is never a known one.
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : YAML::Dump(entry.first);
    if (read_.count(key) == 0) {
      throw InputError(source_ + ": unknown key '" + FieldName(key) + "'");
    }
  }
}

}  // namespace grasp::sim
