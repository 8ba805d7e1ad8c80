#include "grasp_sim/objects/object_set.h"

#include <set>

#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/procedural_objects.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& file, const std::string& where, const std::string& problem) {
  throw InputError(file.string() + ": " + where + ": " + problem);
}

std::string RequiredText(const YAML::Node& node, const fs::path& file, const std::string& where) {
  if (!node || !node.IsScalar() || node.Scalar().empty()) Fail(file, where, "missing or empty");
  return node.Scalar();
}

ObjectSetEntry ParseEntry(const YAML::Node& node, const fs::path& file, std::size_t index) {
  const std::string where = "objects[" + std::to_string(index) + "]";
  if (!node.IsMap()) Fail(file, where, "expected a mapping with id, use, why");
  ObjectSetEntry entry;
  entry.id = RequiredText(node["id"], file, where + ".id");
  const std::string at = where + " (id '" + entry.id + "')";
  entry.why = RequiredText(node["why"], file, at + ".why");
  const YAML::Node use = node["use"];
  if (use) {
    try {
      entry.use = use.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(file, at + ".use", "value '" + use.Scalar() + "' is not true/false");
    }
  }
  return entry;
}

void AppendProcedural(const YAML::Node& node, const fs::path& file,
                      std::optional<int> count_override, ObjectSet* set) {
  if (!node.IsMap()) Fail(file, "procedural", "expected a mapping with count, kinds, why");
  int count = 0;
  try {
    count = node["count"].as<int>();
  } catch (const YAML::Exception&) {
    Fail(file, "procedural.count", "missing or not an integer");
  }
  if (count_override) count = *count_override;
  if (count < 0) Fail(file, "procedural.count", "must be >= 0, got " + std::to_string(count));
  const YAML::Node kinds = node["kinds"];
  if (!kinds || !kinds.IsSequence() || kinds.size() == 0) {
    Fail(file, "procedural.kinds", "expected a non-empty list");
  }
  std::vector<ProceduralKind> parsed;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    try {
      parsed.push_back(ParseProceduralKind(kinds[i].Scalar()));
    } catch (const InputError& e) {
      Fail(file, "procedural.kinds[" + std::to_string(i) + "]", e.what());
    }
  }
  const std::string why = RequiredText(node["why"], file, "procedural.why");
  for (int i = 0; i < count; ++i) {
    const ProceduralKind kind = parsed[static_cast<std::size_t>(i) % parsed.size()];
    set->entries.push_back({ProceduralId(kind, i), true, why, true});
  }
}

}  // namespace

std::vector<std::string> ObjectSet::ids() const {
  std::vector<std::string> out;
  for (const ObjectSetEntry& e : entries) {
    if (e.use) out.push_back(e.id);
  }
  return out;
}

ObjectSet LoadObjectSet(const fs::path& file, std::optional<int> procedural_count) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": object set file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": YAML error: " + e.what());
  }
  if (!root.IsMap()) Fail(file, "top level", "expected a mapping");
  ObjectSet set;
  set.name = RequiredText(root["name"], file, "name");
  if (root["description"]) set.description = root["description"].Scalar();
  const YAML::Node objects = root["objects"];
  if (objects && !objects.IsSequence()) Fail(file, "objects", "expected a list");
  for (std::size_t i = 0; objects && i < objects.size(); ++i) {
    set.entries.push_back(ParseEntry(objects[i], file, i));
  }
  if (root["procedural"]) AppendProcedural(root["procedural"], file, procedural_count, &set);
  std::set<std::string> seen;
  for (const ObjectSetEntry& e : set.entries) {
    if (!seen.insert(e.id).second) Fail(file, "objects", "id '" + e.id + "' listed twice");
  }
  return set;
}

void CheckDisjoint(const ObjectSet& a, const ObjectSet& b) {
  const std::vector<std::string> b_ids = b.ids();
  const std::set<std::string> in_b(b_ids.begin(), b_ids.end());
  for (const std::string& id : a.ids()) {
    if (in_b.count(id) != 0) {
      throw InputError("object '" + id + "' is used in both set '" + a.name + "' and set '" +
                       b.name + "'");
    }
  }
}

}  // namespace grasp::sim
