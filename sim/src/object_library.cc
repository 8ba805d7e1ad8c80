#include "grasp_sim/object_library.h"

#include <cstdlib>
#include <system_error>

#include "grasp/common/error.h"
#include "grasp_sim/mass_properties.h"
#include "grasp_sim/mesh_loading.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

// The first `start/../..../assets/objects` that holds materials.yaml, walking up from `start`.
std::optional<fs::path> FindAssetsUpwards(fs::path start) {
  std::error_code ec;
  start = fs::absolute(start, ec);
  if (ec) return std::nullopt;
  for (fs::path dir = start; !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "assets" / "objects";
    if (fs::is_regular_file(candidate / "materials.yaml", ec)) return candidate;
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

// One convex part read from `file`: its hull, with the mass properties of the hull and of the
// file's own mesh.
struct LoadedPart {
  HullMesh hull;
  MassProperties hull_props;
  double mesh_volume_m3 = 0.0;
};

LoadedPart LoadPart(const fs::path& file) {
  const HullMesh mesh = LoadClosedMesh(file);
  LoadedPart part;
  part.mesh_volume_m3 = MeshMassProperties(mesh.vertices, mesh.triangles).volume_m3;
  if (!(part.mesh_volume_m3 > 0.0)) {
    throw InputError(file.string() + ": collision part is not a closed outward-oriented mesh "
                     "(signed volume " + std::to_string(part.mesh_volume_m3) + " m^3)");
  }
  part.hull = ConvexHullMesh(mesh.vertices);
  if (part.hull.triangles.cols() == 0) {
    throw InputError(file.string() + ": collision part spans no volume");
  }
  part.hull_props = MeshMassProperties(part.hull.vertices, part.hull.triangles);
  return part;
}

}  // namespace

fs::path DefaultObjectAssetsDir() {
  if (const char* env = std::getenv("GRASP_ASSETS_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env) / "objects";
  }
  if (auto found = FindAssetsUpwards(fs::current_path())) return *found;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    if (auto found = FindAssetsUpwards(exe.parent_path())) return *found;
  }
  throw InputError("cannot find the object assets (assets/objects/materials.yaml) above the "
                   "working directory or the program; set GRASP_ASSETS_DIR to the assets folder");
}

MassCheck CheckMass(double manifest_mass_kg, double volume_m3, const Material& material) {
  MassCheck check;
  check.manifest_mass_kg = manifest_mass_kg;
  check.volume_m3 = volume_m3;
  check.implied_density_kg_m3 = manifest_mass_kg / volume_m3;
  check.material = material.name;
  check.min_density_kg_m3 = material.min_density_kg_m3;
  check.max_density_kg_m3 = material.max_density_kg_m3;
  check.corrected = check.implied_density_kg_m3 < material.min_density_kg_m3 ||
                    check.implied_density_kg_m3 > material.max_density_kg_m3;
  check.mass_kg = check.corrected ? volume_m3 * material.density_kg_m3 : manifest_mass_kg;
  return check;
}

ObjectLibrary::ObjectLibrary(std::optional<fs::path> ycb_dir, const fs::path& assets_dir,
                             ProceduralParams procedural)
    : materials_(MaterialTable::Load(assets_dir / "materials.yaml")),
      stand_ins_(StandInTable::Load(assets_dir / "stand_ins.tsv")),
      procedural_(procedural) {
  if (ycb_dir) manifest_ = YcbManifest::Load(*ycb_dir);
}

std::vector<std::string> ObjectLibrary::ids() const {
  return manifest_ ? manifest_->ids() : stand_ins_.ids();
}

std::string ObjectLibrary::SourceDescription() const {
  if (manifest_) return "YCB objects from " + manifest_->dir().string();
  return "NO YCB DIRECTORY (--ycb-dir / GRASP_YCB_DIR unset): the " +
         std::to_string(stand_ins_.specs().size()) +
         " test objects are built-in primitive STAND-INS with the YCB sizes and masses";
}

ObjectLoadReport ObjectLibrary::LoadWithReport(std::string_view id) const {
  if (IsProceduralId(id)) {
    ObjectLoadReport report{MakeProceduralObject(id, procedural_), std::nullopt, 0.0};
    const Material& material = materials_.ForObject(id);
    report.model.friction = material.friction;
    report.model.material = material.name;
    return report;
  }
  if (manifest_) return LoadYcb(manifest_->Find(id));
  if (const StandInSpec* spec = stand_ins_.FindOrNull(id)) {
    return {MakeStandIn(*spec, materials_.ForObject(id)), std::nullopt, 0.0};
  }
  throw InputError("object '" + std::string(id) + "': no YCB directory is set (--ycb-dir or " +
                   kYcbDirEnvVar + ") and built-in stand-ins exist only for the " +
                   std::to_string(stand_ins_.specs().size()) + " test objects (" +
                   stand_ins_.specs().front().id + " ... " + stand_ins_.specs().back().id + ")");
}

ObjectLoadReport ObjectLibrary::LoadYcb(const YcbManifestEntry& entry) const {
  ObjectLoadReport report;
  std::vector<LoadedPart> parts;
  MassProperties solid;
  for (const fs::path& file : entry.collision_files) {
    parts.push_back(LoadPart(file));
    solid = CombineMassProperties(solid, parts.back().hull_props);
    report.mesh_volume_m3 += parts.back().mesh_volume_m3;
  }
  const Material& material = materials_.ForObject(entry.id);
  const MassCheck check = CheckMass(entry.mass_kg, solid.volume_m3, material);
  ObjectModel& model = report.model;
  model.id = entry.id;
  model.mass_kg = check.mass_kg;
  model.p_MOcm = solid.p_Mcm;
  model.I_O = solid.InertiaForMass(check.mass_kg);
  model.friction = material.friction;
  model.material = material.name;
  for (const LoadedPart& part : parts) {
    ConvexPart convex;
    convex.kind = ConvexPart::Kind::kHull;
    convex.points_P = part.hull.vertices.colwise() - model.p_MOcm;
    model.parts.push_back(std::move(convex));
  }
  model.visual = LoadVisualMesh(entry.visual_file);
  model.visual.vertices_O.colwise() -= model.p_MOcm;
  report.mass_check = check;
  return report;
}

}  // namespace grasp::sim
