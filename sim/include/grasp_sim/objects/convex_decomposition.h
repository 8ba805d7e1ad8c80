#pragma once
/// @file
/// Convex decomposition of a triangle mesh into convex collision parts (Bullet's HACD, from
/// libbullet-extras: Mamou and Ghorbel's hierarchical approximate convex decomposition). The
/// parameters are in decomposition_params.h, the cache that decomposes each mesh once in
/// decomposition_cache.h.
///
/// The pipeline (docs/objects.md, "Objects from any mesh"):
///  1. Vertex clustering: the mesh is snapped onto a grid of `grid_cells` cells along its longest
///     bounding-box edge (each cell's vertices merged into their mean; collapsed and repeated
///     triangles dropped). This welds the uv seams of scanned meshes (which split them into
///     islands) and brings a 16k-triangle scan to 1-3k triangles, which HACD handles in seconds.
///  2. HACD clusters the simplified triangles, merging while the cluster's concavity stays below
///     `max_concavity` x the longest edge, down to at least `min_parts` clusters. If that leaves
///     more than `max_parts`, it is rerun to merge down to exactly `max_parts`.
///  3. Each part is the convex hull of the *original* vertices whose grid cell is touched by the
///     cluster's triangles, so the union of the parts covers every vertex of the mesh (neighbouring
///     parts overlap by up to one cell). A hull with more than `max_part_vertices` vertices is
///     thinned to that many: the six axis extremes (so the bounding box is kept), then
///     farthest-point sampling over its vertices. Parts whose hull has no volume are dropped.
///  4. If HACD fails, the clustered mesh has fewer than 4 triangles or no part is left, the one
///     part is the hull of all the vertices, thinned the same way.
///
/// Everything is deterministic: the same file and parameters give the same parts, bit for bit.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp_sim/objects/decomposition_params.h"

namespace grasp::sim {

/// Checks a mesh before it is used for an object: at least one triangle, every vertex finite,
/// every triangle index in range.
/// @throws InputError "<source>: ..." naming the first non-finite vertex, or the number of
///   vertices when a triangle index is out of range.
void ValidateMesh(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                  const std::string& source);

/// The convex parts of a mesh (vertices one per column, in any frame and unit): each part is the
/// point set of one convex hull (its hull vertices), in the mesh's frame. At least one part.
/// @throws InputError "<source>: ..." for a mesh that fails ValidateMesh or spans no volume.
std::vector<Eigen::Matrix3Xd> DecomposeConvex(const Eigen::Matrix3Xd& vertices,
                                              const Eigen::Matrix3Xi& triangles,
                                              const DecompositionParams& params,
                                              const std::string& source);

}  // namespace grasp::sim
