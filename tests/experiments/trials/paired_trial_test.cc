#include "trials/paired_trial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "experiments/trials/box_trials.h"
#include "grasp/perception/object_shape.h"
#include "test_utilities/test_utilities.h"
#include "trials/trial_steps.h"

namespace grasp::cli {
namespace {

using grasp::testing::BoxMethod;
using grasp::testing::BoxTrials;
using grasp::testing::ConstantStabilityModel;
using nlohmann::json;

// The constant classifiers' estimates: (8 + 1) / (8 + 2) and (0 + 1) / (8 + 2) (box_trials.h).
constexpr double kStableP = 0.9;
constexpr double kUnstableP = 0.1;

// Every row a config may list (records/method_row.h) but the vision rows, which need the
// vision classifier (VisionRows* below).
std::vector<std::string> kAllRows = {"random", "naive", "oracle", "replan", "paper+replan"};
std::vector<std::string> kVisionRows = {"vision", "vision+replan", "vision_random",
                                        "vision_random+replan"};

PairedTrialSettings Settings(const std::vector<std::string>& rows, int ceiling_depth = 2) {
  return {.adaption = grasp::testing::TestAdaptionSettings(),
          .methods = MethodRowsOf(rows, "test.methods"),
          .replan_attempts = 2,
          .ceiling_depth = ceiling_depth};
}

// A constant vision classifier of [x; every shape context feature] (p as ConstantStabilityModel's).
PrototypeStabilityModel ConstantVisionModel(bool stable) {
  const TactileLayout layout = BoxTrials::Get().assets().tactile_layout();
  std::vector<StabilitySample> samples;
  for (int i = 0; i < 8; ++i) {
    samples.push_back(
        {0, Eigen::VectorXd::Zero(layout.feature_dim() + ShapeContext::kDim), stable, ""});
  }
  PrototypeStabilitySettings settings;
  settings.features =
      TactileFeatureMap(TactileFeatureSet::kRawTaxels, layout, 0.02, ShapeContext::Names());
  return PrototypeStabilityModel::Train(samples, settings);
}

// The box's trial 0 with the paper's classifier at p `paper_stable` and the vision one at
// `vision_stable`, read back through the record's reader.
PairedTrialRecord RunVisionRows(bool paper_stable, bool vision_stable) {
  const BoxTrials& box = BoxTrials::Get();
  const PrototypeStabilityModel stability =
      ConstantStabilityModel(box.assets().tactile_layout(), paper_stable);
  const PrototypeStabilityModel vision = ConstantVisionModel(vision_stable);
  const json line = PairedTrial(box.setup(), BoxMethod(stability, box.planner(), &vision),
                                Settings(kVisionRows), BoxTrials::Key(0));
  const PairedTrialRecord record = line.get<PairedTrialRecord>();
  EXPECT_EQ(json(record).dump(), line.dump()) << "the line does not read back to its bytes";
  return record;
}

// The line of the box's trial `seed_index` with a classifier of constant p (stable: 0.9, else
// 0.1), read back through the record's reader; expects the reader to give the line's bytes.
PairedTrialRecord RunAndReadBack(bool stable, const PairedTrialSettings& settings,
                                 const GraspPlanner& planner = BoxTrials::Get().planner(),
                                 int seed_index = 0,
                                 const TrialSetup& setup = BoxTrials::Get().setup()) {
  const BoxTrials& box = BoxTrials::Get();
  const PrototypeStabilityModel stability =
      ConstantStabilityModel(box.assets().tactile_layout(), stable);
  const json line =
      PairedTrial(setup, BoxMethod(stability, planner), settings, BoxTrials::Key(seed_index));
  const PairedTrialRecord record = line.get<PairedTrialRecord>();
  EXPECT_EQ(json(record).dump(), line.dump()) << "the line does not read back to its bytes";
  return record;
}

// RunAndReadBack (predicted unstable) of the box's trial 0 with the hand's calibration error at
// `translation_stddev_m` per axis.
PairedTrialRecord RunWithCalibrationError(double translation_stddev_m,
                                          const PairedTrialSettings& settings) {
  const BoxTrials& box = BoxTrials::Get();
  sim::SceneAssets off = box.assets();
  off.calibration.translation_stddev_m = translation_stddev_m;
  const TrialSetup setup = box.setup();
  const TrialSetup off_setup{.assets = off,
                             .library = setup.library,
                             .hand_frame = setup.hand_frame,
                             .actions = setup.actions,
                             .perception = setup.perception,
                             .base_seed = setup.base_seed,
                             .test_lift = setup.test_lift};
  return RunAndReadBack(false, settings, box.planner(), 0, off_setup);
}

TEST(PairedTrial, PredictedStableLiftsAtOnceInEveryRow) {
  const PairedTrialSettings settings = Settings(kAllRows);
  const PairedTrialRecord r = RunAndReadBack(true, settings);
  EXPECT_EQ(r.key, BoxTrials::Key(0).key);
  EXPECT_EQ(r.seed, StageSeed(BoxTrials::Get().setup(), "test", BoxTrials::Key(0)));
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.prototype, 0);
  EXPECT_EQ(r.initial.p, kStableP);
  EXPECT_GT(r.initial.p, settings.adaption.stable_threshold);  // predicted stable
  // The paper lifts a predicted-stable grasp at once in both procedures: one lift, one outcome.
  EXPECT_EQ(r.with.outcome, r.without);
  EXPECT_TRUE(r.with.iterations.empty());
  EXPECT_EQ(r.with.final_p, kStableP);
  EXPECT_EQ(r.with.stop, AdaptionStop::kStable);
  EXPECT_FALSE(r.with.replay_identical.has_value());   // nothing was replayed
  EXPECT_FALSE(r.with.prediction_checks.has_value());  // nor predicted
  // Every other row lifts that grasp too: the rows that read the estimate gate on it, and the
  // replan row sees pads in contact. Each is the lift of "without", so each has its outcome.
  ASSERT_EQ(r.methods.size(), kAllRows.size());
  for (const auto& [name, row] : r.methods) {
    SCOPED_TRACE(name);
    EXPECT_EQ(row.outcome, r.without);
    EXPECT_FALSE(row.anatomy.has_value());  // it held
    EXPECT_FALSE(row.tried.has_value());    // the oracle tried nothing
    if (name == "replan") {
      EXPECT_FALSE(row.initial_p.has_value());  // it reads no estimate
    } else {
      EXPECT_EQ(row.initial_p, kStableP);
    }
    if (name == "random" || name == "naive" || name == "paper+replan") {
      EXPECT_TRUE(row.iterations.empty());
      EXPECT_EQ(row.stop, AdaptionStop::kStable);
      EXPECT_EQ(row.final_p, kStableP);
    }
    if (name == "replan" || name == "paper+replan") {
      ASSERT_TRUE(row.replans.has_value());
      EXPECT_TRUE(row.replans->empty());
    }
  }
  // The centred grasp of the box holds: no failure to take apart, no ceiling to measure.
  ASSERT_EQ(r.without, BranchOutcome::kStable);
  EXPECT_FALSE(r.without_anatomy.has_value());
  EXPECT_FALSE(r.ceiling.has_value());
}

TEST(PairedTrial, PredictedUnstableAdaptsByTheAdaptersStopRules) {
  const PairedTrialSettings settings = Settings({});
  const PairedTrialRecord r = RunAndReadBack(false, settings);
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.initial.p, kUnstableP);
  EXPECT_LE(r.initial.p, settings.adaption.stable_threshold);  // predicted unstable
  // The test's premise: the planned grasp touches the box with a pad, so the loop reaches its
  // first decision (stop rule 2 does not end it before).
  ASSERT_TRUE(r.initial.touches_with_pads());
  // A constant classifier scores every action as the current grasp: no action beats it (rule 4).
  EXPECT_EQ(r.with.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_TRUE(r.with.iterations.empty());
  EXPECT_EQ(r.with.final_p, kUnstableP);
  // Branch "with" replayed the initial grasp on a fresh scene and read it bit for bit as branch
  // "without" did (RunPairedTrial throws otherwise); with no action executed it lifts the same
  // grasp from the same state, so the outcome is the same too.
  EXPECT_EQ(r.with.replay_identical, true);
  EXPECT_EQ(r.with.outcome, r.without);
  ASSERT_TRUE(r.with.prediction_checks.has_value());
  EXPECT_TRUE(r.with.prediction_checks->empty());  // one per executed action
  EXPECT_TRUE(r.methods.empty());                  // the settings list no other row
}

TEST(PairedTrial, EveryRowKeepsTheAdaptersStopRules) {
  const PairedTrialSettings settings = Settings(kAllRows);
  const PairedTrialRecord r = RunAndReadBack(false, settings);
  ASSERT_TRUE(r.initial.touches_with_pads());
  ASSERT_EQ(r.methods.size(), kAllRows.size());
  // Random actions: never stop rule 4 and never rule 1 (p stays 0.1), so the row executes
  // actions until the cap, or until a reading has no pad in contact (rule 2); it starts in
  // contact, so it executes at least one. Its steps predict nothing.
  const MethodRowRecord& random = r.methods.at("random");
  EXPECT_GE(random.iterations.size(), 1u);
  EXPECT_LE(random.iterations.size(), static_cast<std::size_t>(settings.adaption.max_iterations));
  EXPECT_TRUE(random.stop == AdaptionStop::kIterationCap ||
              random.stop == AdaptionStop::kLostContact);
  EXPECT_TRUE(std::isnan(random.iterations[0].b1));
  EXPECT_EQ(random.final_p, kUnstableP);
  EXPECT_EQ(random.initial_p, kUnstableP);
  // The naive predictor (x_{n+1} = x_n) scores no action above the constant: rule 4 at once.
  const MethodRowRecord& naive = r.methods.at("naive");
  EXPECT_EQ(naive.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_TRUE(naive.iterations.empty());
  EXPECT_EQ(naive.outcome, r.without);  // the same grasp lifted from the same state
  // The oracle tries every action of A; it holds when one of them or the lift without did.
  const MethodRowRecord& oracle = r.methods.at("oracle");
  ASSERT_TRUE(oracle.tried.has_value());
  bool any_stable = r.without == BranchOutcome::kStable;
  ASSERT_EQ(oracle.tried->size(), static_cast<std::size_t>(BoxTrials::Get().actions().size()));
  for (const Action& action : BoxTrials::Get().actions().actions()) {
    ASSERT_EQ(oracle.tried->count(action.name), 1u) << action.name;
    any_stable = any_stable || oracle.tried->at(action.name) == BranchOutcome::kStable;
  }
  EXPECT_EQ(oracle.outcome, any_stable ? BranchOutcome::kStable : BranchOutcome::kNoneStable);
  // The grasp has pads in contact: the replan row lifts it at once, and paper+replan is the
  // paper's loop, deciding as "with" does (the same adapter seed on the initial grasp).
  const MethodRowRecord& replan = r.methods.at("replan");
  EXPECT_EQ(replan.outcome, r.without);
  EXPECT_TRUE(replan.replans->empty());
  const MethodRowRecord& paper_replan = r.methods.at("paper+replan");
  EXPECT_EQ(paper_replan.stop, r.with.stop);
  EXPECT_EQ(paper_replan.outcome, r.with.outcome);
  EXPECT_EQ(paper_replan.iterations.size(), r.with.iterations.size());
  EXPECT_TRUE(paper_replan.replans->empty());
}

// The branch tree (docs/protocol.md, "One saved state"): a row that reaches a state another
// row reached gets that row's lift instead of simulating it again. Here naive executes no
// action (it lifts what "without" lifted), paper+replan decides as "with" does and never
// re-plans (it lifts what "with" lifted), and the oracle's single actions may be the random
// row's: each is judged, none simulated twice.
TEST(PairedTrial, ABranchOtherRowsReachIsSimulatedOnce) {
  RunAndReadBack(false, Settings(kAllRows));  // the box's models are made on first use
  const GraspCounts before = ThreadGraspCounts();
  const PairedTrialRecord r = RunAndReadBack(false, Settings(kAllRows));
  const GraspCounts after = ThreadGraspCounts();
  const long judged = after.judged - before.judged;
  const long simulated = after.simulated - before.simulated;
  ASSERT_TRUE(r.initial.touches_with_pads());
  const std::size_t actions = BoxTrials::Get().actions().size();
  // without, with, random, naive, the oracle's tries, paper+replan (replan lifts at once: its
  // outcome is without's, not a judged grasp of its own).
  EXPECT_EQ(judged, static_cast<long>(4 + actions + 1));
  EXPECT_LE(simulated, judged - 2);  // naive's and paper+replan's lifts were reused
  EXPECT_EQ(r.methods.at("naive").outcome, r.without);
  EXPECT_EQ(r.methods.at("paper+replan").outcome, r.with.outcome);
}

TEST(PairedTrial, AFailureWithoutGetsItsAnatomyAndTheActionSetsCeiling) {
  // A hand 20 cm off its planned pose (the calibration error's draw at 0.2 m per axis) closes on
  // air: branch without fails, missed, and no action of 8 or 11 mm reaches the box.
  const PairedTrialRecord r = RunWithCalibrationError(0.2, Settings(kAllRows));
  ASSERT_EQ(r.without, BranchOutcome::kNoContact);
  ASSERT_TRUE(r.without_anatomy.has_value());
  EXPECT_EQ(r.without_anatomy->category, sim::FailureCategory::kMissed);
  EXPECT_EQ(r.without_anatomy->failed_in, "closing");
  EXPECT_TRUE(r.without_anatomy->touching_links.empty());
  // Every single action, then every pair, in the action set's order, each from the identical
  // state: 4 + 16 tries, none stable.
  ASSERT_TRUE(r.ceiling.has_value());
  const std::vector<Action>& actions = BoxTrials::Get().actions().actions();
  const std::size_t n = actions.size();
  EXPECT_EQ(r.ceiling->depth, 2);
  ASSERT_EQ(r.ceiling->tries.size(), n + n * n);
  EXPECT_EQ(r.ceiling->tries[0].actions, std::vector<std::string>{actions[0].name});
  EXPECT_EQ(r.ceiling->tries[n + 1].actions,
            (std::vector<std::string>{actions[0].name, actions[1].name}));
  EXPECT_EQ(r.ceiling->tries.back().actions,
            (std::vector<std::string>{actions[n - 1].name, actions[n - 1].name}));
  for (const CeilingTryRecord& t : r.ceiling->tries) {
    EXPECT_EQ(t.outcome, BranchOutcome::kNoContact);
    EXPECT_EQ(t.category, sim::FailureCategory::kMissed);
  }
  EXPECT_EQ(r.ceiling->outcome, BranchOutcome::kNoneStable);
  EXPECT_FALSE(r.ceiling->rescued_at.has_value());
  // The oracle's tries are the ceiling's single actions (the same replay, run once).
  const MethodRowRecord& oracle = r.methods.at("oracle");
  ASSERT_TRUE(oracle.tried.has_value());
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(oracle.tried->at(actions[i].name), r.ceiling->tries[i].outcome);
  // The adapting branches stop at once on an empty reading and lift nothing: each has its own
  // anatomy only when it lifted a grasp of its own.
  EXPECT_EQ(r.with.stop, AdaptionStop::kLostContact);
  EXPECT_TRUE(r.with.anatomy.has_value());
  EXPECT_EQ(r.with.anatomy->category, sim::FailureCategory::kMissed);
  // The re-planning rows: no pad in contact, so retract, look, plan and grasp again, each grasp
  // a new placement of the hand with its own 20 cm draw of the error; they miss too, up to the
  // cap of two re-plans, and the last grasp is what is lifted (nothing: it touched nothing).
  for (const char* name : {"replan", "paper+replan"}) {
    SCOPED_TRACE(name);
    const MethodRowRecord& row = r.methods.at(name);
    ASSERT_TRUE(row.replans.has_value());
    ASSERT_EQ(row.replans->size(), 2u);
    for (const ReplanRecord& re : *row.replans) {
      EXPECT_EQ(re.plan.status, GraspPlanStatus::kOk);  // the box is where it stood
      EXPECT_EQ(re.prototype, 0);
      EXPECT_EQ(re.closing, sim::ClosingStatus::kNoContact);
      EXPECT_FALSE(re.pad_contact);
      EXPECT_EQ(re.pad_sums.size(), 4u);
    }
    EXPECT_EQ(row.outcome, BranchOutcome::kNoContact);
    ASSERT_TRUE(row.anatomy.has_value());
    EXPECT_EQ(row.anatomy->category, sim::FailureCategory::kMissed);
  }
  // paper+replan runs its loop on every new grasp: it stops at once on each (rule 2).
  const MethodRowRecord& paper_replan = r.methods.at("paper+replan");
  EXPECT_EQ(paper_replan.stop, AdaptionStop::kLostContact);
  for (const ReplanRecord& re : *paper_replan.replans) {
    EXPECT_EQ(re.p, kUnstableP);
    EXPECT_EQ(re.stop, AdaptionStop::kLostContact);
    EXPECT_TRUE(re.iterations.empty());
  }
}

// The box's trial 0 with the hand's calibration error at 2 cm per axis: the planned grasp
// closes on air. The re-planning rows retract, look again and plan on the new view (the box
// stands where it stood), and their new grasp, a new placement of the hand with its own draw of
// the error, holds the box. The paper's row stays the paper's method: lost contact ends it.
TEST(PairedTrial, ARowThatLostContactReplansAndHoldsTheNewGrasp) {
  const PairedTrialRecord r =
      RunWithCalibrationError(0.02, Settings({"replan", "paper+replan"}, 0));
  ASSERT_EQ(r.without, BranchOutcome::kNoContact);
  EXPECT_EQ(r.with.stop, AdaptionStop::kLostContact);
  EXPECT_EQ(r.with.outcome, BranchOutcome::kNoContact);
  for (const char* name : {"replan", "paper+replan"}) {
    SCOPED_TRACE(name);
    const MethodRowRecord& row = r.methods.at(name);
    ASSERT_TRUE(row.replans.has_value());
    ASSERT_EQ(row.replans->size(), 1u);  // the first re-plan holds: no second one
    const ReplanRecord& re = row.replans->front();
    EXPECT_EQ(re.plan.status, GraspPlanStatus::kOk);
    EXPECT_EQ(re.closing, sim::ClosingStatus::kTouching);
    EXPECT_TRUE(re.pad_contact);
    EXPECT_GT(re.pad_sums[0] + re.pad_sums[1], 1.0);  // both fingertips on the box
    EXPECT_EQ(row.outcome, BranchOutcome::kStable);
    EXPECT_FALSE(row.anatomy.has_value());
  }
  // paper+replan runs the paper's loop on the new grasp: the constant classifier finds no
  // action better than it (rule 4), so it lifts the same grasp as the replan row.
  const ReplanRecord& looped = r.methods.at("paper+replan").replans->front();
  EXPECT_EQ(looped.p, kUnstableP);
  EXPECT_EQ(looped.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_EQ(looped.pad_sums, r.methods.at("replan").replans->front().pad_sums);
}

// The vision rows gate on their own estimate: predicted stable by the vision classifier, they
// lift at once while the paper's row adapts.
TEST(PairedTrial, VisionRowsGateOnTheirOwnEstimate) {
  const PairedTrialRecord r = RunVisionRows(false, true);
  EXPECT_EQ(r.initial.p, kUnstableP);
  EXPECT_EQ(r.with.replay_identical, true);  // the paper's row adapted
  ASSERT_EQ(r.methods.size(), kVisionRows.size());
  for (const auto& [name, row] : r.methods) {
    SCOPED_TRACE(name);
    EXPECT_EQ(row.initial_p, kStableP);
    EXPECT_EQ(row.final_p, kStableP);
    EXPECT_EQ(row.stop, AdaptionStop::kStable);
    EXPECT_TRUE(row.iterations.empty());
    EXPECT_EQ(row.outcome, r.without);
  }
}

// Predicted unstable: the vision loop with eq. 5 on a constant classifier finds no action that
// beats it (rule 4); its random row executes actions among A and the view's moves.
TEST(PairedTrial, VisionRowsRunTheVisionLoop) {
  const PairedTrialRecord r = RunVisionRows(true, false);
  EXPECT_EQ(r.with.stop, AdaptionStop::kStable);  // the paper's row lifted at once
  ASSERT_TRUE(r.initial.touches_with_pads());
  const MethodRowRecord& vision = r.methods.at("vision");
  EXPECT_EQ(vision.initial_p, kUnstableP);
  EXPECT_EQ(vision.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_TRUE(vision.iterations.empty());
  EXPECT_EQ(vision.outcome, r.without);  // the same grasp lifted from the same state
  const MethodRowRecord& random = r.methods.at("vision_random");
  ASSERT_GE(random.iterations.size(), 1u);
  EXPECT_TRUE(std::isnan(random.iterations[0].b1));
  EXPECT_TRUE(random.stop == AdaptionStop::kIterationCap ||
              random.stop == AdaptionStop::kLostContact);
}

TEST(PairedTrial, ARowWithoutTheModelItNeedsIsAnError) {
  const BoxTrials& box = BoxTrials::Get();
  const PrototypeStabilityModel stability =
      ConstantStabilityModel(box.assets().tactile_layout(), false);
  for (const auto& [row, message] : std::vector<std::pair<std::string, std::string>>{
           {"vision", "method row 'vision' needs the vision classifier"},
           {"test_lift", "method row 'test_lift' needs the turn detector"}}) {
    GRASP_EXPECT_THROW_MESSAGE(
        PairedTrial(box.setup(), BoxMethod(stability), Settings({row}), BoxTrials::Key(0)),
        std::invalid_argument, message);
  }
}

// A turn detector of one verdict: trained on test lifts of one class only (KLR's constant model,
// p = 0.9 for that class), the centre of mass always at +y_H.
TurnDetector ConstantTurnDetector(TurnClass verdict) {
  const auto d = static_cast<Eigen::Index>(
      TurnFeatureNames(BoxTrials::Get().assets().tactile_layout().num_pads).size());
  std::vector<TurnExample> examples;
  for (int i = 0; i < 8; ++i) examples.push_back({Eigen::VectorXd::Zero(d), verdict, i, 1});
  return TurnDetector::Train(examples, TurnDetectorSettings{});
}

TEST(PairedTrial, TestLiftRowsRegraspOnADetectedRotationUpToTheCapAndLiftOtherwise) {
  const BoxTrials& box = BoxTrials::Get();
  const PrototypeStabilityModel stability =
      ConstantStabilityModel(box.assets().tactile_layout(), true);
  const std::vector<std::string> rows = {"test_lift", "test_lift_halfway", "test_lift_random"};
  // Every test lift a rotation: each row regrasps as often as it may, then lifts.
  const TurnDetector turning = ConstantTurnDetector(TurnClass::kRotation);
  const json line = PairedTrial(box.setup(), BoxMethod(stability, box.planner(), nullptr, &turning),
                                Settings(rows), BoxTrials::Key(0));
  const PairedTrialRecord turned = line.get<PairedTrialRecord>();
  EXPECT_EQ(json(turned).dump(), line.dump()) << "the line does not read back to its bytes";
  const int cap = box.setup().test_lift.max_regrasps;
  for (const std::string& name : rows) {
    SCOPED_TRACE(name);
    const MethodRowRecord& r = turned.methods.at(name);
    ASSERT_TRUE(r.test_lifts.has_value());
    EXPECT_FALSE(r.initial_p.has_value());  // it reads no estimate: it lifts before it decides
    if (r.outcome == BranchOutcome::kDropped && !r.test_lifts->back().truth.held) continue;
    // Up to the cap; a rule whose move is shorter than kMinRegraspMoveM stops earlier (the box
    // hangs centred, so the wrist's lever is short, and the grasp sits near one of its ends).
    ASSERT_LE(r.test_lifts->size(), static_cast<std::size_t>(cap + 1));
    for (std::size_t k = 0; k + 1 < r.test_lifts->size(); ++k) {
      EXPECT_EQ((*r.test_lifts)[k].estimate.turn, TurnClass::kRotation);
      ASSERT_TRUE((*r.test_lifts)[k].move_m.has_value());
      EXPECT_GE(std::abs(*(*r.test_lifts)[k].move_m), kMinRegraspMoveM);
    }
    EXPECT_FALSE(r.test_lifts->back().move_m.has_value());  // no regrasp after the last
  }
  // Some rule had room to regrasp (the random one draws between the box's ends).
  std::size_t most = 0;
  for (const std::string& name : rows)
    most = std::max(most, turned.methods.at(name).test_lifts->size());
  EXPECT_GT(most, 1u);
  // No test lift a rotation: one test lift, no regrasp, then the lift test.
  const TurnDetector still = ConstantTurnDetector(TurnClass::kNoSlip);
  const PairedTrialRecord held =
      PairedTrial(box.setup(), BoxMethod(stability, box.planner(), nullptr, &still),
                  Settings({"test_lift"}), BoxTrials::Key(0))
          .get<PairedTrialRecord>();
  const MethodRowRecord& r = held.methods.at("test_lift");
  ASSERT_EQ(r.test_lifts->size(), 1u);
  EXPECT_FALSE(r.test_lifts->front().move_m.has_value());
  EXPECT_EQ(r.test_lifts->front().estimate.turn, TurnClass::kNoSlip);
  // The centred box holds through a test lift: its truth says so, and it lifts stable as
  // without corrections does.
  EXPECT_TRUE(r.test_lifts->front().truth.held);
  EXPECT_EQ(r.outcome, held.without);
}

TEST(PairedTrial, NoPlanFailsBothBranches) {
  // A planner that accepts no fit: every score (a fraction minus penalties) is below 2.
  GraspPlannerSettings refusing = PlannerSettings();
  refusing.min_score = 2.0;
  const GraspPlanner planner(BoxTrials::Get().dictionary(), refusing);
  const PairedTrialRecord r = RunAndReadBack(false, Settings(kAllRows), planner);
  EXPECT_FALSE(r.plan.has_value());
  ASSERT_TRUE(r.plan_status.has_value());
  EXPECT_EQ(r.plan_status->status, GraspPlanStatus::kNoCandidate);
  EXPECT_GT(r.plan_status->object_points, 0);  // the box was seen, the fit refused
  EXPECT_EQ(r.prototype, -1);
  EXPECT_EQ(r.without, BranchOutcome::kNoGraspPlanned);
  EXPECT_EQ(r.with.outcome, BranchOutcome::kNoGraspPlanned);
  EXPECT_FALSE(r.with.stop.has_value());  // written as "no_grasp_planned"
  EXPECT_TRUE(r.with.iterations.empty());
  EXPECT_FALSE(r.initial.pad_sums.has_value());
  ASSERT_EQ(r.methods.size(), kAllRows.size());  // every row fails with it, and says nothing more
  for (const auto& [name, row] : r.methods) {
    EXPECT_EQ(row.outcome, BranchOutcome::kNoGraspPlanned) << name;
    EXPECT_FALSE(row.initial_p || row.stop || row.tried || row.replans || row.anatomy) << name;
  }
}

TEST(PairedTrial, TheSameKeyGivesTheSameLineBytesOnAnyThread) {
  const BoxTrials& box = BoxTrials::Get();
  const PrototypeStabilityModel stability =
      ConstantStabilityModel(box.assets().tactile_layout(), false);
  const TestMethod method = BoxMethod(stability);
  const PairedTrialSettings settings = Settings({});
  // Two runs of one key at the same time, on two threads: the trial is thread-safe and
  // deterministic per key (the batch runner's premise, docs/batch.md).
  std::string a;
  std::string b;
  std::thread other(
      [&] { a = PairedTrial(box.setup(), method, settings, BoxTrials::Key(1)).dump(); });
  b = PairedTrial(box.setup(), method, settings, BoxTrials::Key(1)).dump();
  other.join();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, PairedTrial(box.setup(), method, settings, BoxTrials::Key(2)).dump());
}

}  // namespace
}  // namespace grasp::cli
