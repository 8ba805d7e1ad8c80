// Stage 3 of the reproduction: one experience trial (trials/experience_trial.h).
#include "trials/experience_trial.h"

#include "grasp/common/random.h"
#include "records/experience_record.h"
#include "trials/test_lift_steps.h"
#include "trials/trial_steps.h"

namespace grasp::cli {

nlohmann::json ExperienceTrial(const TrialSetup& setup, const GraspPlanner& planner,
                               const TrialKey& key) {
  const std::uint64_t seed = StageSeed(setup, "experience", key);
  const sim::ObjectModel model = setup.library.Load(key.object);
  ExperienceRecord record;
  record.header = MakeLineHeader(key, seed);
  sim::GraspScene first(setup.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const PerceivedScene view = ObserveScene(setup, first);
  const GraspPlan plan = planner.PlanInScene(view, plan_rng);
  record.plan_status = PlanStatusRecord::Of(plan);
  if (plan.status != GraspPlanStatus::kOk) {
    record.header.status = "no_grasp_planned";
    return record;
  }
  const Eigen::Isometry3d X_WH = setup.hand_frame.HandPose(plan.X_WA);
  record.plan =
      ExperiencePlanRecord{plan.prototype_id, PoseRecord::Of(plan.X_WA), plan.preshape_opening_m,
                           plan.grasp_type, plan.max_wrist_travel_m};

  const sim::GraspAttempt initial =
      first.Grasp(X_WH, setup.planner_hand().max_opening_m, plan.max_wrist_travel_m);
  // The shape context of each grasp, at the reading (before the lift moves the hand).
  const ShapeContext context = ViewShapeContext(setup, view);
  const bool has_context = context.shape().valid;
  const auto context_of = [&](const sim::GraspAttempt& attempt) -> std::optional<Eigen::VectorXd> {
    if (!has_context) return std::nullopt;
    return GraspContext(context, X_WH, initial.X_WH_commanded, attempt);
  };
  const std::optional<Eigen::VectorXd> context0 = context_of(initial);
  // Each branch starts from the state saved after the reading (docs/protocol.md).
  const sim::SceneState saved = first.Save();
  {
    sim::GraspScene lifted(setup.assets, model, saved);
    record.initial =
        LabelledReading{initial.reading, LiftIfHeld(lifted, initial.closing), context0};
  }
  record.closed0 = initial.closing.touching();

  // From the identical state: the grasp's test lift (the turn detector's experience).
  if (initial.closing.touching()) {
    sim::GraspScene third(setup.assets, model, saved);
    const TestLiftStep step = RunTestLift(third, initial.reading, setup.test_lift);
    if (step.sim_status == sim::SimStatus::kOk) {
      const Eigen::VectorXd z =
          TurnFeatures(step.reading, setup.assets.tactile_layout().pitch_m,
                       setup.test_lift.contact_threshold, setup.test_lift.min_force_n);
      record.test_lift =
          TurnSampleRecord{std::vector<double>(z.data(), z.data() + z.size()), step.truth};
    }
  }

  // From the identical state: one random corrective action.
  Rng action_rng(DeriveSeed(seed, "action", 0));
  const int a = static_cast<int>(action_rng.UniformInt(setup.actions.size()));
  if (!initial.closing.touching()) return record;
  sim::GraspScene second(setup.assets, model, saved);
  const sim::GraspAttempt moved = second.ExecuteAction(setup.actions[a].p_H);
  record.action = setup.actions[a].name;
  const std::optional<Eigen::VectorXd> context1 = context_of(moved);
  record.after = LabelledReading{moved.reading, LiftIfHeld(second, moved.closing), context1};
  return record;
}

}  // namespace grasp::cli
