#pragma once
/// @file
/// The immutable, versioned set of grasp prototypes the planner fits to a scene.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "grasp/planner/hand_geometry.h"
#include "grasp/planner/prototype.h"

namespace grasp {

/// K prototypes learned for one hand. Immutable after construction; share it across threads.
///
/// File format (JSON): {"format": "grasp.prototype_dictionary", "version": 2,
/// "hand": HandGeometry, "prototypes": [Prototype, ...]} with prototype ids 0..K-1 in order.
class PrototypeDictionary {
 public:
  static constexpr int kFormatVersion = 2;  ///< written and accepted (2: "grasp_type")
  static constexpr const char* kFormatName = "grasp.prototype_dictionary";

  /// Validates and takes the prototypes. Throws InputError when there are none, ids are not
  /// 0..K-1 in order, a shape is empty or non-finite, an opening is outside (0, max_opening_m],
  /// a pose is not rigid, or a member count is < 1.
  PrototypeDictionary(std::vector<Prototype> prototypes, HandGeometry hand);

  int size() const { return static_cast<int>(prototypes_.size()); }
  /// Prototype `id` (0 <= id < size()).
  const Prototype& prototype(int id) const;
  const std::vector<Prototype>& prototypes() const { return prototypes_; }
  /// The hand the prototypes were learned with.
  const HandGeometry& hand() const { return hand_; }

  nlohmann::json ToJson() const;
  /// Parses and validates; `source` (a file name) prefixes every error message.
  /// Throws InputError on a wrong format name or version, or any malformed field.
  static PrototypeDictionary FromJson(const nlohmann::json& j, const std::string& source);

  /// Writes the file atomically (temporary file in the same directory, then rename): a reader
  /// never sees a half-written dictionary. Throws InputError when the file cannot be written.
  void Save(const std::filesystem::path& path) const;
  /// Reads a file written by Save. Throws InputError naming the file when it is missing,
  /// unparsable, of another format or version, or fails validation.
  static PrototypeDictionary Load(const std::filesystem::path& path);

 private:
  std::vector<Prototype> prototypes_;
  HandGeometry hand_;
};

}  // namespace grasp
