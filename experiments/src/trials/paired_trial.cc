// Stage 5 of the reproduction: one paired test trial with its method rows (trials/paired_trial.h),
// written as a PairedTrialRecord (records/paired_trial_record.h).
#include "trials/paired_trial.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/prediction_metrics.h"
#include "grasp/adaption/random_action_chooser.h"
#include "grasp/adaption/vision_adapter.h"
#include "grasp/common/random.h"
#include "grasp_sim/scene/failure_anatomy.h"
#include "records/paired_trial_record.h"
#include "trials/test_lift_steps.h"
#include "trials/trial_snapshots.h"
#include "trials/trial_steps.h"

namespace grasp::cli {
namespace {

// How a branch that ends with the grasp `last` ended: the lift test's outcome (nothing is lifted
// when the closing touched nothing, trial_steps.h), and why it failed when it did.
struct Lifted {
  BranchOutcome outcome = BranchOutcome::kSimFault;
  sim::FailureAnatomy anatomy;
  /// The anatomy's record when the lift did not hold, else nullopt.
  std::optional<AnatomyRecord> Failure(const sim::HandDescription& hand) const {
    if (outcome == BranchOutcome::kStable) return std::nullopt;
    return AnatomyRecord::Of(anatomy, hand);
  }
};

// `scene` may be null when `last` does not touch the object (nothing is lifted then).
Lifted LiftAndAnalyse(sim::GraspScene* scene, const sim::GraspAttempt& last) {
  const std::optional<sim::LiftResult> lift = LiftIfTouching(scene, last.closing);
  const sim::GraspStatus status = lift ? lift->status : last.closing.UnliftedOutcome();
  return {ToBranchOutcome(status),
          sim::AnalyseGrasp(last.closing, last.reading, lift ? &*lift : nullptr)};
}

double Estimate(const StabilityEstimator& classifier, const TactileReading& reading) {
  return classifier.ProbabilityStable(reading.ToFeatureVector());
}

// What every row of one trial shares: the trial's setup and settings, its object and seed,
// the planned grasp, and what branch A ("without") saw and got.
struct TrialStart {
  const TrialSetup& setup;
  const PairedTrialSettings& settings;
  const TestMethod& method;
  const std::string& key;
  const sim::ObjectModel& model;
  std::uint64_t seed = 0;
  Eigen::Isometry3d X_WH;
  double opening_m = 0.0;
  double wrist_travel_m = 0.0;
  TactileReading reading;                ///< branch A's reading
  const StabilityEstimator& classifier;  ///< the planned prototype's
  double p0 = 0.0;                       ///< its estimate of `reading`
  BranchOutcome without = BranchOutcome::kSimFault;
  std::optional<AnatomyRecord> without_anatomy;
  /// The vision rows' (docs/vision.md): the initial placement's commanded pose (the robot knows
  /// only X_WH, BelievedHandPose), the initial view's shape context, the planned prototype's
  /// vision classifier (null without a vision model) and its estimate of `reading` (NaN then).
  Eigen::Isometry3d X_WH_commanded = Eigen::Isometry3d::Identity();
  ShapeContext view;
  const StabilityEstimator* vision_classifier = nullptr;
  double p0_vision = std::numeric_limits<double>::quiet_NaN();
  bool initial_touching = false;  ///< branch A's closing touched the object (it was lifted)

  /// The row's estimate of the initial grasp: the vision classifier's for vision rows.
  double P0(const MethodRow& row) const { return row.vision ? p0_vision : p0; }
  bool predicted_stable(const MethodRow& row) const {
    return P0(row) > settings.adaption.stable_threshold;
  }
  // The vision loop on the shape context `shape` with the vision classifier `vision`.
  VisionAdapter Vision(const StabilityEstimator& vision, const ShapeContext& shape,
                       const GraspAdapterSettings& loop) const {
    return VisionAdapter(setup.actions, method.predictor, method.naive, vision,
                         method.vision->features().context(), shape, loop);
  }
  // The adapter's stop rule 2: some pad has a taxel above the contact threshold.
  bool InContact(const TactileReading& r) const {
    return r.AnyPadInContact(settings.adaption.contact_threshold);
  }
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

std::vector<StepRecord> StepsOf(const AdaptionResult& result) {
  std::vector<StepRecord> steps;
  for (const AdaptionStep& s : result.steps) {
    steps.push_back({s.a, s.b1, s.b2, s.action.name, s.predicted_p});
  }
  return steps;
}

// One move of a branch on the trial's saved state: an action (open, translate by p_H, close;
// the regrasps too), or a test lift (docs/test_lift.md).
struct Move {
  bool test_lift = false;
  Eigen::Vector3d p_H = Eigen::Vector3d::Zero();

