// Stage 5 of the reproduction: one paired test trial with its baselines (trial_functions.h),
// written as a PairedTrialRecord (paired_trial_record.h).
#include <algorithm>
#include <functional>
#include <utility>

#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/prediction_metrics.h"
#include "grasp/adaption/random_action_chooser.h"
#include "grasp/common/random.h"
#include "paired_trial_record.h"
#include "trial_functions.h"
#include "trial_snapshots.h"
#include "trial_steps.h"

namespace grasp::cli {
namespace {

// The outcome of a branch that ends with `last_grasp` (trial_steps.h).
BranchOutcome LiftOutcome(sim::GraspScene& scene, const sim::ClosingResult& last_grasp) {
  return ToBranchOutcome(LiftIfHeld(scene, last_grasp));
}

double Estimate(const StabilityEstimator& classifier, const TactileReading& reading) {
  return classifier.ProbabilityStable(reading.ToFeatureVector());
}

// The planned grasp replayed on a fresh scene: the identical state every branch starts from.
struct Start {
  Eigen::Isometry3d X_WH;
  double opening_m = 0.0;
  double wrist_travel_m = 0.0;
  TactileReading reading;  ///< branch A's reading: every replay must reproduce it bit for bit
};

// Ground truth of one executed action: the predictors' error against the true next reading.
std::map<std::string, PredictionCheckRecord> PredictionCheck(
    const TestMethod& method, const StabilityEstimator& classifier, const TactileReading& before,
    const Action& action, const TactileReading& after, std::uint64_t seed, int m) {
  std::map<std::string, PredictionCheckRecord> checks;
  for (const ReadingPredictor* p : std::initializer_list<const ReadingPredictor*>{
           &method.predictor, &method.shift, &method.naive}) {
    if (p == &method.shift && &method.predictor == &method.shift) continue;
    Rng rng(DeriveSeed(seed, "prediction-check/" + p->name(), 0));
    const PredictionMetrics metrics =
        EvaluatePrediction(p->Predict(before, action), after, classifier, m, rng);
    checks[p->name()] = {metrics.rmse_taxels, metrics.log_likelihood_per_feature,
                         metrics.p_predicted, metrics.p_at_mean, metrics.p_truth};
  }
  return checks;
}

// The adaption loop (eq. 4, 5) with `predictor`, then the lift. Records a, b1, b2 per step and,
// for the method's own predictor, the prediction error against the truth. `snapshots` (may be
// null) gets a panel before each action (with its arrow), of the final grasp and of the lift.
AdaptedBranchRecord AdaptBranch(const PipelineContext& ctx, const TestMethod& method,
                                const StabilityEstimator& classifier,
                                const ReadingPredictor& predictor, bool check_predictions,
                                const sim::ObjectModel& model, std::uint64_t seed,
                                const Start& start, TrialSnapshots* snapshots = nullptr) {
  sim::GraspScene scene(ctx.assets, model, seed);
  const sim::GraspAttempt initial = scene.Grasp(start.X_WH, start.opening_m, start.wrist_travel_m);
  GraspAdapterSettings settings = ctx.config.adaption;
  settings.seed = DeriveSeed(seed, "adaption/" + predictor.name(), 0);
  const GraspAdapter adapter(ctx.actions, predictor, classifier, settings);
  AdaptedBranchRecord branch;
  if (check_predictions) branch.prediction_checks.emplace();
  sim::GraspAttempt last = initial;  // the grasp the hand holds now
  int step = 0;
  const AdaptionResult result = adapter.Run(initial.reading, [&](const Action& action) {
    if (snapshots != nullptr) {
      ++step;
      snapshots->Take(scene, "correction" + std::to_string(step),
                      "with: correction " + std::to_string(step) + " " + action.name, &last.reading,
                      Estimate(classifier, last.reading), action.p_H);
    }
    sim::GraspAttempt moved = scene.ExecuteAction(action.p_H);
    if (check_predictions) {
      branch.prediction_checks->push_back(PredictionCheck(
          method, classifier, last.reading, action, moved.reading, seed, settings.num_samples));
    }
    last = std::move(moved);
    return last.reading;
  });
  for (const AdaptionStep& s : result.steps) {
    branch.iterations.push_back({s.a, s.b1, s.b2, s.action.name, s.predicted_p});
  }
  if (snapshots != nullptr) {
    snapshots->Take(scene, "final", "with: final grasp", &last.reading, result.final_p);
  }
  branch.outcome = LiftOutcome(scene, last.closing);
  if (snapshots != nullptr) {
    snapshots->Take(scene, "with_lift", "with: lift " + ToString(branch.outcome), nullptr);
  }
  branch.final_p = result.final_p;
  branch.stop = result.stop;
  branch.replay_identical = initial.reading.ToFeatureVector() == start.reading.ToFeatureVector();
  return branch;
}

// Baseline: a uniformly random action each iteration (RandomActionChooser), with the adapter's
// stop rules on the estimate.
RandomBaselineRecord RandomBranch(const PipelineContext& ctx, const TestMethod& method,
                                  const StabilityEstimator& classifier,
                                  const sim::ObjectModel& model, std::uint64_t seed,
                                  const Start& start) {
  sim::GraspScene scene(ctx.assets, model, seed);
  sim::GraspAttempt attempt = scene.Grasp(start.X_WH, start.opening_m, start.wrist_travel_m);
  const GraspAdapter adapter(ctx.actions, method.predictor, classifier, ctx.config.adaption);
  const ChooseAction random =
      RandomActionChooser(ctx.actions.size(), DeriveSeed(seed, "random-actions", 0));
  const AdaptionResult result = adapter.Run(
      attempt.reading,
      [&](const Action& action) {
        attempt = scene.ExecuteAction(action.p_H);
        return attempt.reading;
      },
      random);
  return {LiftOutcome(scene, attempt.closing), result.num_iterations(), result.final_p};
}

// Upper bound that costs real grasps: try every action physically from the identical state.
OracleBaselineRecord OracleBranch(const PipelineContext& ctx, const sim::ObjectModel& model,
                                  std::uint64_t seed, const Start& start, bool without_stable) {
  OracleBaselineRecord oracle;
  bool any = without_stable;
  for (const Action& action : ctx.actions.actions()) {
    sim::GraspScene scene(ctx.assets, model, seed);
    scene.Grasp(start.X_WH, start.opening_m, start.wrist_travel_m);
    const sim::GraspAttempt moved = scene.ExecuteAction(action.p_H);
    const BranchOutcome outcome = LiftOutcome(scene, moved.closing);
    any = any || outcome == BranchOutcome::kStable;
    oracle.tried[action.name] = outcome;
  }
  oracle.outcome = any ? BranchOutcome::kStable : BranchOutcome::kNoneStable;
  return oracle;
}

// Failing to plan fails both branches: the trial counts, it is not excluded.
void NoPlan(const GraspPlan& plan, PairedTrialRecord& record) {
  record.plan_status = PlanStatusRecord::Of(plan);
  record.prototype = -1;
  record.initial = {0.0, false, std::nullopt, {}};
  record.without = BranchOutcome::kNoGraspPlanned;
  record.with.outcome = BranchOutcome::kNoGraspPlanned;
  record.with.final_p = 0.0;
  record.with.stop = std::nullopt;
}

}  // namespace

PairedTrialRecord RunPairedTrial(const PipelineContext& ctx, const TestMethod& method,
                                 const TrialKey& key, TrialSnapshots& snapshots) {
  const std::uint64_t seed = StageSeed(ctx, "test", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  PairedTrialRecord record;
  record.key = key.key;
  record.object = key.object;
  record.seed_index = key.seed_index;
  record.seed = seed;
  record.stable_threshold = ctx.config.adaption.stable_threshold;
  sim::GraspScene scene(ctx.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const GraspPlan plan = method.planner.PlanInScene(ObserveScene(ctx, scene), plan_rng);
  if (plan.status != GraspPlanStatus::kOk) {
    snapshots.Take(scene, "no_plan", "no grasp planned: " + std::string(ToString(plan.status)),
                   nullptr);
    NoPlan(plan, record);
    return record;
  }
  const Eigen::Isometry3d X_WH = ctx.hand_frame.HandPose(plan.X_WA);

  // Branch A, "without corrections": estimate, then lift at once.
  // Preshape: the hand fully open (it closes until stall, whatever the prototype's opening).
  const double opening_m = ctx.planner_hand().max_opening_m;
  const sim::GraspAttempt initial = scene.Grasp(X_WH, opening_m, plan.max_wrist_travel_m);
  const Start start{X_WH, opening_m, plan.max_wrist_travel_m, initial.reading};
  const StabilityEstimator& classifier = method.stability.ForPrototype(plan.prototype_id);
  const double p0 = Estimate(classifier, initial.reading);
  snapshots.Take(scene, "initial", "initial grasp", &initial.reading, p0);
  record.without = LiftOutcome(scene, initial.closing);
  snapshots.Take(scene, "without_lift", "without: lift " + ToString(record.without), nullptr);
  record.prototype = plan.prototype_id;
  record.plan = PlanRecord{plan.score, PoseRecord::Of(plan.X_WA), plan.preshape_opening_m,
                           plan.grasp_type, plan.max_wrist_travel_m};
  record.initial = {p0, initial.closing.touching(), std::vector<double>{}, {}};
  for (std::size_t k = 0; k < initial.reading.pads.size(); ++k)
    record.initial.pad_sums->push_back(initial.reading.PadSum(static_cast<int>(k)));
  for (int link : initial.closing.pressing_links_at_reading)
    record.initial.touching_links.push_back(ctx.assets.hand.links.at(link).name);
  if (record.predicted_stable()) {
    // Predicted stable: the paper lifts at once in both procedures; the branches are identical.
    record.with.outcome = record.without;
    record.with.final_p = p0;
    record.with.stop = AdaptionStop::kStable;
    return record;
  }
  // Branch B, "with corrections", from the identical state.
  record.with = AdaptBranch(ctx, method, classifier, method.predictor, true, model, seed, start,
                            snapshots.enabled() ? &snapshots : nullptr);
  if (ctx.config.baselines) {
    record.baselines = BaselinesRecord{
        RandomBranch(ctx, method, classifier, model, seed, start),
        AdaptBranch(ctx, method, classifier, method.naive, false, model, seed, start),
        OracleBranch(ctx, model, seed, start, record.without == BranchOutcome::kStable)};
  }
  return record;
}

nlohmann::json PairedTrial(const PipelineContext& ctx, const TestMethod& method,
                           const TrialKey& key, const std::filesystem::path& snapshot_dir) {
  TrialSnapshots snapshots(snapshot_dir, key.object);
  const PairedTrialRecord record = RunPairedTrial(ctx, method, key, snapshots);
  snapshots.WriteSheet(record.plan ? 4 : 0);  // a trial without a plan has one panel
  return record;
}

}  // namespace grasp::cli
