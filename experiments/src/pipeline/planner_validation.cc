// `grasp validate-planner` (pipeline/stages.h): the planner's settings chosen on the held-out
// TRAINING objects, never on the test objects.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "pipeline/stages.h"
#include "trials/trial_steps.h"

namespace grasp::cli {
namespace {

// One row of the grid: a change of the learner's or the planner's settings.
struct PlannerVariant {
  std::string name;
  int num_prototypes = 0;
  PrototypeLearnerSettings learner;
  GraspPlannerSettings planner;
};

// One setting at a time around the run's own (the "default" row): K, the score weights and the
// part box the prototypes keep.
std::vector<PlannerVariant> Grid(const PipelineContext& ctx) {
  const PlannerVariant base{"default", ctx.config.num_prototypes, {}, PlannerSettings()};
  std::vector<PlannerVariant> grid{base};
  auto add = [&](const std::string& name, const std::function<void(PlannerVariant&)>& edit) {
    PlannerVariant v = base;
    v.name = name;
    edit(v);
    grid.push_back(v);
  };
  for (const int k : {4, 12, 16}) {
    if (k != base.num_prototypes)
      add("K=" + std::to_string(k), [k](auto& v) { v.num_prototypes = k; });
  }
  add("empty_weight=0.5", [](auto& v) { v.planner.empty_weight = 0.5; });
  add("empty_weight=2", [](auto& v) { v.planner.empty_weight = 2.0; });
  add("collision_weight=0.005", [](auto& v) { v.planner.collision_weight = 0.005; });
  add("collision_weight=0.08", [](auto& v) { v.planner.collision_weight = 0.08; });
  add("part_box_y=20mm", [](auto& v) { v.learner.shape_half_width_y_m = 0.02; });
  add("part_box_y=45mm", [](auto& v) { v.learner.shape_half_width_y_m = 0.045; });
  return grid;
}

// A planned grasp on a held-out object, from the experience trial's seed (the same view).
nlohmann::json ValidationTrial(const PipelineContext& ctx, const GraspPlanner& planner,
                               const TrialKey& key) {
  const std::uint64_t seed = StageSeed(ctx.trial_setup(), "experience", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  nlohmann::json line = nlohmann::json::object();
  WriteLineHeader(MakeLineHeader(key, seed), line);
  sim::GraspScene scene(ctx.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const GraspPlan plan = planner.PlanInScene(ObserveScene(ctx.trial_setup(), scene), plan_rng);
  line["score"] = plan.score;
  if (plan.status != GraspPlanStatus::kOk) {
    line["outcome"] = "no_grasp_planned";
    return line;
  }
  const sim::GraspAttempt attempt =
      scene.Grasp(ctx.hand_frame.HandPose(plan.X_WA), ctx.planner_hand().max_opening_m,
                  plan.max_wrist_travel_m);
  line["grasp_type"] = ToString(plan.grasp_type);
  line["outcome"] = sim::ToString(LiftIfHeld(scene, attempt.closing));
  return line;
}

}  // namespace

nlohmann::json ValidatePlanner(const PipelineContext& ctx, const std::vector<std::string>& rows) {
  std::vector<PlannerVariant> grid = Grid(ctx);
  if (!rows.empty()) {
    std::vector<PlannerVariant> chosen;
    for (const std::string& name : rows) {
      const auto it = std::find_if(grid.begin(), grid.end(),
                                   [&](const PlannerVariant& v) { return v.name == name; });
      if (it == grid.end()) {
        std::string names;
        for (const PlannerVariant& v : grid) names += (names.empty() ? "" : ", ") + v.name;
        throw InputError("--rows: no setting '" + name + "' (the grid has " + names + ")");
      }
      chosen.push_back(*it);
    }
    grid = std::move(chosen);
  }
  const std::set<std::string> held = ctx.HeldOutObjects();
  const std::vector<std::string> objects(held.begin(), held.end());
  const std::vector<TrialKey> keys = MakeTrialKeys(objects, ctx.config.experience_placements);
  const std::vector<ExplorationSuccess> successes =
      SuccessfulExplorationGrasps(ctx, ExplorationStage(ctx));
  nlohmann::json table = nlohmann::json::array();
  std::printf("planner validation on %zu held-out training objects x %d placements\n",
              objects.size(), ctx.config.experience_placements);
  std::printf("%-24s %8s %8s %8s\n", "setting", "stable", "planned", "rate");
  for (const PlannerVariant& v : grid) {
    const GraspPlanner planner(LearnDictionary(ctx, successes, v.num_prototypes, v.learner),
                               v.planner);
    std::string stage = "validation_" + v.name;
    std::replace(stage.begin(), stage.end(), '=', '_');
    const std::vector<nlohmann::json> lines = RunStage(
        ctx, stage, keys,
        [&ctx, &planner](const TrialKey& key) { return ValidationTrial(ctx, planner, key); },
        false);
    int stable = 0, counted = 0;
    // Below each score the reproduction could refuse to grasp (min_score): what it would lose.
    int stable_below_0 = 0, stable_below_025 = 0;
    for (const nlohmann::json& line : lines) {
      if (line.at("status") != "ok" || line.at("outcome") == "sim_fault") continue;
      ++counted;
      if (line.at("outcome") != "stable") continue;
      ++stable;
      const double score = line.at("score").get<double>();
      stable_below_0 += score < 0.0 ? 1 : 0;
      stable_below_025 += score < 0.25 ? 1 : 0;
    }
    const double rate = counted > 0 ? static_cast<double>(stable) / counted : 0.0;
    std::printf("%-24s %8d %8d %8.3f\n", v.name.c_str(), stable, counted, rate);
    table.push_back({{"setting", v.name},
                     {"stable", stable},
                     {"n", counted},
                     {"rate", rate},
                     {"stable_with_score_below_0", stable_below_0},
                     {"stable_with_score_below_0.25", stable_below_025}});
  }
  const nlohmann::json result = {{"held_out_objects", objects},
                                 {"placements", ctx.config.experience_placements},
                                 {"rows", table}};
  WriteFileAtomically(ctx.out_dir / "planner_validation.json", result.dump(1) + "\n");
  return result;
}

}  // namespace grasp::cli
