#include "grasp_sim/objects/object_library.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>

#include "grasp/common/error.h"
#include "grasp_sim/objects/convex_decomposition.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/mesh_loading.h"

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

// One convex part: a closed shell's hull, with the mass properties of the hull and of the
// shell's own mesh.
struct LoadedPart {
  HullMesh hull;
  MassProperties hull_props;
  double mesh_volume_m3 = 0.0;
};

// The part of the closed shell `mesh`; `source` names it in errors ("<file>" for a file of one
// shell, "<file>: shell k of n" for a file of several).
LoadedPart ShellPart(const HullMesh& mesh, const std::string& source) {
  LoadedPart part;
  part.mesh_volume_m3 = MeshMassProperties(mesh.vertices, mesh.triangles).volume_m3;
  if (!(part.mesh_volume_m3 > 0.0)) {
    throw InputError(source +
                     ": collision part is not a closed outward-oriented mesh "
                     "(signed volume " +
                     std::to_string(part.mesh_volume_m3) + " m^3)");
  }
  part.hull = ConvexHullMesh(mesh.vertices);
  if (part.hull.triangles.cols() == 0) {
    throw InputError(source + ": collision part spans no volume");
  }
  part.hull_props = MeshMassProperties(part.hull.vertices, part.hull.triangles);
  return part;
}

// The convex parts of a collision file: one per closed shell (LoadClosedShells), never the hull of
// several shells. A file of one shell is read exactly as before shells were split (one part, the
// hull of all its vertices); in a file of several, each shell must be closed and consistently
// oriented.
std::vector<LoadedPart> LoadParts(const fs::path& file) {
  const std::vector<HullMesh> shells = LoadClosedShells(file);
  if (shells.size() == 1) return {ShellPart(shells[0], file.string())};
  std::vector<LoadedPart> parts;
  for (std::size_t s = 0; s < shells.size(); ++s) {
    const std::string source = file.string() + ": shell " + std::to_string(s + 1) + " of " +
                               std::to_string(shells.size()) + " (" +
                               std::to_string(shells[s].triangles.cols()) + " triangles)";
    if (const int open = CountUnpairedEdges(shells[s]); open > 0) {
      throw InputError(source + ": not a closed, consistently oriented shell (" +
                       std::to_string(open) +
                       " edges without exactly one opposite twin): a file of several shells is "
                       "split into one convex part per closed shell");
    }
    parts.push_back(ShellPart(shells[s], source));
  }
  return parts;
}

// A part from a point set of a decomposition: its hull and the hull's mass properties.
LoadedPart HullPart(const Eigen::Matrix3Xd& points, const std::string& source) {
  LoadedPart part;
  part.hull = ConvexHullMesh(points);
  if (part.hull.triangles.cols() == 0) throw InputError(source + ": a convex part spans no volume");
  part.hull_props = MeshMassProperties(part.hull.vertices, part.hull.triangles);
  part.mesh_volume_m3 = part.hull_props.volume_m3;
  return part;
}

// The enclosed volume of a visual mesh: its signed volume when positive (a closed, outward mesh;
// small holes of scans change it little), else `fallback_m3` (the parts' volume).
double EnclosedVolume(const TriangleMesh& visual, double fallback_m3) {
  const double volume = MeshMassProperties(visual.vertices_O, visual.triangles).volume_m3;
  return volume > 0.0 ? volume : fallback_m3;
}

// Fills mass properties, parts and visual of `model` (id, friction, material set by the caller).
void AssembleModel(const std::vector<LoadedPart>& parts, const MassProperties& solid,
                   double mass_kg, TriangleMesh visual, ObjectModel* model) {
  model->mass_kg = mass_kg;
  model->p_MOcm = solid.p_Mcm;
  model->I_O = solid.InertiaForMass(mass_kg);
  for (const LoadedPart& part : parts) {
    ConvexPart convex;
    convex.kind = ConvexPart::Kind::kHull;
    convex.points_P = part.hull.vertices.colwise() - model->p_MOcm;
    model->parts.push_back(std::move(convex));
  }
  model->visual = std::move(visual);
  model->visual.vertices_O.colwise() -= model->p_MOcm;
}

std::string DoubleText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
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
  throw InputError(
      "cannot find the object assets (assets/objects/materials.yaml) above the "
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

void WriteNoteToStderr(const std::string& line) {
  const std::string text = "grasp: note: " + line + "\n";
  std::fputs(text.c_str(), stderr);
}

namespace {

// `value` to 3 significant digits, but whole numbers of 4 or more digits in full ("2000").
std::string ThreeDigits(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), std::abs(value) >= 1000.0 ? "%.0f" : "%.3g", value);
  return text;
}

}  // namespace

