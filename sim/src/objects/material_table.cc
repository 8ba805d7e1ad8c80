#include "grasp_sim/objects/material_table.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& file, const std::string& field, const std::string& problem) {
  throw InputError(file.string() + ": " + field + ": " + problem);
}

double PositiveField(const YAML::Node& node, const fs::path& file, const std::string& field) {
  if (!node || !node.IsScalar()) Fail(file, field, "missing");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, field, "value '" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(value) || value <= 0.0) {
    Fail(file, field, "value '" + node.Scalar() + "' must be > 0");
  }
  return value;
}

Material ParseMaterial(const std::string& name, const YAML::Node& node, const fs::path& file) {
  const std::string where = "materials." + name;
  if (!node.IsMap()) Fail(file, where, "expected a mapping");
  Material m;
  m.name = name;
  m.friction = PositiveField(node["friction"], file, where + ".friction");
  m.density_kg_m3 = PositiveField(node["density_kg_m3"], file, where + ".density_kg_m3");
  const YAML::Node range = node["plausible_density_kg_m3"];
  if (!range || !range.IsSequence() || range.size() != 2) {
    Fail(file, where + ".plausible_density_kg_m3", "expected [min, max]");
  }
  m.min_density_kg_m3 = PositiveField(range[0], file, where + ".plausible_density_kg_m3[0]");
  m.max_density_kg_m3 = PositiveField(range[1], file, where + ".plausible_density_kg_m3[1]");
  if (m.min_density_kg_m3 > m.max_density_kg_m3 || m.density_kg_m3 < m.min_density_kg_m3 ||
      m.density_kg_m3 > m.max_density_kg_m3) {
    Fail(file, where, "need min <= density_kg_m3 <= max in plausible_density_kg_m3");
  }
  return m;
}

}  // namespace

MaterialTable MaterialTable::Load(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": material file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": YAML error: " + e.what());
  }
  MaterialTable table;
  table.file_ = file;
  const YAML::Node materials = root["materials"];
  if (!materials || !materials.IsMap()) Fail(file, "materials", "missing or not a mapping");
  for (const auto& item : materials) {
    const std::string name = item.first.as<std::string>();
    table.materials_[name] = ParseMaterial(name, item.second, file);
  }
  const YAML::Node def = root["default_material"];
  if (!def || !def.IsScalar()) Fail(file, "default_material", "missing");
  table.default_material_ = def.as<std::string>();
  table.Get(table.default_material_);
  const YAML::Node objects = root["objects"];
  if (!objects || !objects.IsMap()) Fail(file, "objects", "missing or not a mapping");
  for (const auto& item : objects) {
    const std::string id = item.first.as<std::string>();
    const std::string material = item.second.as<std::string>();
    if (table.materials_.count(material) == 0) {
      Fail(file, "objects." + id, "unknown material '" + material + "'");
    }
    table.object_materials_[id] = material;
  }
  return table;
}

const Material& MaterialTable::Get(std::string_view name) const {
  const auto it = materials_.find(name);
  if (it == materials_.end()) {
    throw InputError(file_.string() + ": unknown material '" + std::string(name) + "'");
  }
  return it->second;
}

const Material& MaterialTable::ForObject(std::string_view object_id) const {
  if (const auto it = object_materials_.find(object_id); it != object_materials_.end()) {
    return Get(it->second);
  }
  std::size_t best_length = 0;
  const std::string* best = &default_material_;
  for (const auto& [prefix, material] : object_materials_) {
    const char last = prefix.empty() ? ' ' : prefix.back();
    if ((last == '-' || last == '_') && object_id.starts_with(prefix) &&
        prefix.size() > best_length) {
      best_length = prefix.size();
      best = &material;
    }
  }
  return Get(*best);
}

}  // namespace grasp::sim
