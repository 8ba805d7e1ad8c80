// Stage 5 of the reproduction: one paired test trial with its baselines (trial_functions.h).
#include <algorithm>
#include <functional>
#include <utility>

#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/prediction_metrics.h"
#include "grasp/adaption/random_action_chooser.h"
#include "grasp/common/random.h"
#include "trial_functions.h"
#include "trial_snapshots.h"
#include "trial_steps.h"

namespace grasp::cli {
namespace {

// The outcome name of a branch that ends with `last_grasp` (trial_steps.h).
std::string LiftOutcome(sim::GraspScene& scene, const sim::ClosingResult& last_grasp) {
  return sim::ToString(LiftIfHeld(scene, last_grasp));
}

double Estimate(const StabilityEstimator& classifier, const TactileReading& reading) {
  return classifier.ProbabilityStable(reading.ToFeatureVector());
}

// The planned grasp replayed on a fresh scene: the identical state every branch starts from.
struct Start {
  Eigen::Isometry3d X_WH;
  double opening_m = 0.0;
  TactileReading reading;  ///< branch A's reading: every replay must reproduce it bit for bit
};

// Ground truth of one executed action: the predictors' error against the true next reading.
nlohmann::json PredictionCheck(const TestMethod& method, const StabilityEstimator& classifier,
                               const TactileReading& before, const Action& action,
                               const TactileReading& after, std::uint64_t seed, int m) {
  nlohmann::json j;
  for (const ReadingPredictor* p :
       std::initializer_list<const ReadingPredictor*>{&method.predictor, &method.naive}) {
    Rng rng(DeriveSeed(seed, "prediction-check/" + p->name(), 0));
    const PredictionMetrics metrics =
        EvaluatePrediction(p->Predict(before, action), after, classifier, m, rng);
    j[p->name()] = {{"rmse_taxels", metrics.rmse_taxels},
                    {"log_likelihood_per_feature", metrics.log_likelihood_per_feature},
                    {"p_predicted", metrics.p_predicted},
                    {"p_at_mean", metrics.p_at_mean},
                    {"p_truth", metrics.p_truth}};
  }
  return j;
}

// The adaption loop (eq. 4, 5) with `predictor`, then the lift. Records a, b1, b2 per step and,
// for the method's own predictor, the prediction error against the truth. `snapshots` (may be
// null) gets a panel before each action (with its arrow), of the final grasp and of the lift.
nlohmann::json AdaptBranch(const PipelineContext& ctx, const TestMethod& method,
                           const StabilityEstimator& classifier, const ReadingPredictor& predictor,
                           bool check_predictions, const sim::ObjectModel& model,
                           std::uint64_t seed, const Start& start,
                           TrialSnapshots* snapshots = nullptr) {
  sim::GraspScene scene(ctx.assets, model, seed);
  const sim::GraspAttempt initial = scene.Grasp(start.X_WH, start.opening_m);
  GraspAdapterSettings settings = ctx.config.adaption;
  settings.seed = DeriveSeed(seed, "adaption/" + predictor.name(), 0);
  const GraspAdapter adapter(ctx.actions, predictor, classifier, settings);
  nlohmann::json checks = nlohmann::json::array();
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
      checks.push_back(PredictionCheck(method, classifier, last.reading, action, moved.reading,
                                       seed, settings.num_samples));
    }
    last = std::move(moved);
    return last.reading;
  });
  nlohmann::json steps = nlohmann::json::array();
  for (const AdaptionStep& s : result.steps) {
    steps.push_back({{"a", s.a},
                     {"b1", s.b1},
                     {"b2", s.b2},
                     {"action", s.action.name},
                     {"predicted_p", s.predicted_p}});
  }
  if (snapshots != nullptr) {
    snapshots->Take(scene, "final", "with: final grasp", &last.reading, result.final_p);
  }
  const std::string outcome = LiftOutcome(scene, last.closing);
  if (snapshots != nullptr) snapshots->Take(scene, "with_lift", "with: lift " + outcome, nullptr);
  nlohmann::json branch = {
      {"outcome", outcome},
      {"iterations", std::move(steps)},
      {"final_p", result.final_p},
      {"stop", ToString(result.stop)},
      {"replay_identical", initial.reading.ToFeatureVector() == start.reading.ToFeatureVector()}};
  if (check_predictions) branch["prediction_checks"] = std::move(checks);
  return branch;
}

// Baseline: a uniformly random action each iteration (RandomActionChooser), with the adapter's
// stop rules on the estimate.
nlohmann::json RandomBranch(const PipelineContext& ctx, const TestMethod& method,
                            const StabilityEstimator& classifier, const sim::ObjectModel& model,
                            std::uint64_t seed, const Start& start) {
  sim::GraspScene scene(ctx.assets, model, seed);
  sim::GraspAttempt attempt = scene.Grasp(start.X_WH, start.opening_m);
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
  return {{"outcome", LiftOutcome(scene, attempt.closing)},
          {"num_iterations", result.num_iterations()},
          {"final_p", result.final_p}};
}