  static Move Action(const Eigen::Vector3d& p_H) { return {false, p_H}; }
  static Move TestLift() { return {true, Eigen::Vector3d::Zero()}; }
  bool operator<(const Move& o) const {
    if (test_lift != o.test_lift) return test_lift < o.test_lift;
    return std::lexicographical_compare(p_H.data(), p_H.data() + 3, o.p_H.data(), o.p_H.data() + 3);
  }
};
// A branch's moves, in order.
using Moves = std::vector<Move>;

// The trial's branch tree (docs/protocol.md, "One saved state"): every branch starts from the
// state saved after branch A's reading, and every move and every lift test starts from a scene
// restored from the state its moves led to. A sequence of moves, and its lift, is therefore
// simulated once per trial, whichever rows (the ceiling, the oracle, the loops) reach it: the
// same state gives the same bytes, so a row that reaches it again gets what the first got.
class Branches {
 public:
  Branches(const TrialSetup& setup, const sim::ObjectModel& model, const std::string& key,
           const sim::SceneState& saved, const sim::GraspAttempt& initial)
      : setup_(setup), model_(model), key_(key) {
    nodes_.emplace(Moves{}, Node{saved, initial, std::nullopt, std::nullopt});
  }

  // The grasp after `moves` (each executed on the state before it; a test lift keeps the
  // reading point).
  const sim::GraspAttempt& After(const Moves& moves) { return NodeAt(moves).last; }
  // The test lift that ends `moves` (Move::TestLift()).
  const TestLiftStep& TestLiftAt(const Moves& moves) { return *NodeAt(moves).test_lift; }

  // A scene in the state after `moves`, for a row that goes on by itself (a re-plan, a test
  // lift, snapshots). Throws std::logic_error when a restore differs from the first of its state.
  std::unique_ptr<sim::GraspScene> SceneAt(const Moves& moves) { return Restore(NodeAt(moves)); }

  // The lift test of the grasp after `moves` and its analysis; `lifted` sees the scene after
  // the lift when it is simulated (the first time). A reused lift counts as a judged grasp
  // (CountReusedGrasp) unless it is a try (the ceiling's, the oracle's: `is_try`) asked for by
  // a try before: the tries always shared their sequences.
  const Lifted& Lift(const Moves& moves, bool is_try = false,
                     const std::function<void(sim::GraspScene&, const Lifted&)>& lifted = {}) {
    const bool tried_before = is_try && !tried_.insert(moves).second;
    if (auto found = lifted_.find(moves); found != lifted_.end()) {
      if (!tried_before) CountReusedGrasp();
      return found->second;
    }
    Node& node = NodeAt(moves);
    // A grasp that touches nothing (or faulted) is judged without a lift, and without a scene.
    const std::unique_ptr<sim::GraspScene> scene =
        node.last.closing.touching() || lifted ? Restore(node) : nullptr;
    const Lifted& out =
        lifted_.emplace(moves, LiftAndAnalyse(scene.get(), node.last)).first->second;
    if (lifted) lifted(*scene, out);
    return out;
  }

 private:
  struct Node {
    sim::SceneState state;
    sim::GraspAttempt last;
    std::optional<TestLiftStep> test_lift;  // when the last move is a test lift
    std::optional<std::uint64_t> digest;    // of the first scene restored from it

    bool faulted() const {
      return last.closing.status == sim::ClosingStatus::kSimFault ||
             (test_lift && test_lift->sim_status != sim::SimStatus::kOk);
    }
  };

  Node& NodeAt(const Moves& moves) {
    if (auto found = nodes_.find(moves); found != nodes_.end()) return found->second;
    Node& parent = NodeAt(Moves(moves.begin(), moves.end() - 1));
    // A fault ends the branch: the world is not to be used again, and every move after it
    // faults too (as an action on a faulted world would).
    if (parent.faulted()) return nodes_.emplace(moves, parent).first->second;
    const std::unique_ptr<sim::GraspScene> scene = Restore(parent);
    Node node{sim::SceneState{}, parent.last, std::nullopt, std::nullopt};
    if (moves.back().test_lift) {
      node.test_lift = RunTestLift(*scene, parent.last.reading, setup_.test_lift);
    } else {
      node.last = scene->ExecuteAction(moves.back().p_H);
    }
    node.state = scene->Save();
    return nodes_.emplace(moves, std::move(node)).first->second;
  }

