// Stages 1 and 2 of the reproduction: exploration on the training objects, then the prototype
// dictionary (pipeline.h).
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/planner/prototype_learner.h"
#include "pipeline.h"
#include "trial_functions.h"
#include "trial_steps.h"

namespace grasp::cli {

PrototypeDictionary LearnPrototypesStage(const PipelineContext& ctx) {
  const auto path = ctx.out_dir / "prototypes.json";
  if (std::filesystem::exists(path)) return PrototypeDictionary::Load(path);
  const auto lines = RunStage(
      ctx, "exploration", MakeTrialKeys(ctx.training_objects, ctx.config.exploration_placements),
      [&ctx](const TrialKey& key) { return ExplorationTrial(ctx, key); }, false);
  // The learner needs the cloud each successful grasp saw: re-observe the same seed (the image
  // is deterministic per seed, so this is the view the grasp was planned on).
  // The held-out training objects stay novel to the planner (PipelineContext::HeldOutObjects).
  const std::set<std::string> held_out = ctx.HeldOutObjects();
  PrototypeLearner learner(ctx.planner_hand());
  int stable = 0, tried = 0;
  ReadingStageLines(ctx, "exploration", [&] {
    for (const nlohmann::json& line : lines) {
      if (line.at("status") != "ok" || held_out.count(line.at("object").get<std::string>())) {
        continue;
      }
      std::optional<PerceivedScene> view;
      for (const nlohmann::json& g : line.at("grasps")) {
        ++tried;
        if (g.at("outcome") != "stable") continue;
        ++stable;
        if (!view) {
          const sim::ObjectModel model = ctx.library->Load(line.at("object").get<std::string>());
          sim::GraspScene scene(ctx.assets, model, line.at("seed").get<std::uint64_t>());
          view = ObserveScene(ctx, scene);
        }
        (void)learner.AddExample(view->objects_W, PoseFromJson(g.at("X_WH")),
                                 g.at("opening_m").get<double>(),
                                 GraspTypeFromString(g.at("grasp_type").get<std::string>()));
      }
    }
  });
  std::fprintf(stderr, "grasp: exploration: %d of %d grasps stable, %d prototype examples\n",
               stable, tried, learner.num_examples());
  if (learner.num_examples() < ctx.config.num_prototypes) {
    throw InputError("exploration gave " + std::to_string(learner.num_examples()) +
                     " successful grasps with a shape, fewer than prototypes.count = " +
                     std::to_string(ctx.config.num_prototypes) +
                     ": raise training.exploration_grasps or the number of training objects");
  }
  Rng rng(DeriveSeed(ctx.config.base_seed, "prototypes", 0));
  PrototypeDictionary dictionary = learner.Learn(ctx.config.num_prototypes, rng).dictionary;
  dictionary.Save(path);
  return dictionary;
}

}  // namespace grasp::cli
