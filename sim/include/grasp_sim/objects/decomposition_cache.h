#pragma once
/// @file
/// The convex decomposition (convex_decomposition.h) with a content-addressed cache on disk, so
/// that each mesh is decomposed once.

#include <atomic>
#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "grasp_sim/objects/decomposition_params.h"

namespace grasp::sim {

/// The default cache folder (see DecompositionParams::cache_dir).
std::filesystem::path DefaultDecompositionCacheDir();

/// Decomposition with a cache on disk keyed by FNV-1a 64 of the mesh file's bytes and the
/// parameters' CanonicalText. Cache files are written atomically (WriteFileAtomically), so
/// concurrent loaders never read a half-written file; a corrupt cache file is ignored and
/// rewritten. Thread-safe.
class DecompositionCache {
 public:
  /// @throws InputError if the parameters are out of range.
  explicit DecompositionCache(DecompositionParams params);

  /// The parts of the mesh read from `mesh_file` (whose vertices and triangles the caller has
  /// loaded): from the cache if present, else decomposed and stored. `reading` names how the
  /// caller read the file when that is not the plain reading (a hand mesh placed by its nodes'
  /// transforms, LoadPlacedMesh), so that two readings of one file never share a cache entry.
  /// @throws InputError for a bad mesh (DecomposeConvex) or an unreadable mesh file.
  std::vector<Eigen::Matrix3Xd> Parts(const std::filesystem::path& mesh_file,
                                      const Eigen::Matrix3Xd& vertices,
                                      const Eigen::Matrix3Xi& triangles,
                                      std::string_view reading = {}) const;

  /// The cache file that holds (or will hold) the parts of `mesh_file` read as `reading`.
  /// @throws InputError if the file cannot be read.
  std::filesystem::path CacheFileFor(const std::filesystem::path& mesh_file,
                                     std::string_view reading = {}) const;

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

}  // namespace grasp::sim
