#include "grasp_sim/objects/decomposition_cache.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/objects/convex_decomposition.h"
#include "objects/decomposition_file.h"

namespace grasp::sim {

namespace fs = std::filesystem;

fs::path DefaultDecompositionCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return fs::path(xdg) / "grasp" / "decomposition";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return fs::path(home) / ".cache" / "grasp" / "decomposition";
  }
  return fs::temp_directory_path() / "grasp" / "decomposition";
}

DecompositionCache::DecompositionCache(DecompositionParams params)
    : params_(std::move(params)),
      dir_(params_.cache_dir.empty() ? DefaultDecompositionCacheDir() : params_.cache_dir) {
  params_.Validate("decomposition parameters");
}

fs::path DecompositionCache::CacheFileFor(const fs::path& mesh_file,
                                          std::string_view reading) const {
  // The plain reading keeps the key it always had (no cache file of a mirror changes name).
  const std::string text = reading.empty()
                               ? params_.CanonicalText()
                               : params_.CanonicalText() + "reading=" + std::string(reading) + ";";
  const std::uint64_t hash = HashString(text, HashString(ReadWholeFile(mesh_file)));
  char name[32];
  std::snprintf(name, sizeof(name), "%016llx.parts", static_cast<unsigned long long>(hash));
  return dir_ / name;
}

std::vector<Eigen::Matrix3Xd> DecompositionCache::Parts(const fs::path& mesh_file,
                                                        const Eigen::Matrix3Xd& vertices,
                                                        const Eigen::Matrix3Xi& triangles,
                                                        std::string_view reading) const {
  const fs::path cache_file = CacheFileFor(mesh_file, reading);
  std::error_code ec;
  if (fs::is_regular_file(cache_file, ec)) {
    try {
      std::vector<Eigen::Matrix3Xd> parts = ReadDecompositionFile(cache_file);
      ++cache_hits_;
      return parts;
    } catch (const InputError&) {
      // A corrupt cache file (e.g. from another version) is recomputed and replaced below.
    }
  }
  std::vector<Eigen::Matrix3Xd> parts =
      DecomposeConvex(vertices, triangles, params_, mesh_file.string());
  ++decompositions_;
  WriteDecompositionFile(cache_file, parts);
  return parts;
}

}  // namespace grasp::sim
