// Stages 1 and 2 of the reproduction: exploration on the training objects, then the prototype
// dictionary (pipeline/stages.h).
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "grasp/common/error.h"
#include "grasp/common/parallel_for.h"
#include "grasp/common/random.h"
#include "pipeline/stages.h"
#include "records/exploration_record.h"
#include "trials/exploration_trial.h"
#include "trials/trial_steps.h"

namespace grasp::cli {

std::vector<nlohmann::json> ExplorationStage(const PipelineContext& ctx, bool sharded) {
  return RunStage(
      ctx, "exploration", MakeTrialKeys(ctx.training_objects, ctx.config.exploration_placements),
      [&ctx](const TrialKey& key) {
        return ExplorationTrial(ctx.trial_setup(), key, ctx.config.exploration_grasps);
      },
      sharded);
}

std::vector<ExplorationSuccess> SuccessfulExplorationGrasps(
    const PipelineContext& ctx, const std::vector<nlohmann::json>& lines) {
  // The held-out training objects stay novel to the planner (PipelineContext::HeldOutObjects).
  const std::set<std::string> held_out = ctx.HeldOutObjects();
  std::vector<ExplorationSuccess> out;
  int tried = 0;
  const std::string where = (ctx.out_dir / "exploration.jsonl").string();
  // The lines the learner reads, and which of them have a stable grasp.
  std::vector<ExplorationRecord> used;
  std::vector<bool> any_stable;
  for (const nlohmann::json& line : lines) {
    ExplorationRecord record = ReadExplorationRecord(line, where);
    if (record.header.status != "ok" || held_out.count(record.header.object)) continue;
    bool stable = false;
    for (const ExplorationGraspRecord& g : record.grasps) {
      ++tried;
      stable |= g.outcome == sim::GraspStatus::kStable;
    }
    used.push_back(std::move(record));
    any_stable.push_back(stable);
  }
  // The learner needs the cloud each successful grasp saw: re-observe the same seed (the image
  // is deterministic per seed, so this is the view the grasp was planned on). The views are
  // independent renders: on the batch's threads, each into its line's slot.
  std::vector<PointCloud> views(used.size());
  ParallelFor(static_cast<int>(used.size()), ResolveJobs(ctx.batch.jobs), [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    if (!any_stable[u]) return;
    const sim::ObjectModel model = ctx.library->Load(used[u].header.object);
    sim::GraspScene scene(ctx.assets, model, used[u].header.seed);
    views[u] = ObserveScene(ctx.trial_setup(), scene).objects_W;
  });
  for (std::size_t u = 0; u < used.size(); ++u) {
    for (const ExplorationGraspRecord& g : used[u].grasps) {
      if (g.outcome != sim::GraspStatus::kStable) continue;
      out.push_back({views[u], g.X_WA.ToIsometry(), g.opening_m, g.grasp_type});
    }
  }
  std::fprintf(stderr,
               "grasp: exploration: %zu of %d grasps stable on the %zu training objects not held "
               "out\n",
               out.size(), tried, ctx.training_objects.size() - held_out.size());
  return out;
}

PrototypeDictionary LearnDictionary(const PipelineContext& ctx,
                                    const std::vector<ExplorationSuccess>& successes,
                                    int num_prototypes, const PrototypeLearnerSettings& settings) {
  PrototypeLearnerSettings threaded = settings;
  threaded.num_threads = ResolveJobs(ctx.batch.jobs);
  PrototypeLearner learner(ctx.planner_hand(), threaded);
  for (const ExplorationSuccess& s : successes) {
    (void)learner.AddExample(s.objects_W, s.X_WA, s.opening_m, s.type);
  }
  if (learner.num_examples() < num_prototypes) {
    throw InputError("exploration gave " + std::to_string(learner.num_examples()) +
                     " successful grasps with a shape, fewer than prototypes.count = " +
                     std::to_string(num_prototypes) +
                     ": raise training.exploration_grasps or the number of training objects");
  }
  Rng rng(DeriveSeed(ctx.config.base_seed, "prototypes", 0));
  return learner.Learn(num_prototypes, rng).dictionary;
}

PrototypeDictionary LearnPrototypesStage(const PipelineContext& ctx) {
  const auto path = ctx.out_dir / "prototypes.json";
  if (std::filesystem::exists(path)) return PrototypeDictionary::Load(path);
  const std::vector<ExplorationSuccess> successes =
      SuccessfulExplorationGrasps(ctx, ExplorationStage(ctx));
  PrototypeDictionary dictionary = LearnDictionary(ctx, successes, ctx.config.num_prototypes, {});
  dictionary.Save(path);
  return dictionary;
}

}  // namespace grasp::cli
