#pragma once
/// @file
/// Reading meshes from files through assimp (the only place in the project that includes it).
/// Nothing is moved or scaled: the geometry stays in the file's frame (for YCB, the scan frame M)
/// and units (metres for YCB).

#include <filesystem>

#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// The visual mesh of an object file (OBJ or anything assimp reads): all meshes of the file merged,
/// triangulated, identical vertices joined; texture coordinates when every merged mesh has them;
/// the diffuse texture of the first material that names one, as an absolute path (resolved
/// relative to the file's folder, surrounding whitespace trimmed), otherwise the diffuse colour.
/// Vertices are in the file's frame (the field name `vertices_O` notwithstanding: the caller
/// shifts them into O).
/// @throws InputError naming the file when it is missing, unreadable, has no triangles, or names a
///   texture file that does not exist.
TriangleMesh LoadVisualMesh(const std::filesystem::path& file);

/// A closed triangle mesh from a file (e.g. one binary STL convex part), identical vertices joined.
/// @throws InputError naming the file when it is missing, unreadable or has no triangles.
HullMesh LoadClosedMesh(const std::filesystem::path& file);

/// A mesh as a URDF's <mesh> means it (a hand link's collision mesh): every mesh of the file placed
/// by the transforms of the file's nodes, so that a COLLADA <unit> (which assimp puts on the root
/// node) is honoured; a COLLADA <up_axis> is not applied (the link's axes are the file's).
/// @throws InputError naming the file when it is missing, unreadable or has no triangles.
HullMesh LoadPlacedMesh(const std::filesystem::path& file);

}  // namespace grasp::sim
