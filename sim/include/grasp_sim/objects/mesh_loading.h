#pragma once
/// @file
/// Reading meshes from files through assimp (the only place in the project that includes it).
/// Nothing is moved or scaled: the geometry stays in the file's frame (for YCB, the scan frame M)
/// and units (metres for YCB).

#include <filesystem>
#include <vector>

#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// The visual mesh of an object file (OBJ or anything assimp reads): all meshes of the file merged,
/// triangulated, identical vertices joined; texture coordinates when every merged mesh has them;
/// the diffuse texture of the first material that names one, as an absolute path (resolved
/// relative to the file's folder, surrounding whitespace trimmed), otherwise the diffuse colour.
/// Vertices are in the file's frame (the field name `vertices_O` notwithstanding: the caller
/// shifts them into O).
/// The texture's header is read (CheckTexture, render/texture_io.h): it must be a PNG or a JPEG.
/// @throws InputError naming the file when it is missing, unreadable, has no triangles, or names a
///   texture file that does not exist or whose header is not a readable PNG or JPEG header.
TriangleMesh LoadVisualMesh(const std::filesystem::path& file);

/// A closed triangle mesh from a file (e.g. one binary STL convex part), identical vertices joined.
/// @throws InputError naming the file when it is missing, unreadable or has no triangles.
HullMesh LoadClosedMesh(const std::filesystem::path& file);

/// The shells of a mesh: its connected components, two triangles being connected when they share
/// a vertex. Vertices at exactly the same position are welded first (an STL repeats every vertex
/// for each triangle; assimp joins them only when their normals agree too). A mesh of one shell is
/// returned unchanged, vertex for vertex; with several, each shell has only its own (welded)
/// vertices, and the shells come in the order of their first triangle in `mesh`.
std::vector<HullMesh> SplitShells(const HullMesh& mesh);

/// How many directed edges of `mesh` lack their single opposite twin: 0 for a closed,
/// consistently oriented (2-manifold) mesh whose coincident vertices are welded, as the shells
/// of SplitShells are.
int CountUnpairedEdges(const HullMesh& mesh);

}  // namespace grasp::sim
