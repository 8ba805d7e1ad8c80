#pragma once
/// @file
/// The manifest of a YCB mirror directory and the rule that finds the directory.
///
/// Layout (see the mirror's ATTRIBUTION.md): `<dir>/manifest.tsv`, tab separated, one header line
/// naming at least the columns id, mass_kg, bbox_x_m, bbox_y_m, bbox_z_m, triangles, visual_file,
/// collision_file (';'-separated list), source_repo, source_commit; then one line per object.
/// Mesh paths are relative to `<dir>`. A mass_kg of "" or "-" means no published mass (the loader
/// then uses volume x material density); a collision_file of "" or "-" means no convex parts (the
/// loader decomposes the visual mesh, convex_decomposition.h).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grasp::sim {

/// One line of manifest.tsv, with paths made absolute.
struct YcbManifestEntry {
  std::string id;                  ///< e.g. "035_power_drill"
  double mass_kg = 0.0;            ///< as published (may be doubtful, see docs/objects.md); 0: none
  std::array<double, 3> bbox_m{};  ///< axis-aligned size of the visual mesh in M [m]
  int triangles = 0;               ///< triangle count of the visual mesh
  std::filesystem::path visual_file;                   ///< textured.obj
  std::vector<std::filesystem::path> collision_files;  ///< textured_coacd_<k>.stl; empty: none
  std::string source_repo;                             ///< provenance
  std::string source_commit;                           ///< provenance
  int line = 0;  ///< 1-based line in manifest.tsv (for messages)

  /// True when the manifest gives a mass.
  bool has_mass() const { return mass_kg > 0.0; }
};

/// The parsed manifest of a YCB mirror. Immutable after construction.
class YcbManifest {
 public:
  /// Reads and validates `<dir>/manifest.tsv`.
  /// @throws InputError naming the file, line, column and value when the manifest is missing, a
  ///   column is missing, a number is malformed or out of range, an id repeats, or a listed mesh
  ///   file does not exist.
  static YcbManifest Load(const std::filesystem::path& dir);

  /// The mirror directory.
  const std::filesystem::path& dir() const { return dir_; }
  /// All entries, in manifest order.
  const std::vector<YcbManifestEntry>& entries() const { return entries_; }
  /// All ids, in manifest order.
  std::vector<std::string> ids() const;
  /// True if `id` is listed.
  bool Contains(std::string_view id) const { return FindOrNull(id) != nullptr; }
  /// The entry of `id`.
  /// @throws InputError "unknown object id" naming the id and the manifest.
  const YcbManifestEntry& Find(std::string_view id) const;
  /// The entry of `id`, or nullptr.
  const YcbManifestEntry* FindOrNull(std::string_view id) const;

 private:
  std::filesystem::path dir_;
  std::vector<YcbManifestEntry> entries_;
};

/// The environment variable that names the YCB mirror.
inline constexpr const char* kYcbDirEnvVar = "GRASP_YCB_DIR";

/// Which YCB directory to use: `flag_value` if given and non-empty, else the environment variable
/// GRASP_YCB_DIR if set and non-empty, else none (the caller then uses stand-ins). The directory is
/// not checked here: YcbManifest::Load reports a bad one.
std::optional<std::filesystem::path> ResolveYcbDir(const std::optional<std::string>& flag_value);

}  // namespace grasp::sim
