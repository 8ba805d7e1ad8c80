// `grasp replay`: reruns one paired test trial of a finished run from that run's saved models and
// settings (<out>/run.json), and prints its trial line: the same line as in <out>/trials.jsonl,
// so any trial of a batch can be looked at and pictured (--snapshots, --dump-tactile) afterwards.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "batch/trial_log.h"
#include "cli/commands.h"
#include "grasp/common/error.h"
#include "pipeline/stages.h"
#include "records/paired_trial_record.h"
#include "summary/summary.h"
#include "trials/paired_trial.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayOptions {
  std::string out;
  std::string key;
  std::string snapshots;     // folder for the snapshot sheet, or empty
  std::string dump_tactile;  // folder for every reading the sheet shows, or empty
};

// The run's models, which replay never trains.
MethodModels LoadModels(const fs::path& out) {
  for (const char* f :
       {"prototypes.json", "stability_model.json", "predictor.json", "residual_predictor.json",
        "naive_predictor.json", "vision_stability_model.json"}) {
    if (!fs::exists(out / f)) {
      throw InputError((out / f).string() + ": missing; replay needs a run that got past training");
    }
  }
  MethodModels models;
  models.dictionary = PrototypeDictionary::Load(out / "prototypes.json");
  models.stability = PrototypeStabilityModel::Load(out / "stability_model.json");
  models.predictor = TactilePredictor::Load(out / "predictor.json");
  models.residual = ResidualPredictor::Load(out / "residual_predictor.json");
  models.naive = NaivePredictor::Load(out / "naive_predictor.json");
  models.vision = PrototypeStabilityModel::Load(out / "vision_stability_model.json");
  if (fs::exists(out / "turn_detector.json")) {  // a run whose config lists a test-lift row
    models.turn = TurnDetector::Load(out / "turn_detector.json");
  }
  return models;
}

TrialKey FindTestKey(const PipelineContext& ctx, const std::string& key) {
  for (const TrialKey& k : MakeTrialKeys(ctx.test_objects, ctx.config.test_seeds)) {
    if (k.key == key) return k;
  }
  throw InputError("--key '" + key + "': not a test trial of this run (keys are <object>#<seed " +
                   "index, 3 digits>, e.g. 035_power_drill#000, for its " +
                   std::to_string(ctx.test_objects.size()) + " test objects and " +
                   std::to_string(ctx.config.test_seeds) + " seeds)");
}

// The trial's canonical line in the run's results (trials.jsonl, else the log), if it has one.
std::optional<nlohmann::json> RecordedLine(const fs::path& out, const std::string& key) {
  for (const char* f : {"trials.jsonl", "trials.log.jsonl"}) {
    if (!fs::exists(out / f)) continue;
    const TrialLogContents contents = ReadTrialLog(out / f);
    const auto it = contents.trials.find(key);
    if (it != contents.trials.end()) return CanonicalTrial(it->second);
  }
  return std::nullopt;
}

void Replay(const ReplayOptions& o) {
  const fs::path out = o.out;
  const RunSettings run = ReadRunSettings(out);
  const PipelineContext ctx = MakePipelineContext(run.assets_dir, run.config_file, run.quick,
                                                  run.ycb_dir, out, BatchOptions{});
  if (ctx.config_hash != run.config_hash) {
    throw InputError(RunSettingsPath(out).string() + ": the run's config hash is " +
                     run.config_hash + ", its config and assets now hash to " + ctx.config_hash +
                     " (edited since the run?): its trials cannot be replayed");
  }
  const TrialKey key = FindTestKey(ctx, o.key);
  const MethodModels models = LoadModels(out);
  const GraspPlanner planner(*models.dictionary, PlannerSettings());
  const TestMethod method = models.ForTrials(planner, ctx.config.method_predictor);
  TrialSnapshots snapshots(o.snapshots, key.object, o.dump_tactile);
  PairedTrialRecord record =
      RunPairedTrial(ctx.trial_setup(), method, ctx.paired_trial_settings(), key, snapshots);
  snapshots.WriteSheet(record.plan ? 4 : 0);
  record.config_hash = ctx.config_hash;  // as the batch runner stamps every line
  const nlohmann::json line = record;
  std::cout << line.dump() << "\n" << std::flush;
  const std::optional<nlohmann::json> recorded = RecordedLine(out, key.key);
  if (!recorded) {
    std::fprintf(stderr, "grasp replay: %s is not in %s yet: nothing to compare with\n",
                 key.key.c_str(), (out / "trials.jsonl").string().c_str());
  } else if (recorded->dump() != line.dump()) {
    throw std::runtime_error("the replay of " + key.key + " differs from its line in " +
                             (out / "trials.jsonl").string());
  } else {
    std::fprintf(stderr, "grasp replay: %s: identical to its line in %s\n", key.key.c_str(),
                 (out / "trials.jsonl").string().c_str());
  }
}

}  // namespace

void RegisterReplayCommand(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Rerun one paired test trial of a finished `grasp reproduce` run from its saved models and "
      "settings (<out>/run.json) and print its trial line, the same as in <out>/trials.jsonl; "
      "optionally with its snapshot sheet and tactile readings");
  cmd->add_option("--out", options->out, "the run's output folder")->required();
  cmd->add_option("--key", options->key, "the trial's key, e.g. 035_power_drill#003")->required();
  cmd->add_option("--snapshots", options->snapshots,
                  "folder for the trial's snapshot sheet (sheet.png and one PNG per panel)");
  cmd->add_option("--dump-tactile", options->dump_tactile,
                  "folder for every reading the sheet shows (<index>_<panel>.png and .txt)");
  cmd->callback([options] { Replay(*options); });
}

}  // namespace grasp::cli
