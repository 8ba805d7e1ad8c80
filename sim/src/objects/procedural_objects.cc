#include "grasp_sim/objects/procedural_objects.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/off_centre_shapes.h"
#include "grasp_sim/render/primitive_meshes.h"

namespace grasp::sim {
namespace {

void CheckParams(const ProceduralParams& p) {
  if (!(p.min_size_m > 0.0 && p.min_size_m <= p.max_grasp_width_m &&
        p.min_size_m <= p.max_length_m)) {
    throw std::invalid_argument(
        "ProceduralParams: need 0 < min_size_m <= max_grasp_width_m, "
        "max_length_m");
  }
  if (!(p.min_density_kg_m3 > 0.0 && p.min_density_kg_m3 <= p.max_density_kg_m3)) {
    throw std::invalid_argument(
        "ProceduralParams: need 0 < min_density_kg_m3 <= max_density_kg_m3");
  }
  if (!(p.max_mass_kg > 0.0)) {
    throw std::invalid_argument("ProceduralParams: max_mass_kg must be > 0");
  }
  if (!(p.friction > 0.0)) throw std::invalid_argument("ProceduralParams: friction must be > 0");
  const OffCentreRanges& o = p.off_centre;
  const auto check_range = [](const UniformRange& r, const char* name) {
    if (!(r.min > 0.0 && r.min <= r.max && std::isfinite(r.max))) {
      throw std::invalid_argument(std::string("ProceduralParams: off_centre.") + name +
                                  ": need 0 < min <= max");
    }
  };
  check_range(o.handle_length_m, "handle_length_m");
  check_range(o.head_thickness_m, "head_thickness_m");
  check_range(o.head_length_m, "head_length_m");
  check_range(o.handle_density_kg_m3, "handle_density_kg_m3");
  check_range(o.head_density_kg_m3, "head_density_kg_m3");
  check_range(o.bar_length_m, "bar_length_m");
  check_range(o.bar_width_m, "bar_width_m");
  check_range(o.dense_fraction, "dense_fraction");
  check_range(o.light_density_kg_m3, "light_density_kg_m3");
  check_range(o.bottle_dense_density_kg_m3, "bottle_dense_density_kg_m3");
  check_range(o.box_dense_density_kg_m3, "box_dense_density_kg_m3");
  if (!(o.handle_max_diameter_m >= p.min_size_m &&
        o.handle_max_diameter_m <= p.max_grasp_width_m)) {
    throw std::invalid_argument(
        "ProceduralParams: need min_size_m <= off_centre.handle_max_diameter_m <= "
        "max_grasp_width_m");
  }
  if (!(o.bar_width_m.max <= p.max_grasp_width_m)) {
    throw std::invalid_argument(
        "ProceduralParams: off_centre.bar_width_m.max must be <= max_grasp_width_m");
  }
  if (!(o.dense_fraction.max < 1.0)) {
    throw std::invalid_argument("ProceduralParams: off_centre.dense_fraction.max must be < 1");
  }
  if (!(o.min_mass_kg > 0.0 && o.min_mass_kg <= p.max_mass_kg)) {
    throw std::invalid_argument("ProceduralParams: need 0 < off_centre.min_mass_kg <= max_mass_kg");
  }
}

// Fills parts, visual and unit-density mass properties of `model` for the given sizes.
MassProperties BuildShape(ProceduralKind kind, const Eigen::Vector3d& size,
                          const ProceduralParams& params, ObjectModel* model) {
  ConvexPart part;
  MassProperties props;
  switch (kind) {
    case ProceduralKind::kBox:
      part.kind = ConvexPart::Kind::kBox;
      part.half_extents_m = size / 2.0;
      props = BoxMassProperties(part.half_extents_m);
      model->visual = MakeBoxMesh(part.half_extents_m);
      break;
    case ProceduralKind::kCylinder:
      part.kind = ConvexPart::Kind::kCylinder;
      part.radius_m = size.x() / 2.0;
      part.half_height_m = size.z() / 2.0;
      props = CylinderMassProperties(part.radius_m, part.half_height_m);
      model->visual = MakeCylinderMesh(part.radius_m, part.half_height_m);
      break;
    case ProceduralKind::kSphere:
      part.kind = ConvexPart::Kind::kSphere;
      part.radius_m = size.x() / 2.0;
      props = SphereMassProperties(part.radius_m);
      model->visual = MakeEllipsoidMesh(Eigen::Vector3d::Constant(part.radius_m));
      break;
    case ProceduralKind::kEllipsoid: {
      part.kind = ConvexPart::Kind::kHull;
      model->visual =
          MakeEllipsoidMesh(size / 2.0, params.ellipsoid_rings, params.ellipsoid_segments);
      part.points_P = model->visual.vertices_O;
      props = MeshMassProperties(model->visual.vertices_O, model->visual.triangles);
      break;
    }
    case ProceduralKind::kHammer:
    case ProceduralKind::kWeightedBottle:
    case ProceduralKind::kWeightedBox:
      GRASP_DEMAND(false, "BuildShape: the off-centre kinds are built by off_centre_shapes.h");
  }
  model->parts.push_back(part);
  return props;
}

// "box, cylinder, ..., weighted_box": every kind, for error messages.
std::string KnownKindsText() {
  std::string known;
  for (ProceduralKind k : kProceduralKinds) {
    if (!known.empty()) known += ", ";
    known += ProceduralKindName(k);
  }
  return known;
}

}  // namespace

std::string_view ProceduralKindName(ProceduralKind kind) {
  switch (kind) {
    case ProceduralKind::kBox: return "box";
    case ProceduralKind::kCylinder: return "cylinder";
    case ProceduralKind::kSphere: return "sphere";
    case ProceduralKind::kEllipsoid: return "ellipsoid";
    case ProceduralKind::kHammer: return "hammer";
    case ProceduralKind::kWeightedBottle: return "weighted_bottle";
    case ProceduralKind::kWeightedBox: return "weighted_box";
  }
  return "?";
}

ProceduralKind ParseProceduralKind(std::string_view name) {
  for (ProceduralKind k : kProceduralKinds) {
    if (ProceduralKindName(k) == name) return k;
  }
  throw InputError("unknown procedural shape kind '" + std::string(name) + "' (expected one of " +
                   KnownKindsText() + ")");
}

bool IsOffCentreKind(ProceduralKind kind) {
  return kind == ProceduralKind::kHammer || kind == ProceduralKind::kWeightedBottle ||
         kind == ProceduralKind::kWeightedBox;
}

std::string ProceduralId(ProceduralKind kind, int index) {
  char digits[16];
  std::snprintf(digits, sizeof(digits), "%04d", index);
  return "proc_" + std::string(ProceduralKindName(kind)) + "_" + digits;
}

bool IsProceduralId(std::string_view id) { return id.starts_with("proc_"); }

ObjectModel MakeProceduralObject(ProceduralKind kind, Rng& rng, const ProceduralParams& params,
                                 int index) {
  CheckParams(params);
  const std::string id = ProceduralId(kind, index);
  switch (kind) {
    case ProceduralKind::kHammer:
      return MakeHammerObject(id, DrawHammer(rng, params), params.friction);
    case ProceduralKind::kWeightedBottle:
      return MakeWeightedBarObject(id, DrawWeightedBar(rng, params, /*round=*/true),
                                   params.friction);
    case ProceduralKind::kWeightedBox:
      return MakeWeightedBarObject(id, DrawWeightedBar(rng, params, /*round=*/false),
                                   params.friction);
    default: break;  // the centred shapes below
  }
  // Fixed draw order: three sizes, then the density (unused sizes are still drawn).
  Eigen::Vector3d size;
  size.x() = rng.Uniform(params.min_size_m, params.max_grasp_width_m);
  size.y() = rng.Uniform(params.min_size_m, params.max_grasp_width_m);
  size.z() = rng.Uniform(params.min_size_m, params.max_length_m);
  const double density = rng.Uniform(params.min_density_kg_m3, params.max_density_kg_m3);
  if (kind == ProceduralKind::kSphere) size.y() = size.z() = size.x();
  if (kind == ProceduralKind::kCylinder) size.y() = size.x();
  ObjectModel model;
  model.id = id;
  model.material = "procedural";
  model.friction = params.friction;
  model.visual.rgb << 0.55, 0.6, 0.7;
  const MassProperties props = BuildShape(kind, size, params, &model);
  model.mass_kg = std::min(density * props.volume_m3, params.max_mass_kg);
  model.I_O = props.InertiaForMass(model.mass_kg);
  return model;
}

ObjectModel MakeProceduralObject(std::string_view id, const ProceduralParams& params) {
  const auto fail = [&]() -> InputError {
    return InputError("bad procedural object id '" + std::string(id) +
                      "' (expected proc_<kind>_<number>, e.g. proc_box_0003, with kind one of " +
                      KnownKindsText() + ")");
  };
  if (!IsProceduralId(id)) throw fail();
  const std::string_view rest = id.substr(5);
  const std::size_t underscore = rest.rfind('_');
  if (underscore == std::string_view::npos) throw fail();
  int index = -1;
  const std::string_view number = rest.substr(underscore + 1);
  const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), index);
  if (number.empty() || ec != std::errc() || ptr != number.data() + number.size() || index < 0) {
    throw fail();
  }
  ProceduralKind kind;
  try {
    kind = ParseProceduralKind(rest.substr(0, underscore));
  } catch (const InputError&) {
    throw fail();
  }
  if (ProceduralId(kind, index) != id) throw fail();  // e.g. "proc_box_3" is not canonical
  Rng rng(DeriveSeed(params.seed, id, 0));
  return MakeProceduralObject(kind, rng, params, index);
}

}  // namespace grasp::sim
