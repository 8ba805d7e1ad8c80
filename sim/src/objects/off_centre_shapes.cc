#include "grasp_sim/objects/off_centre_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/render/primitive_meshes.h"

namespace grasp::sim {
namespace {

// (Names carry "OffCentre": the unity build compiles this file with procedural_objects.cc.)

void RequireOffCentrePositive(double value, const char* function, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(function) + ": " + field + " = " +
                                std::to_string(value) + " must be finite and > 0");
  }
}

// One primitive part in M with its density, before the shift into O.
struct OffCentrePart {
  ConvexPart part;  // X_OP holds X_MP until the shift
  BodyMass mass;    // in M
};

OffCentrePart BoxPart(const Eigen::Vector3d& size_m, const Eigen::Vector3d& p_MP,
                      double density_kg_m3) {
  OffCentrePart out;
  out.part.kind = ConvexPart::Kind::kBox;
  out.part.half_extents_m = size_m / 2.0;
  out.part.X_OP = Eigen::Translation3d(p_MP);
  out.mass = WithDensity(Transformed(BoxMassProperties(out.part.half_extents_m), out.part.X_OP),
                         density_kg_m3);
  return out;
}

// A cylinder about x_M: the part's z_P is turned onto x_M (a quarter turn about y).
OffCentrePart CylinderAlongXPart(double radius_m, double length_m, const Eigen::Vector3d& p_MP,
                                 double density_kg_m3) {
  OffCentrePart out;
  out.part.kind = ConvexPart::Kind::kCylinder;
  out.part.radius_m = radius_m;
  out.part.half_height_m = length_m / 2.0;
  out.part.X_OP = Eigen::Translation3d(p_MP) *
                  Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitY());
  out.mass = WithDensity(
      Transformed(CylinderMassProperties(radius_m, out.part.half_height_m), out.part.X_OP),
      density_kg_m3);
  return out;
}

TriangleMesh OffCentrePartMesh(const ConvexPart& part) {
  if (part.kind == ConvexPart::Kind::kCylinder) {
    return MakeCylinderMesh(part.radius_m, part.half_height_m);
  }
  return MakeBoxMesh(part.half_extents_m);
}

// The object of `parts` (posed in M): O at their centre of mass, each part re-posed in O, the
// visual their meshes, p_MOcm and the inertia from the mass-weighted combination.
ObjectModel AssembleOffCentre(const std::string& id, const std::vector<OffCentrePart>& parts,
                              double friction) {
  BodyMass total = parts.front().mass;
  for (std::size_t i = 1; i < parts.size(); ++i) total = CombineBodyMasses(total, parts[i].mass);
  ObjectModel model;
  model.id = id;
  model.material = "procedural";
  model.friction = friction;
  model.mass_kg = total.mass_kg;
  model.p_MOcm = total.p_Mcm;
  model.I_O = 0.5 * (total.I_cm + total.I_cm.transpose());  // exactly symmetric for World
  model.visual.rgb << 0.55, 0.6, 0.7;
  model.visual.vertices_O.resize(3, 0);
  model.visual.triangles.resize(3, 0);
  const Eigen::Translation3d X_OM(-total.p_Mcm);
  for (const OffCentrePart& p : parts) {
    ConvexPart part = p.part;
    part.X_OP = X_OM * p.part.X_OP;
    AppendMesh(OffCentrePartMesh(part), part.X_OP, &model.visual);
    model.parts.push_back(part);
  }
  return model;
}

double DrawIn(Rng& rng, const UniformRange& range) { return rng.Uniform(range.min, range.max); }

// The factor that brings `mass_kg` into [min_kg, max_kg].
double MassScale(double mass_kg, double min_kg, double max_kg) {
  return std::clamp(mass_kg, min_kg, max_kg) / mass_kg;
}

}  // namespace

ObjectModel MakeHammerObject(const std::string& id, const HammerShape& s, double friction) {
  RequireOffCentrePositive(s.handle_length_m, "MakeHammerObject", "handle_length_m");
  RequireOffCentrePositive(s.handle_diameter_m, "MakeHammerObject", "handle_diameter_m");
  for (int i = 0; i < 3; ++i) {
    RequireOffCentrePositive(s.head_size_m[i], "MakeHammerObject", "head_size_m");
  }
  RequireOffCentrePositive(s.handle_density_kg_m3, "MakeHammerObject", "handle_density_kg_m3");
  RequireOffCentrePositive(s.head_density_kg_m3, "MakeHammerObject", "head_density_kg_m3");
  // In M: x from -length/2 (the handle's free end) to +length/2 (the head's face), y centred,
  // z from -height/2 (the table) up.
  const double length = s.handle_length_m + s.head_size_m.x();
  const double height = std::max(s.handle_diameter_m, s.head_size_m.z());
  const Eigen::Vector3d p_MHandle(-length / 2.0 + s.handle_length_m / 2.0, 0.0,
                                  -height / 2.0 + s.handle_diameter_m / 2.0);
  const Eigen::Vector3d p_MHead(length / 2.0 - s.head_size_m.x() / 2.0, 0.0,
                                -height / 2.0 + s.head_size_m.z() / 2.0);
  return AssembleOffCentre(id,
                           {CylinderAlongXPart(s.handle_diameter_m / 2.0, s.handle_length_m,
                                               p_MHandle, s.handle_density_kg_m3),
                            BoxPart(s.head_size_m, p_MHead, s.head_density_kg_m3)},
                           friction);
}

