// Stages 1 and 3 of the reproduction: exploration and experience trials (trial_functions.h).
#include <algorithm>

#include "grasp/common/random.h"
#include "grasp/planner/candidate_grasps.h"
#include "trial_functions.h"

namespace grasp::cli {

std::uint64_t StageSeed(const PipelineContext& ctx, const std::string& stage, const TrialKey& key) {
  return DeriveSeed(ctx.config.base_seed, stage + "/" + key.object,
                    static_cast<std::uint64_t>(key.seed_index));
}

PerceivedScene ObserveScene(const PipelineContext& ctx, sim::GraspScene& scene) {
  const DepthImage image = scene.Observe();
  Rng rng(DeriveSeed(scene.seed(), "perception", 0));
  return PerceiveScene(image, ctx.perception, rng);
}

std::string OutcomeName(const sim::GraspOutcome& outcome) { return sim::ToString(outcome.status); }

namespace {

bool ClosedOnObject(const sim::GraspOutcome& outcome) {
  return outcome.status == sim::GraspStatus::kStable;
}

// Lifts when the hand closed on the object, else keeps the closing outcome (no contact, fault).
sim::GraspOutcome LiftIfHeld(sim::GraspScene& scene, const sim::GraspOutcome& closing) {
  return ClosedOnObject(closing) ? scene.Lift() : closing;
}

nlohmann::json BaseLine(const TrialKey& key, std::uint64_t seed) {
  return {{"key", key.key},
          {"object", key.object},
          {"seed_index", key.seed_index},
          {"seed", seed},
          {"status", "ok"}};
}

}  // namespace

nlohmann::json ExplorationTrial(const PipelineContext& ctx, const TrialKey& key) {
  const std::uint64_t seed = StageSeed(ctx, "explore", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  std::vector<CandidateGrasp> candidates;
  {
    sim::GraspScene scene(ctx.assets, model, seed);
    const PerceivedScene view = ObserveScene(ctx, scene);
    Rng rng(DeriveSeed(seed, "candidates", 0));
    candidates = CandidateGraspGenerator(ctx.planner_hand)
                     .Generate(view.objects_W, view.camera_position_W(), view.table, rng);
    // A seeded Fisher-Yates shuffle: which candidates are tried does not favour one kind.
    for (std::size_t i = candidates.size(); i > 1; --i) {
      std::swap(candidates[i - 1], candidates[rng.UniformInt(i)]);
    }
  }
  nlohmann::json line = BaseLine(key, seed);
  line["num_candidates"] = candidates.size();
  nlohmann::json grasps = nlohmann::json::array();
  const auto n = std::min<std::size_t>(candidates.size(), ctx.config.exploration_grasps);
  for (std::size_t i = 0; i < n; ++i) {
    sim::GraspScene scene(ctx.assets, model, seed);  // the identical state for every candidate
    const auto& c = candidates[i];
    const sim::GraspAttempt attempt =
        scene.Grasp(PlannerToHandFrame(c.X_WH, ctx.palm_face_m), ctx.planner_hand.max_opening_m);
    const sim::GraspOutcome outcome = LiftIfHeld(scene, attempt.outcome);
    grasps.push_back({{"X_WH", PoseJson(c.X_WH)},
                      {"opening_m", c.opening_m},
                      {"outcome", OutcomeName(outcome)}});
  }
  line["grasps"] = std::move(grasps);
  return line;
}

nlohmann::json ExperienceTrial(const PipelineContext& ctx, const GraspPlanner& planner,
                               const TrialKey& key) {
  const std::uint64_t seed = StageSeed(ctx, "experience", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  nlohmann::json line = BaseLine(key, seed);
  sim::GraspScene first(ctx.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const GraspPlan plan = planner.PlanInScene(ObserveScene(ctx, first), plan_rng);
  line["plan_status"] = std::string(ToString(plan.status));
  line["plan_diagnostics"] = {{"candidates", plan.num_candidates},
                              {"object_points", plan.num_object_points},
                              {"score", plan.score}};
  if (plan.status != GraspPlanStatus::kOk) {
    line["status"] = "no_grasp_planned";
    return line;
  }
  const Eigen::Isometry3d X_WH = PlannerToHandFrame(plan.X_WH, ctx.palm_face_m);
  line["prototype"] = plan.prototype_id;
  line["X_WH"] = PoseJson(plan.X_WH);
  line["opening_m"] = plan.preshape_opening_m;

  const sim::GraspAttempt initial = first.Grasp(X_WH, ctx.planner_hand.max_opening_m);
  line["x0"] = initial.reading;
  line["label0"] = OutcomeName(LiftIfHeld(first, initial.outcome));

  // From the identical state: the same grasp, then one random corrective action.
  Rng action_rng(DeriveSeed(seed, "action", 0));
  const int a = static_cast<int>(action_rng.UniformInt(ctx.actions.size()));
  sim::GraspScene second(ctx.assets, model, seed);
  const sim::GraspAttempt again = second.Grasp(X_WH, ctx.planner_hand.max_opening_m);
  line["closed0"] = ClosedOnObject(initial.outcome);
  if (!ClosedOnObject(again.outcome)) return line;
  const sim::GraspAttempt moved = second.ExecuteAction(ctx.actions[a].p_H);
  line["action"] = ctx.actions[a].name;
  line["x1"] = moved.reading;
  line["label1"] = OutcomeName(LiftIfHeld(second, moved.outcome));
  return line;
}

}  // namespace grasp::cli