  std::unique_ptr<sim::GraspScene> Restore(Node& node) {
    auto scene = std::make_unique<sim::GraspScene>(setup_.assets, model_, node.state);
    const std::uint64_t digest = scene->Save().Digest();
    if (!node.digest) node.digest = digest;
    if (digest != *node.digest) {
      throw std::logic_error("trial '" + key_ +
                             "': a scene restored from a saved state differs from the first "
                             "restored from it (the restore is not deterministic)");
    }
    return scene;
  }

  const TrialSetup& setup_;
  const sim::ObjectModel& model_;
  const std::string& key_;
  std::map<Moves, Node> nodes_;
  std::map<Moves, Lifted> lifted_;
  std::set<Moves> tried_;  // the tries' sequences
};

// What the paper's row records beyond a row's record: the prediction checks and the panels.
struct RowExtras {
  /// Check every executed action's prediction against the true next reading
  /// (PredictionCheckRecord).
  bool check_predictions = false;
  /// Panels before each action (with its arrow), of the final grasp and of the lift; may be null.
  TrialSnapshots* snapshots = nullptr;
};

// One row's run: its record, whether it acted (or lifted the initial grasp at once) and, when
// asked, the prediction checks of its executed actions.
struct RowRun {
  MethodRowRecord record;
  bool acted = false;
  std::vector<std::map<std::string, PredictionCheckRecord>> checks;
};

// The hand of one acting row: its scene, the grasp it holds (if any) and the classifier of that
// grasp's prototype (the vision classifier for vision rows); for vision rows also the view the
// grasp was planned on and its placement (planned and commanded pose, BelievedHandPose).
struct RowHand {
  Branches* branches = nullptr;
  /// The row's moves on the trial's branch tree; nullopt once it left the tree (a re-plan) and
  /// its own `scene` goes on.
  std::optional<Moves> moves = Moves{};
  std::unique_ptr<sim::GraspScene> scene;
  sim::GraspAttempt last;
  bool holding = true;  // false after a re-plan that found no grasp: the hand is parked
  const StabilityEstimator* classifier = nullptr;
  ShapeContext view;
  Eigen::Isometry3d X_WH_planned = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WH_commanded = Eigen::Isometry3d::Identity();

  // Executes the action `p_H` on the grasp the hand holds.
  void Execute(const Eigen::Vector3d& p_H) {
    if (!moves) {
      last = scene->ExecuteAction(p_H);
      return;
    }
    moves->push_back(Move::Action(p_H));
    last = branches->After(*moves);
  }
  // The scene in the hand's state (for snapshots; on the tree a restored copy of it).
  sim::GraspScene& Scene() {
    if (moves) scene = branches->SceneAt(*moves);
    return *scene;
  }
  // Leaves the tree: the row's own scene goes on from the hand's state.
  sim::GraspScene& Leave() {
    if (moves) scene = branches->SceneAt(*moves);
    moves.reset();
    return *scene;
  }
  // The lift test of the grasp the hand holds.
  Lifted Lift() { return moves ? branches->Lift(*moves) : LiftAndAnalyse(scene.get(), last); }

