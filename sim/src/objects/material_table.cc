#include "grasp_sim/objects/material_table.h"

#include <cmath>

#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

double PositiveDensity(YamlMap& node, const std::string& key, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    node.Fail(key, "= " + std::to_string(value) + " must be > 0");
  }
  return value;
}

Material ParseMaterial(const std::string& name, YamlMap node) {
  Material m;
  m.name = name;
  m.friction = node.GetPositive("friction");
  m.density_kg_m3 = node.GetPositive("density_kg_m3");
  const auto range = node.Get<std::vector<double>>("plausible_density_kg_m3");
  if (range.size() != 2) node.Fail("plausible_density_kg_m3", "must be [min, max]");
  m.min_density_kg_m3 = PositiveDensity(node, "plausible_density_kg_m3", range[0]);
  m.max_density_kg_m3 = PositiveDensity(node, "plausible_density_kg_m3", range[1]);
  if (m.min_density_kg_m3 > m.max_density_kg_m3 || m.density_kg_m3 < m.min_density_kg_m3 ||
      m.density_kg_m3 > m.max_density_kg_m3) {
    node.Fail("plausible_density_kg_m3",
              "[min, max]: need min <= density_kg_m3 <= max in plausible_density_kg_m3");
  }
  node.RejectUnknownKeys();
  return m;
}

}  // namespace

MaterialTable MaterialTable::Load(const fs::path& file) {
  YamlMap root = YamlMap::LoadFile(file);
  MaterialTable table;
  table.file_ = file;
  YamlMap materials = root.Map("materials");
  for (const std::string& name : materials.Keys()) {
    table.materials_[name] = ParseMaterial(name, materials.Map(name));
  }
  table.default_material_ = root.Get<std::string>("default_material");
  table.Get(table.default_material_);
  YamlMap objects = root.Map("objects");
  for (const std::string& id : objects.Keys()) {
    const std::string material = objects.Get<std::string>(id);
    if (table.materials_.count(material) == 0) {
      objects.Fail(id, "names an unknown material '" + material + "'");
    }
    table.object_materials_[id] = material;
  }
  root.RejectUnknownKeys();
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
