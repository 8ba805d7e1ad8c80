// Stage 5 of the reproduction: the paired test trials, and their snapshot replays
// (pipeline/stages.h).
#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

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

TestMethod MethodModels::ForTrials(const GraspPlanner& planner,
                                   const std::string& predictor_name) const {
  GRASP_DEMAND(dictionary && stability && predictor && naive, "ForTrials needs every model");
  return {planner,
          *stability,
          MethodPredictor(predictor_name),
          *predictor,
          *naive,
          vision ? &*vision : nullptr,
          turn ? &*turn : nullptr};
}

std::vector<nlohmann::json> TestStage(const PipelineContext& ctx, const MethodModels& models) {
  return RunTestTrials(ctx, ctx.trial_setup(), ctx.paired_trial_settings(), models, ctx.out_dir,
                       ctx.config_hash, MakeTrialKeys(ctx.test_objects, ctx.config.test_seeds));
}

std::vector<nlohmann::json> RunTestTrials(const PipelineContext& ctx, const TrialSetup& setup,
                                          const PairedTrialSettings& settings,
                                          const MethodModels& models,
                                          const std::filesystem::path& dir,
                                          const std::string& config_hash,
                                          const std::vector<TrialKey>& keys) {
  GRASP_DEMAND(models.dictionary.has_value(), "RunTestTrials needs every model");
  const GraspPlanner planner(*models.dictionary, PlannerSettings());
  const TestMethod method = models.ForTrials(planner, ctx.config.method_predictor);
  return RunStageIn(
      ctx, dir, config_hash, "trials", keys,
      [&](const TrialKey& key) { return PairedTrial(setup, method, settings, key); }, true);
}

void CheckReplaysMatch(const std::vector<nlohmann::json>& replayed,
                       const std::vector<nlohmann::json>& counted, const std::string& where) {
  std::map<std::string, std::string> by_key;
  for (const nlohmann::json& line : counted) {
    by_key[line.at("key").get<std::string>()] = line.dump();
  }
  std::string differ;
  std::size_t num_differ = 0;
  for (const nlohmann::json& line : replayed) {
    const std::string key = line.at("key").get<std::string>();
    const auto it = by_key.find(key);
    if (it != by_key.end() && it->second == line.dump()) continue;
    differ += (num_differ++ == 0 ? "" : ", ") + key;
    if (it == by_key.end()) differ += " (not counted)";
  }
  if (num_differ == 0) return;
  throw std::runtime_error(where + ": " + std::to_string(num_differ) + " of " +
                           std::to_string(replayed.size()) +
                           " replayed trials differ from their counted lines: " + differ +
                           " (the snapshots would show other trials than were counted)");
}

void SnapshotStage(const PipelineContext& ctx, const MethodModels& models, int count) {
  GRASP_DEMAND(models.dictionary.has_value(), "SnapshotStage needs every model");
  std::vector<TrialKey> keys = MakeTrialKeys(ctx.test_objects, ctx.config.test_seeds);
  if (count >= 0 && static_cast<std::size_t>(count) < keys.size()) keys.resize(count);
  if (keys.empty()) return;
  const GraspPlanner planner(*models.dictionary, PlannerSettings());
  const TestMethod method = models.ForTrials(planner, ctx.config.method_predictor);
  const auto replayed = RunStage(
      ctx, "snapshots", keys,
      [&](const TrialKey& key) {
        return PairedTrial(ctx.trial_setup(), method, ctx.paired_trial_settings(), key,
                           SnapshotDir(ctx.out_dir, key.key));
      },
      true);
  // The snapshots must show the trials that were counted: compare with the test stage's lines.
  const std::filesystem::path trials = ctx.out_dir / "trials.jsonl";
  CheckReplaysMatch(replayed, ReadTrialLines(trials),
                    (ctx.out_dir / "snapshots.jsonl").string() + " against " + trials.string());
  std::fprintf(stderr,
               "grasp: snapshots: %zu sheets in %s; %zu of %zu replays identical to "
               "trials.jsonl\n",
               replayed.size(), (ctx.out_dir / "snapshots").string().c_str(), replayed.size(),
               replayed.size());
}

}  // namespace grasp::cli
