#pragma once
/// @file
/// Convex decomposition of a triangle mesh into convex collision parts (Bullet's HACD, from
/// libbullet-extras: Mamou and Ghorbel's hierarchical approximate convex decomposition), with a
/// content-addressed cache so that each mesh is decomposed once.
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
///
/// Everything is deterministic: the same file and parameters give the same parts, bit for bit.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace grasp::sim {

/// Parameters of the decomposition (assets/configs/decomposition.yaml documents every value).
struct DecompositionParams {
  int grid_cells = 16;             ///< vertex-clustering cells along the longest edge [-], >= 4
  double max_concavity = 0.2;      ///< HACD concavity bound, fraction of the longest edge [-]
  int min_parts = 1;               ///< HACD merges down to at least this many parts [-]
  int max_parts = 16;              ///< at most this many parts (rerun with a forced count) [-]
  int max_hull_vertices = 64;      ///< vertices of HACD's internal hulls (its concavity test) [-]
  int max_part_vertices = 64;      ///< vertices of a final part at most (thinned, see below) [-]
  double compacity_weight = 0.1;   ///< HACD's alpha: weight of the perimeter^2/area term [-]
  double volume_weight = 0.0;      ///< HACD's beta: weight of the volume term [-]
  double connect_distance = 0.03;  ///< disconnected pieces closer than this fraction of the
                                   ///< longest edge are joined in HACD's graph [-]
  bool add_extra_distance_points = false;  ///< HACD: extra points in the concavity test
  bool add_face_points = false;            ///< HACD: face centres in the concavity test
  /// Plausible size of an object: a mesh (after its scale) whose longest bounding-box edge lies
  /// outside [min_extent_m, max_extent_m] is rejected (a mesh in millimetres read as metres is
  /// 1000x too big). Not part of the cache key.
  double min_extent_m = 0.005;
  double max_extent_m = 2.0;
  /// Where cached parts go; empty: $XDG_CACHE_HOME/grasp/decomposition, else
  /// $HOME/.cache/grasp/decomposition (DefaultDecompositionCacheDir).
  std::filesystem::path cache_dir;

  /// Reads `file` (every field required except cache_dir; a relative cache_dir is relative to
  /// the file's folder).
  /// @throws InputError naming the file, field and value for a missing file, a missing field or
  ///   a value out of range.
  static DecompositionParams Load(const std::filesystem::path& file);
  /// Every parameter that changes the parts, as text (part of the cache key; not cache_dir).
  std::string CanonicalText() const;
  /// @throws InputError naming `source` and the field when a value is out of range.
  void Validate(const std::string& source) const;
};

/// Checks the longest bounding-box edge of `vertices` [m] against the params' extent range.
/// @throws InputError "<source>: ..." naming the extent, the range and the scale to try.
void CheckObjectExtent(const Eigen::Matrix3Xd& vertices, const DecompositionParams& params,
                       const std::string& source);

/// The default cache folder (see DecompositionParams::cache_dir).
std::filesystem::path DefaultDecompositionCacheDir();

/// Checks a mesh before it is used for an object: at least one triangle, every vertex finite,
/// every triangle index in range.
/// @throws InputError "<source>: ..." naming the first bad vertex or triangle.
void ValidateMesh(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                  const std::string& source);

/// The convex parts of a mesh (vertices one per column, in any frame and unit): each part is the
/// point set of one convex hull (its hull vertices), in the mesh's frame. At least one part.
/// @throws InputError "<source>: ..." for a mesh that fails ValidateMesh or spans no volume.
std::vector<Eigen::Matrix3Xd> DecomposeConvex(const Eigen::Matrix3Xd& vertices,
                                              const Eigen::Matrix3Xi& triangles,
                                              const DecompositionParams& params,
                                              const std::string& source);

/// Decomposition with a cache on disk keyed by FNV-1a 64 of the mesh file's bytes and the
/// parameters' CanonicalText. Cache files are written atomically (temporary file + rename), so
/// concurrent loaders never read a half-written file; a corrupt cache file is ignored and
/// rewritten. Thread-safe.
class DecompositionCache {
 public:
  /// @throws InputError if the parameters are out of range.
  explicit DecompositionCache(DecompositionParams params);

  /// The parts of the mesh read from `mesh_file` (whose vertices and triangles the caller has
  /// loaded): from the cache if present, else decomposed and stored.
  /// @throws InputError for a bad mesh (DecomposeConvex) or an unreadable mesh file.
  std::vector<Eigen::Matrix3Xd> Parts(const std::filesystem::path& mesh_file,
                                      const Eigen::Matrix3Xd& vertices,
                                      const Eigen::Matrix3Xi& triangles) const;

  /// The cache file that holds (or will hold) the parts of `mesh_file`.
  /// @throws InputError if the file cannot be read.
  std::filesystem::path CacheFileFor(const std::filesystem::path& mesh_file) const;

  /// How many meshes this cache has decomposed (cache misses) since construction.
  int decompositions() const { return decompositions_.load(); }
  /// How many Parts calls were answered from the cache.
  int cache_hits() const { return cache_hits_.load(); }
  const DecompositionParams& params() const { return params_; }
  /// The folder the cache files are in.
  const std::filesystem::path& dir() const { return dir_; }

 private:
  DecompositionParams params_;
  std::filesystem::path dir_;
  mutable std::atomic<int> decompositions_{0};
  mutable std::atomic<int> cache_hits_{0};
};

/// Writes `parts` in the cache format (text, shortest round-trip decimals) to `file` atomically.
/// @throws InputError naming the file when it cannot be written.
void WriteDecompositionFile(const std::filesystem::path& file,
                            const std::vector<Eigen::Matrix3Xd>& parts);
/// Reads a file written by WriteDecompositionFile.
/// @throws InputError naming the file and line when it is missing or malformed.
std::vector<Eigen::Matrix3Xd> ReadDecompositionFile(const std::filesystem::path& file);

}  // namespace grasp::sim
