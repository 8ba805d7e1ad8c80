#pragma once
/// @file
/// How a `grasp reproduce` (or learn-prototypes / train) folder was made: <out>/run.json, written
/// when the command starts. `grasp replay` rebuilds the run's context from it (and checks that
/// the config hash is still the run's), and `grasp summarize` takes the run's stable threshold
/// from it. JSON: {"format": "grasp.run", "version": 1, "assets_dir", "config_file", "quick",
/// "ycb_dir" (null: none, so stand-ins), "config_hash", "stable_threshold"}.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/adaption/grasp_adapter.h"

namespace grasp::cli {

/// The settings of one run.
struct RunSettings {
  std::filesystem::path assets_dir;              ///< the assets folder it read
  std::filesystem::path config_file;             ///< its reproduce config
  bool quick = false;                            ///< --quick
  std::optional<std::filesystem::path> ycb_dir;  ///< the YCB mirror, or none (stand-ins)
  std::string config_hash;                       ///< of every file that shapes the results
  double stable_threshold = GraspAdapterSettings{}.stable_threshold;  ///< adaption.stable_threshold
};

void to_json(nlohmann::json& j, const RunSettings& settings);
/// Throws InputError naming the field for a file this version does not write.
void from_json(const nlohmann::json& j, RunSettings& settings);

/// <out>/run.json.
std::filesystem::path RunSettingsPath(const std::filesystem::path& out_dir);

/// Writes `settings` into <out>/run.json (atomically). A folder that already holds the run.json
/// of another config hash is refused, as its logs would be.
/// @throws InputError naming the file and both hashes.
void WriteRunSettings(const std::filesystem::path& out_dir, const RunSettings& settings);

/// Reads <out>/run.json. @throws InputError naming the file when it is missing or malformed.
RunSettings ReadRunSettings(const std::filesystem::path& out_dir);

}  // namespace grasp::cli
