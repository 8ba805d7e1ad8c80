#pragma once
/// @file
/// Object sets (assets/objects/test_set.yaml, training_set.yaml): which objects an experiment
/// uses, each listed with why it is there (or why it is left out).
///
/// File layout:
///   name: training                 # set name
///   description: free text
///   objects:                       # listed objects, in order
///     - id: 026_sponge
///       use: true                  # false: listed for the record but not used
///       why: "19 mm thin, graspable across its 79 mm width"
///       class: box                 # the shape class (ObjectClass), for per-class tables
///   procedural:                    # optional: generated shapes appended after the objects
///     count: 40                    # how many (overridable by the caller)
///     kinds: [box, cylinder, sphere, ellipsoid]   # cycled: entry i has kind kinds[i % n]
///     why: "..."
///   off_centre:                    # optional: long shapes with their mass off centre, after them
///     count: 24
///     kinds: [hammer, weighted_bottle, weighted_box]
///     why: "..."
/// Entry i of either block gets the id ProceduralId(kinds[i % n], i) and the class of its kind
/// (ClassOfKind). `procedural` takes the centred kinds (box, cylinder, sphere, ellipsoid),
/// `off_centre` the others (IsOffCentreKind), so their ids never collide.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp_sim/objects/procedural_objects.h"

namespace grasp::sim {

/// The shape class of an object, for results per class: boxes (and bricks, cubes), cylinders
/// (cans, bottles), spheres and fruit, flat or long tools (cutlery, screwdrivers, clamps, ...)
/// and open containers (bowl, mug, cups, pitcher, plate, lid).
enum class ObjectClass { kBox, kCylinder, kSphereFruit, kFlatTool, kOpenContainer };

/// Every class, in the order tables list them.
inline constexpr ObjectClass kObjectClasses[] = {ObjectClass::kBox, ObjectClass::kCylinder,
                                                 ObjectClass::kSphereFruit, ObjectClass::kFlatTool,
                                                 ObjectClass::kOpenContainer};

/// "box", "cylinder", "sphere_fruit", "flat_tool", "open_container" (the set files' words).
std::string ToString(ObjectClass c);
/// Inverse of ToString. @throws InputError naming the text and the allowed words.
ObjectClass ParseObjectClass(std::string_view text);
/// The class of a procedural kind: box, cylinder; spheres and ellipsoids are kSphereFruit; a
/// hammer is a kFlatTool (as the test set's hammer, wrench and drill), a weighted bottle a
/// kCylinder (as its bottles), a weighted box a kBox.
ObjectClass ClassOfKind(ProceduralKind kind);

/// One object of a set.
struct ObjectSetEntry {
  std::string id;
  bool use = true;          ///< false: listed with the reason it is excluded
  std::string why;          ///< the reason it is (or is not) in the set
  bool procedural = false;  ///< generated from the `procedural` or `off_centre` block
  ObjectClass object_class = ObjectClass::kBox;  ///< `class` (procedural: ClassOfKind)
};

/// A loaded object set.
struct ObjectSet {
  std::string name;
  std::string description;
  std::vector<ObjectSetEntry> entries;  ///< used and excluded, in file order, procedural last

  /// The ids with use == true, in order.
  std::vector<std::string> ids() const;
};

/// Reads a set file; `procedural_count` and `off_centre_count` replace the counts of the file's
/// `procedural` and `off_centre` blocks when given (and the block exists).
/// @throws InputError naming the file and entry on a missing file, YAML error, missing id, why or
///   class, a class not of ObjectClass, a non-boolean `use`, a repeated id, a bad procedural kind,
///   a kind in the wrong block or a negative count.
ObjectSet LoadObjectSet(const std::filesystem::path& file,
                        std::optional<int> procedural_count = std::nullopt,
                        std::optional<int> off_centre_count = std::nullopt);

/// @throws InputError naming both sets and the id when a used id of `a` is also used in `b`.
void CheckDisjoint(const ObjectSet& a, const ObjectSet& b);

/// The class of object `id`: for a procedural id ("proc_box_0003") the class of its kind, whether
/// or not a set lists it; else the class of its entry in the first of `sets` that lists it (used
/// or not). nullopt when no set lists it.
/// @throws InputError naming the id for a "proc_" id without a known kind.
std::optional<ObjectClass> FindObjectClass(const std::vector<ObjectSet>& sets, std::string_view id);

}  // namespace grasp::sim
