#include "cli/mesh_object_flags.h"

namespace grasp::cli {

std::shared_ptr<MeshObjectFlags> AddMeshObjectFlags(CLI::App& cmd) {
  auto flags = std::make_shared<MeshObjectFlags>();
  CLI::Option* mesh = cmd.add_option(
      "--mesh", flags->mesh,
      "Grasp an object made from this mesh file (in no manifest): decomposed into convex parts, "
      "cached (assets/configs/decomposition.yaml)");
  CLI::Option* mass = cmd.add_option("--mass", flags->mass_kg, "Mass of the --mesh object [kg]");
  CLI::Option* density = cmd.add_option(
      "--density", flags->density_kg_m3,
      "Density of the --mesh object [kg/m^3] (mass = enclosed volume x density); default: the "
      "default material's (assets/objects/materials.yaml)");
  CLI::Option* scale = cmd.add_option("--scale", flags->scale,
                                      "Scale of the --mesh file's units to metres (0.001 for mm)")
                           ->capture_default_str();
  CLI::Option* id = cmd.add_option("--mesh-id", flags->id,
                                   "Object id of the --mesh object (default: mesh_<file stem>)");
  mass->excludes(density);
  for (CLI::Option* option : {mass, density, scale, id}) option->needs(mesh);
  return flags;
}

std::optional<sim::ObjectLoadReport> LoadMeshObjectFromFlags(const MeshObjectFlags& flags,
                                                             const sim::ObjectLibrary& library) {
  if (!flags.given()) return std::nullopt;
  return library.LoadMeshObject(
      {flags.mesh, flags.mass_kg, flags.density_kg_m3, flags.scale, flags.id});
}

}  // namespace grasp::cli
