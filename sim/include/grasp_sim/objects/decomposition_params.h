#pragma once
/// @file
/// The parameters of the convex decomposition (convex_decomposition.h) and their YAML reader
/// (assets/configs/decomposition.yaml documents every value), with the plausible-size check of
/// an object that the same file configures.

#include <filesystem>
#include <string>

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
  /// $HOME/.cache/grasp/decomposition (DefaultDecompositionCacheDir, decomposition_cache.h).
  std::filesystem::path cache_dir;

  /// Reads `file` (every field required except cache_dir; a relative cache_dir is relative to
  /// the file's folder).
  /// @throws InputError naming the file, field and value for a missing file, a missing field or
  ///   a value out of range.
  static DecompositionParams Load(const std::filesystem::path& file);
  /// Every parameter that changes the parts, as text, ending in the cache file format's tag
  /// (part of the cache key; not the extent range, not cache_dir).
  std::string CanonicalText() const;
  /// @throws InputError naming `source` and the field when a value is out of range.
  void Validate(const std::string& source) const;
};

/// Checks the longest bounding-box edge of `vertices` [m] against the params' extent range.
/// @throws InputError "<source>: ..." naming the extent, the range and the scale to try.
void CheckObjectExtent(const Eigen::Matrix3Xd& vertices, const DecompositionParams& params,
                       const std::string& source);

}  // namespace grasp::sim
