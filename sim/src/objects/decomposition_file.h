#pragma once
// Private to the decomposition cache (decomposition_cache.h): the format of its cache files.
//
// Text, shortest round-trip decimals, so a cached load gives bit-identical parts:
//
//   grasp-convex-decomposition 1
//   parts <number of parts>
//   points <number of points of part 0>
//   <x> <y> <z>                       (one line per point)
//   points <number of points of part 1>
//   ...
//   end

#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace grasp::sim {

// The first line of every cache file; it is also part of the cache key
// (DecompositionParams::CanonicalText), so a new format never reads an old file.
inline constexpr const char* kDecompositionFileMagic = "grasp-convex-decomposition 1";

// Writes `parts` to `file` atomically (WriteFileAtomically), creating its folder if needed.
// Throws InputError naming the folder or file when it cannot be created or written.
void WriteDecompositionFile(const std::filesystem::path& file,
                            const std::vector<Eigen::Matrix3Xd>& parts);

// Reads a file written by WriteDecompositionFile. Throws InputError naming the file and line
// when it is missing or malformed (no magic line, a bad count or number, no 'end', no parts).
std::vector<Eigen::Matrix3Xd> ReadDecompositionFile(const std::filesystem::path& file);

}  // namespace grasp::sim
