#include "grasp_sim/objects/builtin_shapes.h"

#include <algorithm>
#include <limits>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

// Friction coefficient of the built-in objects (hard plastic/cardboard on rubber pads) [-].
constexpr double kDefaultFriction = 0.8;

}  // namespace

ObjectModel MakeBoxModel(const std::string& id, const Eigen::Vector3d& size_m, double mass_kg,
                         double friction) {
  if (!((size_m.array() > 0).all()) || !(mass_kg > 0)) {
    throw InputError("box '" + id + "': sizes and mass must be positive");
  }
  ObjectModel model;
  model.id = id;
  model.mass_kg = mass_kg;
  model.friction = friction;
  const Eigen::Vector3d s2 = size_m.cwiseProduct(size_m);
  model.I_O = (mass_kg / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()))
                  .asDiagonal();
  ConvexPart part;
  part.kind = ConvexPart::Kind::kBox;
  part.half_extents_m = 0.5 * size_m;
  model.parts.push_back(part);
  return model;
}

ObjectModel MakeCylinderModel(const std::string& id, double radius_m, double height_m,
                              double mass_kg, double friction) {
  if (!(radius_m > 0 && height_m > 0 && mass_kg > 0)) {
    throw InputError("cylinder '" + id + "': radius, height and mass must be positive");
  }
  ObjectModel model;
  model.id = id;
  model.mass_kg = mass_kg;
  model.friction = friction;
  const double ixy = mass_kg * (3 * radius_m * radius_m + height_m * height_m) / 12.0;
  model.I_O = Eigen::Vector3d(ixy, ixy, 0.5 * mass_kg * radius_m * radius_m).asDiagonal();
  ConvexPart part;
  part.kind = ConvexPart::Kind::kCylinder;
  part.radius_m = radius_m;
  part.half_height_m = 0.5 * height_m;
  model.parts.push_back(part);
  return model;
}

std::vector<std::string> BuiltInObjectNames() { return {"box", "heavy_box", "cylinder"}; }

ObjectModel BuiltInObject(const std::string& name) {
  if (name == "box") return MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, kDefaultFriction);
  if (name == "heavy_box")
    return MakeBoxModel("heavy_box", {0.06, 0.06, 0.12}, 0.5, kDefaultFriction);
  if (name == "cylinder") return MakeCylinderModel("cylinder", 0.035, 0.12, 0.4, kDefaultFriction);
  std::string known;
  for (const std::string& n : BuiltInObjectNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown object '" + name + "' (built-in objects: " + known + ")");
}

bool IsBuiltInObject(const std::string& name) {
  const std::vector<std::string> names = BuiltInObjectNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

double ExtentAlongAxis(const ObjectModel& model, const Eigen::Vector3d& u_O) {
  double extent = -std::numeric_limits<double>::infinity();
  for (const ConvexPart& part : model.parts) {
    const Eigen::Vector3d u_P = part.X_OP.linear().transpose() * u_O;
    double reach = 0.0;  // support of the part along u, measured from the part origin
    switch (part.kind) {
      case ConvexPart::Kind::kBox: reach = part.half_extents_m.dot(u_P.cwiseAbs()); break;
      case ConvexPart::Kind::kSphere: reach = part.radius_m; break;
      case ConvexPart::Kind::kCylinder:
        reach = part.half_height_m * std::abs(u_P.z()) + part.radius_m * u_P.head<2>().norm();
        break;
      case ConvexPart::Kind::kHull:
        reach = part.points_P.cols() > 0 ? (u_P.transpose() * part.points_P).maxCoeff() : 0.0;
        break;
    }
    extent = std::max(extent, part.X_OP.translation().dot(u_O) + reach);
  }
  return extent;
}

}  // namespace grasp::sim
