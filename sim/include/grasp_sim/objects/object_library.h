#pragma once
/// @file
/// The objects of the testbed by id: YCB objects from a mirror directory, built-in stand-ins when
/// there is none, and procedural shapes ("proc_box_0003") in either case.
///
/// YCB objects: the visual mesh (textured.obj) and the convex parts (textured_coacd_*.stl) are read
/// in the scan frame M; a collision file of several closed shells gives one part per shell
/// (SplitShells, mesh_loading.h), never the hull of the whole file. The solid is the union of the
/// convex hulls of the parts (what the simulator collides with); its volume, centroid and
/// unit-density inertia are exact polyhedral integrals (mass_properties.h). The centroid becomes
/// p_MOcm and all geometry is shifted into O. The mass is the manifest's unless its implied density
/// (mass / volume) lies outside the plausible range of the object's material (materials.yaml); then
/// it is volume x the material's density, and the load report says so (docs/objects.md lists the
/// corrections). Inertia = mass / volume x the unit-density inertia. Friction and material name
/// come from materials.yaml.
///
/// Objects without convex parts (a manifest line with no collision_file, or a mesh given by path,
/// LoadMeshObject) are decomposed into parts (convex_decomposition.h, parameters in
/// assets/configs/decomposition.yaml), cached on disk by the mesh's content hash
/// (decomposition_cache.h). Without a
/// published mass, the mass is the visual mesh's enclosed volume x the material's density.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grasp_sim/objects/decomposition_cache.h"
#include "grasp_sim/objects/material_table.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/objects/procedural_objects.h"
#include "grasp_sim/objects/stand_ins.h"
#include "grasp_sim/objects/ycb_manifest.h"

namespace grasp::sim {

/// The outcome of checking a manifest mass against the object's volume and material.
struct MassCheck {
  double manifest_mass_kg = 0.0;       ///< as published [kg]
  double volume_m3 = 0.0;              ///< union of the convex hulls [m^3]
  double implied_density_kg_m3 = 0.0;  ///< manifest_mass_kg / volume_m3
  std::string material;                ///< material whose plausible range was used
  double min_density_kg_m3 = 0.0;      ///< that range
  double max_density_kg_m3 = 0.0;
  bool corrected = false;  ///< true if mass_kg != manifest_mass_kg
  double mass_kg = 0.0;    ///< the mass used [kg]
};

/// An object and what was found while loading it.
struct ObjectLoadReport {
  ObjectModel model;
  std::optional<MassCheck> mass_check;  ///< YCB objects with a published mass only
  double mesh_volume_m3 = 0.0;  ///< YCB: volume of the parts' own (dented) meshes, for comparison
  bool decomposed = false;      ///< true if the parts come from a convex decomposition
  /// How the mass was found: "manifest", "manifest corrected", "given", "volume x density".
  std::string mass_source;
  double mass_volume_m3 = 0.0;  ///< for "volume x density": the volume used [m^3]
};

/// Where a library's notes go: one complete line each, without the newline.
using ObjectNoteSink = std::function<void(const std::string& line)>;

/// The default note sink: writes "grasp: note: <line>\n" to stderr in one call.
void WriteNoteToStderr(const std::string& line);

/// The note that says that and why the manifest mass of `id` was replaced (`check.corrected`):
/// the manifest mass, the implied density, the material's plausible range and the mass used.
std::string MassCorrectionNote(std::string_view id, const MassCheck& check);

/// An object from a mesh file that is in no manifest (LoadMeshObject).
struct MeshObjectSpec {
  std::filesystem::path mesh_file;      ///< anything assimp reads (OBJ, STL, PLY, ...)
  std::optional<double> mass_kg;        ///< the mass [kg], if known
  std::optional<double> density_kg_m3;  ///< else a density [kg/m^3] x the mesh's volume
  double scale = 1.0;                   ///< file units -> metres (0.001 for millimetres)
  std::string id;                       ///< object id; empty: "mesh_<file stem>"
};

/// Where the object assets are: $GRASP_ASSETS_DIR/objects if GRASP_ASSETS_DIR is set, else the
/// first `assets/objects` holding materials.yaml found walking up from the working directory, then
/// from the running program's folder.
/// @throws InputError when none is found.
std::filesystem::path DefaultObjectAssetsDir();

/// Loads objects by id. Immutable after construction; Load may be called from several threads.
class ObjectLibrary {
 public:
  /// @param ycb_dir  the YCB mirror (see ResolveYcbDir), or nullopt for stand-ins
  /// @param assets_dir  folder with materials.yaml and stand_ins.tsv
  /// @param procedural  ranges of procedural shapes
  /// @param decomposition  parameters of the convex decomposition; nullopt: read
  ///   `assets_dir/../configs/decomposition.yaml` if it exists (else decomposing throws)
  /// @throws InputError for a bad YCB directory (YcbManifest::Load) or a bad asset file.
  explicit ObjectLibrary(std::optional<std::filesystem::path> ycb_dir,
                         const std::filesystem::path& assets_dir = DefaultObjectAssetsDir(),
                         ProceduralParams procedural = {},
                         std::optional<DecompositionParams> decomposition = std::nullopt);

