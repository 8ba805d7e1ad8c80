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
///   procedural:                    # optional: generated shapes appended after the objects
///     count: 40                    # how many (overridable by the caller)
///     kinds: [box, cylinder, sphere, ellipsoid]   # cycled: entry i has kind kinds[i % n]
///     why: "..."
/// Procedural entry i gets the id ProceduralId(kinds[i % n], i).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grasp::sim {

/// One object of a set.
struct ObjectSetEntry {
  std::string id;
  bool use = true;          ///< false: listed with the reason it is excluded
  std::string why;          ///< the reason it is (or is not) in the set
  bool procedural = false;  ///< generated from the `procedural` block
};

/// A loaded object set.
struct ObjectSet {
  std::string name;
  std::string description;
  std::vector<ObjectSetEntry> entries;  ///< used and excluded, in file order, procedural last

  /// The ids with use == true, in order.
  std::vector<std::string> ids() const;
};

/// Reads a set file; `procedural_count` replaces the file's procedural count when given.
/// @throws InputError naming the file and entry on a missing file, YAML error, missing id or why,
///   a non-boolean `use`, a repeated id, a bad procedural kind or a negative count.
ObjectSet LoadObjectSet(const std::filesystem::path& file,
                        std::optional<int> procedural_count = std::nullopt);

/// @throws InputError naming both sets and the id when a used id of `a` is also used in `b`.
void CheckDisjoint(const ObjectSet& a, const ObjectSet& b);

}  // namespace grasp::sim
