#include "grasp_sim/objects/object_set.h"

#include <set>

#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/objects/procedural_objects.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

std::string RequiredText(YamlMap& node, const std::string& key) {
  const std::string text = node.Get<std::string>(key);
  if (text.empty()) node.Fail(key, "is empty");
  return text;
}

ObjectSetEntry ParseSetEntry(YamlMap node) {
  ObjectSetEntry entry;
  entry.id = RequiredText(node, "id");
  entry.why = RequiredText(node, "why");
  node.Read("use", entry.use);
  if (!node.Has("class")) node.Fail("class", "is missing for object '" + entry.id + "'");
  const std::string object_class = node.Get<std::string>("class");
  try {
    entry.object_class = ParseObjectClass(object_class);
  } catch (const InputError& e) {
    node.Fail("class", "of object '" + entry.id + "': " + e.what());
  }
  node.RejectUnknownKeys();
  return entry;
}

// Appends the generated shapes of a `procedural:` (off_centre false) or `off_centre:` block: entry
// i gets ProceduralId(kinds[i % n], i). Each block takes only its own kinds, so the two blocks'
// ids never collide.
void AppendProcedural(YamlMap node, std::optional<int> count_override, bool off_centre,
                      ObjectSet* set) {
  int count = node.Get<int>("count");
  if (count_override) count = *count_override;
  if (count < 0) node.Fail("count", "must be >= 0, got " + std::to_string(count));
  const auto kinds = node.Get<std::vector<std::string>>("kinds");
  if (kinds.empty()) node.Fail("kinds", "must be a non-empty list");
  std::vector<ProceduralKind> parsed;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const std::string field = node.FieldName("kinds") + "[" + std::to_string(i) + "]";
    try {
      parsed.push_back(ParseProceduralKind(kinds[i]));
    } catch (const InputError& e) {
      throw InputError(node.source() + ": field '" + field + "': " + e.what());
    }
    if (IsOffCentreKind(parsed.back()) != off_centre) {
      throw InputError(node.source() + ": field '" + field + "': kind '" + kinds[i] + "' " +
                       (off_centre ? "is not an off-centre kind (hammer, weighted_bottle, "
                                     "weighted_box); list it under 'procedural'"
                                   : "has its mass off centre; list it under 'off_centre'"));
    }
  }
  const std::string why = RequiredText(node, "why");
  node.RejectUnknownKeys();
  for (int i = 0; i < count; ++i) {
    const ProceduralKind kind = parsed[static_cast<std::size_t>(i) % parsed.size()];
    set->entries.push_back({ProceduralId(kind, i), true, why, true, ClassOfKind(kind)});
  }
}

}  // namespace

std::string ToString(ObjectClass c) {
  switch (c) {
    case ObjectClass::kBox: return "box";
    case ObjectClass::kCylinder: return "cylinder";
    case ObjectClass::kSphereFruit: return "sphere_fruit";
    case ObjectClass::kFlatTool: return "flat_tool";
    case ObjectClass::kOpenContainer: return "open_container";
  }
  return "?";
}

ObjectClass ParseObjectClass(std::string_view text) {
  for (ObjectClass c : kObjectClasses) {
    if (ToString(c) == text) return c;
  }
  throw InputError("unknown object class '" + std::string(text) +
                   "' (expected box, cylinder, sphere_fruit, flat_tool or open_container)");
}

ObjectClass ClassOfKind(ProceduralKind kind) {
  switch (kind) {
    case ProceduralKind::kBox: return ObjectClass::kBox;
    case ProceduralKind::kCylinder: return ObjectClass::kCylinder;
    case ProceduralKind::kSphere:
    case ProceduralKind::kEllipsoid: return ObjectClass::kSphereFruit;
    case ProceduralKind::kHammer: return ObjectClass::kFlatTool;
    case ProceduralKind::kWeightedBottle: return ObjectClass::kCylinder;
    case ProceduralKind::kWeightedBox: return ObjectClass::kBox;
  }
  return ObjectClass::kBox;
}

std::vector<std::string> ObjectSet::ids() const {
  std::vector<std::string> out;
  for (const ObjectSetEntry& e : entries) {
    if (e.use) out.push_back(e.id);
  }
  return out;
}

ObjectSet LoadObjectSet(const fs::path& file, std::optional<int> procedural_count,
                        std::optional<int> off_centre_count) {
  YamlMap root = YamlMap::LoadFile(file);
  ObjectSet set;
  set.name = RequiredText(root, "name");
  root.Read("description", set.description);
  if (root.Has("objects")) {
    for (YamlMap entry : root.MapList("objects", /*non_empty=*/false)) {
      set.entries.push_back(ParseSetEntry(entry));
    }
  }
  if (std::optional<YamlMap> procedural = root.OptionalMap("procedural")) {
    AppendProcedural(*procedural, procedural_count, /*off_centre=*/false, &set);
  }
  if (std::optional<YamlMap> off_centre = root.OptionalMap("off_centre")) {
    AppendProcedural(*off_centre, off_centre_count, /*off_centre=*/true, &set);
  }
  root.RejectUnknownKeys();
  std::set<std::string> seen;
  for (const ObjectSetEntry& e : set.entries) {
    if (!seen.insert(e.id).second) {
      throw InputError(file.string() + ": objects: id '" + e.id + "' listed twice");
    }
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

std::optional<ObjectClass> FindObjectClass(const std::vector<ObjectSet>& sets,
                                           std::string_view id) {
  if (IsProceduralId(id)) {
    // "proc_<kind>_<index>": the kind lies between the prefix and the last underscore.
    const std::size_t underscore = id.rfind('_');
    const std::string_view kind = underscore > 5 ? id.substr(5, underscore - 5) : id.substr(5);
    try {
      return ClassOfKind(ParseProceduralKind(kind));
    } catch (const InputError& e) {
      throw InputError("object '" + std::string(id) + "': " + e.what());
    }
  }
  for (const ObjectSet& set : sets) {
    for (const ObjectSetEntry& e : set.entries) {
      if (e.id == id) return e.object_class;
    }
  }
  return std::nullopt;
}

}  // namespace grasp::sim