  // Where the robot believes the hand of `attempt` is.
  Eigen::Isometry3d Believed(const sim::GraspAttempt& attempt) const {
    return BelievedHandPose(X_WH_planned, X_WH_commanded, attempt.closing.X_WH_reading);
  }
  // The row's estimate of the grasp the hand holds, by the hand's classifier (with the grasp's
  // shape context for a vision row).
  double EstimateFor(const TrialStart& start, const MethodRow& row) const {
    if (!row.vision) return Estimate(*classifier, last.reading);
    return start.Vision(*classifier, view, start.settings.adaption)
        .Estimate(last.reading, Believed(last));
  }
};

// The vision loop of `row` (eq. 5 or random among its candidates) on the hand's k-th grasp.
AdaptionResult RunVisionLoop(const TrialStart& start, const MethodRow& row, int k, RowHand& hand) {
  GraspAdapterSettings settings = start.settings.adaption;
  const auto index = static_cast<std::uint64_t>(k);
  settings.seed = DeriveSeed(start.seed, "adaption/vision", index);
  const VisionAdapter adapter = start.Vision(*hand.classifier, hand.view, settings);
  const ExecuteVisionAction execute = [&](const Action& action) {
    hand.Execute(action.p_H);
    return VisionGrasp{hand.last.reading, hand.Believed(hand.last)};
  };
  const VisionGrasp grasp{hand.last.reading, hand.Believed(hand.last)};
  if (row.policy == RowPolicy::kRandom) {
    return adapter.RunRandom(grasp, execute,
                             DeriveSeed(start.seed, "vision-random-actions", index));
  }
  return adapter.Run(grasp, execute);
}

// The loop (eq. 4 and 5, or random actions; the adapter's stop rules) of `row` on the grasp the
// hand holds, its k-th grasp. Executes the chosen actions, updating hand.last.
AdaptionResult RunLoop(const TrialStart& start, const MethodRow& row, int k, RowHand& hand,
                       const RowExtras& extras, RowRun& run) {
  if (row.vision) return RunVisionLoop(start, row, k, hand);
  const bool naive = row.policy == RowPolicy::kEq5 && row.predictor == RowPredictor::kNaive;
  const ReadingPredictor& predictor = naive ? start.method.naive : start.method.predictor;
  GraspAdapterSettings settings = start.settings.adaption;
  const auto index = static_cast<std::uint64_t>(k);
  if (row.policy == RowPolicy::kEq5) {
    settings.seed = DeriveSeed(start.seed, "adaption/" + predictor.name(), index);
  }
  const GraspAdapter adapter(start.setup.actions, predictor, *hand.classifier, settings);
  int step = 0;
  const ExecuteAction execute = [&](const Action& action) {
    if (extras.snapshots != nullptr) {
      ++step;
      extras.snapshots->Take(hand.Scene(), "correction" + std::to_string(step),
                             row.name + ": correction " + std::to_string(step) + " " + action.name,
                             &hand.last.reading, Estimate(*hand.classifier, hand.last.reading),
                             action.p_H);
    }
    const TactileReading before = hand.last.reading;
    hand.Execute(action.p_H);
    if (extras.check_predictions) {
      run.checks.push_back(PredictionCheck(start.method, *hand.classifier, before, action,
                                           hand.last.reading, start.seed, settings.num_samples));
    }
    return hand.last.reading;
  };
  if (row.policy == RowPolicy::kRandom) {
    const ChooseAction random = RandomActionChooser(
        start.setup.actions.size(), DeriveSeed(start.seed, "random-actions", index));
    return adapter.Run(hand.last.reading, execute, random);
  }
  return adapter.Run(hand.last.reading, execute);
}

// Re-plan k of `row` (records/method_row.h): retract, a new view, a new plan, a new grasp, and
// the row's loop on it. Returns whether the row's grasp has still lost contact (or no grasp was
// planned); sets `fault` when the simulation faulted (the row ends: sim_fault).
bool Replan(const TrialStart& start, const MethodRow& row, int k, RowHand& hand,
            std::vector<ReplanRecord>& replans, double& final_p, bool& fault, RowRun& run) {
  // A grasp or an action that faulted left a world not to be used again; so does a retract that
  // faults. Neither is a re-plan of the record.
  const bool faulted = hand.holding && hand.last.closing.status == sim::ClosingStatus::kSimFault;
  if (faulted || (hand.holding && hand.Leave().Retract() != sim::SimStatus::kOk)) {
    fault = true;
    return true;
  }
  hand.holding = false;
  ReplanRecord& replan = replans.emplace_back();
  const PerceivedScene view = ObserveScene(start.setup, *hand.scene, k);
  Rng plan_rng(DeriveSeed(start.seed, "plan", static_cast<std::uint64_t>(k)));
  const GraspPlan plan = start.method.planner.PlanInScene(view, plan_rng);
  replan.plan = PlanStatusRecord::Of(plan);
  if (plan.status != GraspPlanStatus::kOk) return true;
  hand.X_WH_planned = start.setup.hand_frame.HandPose(plan.X_WA);
  hand.last = hand.scene->Grasp(hand.X_WH_planned, start.opening_m, plan.max_wrist_travel_m);
  hand.X_WH_commanded = hand.last.X_WH_commanded;
  hand.view = ViewShapeContext(start.setup, view);
  hand.holding = true;
  replan.prototype = plan.prototype_id;
  replan.closing = hand.last.closing.status;
  for (std::size_t i = 0; i < hand.last.reading.pads.size(); ++i)
    replan.pad_sums.push_back(hand.last.reading.PadSum(static_cast<int>(i)));
  replan.pad_contact = start.InContact(hand.last.reading);
  if (hand.last.closing.status == sim::ClosingStatus::kSimFault) {
    fault = true;
    return true;
  }
  if (!row.reads_estimate()) return !replan.pad_contact;
  hand.classifier = row.vision ? &start.method.vision->ForPrototype(plan.prototype_id)
                               : &start.method.stability.ForPrototype(plan.prototype_id);
  replan.p = hand.EstimateFor(start, row);
  final_p = *replan.p;
  if (!row.has_loop()) return !replan.pad_contact;
  const AdaptionResult result = RunLoop(start, row, k, hand, RowExtras{}, run);
  replan.iterations = StepsOf(result);
  replan.stop = result.stop;
  final_p = result.final_p;
  return result.stop == AdaptionStop::kLostContact;
}

// A row that does not act on this trial lifts the initial grasp at once: the lift of "without".
RowRun AtOnce(const TrialStart& start, const MethodRow& row) {
  RowRun run;
  MethodRowRecord& r = run.record;
  r.outcome = start.without;
  r.anatomy = start.without_anatomy;
  if (row.reads_estimate()) r.initial_p = start.P0(row);
  if (row.has_loop()) {  // it gated on the estimate: stop rule 1
    r.final_p = start.P0(row);
    r.stop = AdaptionStop::kStable;
  }
  if (row.replan_on_lost_contact) r.replans.emplace();
  if (row.policy == RowPolicy::kTestLift) r.test_lifts.emplace();  // nothing held to test
  return run;
}

// Whether `row` acts on the trial: a row that reads the estimate gates on it (a grasp predicted
// stable is lifted at once); a row without actions acts only to re-plan on lost contact.
bool RowActs(const TrialStart& start, const MethodRow& row) {
  if (row.reads_estimate() && start.predicted_stable(row)) return false;
  if (row.policy == RowPolicy::kNone) {
    return row.replan_on_lost_contact && !start.InContact(start.reading);
  }
  if (row.policy == RowPolicy::kTestLift) return start.initial_touching;
  return true;
}

// The moves of a sequence of actions (indices into the action set).
Moves MovesOf(const TrialStart& start, const std::vector<int>& sequence) {
  Moves moves;
  for (int i : sequence) moves.push_back(Move::Action(start.setup.actions.actions().at(i).p_H));
  return moves;
}

// The oracle: every single action tried physically from the identical state; stable when one
// of them, or the lift without one, held. An upper bound that costs real grasps.
RowRun OracleRow(const TrialStart& start, Branches& branches) {
  RowRun run;
  run.acted = true;
  MethodRowRecord& r = run.record;
  r.initial_p = start.p0;
  r.tried.emplace();
  bool any = start.without == BranchOutcome::kStable;
  const std::vector<Action>& actions = start.setup.actions.actions();
  for (int i = 0; i < static_cast<int>(actions.size()); ++i) {
    const BranchOutcome outcome = branches.Lift(MovesOf(start, {i}), true).outcome;
    any = any || outcome == BranchOutcome::kStable;
    (*r.tried)[actions[static_cast<std::size_t>(i)].name] = outcome;
  }
  r.outcome = any ? BranchOutcome::kStable : BranchOutcome::kNoneStable;
  return run;
}

// A test-lift row (records/method_row.h, kTestLift; docs/test_lift.md) on the initial grasp:
// test lift, and on a detected rotation a regrasp along y_H by the row's rule (executed like an
// action: open, translate, close; none shorter than kMinRegraspMoveM), up to
// test_lift.max_regrasps times; then the lift test of the last grasp, judged from its reading
// point, so the test lifts' motion counts. A test lift that drops the object ends the row:
// dropped.
RowRun TestLiftRow(const TrialStart& start, const MethodRow& row, Branches& branches) {
  RowRun run;
  run.acted = true;
  MethodRowRecord& r = run.record;
  r.test_lifts.emplace();
  Moves moves;
  sim::GraspAttempt last = branches.After(moves);
  const TestLiftSettings& settings = start.setup.test_lift;
  const double pitch_m = start.setup.assets.tactile_layout().pitch_m;
  Rng random(DeriveSeed(start.seed, "regrasp-random", 0));
  for (int k = 0;; ++k) {
    moves.push_back(Move::TestLift());
    const TestLiftStep& step = branches.TestLiftAt(moves);
    if (step.sim_status != sim::SimStatus::kOk) {
      r.outcome = BranchOutcome::kSimFault;
      return run;
    }
    TestLiftRecord& t = r.test_lifts->emplace_back();
    t.truth = step.truth;
    t.estimate = start.method.turn->Classify(step.reading, pitch_m);
    if (!step.truth.held) {  // the test lift dropped it: the row fails
      r.outcome = BranchOutcome::kDropped;
      return run;
    }
    if (t.estimate.turn != TurnClass::kRotation || k == settings.max_regrasps) break;
    // Where the robot believes its hand is, and the view's object relative to the grasp.
    const Eigen::Isometry3d believed =
        BelievedHandPose(start.X_WH, start.X_WH_commanded, last.closing.X_WH_reading);
    const Eigen::Vector3d c_H = GraspCentre_H(last.reading);
    const double u = random.Uniform(0.0, 1.0);
    const double move =
        RegraspMove(row.regrasp, t.estimate, step.reading.load_top, settings.min_force_n,
                    start.view.EndsAlongY(believed, c_H), start.view.SignedOffsetY(believed, c_H),
                    settings.regrasp_margin_m, u);
    if (std::abs(move) < kMinRegraspMoveM) break;  // no room to move: lift this grasp
    t.move_m = move;
    moves.push_back(Move::Action(Eigen::Vector3d(0.0, move, 0.0)));
    last = branches.After(moves);
    if (!last.closing.touching()) break;
  }
  const Lifted& lifted = branches.Lift(moves);
  r.outcome = lifted.outcome;
  r.anatomy = lifted.Failure(start.setup.assets.hand);
  return run;
}

// The one function that runs a method row from the trial's start (records/method_row.h), lifts
// its last grasp and judges it (LiftAndAnalyse).
RowRun RunRow(const TrialStart& start, const MethodRow& row, Branches& branches,
              const RowExtras& extras = {}) {
  if (!RowActs(start, row)) return AtOnce(start, row);
  if (row.policy == RowPolicy::kOracle) return OracleRow(start, branches);
  if (row.policy == RowPolicy::kTestLift) return TestLiftRow(start, row, branches);
  RowRun run;
  run.acted = true;
  MethodRowRecord& r = run.record;
  RowHand hand{.branches = &branches,
               .moves = Moves{},
               .scene = nullptr,
               .last = branches.After({}),
               .holding = true,
               .classifier = row.vision ? start.vision_classifier : &start.classifier,
               .view = start.view,
               .X_WH_planned = start.X_WH,
               .X_WH_commanded = start.X_WH_commanded};
  double final_p = start.P0(row);
  bool lost = !start.InContact(hand.last.reading);
  if (row.reads_estimate()) r.initial_p = start.P0(row);
  if (row.has_loop()) {
    const AdaptionResult result = RunLoop(start, row, 0, hand, extras, run);
    r.iterations = StepsOf(result);
    r.stop = result.stop;
    final_p = result.final_p;
    lost = result.stop == AdaptionStop::kLostContact;
  }
  bool fault = false;
  if (row.replan_on_lost_contact) {
    r.replans.emplace();
    for (int k = 1; lost && !fault && k <= start.settings.replan_attempts; ++k) {
      lost = Replan(start, row, k, hand, *r.replans, final_p, fault, run);
    }
  }
  if (row.has_loop()) r.final_p = final_p;
  if (fault || !hand.holding) {
    r.outcome = fault ? BranchOutcome::kSimFault : BranchOutcome::kNoGraspPlanned;
    return run;
  }
  TrialSnapshots* snapshots = extras.snapshots;
  if (snapshots != nullptr) {  // the lift is drawn: the row lifts in a scene of its own
    snapshots->Take(hand.Leave(), "final", row.name + ": final grasp", &hand.last.reading, final_p);
  }
  const Lifted lifted = hand.Lift();
  r.outcome = lifted.outcome;
  r.anatomy = lifted.Failure(start.setup.assets.hand);
  if (snapshots != nullptr) {
    snapshots->Take(*hand.scene, row.name + "_lift", row.name + ": lift " + ToString(r.outcome),
                    nullptr);
  }
  return run;
}

// The paper's row as the line's "with" (records/paired_trial_record.h): no anatomy nor replay
// check when it lifted at once (the line's "without" has that lift).
AdaptedBranchRecord WithRecord(RowRun run) {
  AdaptedBranchRecord with;
  MethodRowRecord& r = run.record;
  with.outcome = r.outcome;
  with.iterations = std::move(r.iterations);
  with.final_p = r.final_p.value_or(0.0);
  with.stop = r.stop;
  if (run.acted) {
    with.replay_identical = true;  // Restore checked it
    with.prediction_checks = std::move(run.checks);
    with.anatomy = std::move(r.anatomy);
  }
  return with;
}

// The action set's ceiling: every sequence of 1 to `depth` actions, shortest first, each length
// in the order of the action set (the last action varying fastest).
CeilingRecord CeilingBranch(const TrialStart& start, Branches& branches, int depth) {
  CeilingRecord ceiling;
  ceiling.depth = depth;
  const std::vector<Action>& actions = start.setup.actions.actions();
  const int n = static_cast<int>(actions.size());
  for (int length = 1; length <= depth; ++length) {
    std::vector<int> sequence(static_cast<std::size_t>(length), 0);
    while (true) {
      const Lifted& lifted = branches.Lift(MovesOf(start, sequence), true);
      CeilingTryRecord t;
      for (int i : sequence) t.actions.push_back(actions[static_cast<std::size_t>(i)].name);
      t.outcome = lifted.outcome;
      t.category = lifted.anatomy.category;
      if (t.outcome == BranchOutcome::kStable && !ceiling.rescued_at) ceiling.rescued_at = length;
      ceiling.tries.push_back(std::move(t));
      int k = length - 1;  // the next sequence: count in base n
      while (k >= 0 && ++sequence[static_cast<std::size_t>(k)] == n)
        sequence[static_cast<std::size_t>(k--)] = 0;
      if (k < 0) break;
    }
  }
  ceiling.outcome = ceiling.rescued_at ? BranchOutcome::kStable : BranchOutcome::kNoneStable;
  return ceiling;
}

// Failing to plan fails both branches and every row: the trial counts, it is not excluded.
void NoPlan(const GraspPlan& plan, const PairedTrialSettings& settings, PairedTrialRecord& record) {
  record.plan_status = PlanStatusRecord::Of(plan);
  record.prototype = -1;
  record.initial = {0.0, false, std::nullopt, {}};
  record.without = BranchOutcome::kNoGraspPlanned;
  record.with.outcome = BranchOutcome::kNoGraspPlanned;
  record.with.final_p = 0.0;
  record.with.stop = std::nullopt;
  for (const MethodRow& row : settings.methods) {
    record.methods[row.name].outcome = BranchOutcome::kNoGraspPlanned;
  }
}

// The line's plan and initial grasp of branch A.
void RecordInitial(const TrialSetup& setup, const GraspPlan& plan, const sim::GraspAttempt& initial,
                   double p0, PairedTrialRecord& record) {
  record.prototype = plan.prototype_id;
  record.plan = PlanRecord{plan.score, PoseRecord::Of(plan.X_WA), plan.preshape_opening_m,
                           plan.grasp_type, plan.max_wrist_travel_m};
  record.initial = {p0, initial.closing.touching(), std::vector<double>{}, {}};
  for (std::size_t k = 0; k < initial.reading.pads.size(); ++k)
    record.initial.pad_sums->push_back(initial.reading.PadSum(static_cast<int>(k)));
  for (int link : initial.closing.pressing_links_at_reading)
    record.initial.touching_links.push_back(setup.assets.hand.links.at(link).name);
}

}  // namespace

PairedTrialRecord RunPairedTrial(const TrialSetup& setup, const TestMethod& method,
                                 const PairedTrialSettings& settings, const TrialKey& key,
                                 TrialSnapshots& snapshots) {
  for (const MethodRow& row : settings.methods) {
    if (row.policy == RowPolicy::kTestLift && method.turn == nullptr) {
      throw std::invalid_argument("method row '" + row.name +
                                  "' needs the turn detector (turn_detector.json), which this run "
                                  "does not have");
    }
    if (row.vision && method.vision == nullptr) {
      throw std::invalid_argument("method row '" + row.name +
                                  "' needs the vision classifier (vision_stability_model.json), "
                                  "which this run does not have");
    }
  }
  const std::uint64_t seed = StageSeed(setup, "test", key);
  const sim::ObjectModel model = setup.library.Load(key.object);
  PairedTrialRecord record;
  record.key = key.key;
  record.object = key.object;
  record.seed_index = key.seed_index;
  record.seed = seed;
  sim::GraspScene scene(setup.assets, model, seed);
  Rng plan_rng(DeriveSeed(seed, "plan", 0));
  const PerceivedScene view = ObserveScene(setup, scene);
  const GraspPlan plan = method.planner.PlanInScene(view, plan_rng);
  if (plan.status != GraspPlanStatus::kOk) {
    snapshots.Take(scene, "no_plan", "no grasp planned: " + std::string(ToString(plan.status)),
                   nullptr);
    NoPlan(plan, settings, record);
    return record;
  }
  const Eigen::Isometry3d X_WH = setup.hand_frame.HandPose(plan.X_WA);

  // Branch A, "without corrections": estimate, then lift at once.
  // Preshape: the hand fully open (it closes until stall, whatever the prototype's opening).
  const double opening_m = setup.planner_hand().max_opening_m;
  const sim::GraspAttempt initial = scene.Grasp(X_WH, opening_m, plan.max_wrist_travel_m);
  const StabilityEstimator& classifier = method.stability.ForPrototype(plan.prototype_id);
  const double p0 = Estimate(classifier, initial.reading);
  snapshots.Take(scene, "initial", "initial grasp", &initial.reading, p0);
  // Every branch, this one first, starts from the state saved after the reading
  // (docs/protocol.md, "One saved state").
  Branches branches(setup, model, key.key, scene.Save(), initial);
  const Lifted& without = branches.Lift({}, false, [&](sim::GraspScene& lifted, const Lifted& out) {
    snapshots.Take(lifted, "without_lift", "without: lift " + ToString(out.outcome), nullptr);
  });
  record.without = without.outcome;
  record.without_anatomy = without.Failure(setup.assets.hand);
  RecordInitial(setup, plan, initial, p0, record);

  // Every row from the identical state: the action set's ceiling on a failure, the paper's row,
  // then the config's rows.
  TrialStart start{.setup = setup,
                   .settings = settings,
                   .method = method,
                   .key = key.key,
                   .model = model,
                   .seed = seed,
                   .X_WH = X_WH,
                   .opening_m = opening_m,
                   .wrist_travel_m = plan.max_wrist_travel_m,
                   .reading = initial.reading,
                   .classifier = classifier,
                   .p0 = p0,
                   .without = record.without,
                   .without_anatomy = record.without_anatomy,
                   .X_WH_commanded = initial.X_WH_commanded,
                   .view = ViewShapeContext(setup, view),
                   .vision_classifier = nullptr,
                   .p0_vision = std::numeric_limits<double>::quiet_NaN(),
                   .initial_touching = initial.closing.touching()};
  if (method.vision != nullptr) {
    start.vision_classifier = &method.vision->ForPrototype(plan.prototype_id);
    start.p0_vision =
        start.Vision(*start.vision_classifier, start.view, settings.adaption)
            .Estimate(initial.reading,
                      BelievedHandPose(X_WH, initial.X_WH_commanded, initial.closing.X_WH_reading));
  }
  if (record.without != BranchOutcome::kStable && settings.ceiling_depth > 0) {
    record.ceiling = CeilingBranch(start, branches, settings.ceiling_depth);
  }
  record.with = WithRecord(
      RunRow(start, PaperRow(), branches,
             {.check_predictions = true, .snapshots = snapshots.enabled() ? &snapshots : nullptr}));
  for (const MethodRow& row : settings.methods) {
    record.methods[row.name] = RunRow(start, row, branches).record;
  }
  return record;
}

nlohmann::json PairedTrial(const TrialSetup& setup, const TestMethod& method,
                           const PairedTrialSettings& settings, const TrialKey& key,
                           const std::filesystem::path& snapshot_dir) {
  TrialSnapshots snapshots(snapshot_dir, key.object);
  const PairedTrialRecord record = RunPairedTrial(setup, method, settings, key, snapshots);
  snapshots.WriteSheet(record.plan ? 4 : 0);  // a trial without a plan has one panel
  return record;
}

}  // namespace grasp::cli
