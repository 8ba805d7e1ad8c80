// Stage 5 of the reproduction: the paired test trials, and their snapshot replays
// (pipeline/stages.h).
#include <algorithm>
#include <cstdio>
#include <map>

#include "batch/trial_log.h"
#include "grasp/common/error.h"
#include "pipeline/stages.h"
#include "trials/paired_trial.h"
#include "trials/trial_steps.h"

namespace grasp::cli {

const ReadingPredictor& MethodModels::MethodPredictor(const std::string& name) const {
  if (name == "shift" && predictor) return *predictor;
  GRASP_DEMAND(name == "residual" && residual, "MethodPredictor: model not loaded");
  return *residual;
}

std::vector<nlohmann::json> TestStage(const PipelineContext& ctx, const MethodModels& models) {
  GRASP_DEMAND(models.dictionary && models.stability && models.predictor && models.naive,
               "TestStage needs every model");
  const GraspPlanner planner(*models.dictionary, PlannerSettings());
  const TestMethod method{planner, *models.stability,
                          models.MethodPredictor(ctx.config.method_predictor), *models.predictor,
                          *models.naive};
  return RunStage(
      ctx, "trials", MakeTrialKeys(ctx.test_objects, ctx.config.test_seeds),
      [&](const TrialKey& key) {
        return PairedTrial(ctx.trial_setup(), method, ctx.paired_trial_settings(), key);
      },
      true);
}

int SnapshotStage(const PipelineContext& ctx, const MethodModels& models, int count) {
  GRASP_DEMAND(models.dictionary && models.stability && models.predictor && models.naive,
               "SnapshotStage needs every model");
  std::vector<TrialKey> keys = MakeTrialKeys(ctx.test_objects, ctx.config.test_seeds);
  if (count >= 0 && static_cast<std::size_t>(count) < keys.size()) keys.resize(count);
  if (keys.empty()) return 0;
  const GraspPlanner planner(*models.dictionary, PlannerSettings());
  const TestMethod method{planner, *models.stability,
                          models.MethodPredictor(ctx.config.method_predictor), *models.predictor,
                          *models.naive};
  const auto replayed = RunStage(
      ctx, "snapshots", keys,
      [&](const TrialKey& key) {
        return PairedTrial(ctx.trial_setup(), method, ctx.paired_trial_settings(), key,
                           SnapshotDir(ctx.out_dir, key.key));
      },
      true);
  // The snapshots must show the trials that were counted: compare with the test stage's lines.
  std::map<std::string, std::string> counted;
  for (const nlohmann::json& line : ReadTrialLines(ctx.out_dir / "trials.jsonl")) {
    counted[line.at("key").get<std::string>()] = line.dump();
  }
  int differ = 0;
  for (const nlohmann::json& line : replayed) {
    const std::string key = line.at("key").get<std::string>();
    if (counted.count(key) == 0 || counted[key] != line.dump()) {
      ++differ;
      std::fprintf(stderr,
                   "grasp: WARNING: the snapshot replay of %s differs from its line in "
                   "trials.jsonl\n",
                   key.c_str());
    }
  }
  std::fprintf(stderr,
               "grasp: snapshots: %zu sheets in %s; %zu of %zu replays identical to "
               "trials.jsonl\n",
               replayed.size(), (ctx.out_dir / "snapshots").string().c_str(),
               replayed.size() - static_cast<std::size_t>(differ), replayed.size());
  return differ;
}

}  // namespace grasp::cli