// Upper bound that costs real grasps: try every action physically from the identical state.
nlohmann::json OracleBranch(const PipelineContext& ctx, const sim::ObjectModel& model,
                            std::uint64_t seed, const Start& start, bool without_stable) {
  nlohmann::json tried = nlohmann::json::object();
  bool any = without_stable;
  for (const Action& action : ctx.actions.actions()) {
    sim::GraspScene scene(ctx.assets, model, seed);
    scene.Grasp(start.X_WH, start.opening_m);
    const sim::GraspAttempt moved = scene.ExecuteAction(action.p_H);
    const std::string outcome = LiftOutcome(scene, moved.closing);
    any = any || outcome == "stable";
    tried[action.name] = outcome;
  }
  return {{"outcome", any ? "stable" : "unstable"}, {"tried", std::move(tried)}};
}

nlohmann::json NoPlanLine(nlohmann::json line, const GraspPlan& plan) {
  // Failing to plan fails both branches: the trial counts, it is not excluded.
  AddPlanStatus(plan, line);
  line["prototype"] = -1;
  line["initial"] = {{"p", 0.0}, {"closed", false}};
  line["without"] = {{"outcome", "no_grasp_planned"}};
  line["with"] = {{"outcome", "no_grasp_planned"},
                  {"iterations", nlohmann::json::array()},
                  {"final_p", 0.0},
                  {"stop", "no_grasp_planned"}};
  return line;
}

}  // namespace

nlohmann::json PairedTrial(const PipelineContext& ctx, const TestMethod& method,
                           const TrialKey& key, const std::filesystem::path& snapshot_dir) {
  const std::uint64_t seed = StageSeed(ctx, "test", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  nlohmann::json line = TrialLineHeader(key, seed);
  sim::GraspScene scene(ctx.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const GraspPlan plan = method.planner.PlanInScene(ObserveScene(ctx, scene), plan_rng);
  if (plan.status != GraspPlanStatus::kOk) {
    TrialSnapshots snapshots(snapshot_dir, key.object);
    snapshots.Take(scene, "no_plan", "no grasp planned: " + std::string(ToString(plan.status)),
                   nullptr);
    snapshots.WriteSheet();
    return NoPlanLine(std::move(line), plan);
  }
  const Eigen::Isometry3d X_WH = ctx.hand_frame.HandPose(plan.X_WA);

  // Branch A, "without corrections": estimate, then lift at once.
  // Preshape: the hand fully open (it closes until stall, whatever the prototype's opening).
  const sim::GraspAttempt initial = scene.Grasp(X_WH, ctx.planner_hand().max_opening_m);
  const Start start{X_WH, ctx.planner_hand().max_opening_m, initial.reading};
  const StabilityEstimator& classifier = method.stability.ForPrototype(plan.prototype_id);
  const double p0 = Estimate(classifier, initial.reading);
  TrialSnapshots snapshots(snapshot_dir, key.object, /*columns=*/4);
  snapshots.Take(scene, "initial", "initial grasp", &initial.reading, p0);
  const std::string without = LiftOutcome(scene, initial.closing);
  snapshots.Take(scene, "without_lift", "without: lift " + without, nullptr);
  line["prototype"] = plan.prototype_id;
  line["plan"] = {
      {"score", plan.score}, {"X_WH", PoseJson(plan.X_WA)}, {"opening_m", plan.preshape_opening_m}};
  line["initial"] = {{"p", p0},
                     {"closed", initial.closing.touching()},
                     {"pad_sums", {initial.reading.PadSum(0), initial.reading.PadSum(1)}}};
  line["without"] = {{"outcome", without}};
  if (p0 > ctx.config.adaption.stable_threshold) {
    // Predicted stable: the paper lifts at once in both procedures; the branches are identical.
    line["with"] = {{"outcome", without},
                    {"iterations", nlohmann::json::array()},
                    {"final_p", p0},
                    {"stop", "stable"}};
    snapshots.WriteSheet();
    return line;
  }
  // Branch B, "with corrections", from the identical state.
  line["with"] = AdaptBranch(ctx, method, classifier, method.predictor, true, model, seed, start,
                             snapshots.enabled() ? &snapshots : nullptr);
  snapshots.WriteSheet();
  if (ctx.config.baselines) {
    line["baselines"] = {
        {"random", RandomBranch(ctx, method, classifier, model, seed, start)},
        {"naive", AdaptBranch(ctx, method, classifier, method.naive, false, model, seed, start)},
        {"oracle", OracleBranch(ctx, model, seed, start, without == "stable")}};
  }
  return line;
}

}  // namespace grasp::cli
