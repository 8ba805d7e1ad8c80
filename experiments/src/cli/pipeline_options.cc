#include "cli/pipeline_options.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include "batch/run_lock.h"
#include "cli/batch_flags.h"

namespace grasp::cli {
namespace fs = std::filesystem;
namespace {

// The first python3 that has matplotlib: GRASP_PYTHON, python3 on PATH, Debian's own.
std::optional<std::string> FindPython() {
  std::vector<std::string> candidates;
  if (const char* p = std::getenv("GRASP_PYTHON"); p != nullptr && *p != '\0')
    candidates.push_back(p);
  candidates.push_back("python3");
  candidates.push_back("/usr/bin/python3");
  for (const std::string& c : candidates) {
    const std::string probe = c + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return c;
  }
  return std::nullopt;
}

}  // namespace

void AddPipelineOptions(CLI::App* cmd, PipelineOptions& o) {
  o.command = cmd->get_name();
  cmd->add_flag("--quick", o.quick, "a small but real run (the config's quick: block)");
  cmd->add_option("--config", o.config, "reproduce config (default assets/configs/reproduce.yaml)");
  cmd->add_option("--ycb-dir", o.ycb_dir, "YCB mirror (default $GRASP_YCB_DIR, else stand-ins)");
  cmd->add_option("--out", o.out, "output folder (resumes what is already there)")
      ->capture_default_str();
  AddBatchOptions(*cmd, o.batch);
}

PipelineContext MakeCommandContext(const PipelineOptions& o) {
  const fs::path assets = FindAssetsDir();
  const fs::path config =
      o.config.empty() ? assets / "configs" / "reproduce.yaml" : fs::path(o.config);
  std::optional<fs::path> ycb;
  if (!o.ycb_dir.empty()) ycb = o.ycb_dir;
  fs::create_directories(o.out);
  // Before anything is written: a second writer of the folder stops here (docs/batch.md, "Locks").
  auto lock = std::make_shared<const RunFolderLock>(RunFolderLock::Acquire(
      o.out, "folder", o.batch.shard, CurrentCommandLine("grasp " + o.command)));
  PipelineContext ctx = MakePipelineContext(assets, config, o.quick, ycb, o.out, o.batch);
  ctx.folder_lock = std::move(lock);
  WriteRunSettings(ctx.out_dir, ctx.run);  // for grasp replay and grasp summarize
  std::fprintf(stderr, "grasp: objects: %s\n", ctx.library->SourceDescription().c_str());
  std::fprintf(stderr, "grasp: config %s (hash %s), %zu training objects, %zu test objects\n",
               ctx.config.source.c_str(), ctx.config_hash.c_str(), ctx.training_objects.size(),
               ctx.test_objects.size());
  return ctx;
}

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

bool RunReportScript(const std::string& arguments) {
  const fs::path script =
      FindAssetsDir().parent_path() / "experiments" / "report" / "make_report.py";
  const auto python = FindPython();
  if (!python || !fs::exists(script)) {
    std::fprintf(stderr, "grasp: no python3 with matplotlib (or no %s): report not drawn\n",
                 script.string().c_str());
    return false;
  }
  const std::string command = *python + " " + ShellQuote(script.string()) + " " + arguments;
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("the report script failed: " + command);
  }
  return true;
}

}  // namespace grasp::cli
