#pragma once
/// @file
/// Materials of objects: friction and density, read from a config (assets/objects/materials.yaml).
///
/// A material is a class of object surface and build ("cardboard box", "hollow toy plastic"),
/// not a pure substance: its density is the effective bulk density of whole objects of that
/// class (mass / enclosed volume, hollowness and contents included).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace grasp::sim {

/// One material of the table.
struct Material {
  std::string name;
  double friction = 0.0;           ///< Coulomb coefficient against the finger pads and the table
  double density_kg_m3 = 0.0;      ///< effective bulk density used when a mass must be made up
  double min_density_kg_m3 = 0.0;  ///< implied densities (mass / volume) below this are implausible
  double max_density_kg_m3 = 0.0;  ///< ... and above this
};

/// The material table and the material of each known object. Immutable after loading.
class MaterialTable {
 public:
  /// Reads the YAML file (layout and meaning of every value: assets/objects/materials.yaml).
  /// @throws InputError naming the file and the field on a missing file, a YAML syntax error, a
  ///   missing or non-positive value, min > max, or an object naming an unknown material.
  static MaterialTable Load(const std::filesystem::path& file);

  /// The material of `object_id`: its own entry, else the longest listed id prefix that ends in
  /// '-' or '_' (so "073-" covers 073-a..f), else the default material.
  const Material& ForObject(std::string_view object_id) const;
  /// A material by name.
  /// @throws InputError naming the file when `name` is not in the table.
  const Material& Get(std::string_view name) const;
  /// The file the table came from.
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::map<std::string, Material, std::less<>> materials_;
  std::map<std::string, std::string, std::less<>> object_materials_;
  std::string default_material_;
};

}  // namespace grasp::sim