ObjectModel MakeWeightedBarObject(const std::string& id, const WeightedBarShape& s,
                                  double friction) {
  RequireOffCentrePositive(s.length_m, "MakeWeightedBarObject", "length_m");
  RequireOffCentrePositive(s.width_m, "MakeWeightedBarObject", "width_m");
  RequireOffCentrePositive(s.height_m, "MakeWeightedBarObject", "height_m");
  RequireOffCentrePositive(s.light_density_kg_m3, "MakeWeightedBarObject", "light_density_kg_m3");
  RequireOffCentrePositive(s.dense_density_kg_m3, "MakeWeightedBarObject", "dense_density_kg_m3");
  if (!(s.dense_fraction > 0.0 && s.dense_fraction < 1.0)) {
    throw std::invalid_argument("MakeWeightedBarObject: dense_fraction = " +
                                std::to_string(s.dense_fraction) + " must be in (0, 1)");
  }
  if (s.round && s.height_m != s.width_m) {
    throw std::invalid_argument("MakeWeightedBarObject: a round bar's height_m (" +
                                std::to_string(s.height_m) + ") must equal its width_m (" +
                                std::to_string(s.width_m) + ")");
  }
  // In M: the light section from x = -length/2, the dense one to +length/2; the join at x_j.
  const double dense_length = s.dense_fraction * s.length_m;
  const double light_length = s.length_m - dense_length;
  const double x_join = -s.length_m / 2.0 + light_length;
  const Eigen::Vector3d p_MLight(x_join - light_length / 2.0, 0.0, 0.0);
  const Eigen::Vector3d p_MDense(x_join + dense_length / 2.0, 0.0, 0.0);
  std::vector<OffCentrePart> parts;
  if (s.round) {
    const double r = s.width_m / 2.0;
    parts = {CylinderAlongXPart(r, light_length, p_MLight, s.light_density_kg_m3),
             CylinderAlongXPart(r, dense_length, p_MDense, s.dense_density_kg_m3)};
  } else {
    parts = {BoxPart({light_length, s.width_m, s.height_m}, p_MLight, s.light_density_kg_m3),
             BoxPart({dense_length, s.width_m, s.height_m}, p_MDense, s.dense_density_kg_m3)};
  }
  return AssembleOffCentre(id, parts, friction);
}

HammerShape DrawHammer(Rng& rng, const ProceduralParams& params) {
  const OffCentreRanges& r = params.off_centre;
  HammerShape s;
  s.handle_length_m = DrawIn(rng, r.handle_length_m);
  s.handle_diameter_m = rng.Uniform(params.min_size_m, r.handle_max_diameter_m);
  s.head_size_m.x() = DrawIn(rng, r.head_thickness_m);
  s.head_size_m.y() = DrawIn(rng, r.head_length_m);
  s.head_size_m.z() = s.handle_diameter_m;
  s.handle_density_kg_m3 = DrawIn(rng, r.handle_density_kg_m3);
  s.head_density_kg_m3 = DrawIn(rng, r.head_density_kg_m3);
  const double handle_volume =
      std::numbers::pi * s.handle_diameter_m * s.handle_diameter_m / 4.0 * s.handle_length_m;
  const double mass =
      handle_volume * s.handle_density_kg_m3 + s.head_size_m.prod() * s.head_density_kg_m3;
  const double scale = MassScale(mass, r.min_mass_kg, params.max_mass_kg);
  s.handle_density_kg_m3 *= scale;
  s.head_density_kg_m3 *= scale;
  return s;
}

WeightedBarShape DrawWeightedBar(Rng& rng, const ProceduralParams& params, bool round) {
  const OffCentreRanges& r = params.off_centre;
  WeightedBarShape s;
  s.round = round;
  s.length_m = DrawIn(rng, r.bar_length_m);
  s.width_m = DrawIn(rng, r.bar_width_m);
  s.height_m = DrawIn(rng, r.bar_width_m);
  if (round) s.height_m = s.width_m;
  s.dense_fraction = DrawIn(rng, r.dense_fraction);
  s.light_density_kg_m3 = DrawIn(rng, r.light_density_kg_m3);
  s.dense_density_kg_m3 =
      DrawIn(rng, round ? r.bottle_dense_density_kg_m3 : r.box_dense_density_kg_m3);
  const double area =
      round ? std::numbers::pi * s.width_m * s.width_m / 4.0 : s.width_m * s.height_m;
  const double mass =
      area * s.length_m *
      ((1.0 - s.dense_fraction) * s.light_density_kg_m3 + s.dense_fraction * s.dense_density_kg_m3);
  const double scale = MassScale(mass, r.min_mass_kg, params.max_mass_kg);
  s.light_density_kg_m3 *= scale;
  s.dense_density_kg_m3 *= scale;
  return s;
}

}  // namespace grasp::sim
