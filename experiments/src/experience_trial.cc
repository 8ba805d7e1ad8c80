// Stage 3 of the reproduction: one experience trial (trial_functions.h).
#include "grasp/common/random.h"
#include "trial_functions.h"
#include "trial_steps.h"

namespace grasp::cli {

nlohmann::json ExperienceTrial(const PipelineContext& ctx, const GraspPlanner& planner,
                               const TrialKey& key) {
  const std::uint64_t seed = StageSeed(ctx, "experience", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  nlohmann::json line = TrialLineHeader(key, seed);
  sim::GraspScene first(ctx.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const GraspPlan plan = planner.PlanInScene(ObserveScene(ctx, first), plan_rng);
  AddPlanStatus(PlanStatusRecord::Of(plan), line);
  if (plan.status != GraspPlanStatus::kOk) {
    line["status"] = "no_grasp_planned";
    return line;
  }
  const Eigen::Isometry3d X_WH = ctx.hand_frame.HandPose(plan.X_WA);
  line["prototype"] = plan.prototype_id;
  line["X_WH"] = PoseJson(plan.X_WA);
  line["opening_m"] = plan.preshape_opening_m;
  line["grasp_type"] = ToString(plan.grasp_type);
  line["wrist_travel_m"] = plan.max_wrist_travel_m;

  const sim::GraspAttempt initial =
      first.Grasp(X_WH, ctx.planner_hand().max_opening_m, plan.max_wrist_travel_m);
  line["x0"] = initial.reading;
  line["label0"] = sim::ToString(LiftIfHeld(first, initial.closing));

  // From the identical state: the same grasp, then one random corrective action.
  Rng action_rng(DeriveSeed(seed, "action", 0));
  const int a = static_cast<int>(action_rng.UniformInt(ctx.actions.size()));
  sim::GraspScene second(ctx.assets, model, seed);
  const sim::GraspAttempt again =
      second.Grasp(X_WH, ctx.planner_hand().max_opening_m, plan.max_wrist_travel_m);
  line["closed0"] = initial.closing.touching();
  if (!again.closing.touching()) return line;
  const sim::GraspAttempt moved = second.ExecuteAction(ctx.actions[a].p_H);
  line["action"] = ctx.actions[a].name;
  line["x1"] = moved.reading;
  line["label1"] = sim::ToString(LiftIfHeld(second, moved.closing));
  return line;
}

}  // namespace grasp::cli
