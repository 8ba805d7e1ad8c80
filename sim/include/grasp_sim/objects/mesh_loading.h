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

/// A mesh as a URDF's <mesh> means it (a hand link's collision mesh): every mesh of the file placed
/// by the transforms of the file's nodes, so that a COLLADA <unit> (which assimp puts on the root
/// node) is honoured; a COLLADA <up_axis> is not applied (the link's axes are the file's).
/// @throws InputError naming the file when it is missing, unreadable or has no triangles.
HullMesh LoadPlacedMesh(const std::filesystem::path& file);

/// The closed shells of a mesh: vertices at exactly the same position are welded (an STL repeats
/// every vertex for each triangle), then two triangles are in one shell when they are joined
/// through manifold edges (an edge of exactly two triangles that run along it in opposite
/// directions). Shells that only touch, at a vertex or along an edge of four triangles, stay
/// apart (two convex parts of one merged file may share a vertex: the current mirror's
/// 002_master_chef_can parts 2 and 3 do). A mesh of one shell is returned unchanged, vertex for
/// vertex; with several, each shell has only its own (welded) vertices, and the shells come in
/// the order of their first triangle in `mesh`.
std::vector<HullMesh> SplitShells(const HullMesh& mesh);

/// The shells of the mesh file `file` (SplitShells of the file read without assimp's
/// approximate vertex join, which could join shells): a file of one shell gives exactly
/// LoadClosedMesh(file).
/// @throws InputError as LoadClosedMesh.
std::vector<HullMesh> LoadClosedShells(const std::filesystem::path& file);

/// How many directed edges of `mesh` lack their single opposite twin: 0 for a closed,
/// consistently oriented (2-manifold) mesh whose coincident vertices are welded, as the shells
/// of SplitShells are.
int CountUnpairedEdges(const HullMesh& mesh);

}  // namespace grasp::sim
