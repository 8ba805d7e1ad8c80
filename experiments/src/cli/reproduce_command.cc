// `grasp reproduce`: the paper's experiment end to end (pipeline/stages.h), then the summary and
// the report. Also `grasp learn-prototypes` and `grasp train`, which stop after their stage.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "batch/integer_text.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "pipeline/stages.h"
#include "summary/build_summary.h"
#include "summary/calibration_summary.h"

namespace grasp::cli {
namespace fs = std::filesystem;
namespace {

// grasp reproduce's flags: the pipeline's, and --snapshots.
struct ReproduceOptions : PipelineOptions {
  std::string snapshots;  // reproduce only: "", a count of test trials, or "all"
};

// --snapshots: -1 for "all", else a count >= 1 (ParseIntegerText); 0 when the flag is absent.
int SnapshotCount(bool given, const std::string& text) {
  if (!given) return 0;
  if (text == "all") return -1;
  return ParseIntegerText<int>("grasp reproduce: --snapshots (a number of test trials or 'all')",
                               text, 1);
}

void WriteSummaryAndReport(const PipelineContext& ctx) {
  const nlohmann::json summary = BuildSummary(ctx.out_dir);
  const fs::path summary_path = ctx.out_dir / "summary.json";
  WriteFileAtomically(summary_path, summary.dump(2) + "\n");
  std::fprintf(stderr, "grasp: wrote %s\n", summary_path.string().c_str());
  std::fprintf(stderr, "grasp: %s", FormatCalibrationLine(summary).c_str());
  RunReportScript("--summary " + ShellQuote(summary_path.string()) + " --out-dir " +
                  ShellQuote((ctx.out_dir / "report").string()));
}

// One line on stdout: the headline figures of the run.
void PrintHeadline(const PipelineContext& ctx) {
  const nlohmann::json s = ReadJsonFile(ctx.out_dir / "summary.json");
  nlohmann::json headline = {{"out", ctx.out_dir.string()},
                             {"objects", ctx.library->using_stand_ins() ? "stand-ins" : "ycb"},
                             {"with", s["table1"]["with"]["total"]},
                             {"without", s["table1"]["without"]["total"]},
                             {"mcnemar_p", s["mcnemar"]["p_value"]}};
  const nlohmann::json& cost = s["accounting"]["all"];  // docs/performance.md, "Accounting"
  for (const char* field :
       {"grasps", "simulated_s", "cpu_s", "cpu_s_per_grasp", "real_time_factor"})
    headline[field] = cost[field];
  std::printf("%s\n", headline.dump().c_str());
}

}  // namespace

void RegisterReproduceCommands(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  auto* reproduce = app.add_subcommand(
      "reproduce",
      "The paper's experiment: learn prototypes, collect experience, train, then "
      "42 test objects x seeds with and without corrections; writes trials, summary "
      "and report into --out");
  AddPipelineOptions(reproduce, *options);
  reproduce->add_option("--snapshots", options->snapshots,
                        "snapshot sheets of the first N test trials (or 'all') in "
                        "<out>/snapshots/<object>_<seed index>/sheet.png; replayed after the "
                        "test stage, the trials' results are unchanged");
  reproduce->callback([options, reproduce] {
    const int snapshots = SnapshotCount(reproduce->count("--snapshots") > 0,
                                        options->snapshots);  // bad flag: fail before any work
    const PipelineContext ctx = MakeCommandContext(*options);
    MethodModels models = TrainStage(ctx, LearnPrototypesStage(ctx));
    TestStage(ctx, models);
    if (snapshots != 0) SnapshotStage(ctx, models, snapshots);
    if (ctx.batch.shard.count > 1) {
      std::fprintf(stderr, "grasp: shard done; merge the shards' trials.jsonl with grasp merge\n");
      return;
    }
    WriteSummaryAndReport(ctx);
    PrintHeadline(ctx);
  });

  auto learn_options = std::make_shared<ReproduceOptions>();
  auto* learn = app.add_subcommand("learn-prototypes",
                                   "Explore grasps on the training objects and learn the prototype "
                                   "dictionary (<out>/prototypes.json)");
  AddPipelineOptions(learn, *learn_options);
  learn->callback([learn_options] {
    const PipelineContext ctx = MakeCommandContext(*learn_options);
    const PrototypeDictionary d = LearnPrototypesStage(ctx);
    std::printf("{\"prototypes\":%d,\"file\":\"%s\"}\n", d.size(),
                (ctx.out_dir / "prototypes.json").string().c_str());
  });

  auto train_options = std::make_shared<ReproduceOptions>();
  auto* train = app.add_subcommand(
      "train",
      "Collect experience with the dictionary and train the per-prototype classifiers "
      "and the tactile predictor; prints the held-out evaluation");
  AddPipelineOptions(train, *train_options);
  train->callback([train_options] {
    const PipelineContext ctx = MakeCommandContext(*train_options);
    TrainStage(ctx, LearnPrototypesStage(ctx));
    const auto report = ReadJsonFile(ctx.out_dir / "training_report.json");
    std::printf("%s\n", report.dump().c_str());
  });

  // The two training stages that are batches of trials, alone and shardable (a Slurm array
  // task each, experiments/slurm/reproduce_array.sh): `--shard i/N` runs that shard's trials.
  auto explore_options = std::make_shared<ReproduceOptions>();
  auto* explore = app.add_subcommand(
      "explore",
      "Stage 1 alone: the exploration trials on the training objects (<out>/exploration.jsonl), "
      "only --shard's with --shard");
  AddPipelineOptions(explore, *explore_options);
  explore->callback([explore_options] {
    const PipelineContext ctx = MakeCommandContext(*explore_options);
    ExplorationStage(ctx, true);
  });
  auto experience_options = std::make_shared<ReproduceOptions>();
  auto* experience =
      app.add_subcommand("experience",
                         "Stage 3 alone: the experience trials with <out>/prototypes.json "
                         "(<out>/experience.jsonl), only --shard's with --shard");
  AddPipelineOptions(experience, *experience_options);
  experience->callback([experience_options] {
    const PipelineContext ctx = MakeCommandContext(*experience_options);
    const auto path = ctx.out_dir / "prototypes.json";
    if (!fs::exists(path)) {
      throw InputError(path.string() + ": missing; run grasp learn-prototypes first");
    }
    ExperienceStage(ctx, PrototypeDictionary::Load(path), true);
  });

  auto validate_options = std::make_shared<ReproduceOptions>();
  auto* validate = app.add_subcommand(
      "validate-planner",
      "Choose the planner's settings on the held-out training objects: from --out's exploration, "
      "one dictionary per setting of a grid (K, score weights, part box), each planned and "
      "executed on every held-out object's experience placements; prints the table and writes "
      "<out>/planner_validation.json (docs/planner.md)");
  AddPipelineOptions(validate, *validate_options);
  auto rows = std::make_shared<std::vector<std::string>>();
  validate->add_option("--rows", *rows, "only these settings, e.g. default,K=4 (default: all)")
      ->delimiter(',');
  validate->callback(
      [validate_options, rows] { ValidatePlanner(MakeCommandContext(*validate_options), *rows); });
}

}  // namespace grasp::cli
