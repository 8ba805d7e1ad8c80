#pragma once
/// @file
/// Built-in stand-ins for the 42 test objects when no YCB mirror is available: one primitive each
/// (box, cylinder or sphere) with the YCB object's published bounding-box size and mass, listed in
/// assets/objects/stand_ins.tsv (columns id, kind, axis, size_x_m, size_y_m, size_z_m, mass_kg,
/// why). The stand-in's mesh frame M is its body frame O (the primitive is centred on its COM).
///
/// Sizing: a box takes the three sizes as edge lengths; a cylinder's axis is the named mesh axis
/// (x, y or z), its height the size along that axis and its diameter the mean of the other two
/// sizes; a sphere's diameter is the mean of the three sizes.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "grasp_sim/objects/material_table.h"
#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// One line of stand_ins.tsv.
struct StandInSpec {
  std::string id;                                  ///< YCB id of the object it stands in for
  ConvexPart::Kind kind = ConvexPart::Kind::kBox;  ///< kBox, kCylinder or kSphere
  int axis = 2;                                    ///< cylinder axis: 0 = x, 1 = y, 2 = z
  Eigen::Vector3d size_m{0, 0, 0};                 ///< YCB bounding-box size [m]
  double mass_kg = 0.0;                            ///< YCB published mass [kg]
};

/// The stand-in table. Immutable after loading.
class StandInTable {
 public:
  /// Reads stand_ins.tsv.
  /// @throws InputError naming the file, line, column and value on a bad kind, axis or number, a
  ///   repeated id or a missing column.
  static StandInTable Load(const std::filesystem::path& file);

  /// All specs in file order.
  const std::vector<StandInSpec>& specs() const { return specs_; }
  /// All ids in file order.
  std::vector<std::string> ids() const;
  /// The spec of `id`, or nullptr.
  const StandInSpec* FindOrNull(std::string_view id) const;

 private:
  std::vector<StandInSpec> specs_;
};

/// The object model of a stand-in: one primitive part at the origin of O, exact primitive mass
/// properties, a tessellated visual mesh in the material's grey, `is_stand_in = true`, friction and
/// material name from `material`.
ObjectModel MakeStandIn(const StandInSpec& spec, const Material& material);

}  // namespace grasp::sim
