#pragma once
/// @file
/// What the subcommands that run the reproduction's stages share (`grasp reproduce`, `grasp
/// sweep`, the single stages): their flags, the context they make from them, and the report
/// script they run at the end.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "batch/batch_runner.h"
#include "pipeline/pipeline_context.h"

namespace grasp::cli {

/// The flags of a command that runs stages.
struct PipelineOptions {
  bool quick = false;
  std::string config;   ///< empty: <assets>/configs/reproduce.yaml
  std::string ycb_dir;  ///< empty: GRASP_YCB_DIR, else stand-ins
  std::string out = "results/reproduce";
  BatchOptions batch;
  std::string command;  ///< the subcommand's name (AddPipelineOptions), for the folder lock
};

/// Adds --quick, --config, --ycb-dir, --out (its default shown) and the batch flags to `command`,
/// writing into `options` (which must outlive the parse).
void AddPipelineOptions(CLI::App* command, PipelineOptions& options);

/// The context of `options`: creates --out and locks it for this process (RunFolderLock, as a
/// writer of --shard's shard; a second writer is refused, InputError), writes its run.json (refused
/// when the folder holds another config hash's) and says on stderr what the run uses.
/// @throws InputError as MakePipelineContext and WriteRunSettings.
PipelineContext MakeCommandContext(const PipelineOptions& options);

/// Runs experiments/report/make_report.py with `arguments` (already quoted) on the first python3
/// that has matplotlib (GRASP_PYTHON, python3 on PATH, Debian's own). Without one, or without the
/// script, says so on stderr and returns false (the report is not drawn).
/// @throws std::runtime_error when the script fails.
bool RunReportScript(const std::string& arguments);

/// `text` in single quotes for a shell command line (a quote inside is closed, escaped, reopened).
std::string ShellQuote(const std::string& text);

}  // namespace grasp::cli
