#pragma once
/// @file
/// The command-line flags of a batch (--jobs, --shard, --progress), shared by the subcommands
/// that run stages.

#include <CLI/CLI.hpp>

#include "batch/batch_runner.h"

namespace grasp::cli {

/// Adds --jobs, --shard and --progress to a subcommand, writing into `options` (which must
/// outlive the parse).
void AddBatchOptions(CLI::App& command, BatchOptions& options);

}  // namespace grasp::cli