  /// The object `id`: a YCB id, a stand-in id (without a mirror) or a procedural id.
  /// @throws InputError for an unknown id (naming it and the manifest), for a YCB id without a
  ///   mirror that has no stand-in (stand-ins exist only for the test set), or for a broken mesh.
  ObjectModel Load(std::string_view id) const { return LoadWithReport(id).model; }
  /// As Load, with the mass check of YCB objects.
  ///
  /// A YCB object whose manifest mass is corrected (CheckMass) makes the library send its
  /// MassCorrectionNote to the note sink (stderr unless SetNoteSink), once per object id for the
  /// life of the library and its copies, however many times and from however many threads it is
  /// loaded: every command that loads objects through a library prints it, with no code of its own.
  ObjectLoadReport LoadWithReport(std::string_view id) const;

  /// Sends the library's notes (and those of its copies) to `sink` instead of stderr. Call it
  /// before loading from several threads.
  void SetNoteSink(ObjectNoteSink sink);

  /// An object from a mesh file in no manifest: validated (triangles, finite vertices, size after
  /// scaling within decomposition.min/max_extent_m), decomposed into convex parts (cached), mass
  /// = spec.mass_kg, else volume x spec.density_kg_m3, else volume x the default material's
  /// density; COM and inertia from the parts. Friction from the id's material (materials.yaml).
  /// @throws InputError naming the file and the problem (missing file, no triangles, NaN vertex,
  ///   implausible size, non-positive mass/density/scale, both mass and density given).
  ObjectLoadReport LoadMeshObject(const MeshObjectSpec& spec) const;

  /// The decomposition cache (its counters tell how many meshes were decomposed).
  /// @throws InputError when there is no decomposition config.
  const DecompositionCache& decomposition() const;

  /// True when there is no YCB mirror and YCB ids load as primitive stand-ins.
  bool using_stand_ins() const { return !manifest_.has_value(); }
  /// The loadable non-procedural ids: the manifest's, or the stand-ins'.
  std::vector<std::string> ids() const;
  /// One line for logs and reports: the mirror's path, or a loud note that stand-ins are used.
  std::string SourceDescription() const;
  /// Every file the library read when it was made and whose content shapes an object: the
  /// materials, the stand-ins, the decomposition config (when there is one) and the YCB
  /// manifest (with a mirror), in that order. A run's config hash covers them.
  std::vector<std::filesystem::path> config_files() const;

  const MaterialTable& materials() const { return materials_; }
  const std::optional<YcbManifest>& manifest() const { return manifest_; }
  const StandInTable& stand_ins() const { return stand_ins_; }
  const ProceduralParams& procedural_params() const { return procedural_; }

 private:
  ObjectLoadReport LoadYcb(const YcbManifestEntry& entry) const;
  // The convex parts of a visual mesh without shipped parts (validated, decomposed, cached).
  std::vector<Eigen::Matrix3Xd> DecomposedParts(const std::filesystem::path& file,
                                                const TriangleMesh& visual) const;

  std::optional<YcbManifest> manifest_;
  MaterialTable materials_;
  StandInTable stand_ins_;
  ProceduralParams procedural_;
  std::shared_ptr<const DecompositionCache> decomposition_;  // null without a config
  std::filesystem::path decomposition_config_;               // for the error without one
  std::vector<std::filesystem::path> config_files_;          // config_files()
  struct Notes;                                              // the sink, the ids noted so far
  std::shared_ptr<Notes> notes_;                             // shared by copies
  // Sends `line` to the sink unless a note about `id` was sent already.
  void NoteOnce(const std::string& id, const std::string& line) const;
};

/// The mass check rule on its own: `manifest_mass_kg` over `volume_m3` against `material`.
MassCheck CheckMass(double manifest_mass_kg, double volume_m3, const Material& material);

}  // namespace grasp::sim
