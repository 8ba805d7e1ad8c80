#pragma once
/// @file
/// What every stage's line (exploration, experience, test trials) begins with, and the words of
/// a grasp's lift outcome in the stage lines (sim::GraspStatus's ToString).

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp_sim/scene/grasp_executor.h"
#include "records/json_field.h"

namespace grasp::cli {

/// The first fields of every stage's line: key, object, seed_index, seed and status, and the
/// config hash the batch runner stamps on every line it logs.
struct LineHeader {
  std::string key;         ///< "<object>#<seed index>" (batch/batch_runner.h)
  std::string object;      ///< the object's id
  int seed_index = 0;      ///< which of the object's seeds
  std::uint64_t seed = 0;  ///< the trial's seed (StageSeed)
  /// "ok" for a trial that ran; a stage may write another word (the experience stage:
  /// "no_grasp_planned"). Readers skip lines that are not "ok".
  std::string status = "ok";
  std::optional<std::string> config_hash;  ///< stamped by the batch runner
};

/// Writes the header's fields into the object `line`.
void WriteLineHeader(const LineHeader& header, nlohmann::json& line);
/// Reads the header of `line` ("where" names the file); a line's key names it in later errors.
/// @throws InputError naming the file, the key and the field.
LineHeader ReadLineHeader(const JsonField& line);

/// The line keys a header writes (and "timing", which the batch runner adds to log lines).
inline constexpr const char* kLineHeaderKeys[] = {"key",    "object",      "seed_index", "seed",
                                                  "status", "config_hash", "timing"};

/// A lift outcome as the stage lines write it (sim::ToString).
sim::GraspStatus ReadGraspStatus(const JsonField& field);

}  // namespace grasp::cli