std::string MassCorrectionNote(std::string_view id, const MassCheck& check) {
  return "object '" + std::string(id) + "': manifest mass " +
         ThreeDigits(check.manifest_mass_kg * 1000.0) + " g over the collision parts' " +
         ThreeDigits(check.volume_m3 * 1e6) + " cm^3 is " +
         ThreeDigits(check.implied_density_kg_m3) + " kg/m^3, outside the plausible " +
         ThreeDigits(check.min_density_kg_m3) + "-" + ThreeDigits(check.max_density_kg_m3) +
         " kg/m^3 of material '" + check.material + "': its mass is " +
         ThreeDigits(check.mass_kg * 1000.0) + " g (volume x " +
         ThreeDigits(check.mass_kg / check.volume_m3) +
         " kg/m^3) instead (docs/objects.md, the mass rule)";
}

struct ObjectLibrary::Notes {
  std::mutex mutex;
  ObjectNoteSink sink = WriteNoteToStderr;
  std::set<std::string> noted;  // ids whose note was sent
};

void ObjectLibrary::SetNoteSink(ObjectNoteSink sink) {
  const std::lock_guard<std::mutex> lock(notes_->mutex);
  notes_->sink = std::move(sink);
}

void ObjectLibrary::NoteOnce(const std::string& id, const std::string& line) const {
  const std::lock_guard<std::mutex> lock(notes_->mutex);
  if (!notes_->noted.insert(id).second) return;
  if (notes_->sink) notes_->sink(line);
}

ObjectLibrary::ObjectLibrary(std::optional<fs::path> ycb_dir, const fs::path& assets_dir,
                             ProceduralParams procedural,
                             std::optional<DecompositionParams> decomposition)
    : materials_(MaterialTable::Load(assets_dir / "materials.yaml")),
      stand_ins_(StandInTable::Load(assets_dir / "stand_ins.tsv")),
      procedural_(procedural),
      decomposition_config_(assets_dir.parent_path() / "configs" / "decomposition.yaml"),
      notes_(std::make_shared<Notes>()) {
  config_files_ = {assets_dir / "materials.yaml", assets_dir / "stand_ins.tsv"};
  if (ycb_dir) manifest_ = YcbManifest::Load(*ycb_dir);
  if (!decomposition && fs::is_regular_file(decomposition_config_)) {
    decomposition = DecompositionParams::Load(decomposition_config_);
    config_files_.push_back(decomposition_config_);
  }
  if (manifest_) config_files_.push_back(manifest_->dir() / "manifest.tsv");
  if (decomposition) decomposition_ = std::make_shared<const DecompositionCache>(*decomposition);
}

std::vector<fs::path> ObjectLibrary::config_files() const { return config_files_; }

const DecompositionCache& ObjectLibrary::decomposition() const {
  if (decomposition_ == nullptr) {
    throw InputError(decomposition_config_.string() +
                     ": not found; it is needed to decompose meshes without convex parts");
  }
  return *decomposition_;
}

std::vector<Eigen::Matrix3Xd> ObjectLibrary::DecomposedParts(const fs::path& file,
                                                             const TriangleMesh& visual) const {
  ValidateMesh(visual.vertices_O, visual.triangles, file.string());
  return decomposition().Parts(file, visual.vertices_O, visual.triangles);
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
    ObjectLoadReport report;
    report.model = MakeProceduralObject(id, procedural_);
    const Material& material = materials_.ForObject(id);
    report.model.friction = material.friction;
    report.model.material = material.name;
    return report;
  }
  if (manifest_) return LoadYcb(manifest_->Find(id));
  if (const StandInSpec* spec = stand_ins_.FindOrNull(id)) {
    ObjectLoadReport report;
    report.model = MakeStandIn(*spec, materials_.ForObject(id));
    return report;
  }
  throw InputError("object '" + std::string(id) + "': no YCB directory is set (--ycb-dir or " +
                   kYcbDirEnvVar + ") and built-in stand-ins exist only for the " +
                   std::to_string(stand_ins_.specs().size()) + " test objects (" +
                   stand_ins_.specs().front().id + " ... " + stand_ins_.specs().back().id + ")");
}

