#pragma once
/// @file
/// Built-in primitive objects for tests and `grasp trial --object <name>` before an object library
/// is connected: solid boxes and cylinders with uniform density.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// A solid box of full size `size_m` [m] and mass `mass_kg`, centred on O, with the inertia of a
/// uniform box. Throws InputError if a size or the mass is not positive.
ObjectModel MakeBoxModel(const std::string& id, const Eigen::Vector3d& size_m, double mass_kg,
                         double friction);

/// A solid cylinder about z_O (radius, full height) with uniform density.
ObjectModel MakeCylinderModel(const std::string& id, double radius_m, double height_m,
                              double mass_kg, double friction);

/// Names accepted by BuiltInObject: "box" (5 x 5 x 10 cm, 0.3 kg), "heavy_box" (6 x 6 x 12 cm,
/// 0.5 kg), "cylinder" (r 3.5 cm, h 12 cm, 0.4 kg).
std::vector<std::string> BuiltInObjectNames();

/// The built-in object `name`; throws InputError listing the known names when it is unknown.
ObjectModel BuiltInObject(const std::string& name);
/// True for a name of BuiltInObjectNames().
bool IsBuiltInObject(const std::string& name);

/// Support of the collision parts along the unit direction `u_O`: max over points of p_O . u_O [m].
double ExtentAlongAxis(const ObjectModel& model, const Eigen::Vector3d& u_O);

/// Height of the object's lowest collision point below O along z_O [m] (to rest it on the table).
inline double LowestPointBelowOrigin(const ObjectModel& model) {
  return ExtentAlongAxis(model, -Eigen::Vector3d::UnitZ());
}

}  // namespace grasp::sim
