#pragma once
/// @file
/// The flags that make an object from any mesh file (`--mesh path --mass 0.3 --scale 0.001`), for
/// `grasp trial` and other subcommands. The object is loaded by ObjectLibrary::LoadMeshObject
/// (validated, decomposed into convex parts, cached; docs/objects.md).

#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "grasp_sim/objects/object_library.h"

namespace grasp::cli {

/// The values of the mesh-object flags after parsing.
struct MeshObjectFlags {
  std::string mesh;                     ///< --mesh: mesh file (OBJ, STL, PLY, ...); empty: unused
  std::optional<double> mass_kg;        ///< --mass [kg]
  std::optional<double> density_kg_m3;  ///< --density [kg/m^3] (instead of --mass)
  double scale = 1.0;                   ///< --scale: file units -> metres
  std::string id;                       ///< --mesh-id; empty: "mesh_<file stem>"

  /// True when --mesh was given.
  bool given() const { return !mesh.empty(); }
};

/// Adds --mesh, --mass, --density, --scale and --mesh-id to `cmd`. The returned flags are filled
/// when `cmd` parses (keep the pointer until the callback runs). --mass and --density exclude
/// each other; both need --mesh.
std::shared_ptr<MeshObjectFlags> AddMeshObjectFlags(CLI::App& cmd);

/// The object the flags describe, or nullopt without --mesh.
/// @throws InputError (exit status 2) for a bad mesh, a bad scale or mass (LoadMeshObject).
std::optional<sim::ObjectLoadReport> LoadMeshObjectFromFlags(const MeshObjectFlags& flags,
                                                             const sim::ObjectLibrary& library);

}  // namespace grasp::cli
