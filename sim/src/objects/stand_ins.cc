#include "grasp_sim/objects/stand_ins.h"

#include <set>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/render/primitive_meshes.h"
#include "objects/tsv_table.h"

namespace grasp::sim {
namespace {

constexpr const char* kColumns[] = {"id",       "kind",     "axis",    "size_x_m",
                                    "size_y_m", "size_z_m", "mass_kg", "why"};

ConvexPart::Kind ParseKind(const TsvRow& row) {
  const std::string& kind = row.Text("kind");
  if (kind == "box") return ConvexPart::Kind::kBox;
  if (kind == "cylinder") return ConvexPart::Kind::kCylinder;
  if (kind == "sphere") return ConvexPart::Kind::kSphere;
  row.Fail("kind", kind, "expected box, cylinder or sphere");
}

int ParseAxis(const TsvRow& row) {
  const std::string& axis = row.Text("axis");
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z" || axis == "-") return 2;
  row.Fail("axis", axis, "expected x, y, z (or - for no axis)");
}

// The rotation taking the part's z axis onto mesh axis `axis`.
Eigen::Matrix3d AxisRotation(int axis) {
  if (axis == 0)
    return Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (axis == 1)
    return Eigen::AngleAxisd(-EIGEN_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

}  // namespace

StandInTable StandInTable::Load(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": stand-in table not found");
  }
  const TsvTable table = ReadTsv(file, kColumns);
  StandInTable out;
  std::set<std::string> seen;
  for (const TsvRow& row : table.rows) {
    StandInSpec spec;
    spec.id = row.Text("id");
    if (spec.id.empty()) row.Fail("id", spec.id, "empty id");
    if (!seen.insert(spec.id).second) row.Fail("id", spec.id, "id listed twice");
    spec.kind = ParseKind(row);
    spec.axis = ParseAxis(row);
    spec.size_m << row.PositiveNumber("size_x_m"), row.PositiveNumber("size_y_m"),
        row.PositiveNumber("size_z_m");
    spec.mass_kg = row.PositiveNumber("mass_kg");
    out.specs_.push_back(spec);
  }
  return out;
}

std::vector<std::string> StandInTable::ids() const {
  std::vector<std::string> out;
  for (const StandInSpec& s : specs_) out.push_back(s.id);
  return out;
}

const StandInSpec* StandInTable::FindOrNull(std::string_view id) const {
  for (const StandInSpec& s : specs_) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

ObjectModel MakeStandIn(const StandInSpec& spec, const Material& material) {
  ObjectModel model;
  model.id = spec.id;
  model.is_stand_in = true;
  model.mass_kg = spec.mass_kg;
  model.friction = material.friction;
  model.material = material.name;
  ConvexPart part;
  part.kind = spec.kind;
  MassProperties props;
  if (spec.kind == ConvexPart::Kind::kBox) {
    part.half_extents_m = spec.size_m / 2.0;
    props = BoxMassProperties(part.half_extents_m);
    model.visual = MakeBoxMesh(part.half_extents_m);
  } else if (spec.kind == ConvexPart::Kind::kSphere) {
    part.radius_m = spec.size_m.mean() / 2.0;
    props = SphereMassProperties(part.radius_m);
    model.visual = MakeEllipsoidMesh(Eigen::Vector3d::Constant(part.radius_m));
  } else {
    const int a = spec.axis;
    part.half_height_m = spec.size_m[a] / 2.0;
    part.radius_m = (spec.size_m.sum() - spec.size_m[a]) / 4.0;
    const Eigen::Matrix3d R_OP = AxisRotation(a);
    part.X_OP.linear() = R_OP;
    props = CylinderMassProperties(part.radius_m, part.half_height_m);
    props.I_cm_unit = R_OP * props.I_cm_unit * R_OP.transpose();
    model.visual = MakeCylinderMesh(part.radius_m, part.half_height_m);
    model.visual.vertices_O = R_OP * model.visual.vertices_O;
  }
  model.I_O = props.InertiaForMass(spec.mass_kg);
  model.parts.push_back(part);
  return model;
}

}  // namespace grasp::sim
