#pragma once
/// @file
/// How a `grasp reproduce` (or learn-prototypes / train) folder was made: <out>/run.json, written
/// when the command starts. `grasp replay` rebuilds the run's context from it (and checks that
/// the config hash is still the run's), and `grasp summarize` takes the run's stable threshold
/// from it, and the facts of the run it reports (BuildSummary). JSON: {"format": "grasp.run",
/// "version": 2, "assets_dir", "config_file", "quick", "ycb_dir" (null: none, so stand-ins),
/// "config_hash", "stable_threshold", "facts": {"objects_source", "stand_ins", "config_source",
/// "test_seeds", "prototypes", "training_objects"}}. Version 1 files (without "facts") still read.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/adaption/grasp_adapter.h"

namespace grasp::cli {

/// What the summary reports of how a run was made (summary.json "objects_source", "stand_ins"
/// and "config").
struct RunFacts {
  std::string objects_source;  ///< the object library's description (YCB mirror or stand-ins)
  bool stand_ins = false;      ///< the test objects are built-in stand-ins, not YCB scans
  std::string config_source;   ///< the reproduce config's file (and "(quick)")
  int test_seeds = 0;          ///< seeds per test object
  int num_prototypes = 0;      ///< prototypes of the dictionary
  int num_training_objects = 0;
};

/// The settings of one run.
struct RunSettings {
  std::filesystem::path assets_dir;              ///< the assets folder it read
  std::filesystem::path config_file;             ///< its reproduce config
  bool quick = false;                            ///< --quick
  std::optional<std::filesystem::path> ycb_dir;  ///< the YCB mirror, or none (stand-ins)
  std::string config_hash;                       ///< of every file that shapes the results
  double stable_threshold = GraspAdapterSettings{}.stable_threshold;  ///< adaption.stable_threshold
  std::optional<RunFacts> facts;  ///< absent in a version 1 file (optional in version 2)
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

/// <out>/snapshots/<key, '#' replaced by '_'>: the folder of a test trial's snapshot sheet
/// (e.g. results/reproduce/snapshots/035_power_drill_003).
std::filesystem::path SnapshotDir(const std::filesystem::path& out_dir, const std::string& key);

/// Reads <out>/run.json. @throws InputError naming the file when it is missing or malformed.
RunSettings ReadRunSettings(const std::filesystem::path& out_dir);

}  // namespace grasp::cli