ObjectLoadReport ObjectLibrary::LoadYcb(const YcbManifestEntry& entry) const {
  ObjectLoadReport report;
  TriangleMesh visual = LoadVisualMesh(entry.visual_file);
  std::vector<LoadedPart> parts;
  if (entry.collision_files.empty()) {  // no shipped parts: decompose the visual mesh
    ValidateMesh(visual.vertices_O, visual.triangles, entry.visual_file.string());
    CheckObjectExtent(visual.vertices_O, decomposition().params(), entry.visual_file.string());
    for (const Eigen::Matrix3Xd& points : DecomposedParts(entry.visual_file, visual)) {
      parts.push_back(HullPart(points, entry.visual_file.string()));
    }
    report.decomposed = true;
  }
  for (const fs::path& file : entry.collision_files) {
    for (LoadedPart& part : LoadParts(file)) parts.push_back(std::move(part));
  }
  MassProperties solid;
  for (const LoadedPart& part : parts) {
    solid = CombineMassProperties(solid, part.hull_props);
    report.mesh_volume_m3 += part.mesh_volume_m3;
  }
  const Material& material = materials_.ForObject(entry.id);
  double mass_kg = 0.0;
  if (entry.has_mass()) {
    const MassCheck check = CheckMass(entry.mass_kg, solid.volume_m3, material);
    mass_kg = check.mass_kg;
    report.mass_source = check.corrected ? "manifest corrected" : "manifest";
    report.mass_check = check;
    if (check.corrected) NoteOnce(entry.id, MassCorrectionNote(entry.id, check));
  } else {
    report.mass_volume_m3 = EnclosedVolume(visual, solid.volume_m3);
    mass_kg = report.mass_volume_m3 * material.density_kg_m3;
    report.mass_source = "volume x density";
  }
  ObjectModel& model = report.model;
  model.id = entry.id;
  model.friction = material.friction;
  model.material = material.name;
  AssembleModel(parts, solid, mass_kg, std::move(visual), &model);
  return report;
}

ObjectLoadReport ObjectLibrary::LoadMeshObject(const MeshObjectSpec& spec) const {
  const std::string source = spec.mesh_file.string();
  if (!(spec.scale > 0.0) || !std::isfinite(spec.scale)) {
    throw InputError(source + ": scale " + DoubleText(spec.scale) + " must be finite and > 0");
  }
  if (spec.mass_kg && spec.density_kg_m3) {
    throw InputError(source + ": give a mass or a density, not both");
  }
  if (spec.mass_kg && (!(*spec.mass_kg > 0.0) || !std::isfinite(*spec.mass_kg))) {
    throw InputError(source + ": mass " + DoubleText(*spec.mass_kg) + " kg must be finite and > 0");
  }
  if (spec.density_kg_m3 && (!(*spec.density_kg_m3 > 0.0) || !std::isfinite(*spec.density_kg_m3))) {
    throw InputError(source + ": density " + DoubleText(*spec.density_kg_m3) +
                     " kg/m^3 must be finite and > 0");
  }
  TriangleMesh visual = LoadVisualMesh(spec.mesh_file);
  ValidateMesh(visual.vertices_O, visual.triangles, source);
  CheckObjectExtent(spec.scale * visual.vertices_O, decomposition().params(), source);
  ObjectLoadReport report;
  report.decomposed = true;
  std::vector<LoadedPart> parts;
  MassProperties solid;
  for (const Eigen::Matrix3Xd& points : DecomposedParts(spec.mesh_file, visual)) {
    parts.push_back(HullPart(spec.scale * points, source));
    solid = CombineMassProperties(solid, parts.back().hull_props);
    report.mesh_volume_m3 += parts.back().mesh_volume_m3;
  }
  visual.vertices_O *= spec.scale;
  ObjectModel& model = report.model;
  model.id = spec.id.empty() ? "mesh_" + spec.mesh_file.stem().string() : spec.id;
  const Material& material = materials_.ForObject(model.id);
  model.friction = material.friction;
  model.material = material.name;
  double mass_kg = spec.mass_kg.value_or(0.0);
  report.mass_source = "given";
  if (!spec.mass_kg) {
    report.mass_volume_m3 = EnclosedVolume(visual, solid.volume_m3);
    mass_kg = report.mass_volume_m3 * spec.density_kg_m3.value_or(material.density_kg_m3);
    report.mass_source = "volume x density";
  }
  AssembleModel(parts, solid, mass_kg, std::move(visual), &model);
  return report;
}

}  // namespace grasp::sim
