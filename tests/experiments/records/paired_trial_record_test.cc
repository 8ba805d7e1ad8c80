#include "records/paired_trial_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "experiments/summary/summary_fixture.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

// The trial line as a type: to_json writes what paired_trial.cc fills, from_json reads back only
// what the program writes. The lines are HandMadeTrialRecords' (the summary's fixture, built with
// the producer's own types); tests/experiments/trials/paired_trial_test.cc reads back the lines of
// real trials.
namespace grasp::cli {
namespace {

using grasp::testing::HandMadeTrialLines;
using nlohmann::json;

TEST(PairedTrialRecord, LinesReadBackToTheSameBytes) {
  for (const json& line : HandMadeTrialLines()) {
    EXPECT_EQ(json(line.get<PairedTrialRecord>()).dump(), line.dump());
  }
  // A line's run-dependent timing is read over.
  json timed = HandMadeTrialLines()[0];
  timed["timing"] = {{"wall_s", 1.5}};
  EXPECT_EQ(json(timed.get<PairedTrialRecord>()).dump(), HandMadeTrialLines()[0].dump());
}

// The record's reader of `lines` (the summary's input).
std::vector<PairedTrialRecord> ParseRecords(const std::vector<json>& lines) {
  return ParsePairedTrialRecords(lines);
}

TEST(PairedTrialRecord, RejectsBadLinesNamingKeyAndField) {
  auto lines = HandMadeTrialLines();
  lines[1]["initial"]["p"] = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#001'.initial.p: must be a probability in [0, 1], got 1.5");
  lines = HandMadeTrialLines();
  lines[2]["with"]["iterations"][0].erase("b2");
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'B#000'.with.iterations[0]: missing field 'b2'");
  lines = HandMadeTrialLines();
  lines[0].erase("without");
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#000': missing field 'without'");
  lines[0].erase("status");
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError, "missing field 'status'");
  // Found by fuzz_trial_results in CI: a number where a name belongs escaped as a JSON type error.
  lines = HandMadeTrialLines();
  lines[0]["object"] = 7;
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#000'.object: must be a string, got 7");
  lines = HandMadeTrialLines();
  lines[2]["with"]["stop"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'B#000'.with.stop: must be a string, got []");
}

TEST(PairedTrialRecord, RejectsWordsTheProgramNeverWrites) {
  auto lines = HandMadeTrialLines();
  lines[2]["with"]["stop"] = "predicted_stable";
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'B#000'.with.stop: unknown stop reason 'predicted_stable'");
  lines = HandMadeTrialLines();
  lines[1]["with"]["outcome"] = "unstable";  // the oracle's word alone
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#001'.with.outcome: unknown outcome 'unstable'");
  lines = HandMadeTrialLines();
  lines[2]["methods"]["oracle"]["outcome"] = "slipped";  // the oracle says stable or unstable
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError, "unknown outcome 'slipped'");
  lines = HandMadeTrialLines();
  lines[0]["initial"]["estimate"] = 0.8;
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#000'.initial: unknown field 'estimate'");
  EXPECT_EQ(ToString(BranchOutcome::kNoContact), sim::ToString(sim::GraspStatus::kNoContact));
  EXPECT_EQ(BranchOutcomeFromString("no_grasp_planned"), BranchOutcome::kNoGraspPlanned);
  GRASP_EXPECT_THROW_MESSAGE(BranchOutcomeFromString("unknown"), InputError, "'unknown'");
}

// The anatomy and the ceiling (issue 27): a category the rule never gives, a ceiling whose
// rescued_at disagrees with its outcome or its tries, a sequence longer than its depth.
TEST(PairedTrialRecord, RejectsBadAnatomyAndCeilingFields) {
  auto lines = HandMadeTrialLines();  // [1] A#001: slipped, no try stable; [2] B#000: one action
  ASSERT_TRUE(lines[1]["without"].contains("anatomy"));
  ASSERT_TRUE(lines[2].contains("ceiling"));
  lines[1]["without"]["anatomy"]["category"] = "fell_over";
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'A#001'.without.anatomy.category: unknown failure category 'fell_over'");
  lines = HandMadeTrialLines();
  lines[2]["methods"]["random"]["anatomy"]["category"] = "held";  // a failure's anatomy
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'B#000'.methods.random.anatomy.category: 'held' names no failure, but the outcome "
      "is dropped");
  lines = HandMadeTrialLines();
  lines[2]["with"]["anatomy"] = lines[2]["without"]["anatomy"];  // "with" held
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'B#000'.with.anatomy: only a lift that did not hold has one");
  lines = HandMadeTrialLines();
  lines[2]["ceiling"]["rescued_at"] = nullptr;  // outcome stable
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'B#000'.ceiling.rescued_at: must be set exactly when the outcome is stable");
  lines = HandMadeTrialLines();
  lines[1]["ceiling"]["rescued_at"] = 1;  // outcome unstable
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'A#001'.ceiling.rescued_at: must be set exactly when the outcome is stable");
  lines = HandMadeTrialLines();
  lines[2]["ceiling"]["rescued_at"] = 2;  // its one-action try held
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'B#000'.ceiling.rescued_at: must be the length of the shortest stable try (1)");
  lines = HandMadeTrialLines();
  lines[2]["ceiling"]["rescued_at"] = 3;  // beyond the depth
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'B#000'.ceiling.rescued_at: must be an integer in [1, 2], got 3");
  lines = HandMadeTrialLines();
  lines[1]["ceiling"]["tries"][1]["actions"] = {"approach+11mm", "lateral+8mm", "lateral-8mm"};
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'A#001'.ceiling.tries[1].actions: must name 1 to depth actions");
  lines = HandMadeTrialLines();
  lines[1]["ceiling"]["tries"][0]["outcome"] = "unstable";  // the ceiling's word, not a try's
  GRASP_EXPECT_THROW_MESSAGE(ParseRecords(lines), InputError,
                             "trial 'A#001'.ceiling.tries[0].outcome: unknown outcome 'unstable'");
  lines = HandMadeTrialLines();
  lines[0]["ceiling"] = lines[1]["ceiling"];  // A#000 held without corrections
  GRASP_EXPECT_THROW_MESSAGE(
      ParseRecords(lines), InputError,
      "trial 'A#000'.ceiling: only a trial whose branch without failed has one");
}

// Every kind of method row (records/method_row.h) as paired_trial.cc fills it, on one line: a
// loop row (paper+replan) that re-planned twice, once without a plan and once onto a grasp it
// adapted and lifted; the replan row, whose re-grasp faulted; the oracle where it tried; the
// random row, whose steps predict nothing. The line reads back to its bytes and its fields.
PairedTrialRecord EveryKindOfRow() {
  PairedTrialRecord r = grasp::testing::HandMadeTrialRecords()[2];  // B#000, adapted
  GRASP_DEMAND(r.key == "B#000", "the hand-made trials changed order");
  ReplanRecord no_plan;
  no_plan.plan = {GraspPlanStatus::kNoCandidate, 14, 800, 0.1};
  ReplanRecord regrasp;
  regrasp.plan = {GraspPlanStatus::kOk, 120, 900, 0.7};
  regrasp.prototype = 2;
  regrasp.closing = sim::ClosingStatus::kTouching;
  regrasp.pad_sums = {4.0, 0.5, 0.0, 0.0};
  regrasp.pad_contact = true;
  regrasp.p = 0.35;
  regrasp.iterations = {{0.35, 0.6, 0.7, "lateral+8mm", {0.6, 0.3, 0.2, 0.1}}};
  regrasp.stop = AdaptionStop::kStable;
  MethodRowRecord& paper_replan = r.methods["paper+replan"];
  paper_replan.outcome = BranchOutcome::kStable;
  paper_replan.initial_p = 0.3;
  paper_replan.final_p = 0.7;
  paper_replan.stop = AdaptionStop::kLostContact;
  paper_replan.replans = std::vector<ReplanRecord>{no_plan, regrasp};
  ReplanRecord faulted = regrasp;
  faulted.closing = sim::ClosingStatus::kSimFault;
  faulted.pad_sums = {0.0, 0.0, 0.0, 0.0};
  faulted.pad_contact = false;
  faulted.p.reset();  // the row reads no estimate
  faulted.iterations.clear();
  faulted.stop.reset();
  MethodRowRecord& replan = r.methods["replan"];
  replan.outcome = BranchOutcome::kSimFault;
  replan.replans = std::vector<ReplanRecord>{faulted};
  // A test-lift row that regrasped once after a detected rotation, then lifted.
  MethodRowRecord& lift = r.methods["test_lift"];
  lift.outcome = BranchOutcome::kStable;
  TestLiftRecord turned;
  turned.estimate = {.turn = TurnClass::kRotation,
                     .p_rotation = 0.9,
                     .p_translation = 0.1,
                     .p_plus = 0.2,
                     .sense = -1};
  turned.move_m = -0.04;
  turned.truth = {.rotation_deg = 7.5,
                  .translation_m = 0.004,
                  .held = true,
                  .com_side = -1,
                  .label = TurnClass::kRotation};
  TestLiftRecord still = turned;
  still.estimate.turn = TurnClass::kNoSlip;
  still.estimate.p_rotation = 0.1;
  still.move_m.reset();
  still.truth.rotation_deg = 0.5;
  still.truth.label = TurnClass::kNoSlip;
  lift.test_lifts = std::vector<TestLiftRecord>{turned, still};
  return r;
}

// A re-planning row whose re-plan found no grasp ends "no_grasp_planned" on a trial that had a
// plan: its line keeps the re-plans, and reads back to its bytes.
TEST(PairedTrialRecord, AReplanThatFoundNoGraspKeepsItsReplans) {
  PairedTrialRecord r = EveryKindOfRow();
  MethodRowRecord& replan = r.methods["replan"];
  replan.outcome = BranchOutcome::kNoGraspPlanned;
  replan.replans->front().plan = {GraspPlanStatus::kNoCandidate, 14, 800, 0.1};
  replan.replans->front().prototype = -1;
  replan.replans->front().closing.reset();
  replan.replans->front().pad_sums.clear();
  replan.replans->front().pad_contact = false;
  const json line = r;
  const PairedTrialRecord back = line.get<PairedTrialRecord>();
  EXPECT_EQ(json(back).dump(), line.dump());
  EXPECT_EQ(back.methods.at("replan").outcome, BranchOutcome::kNoGraspPlanned);
  ASSERT_TRUE(back.methods.at("replan").replans.has_value());
  EXPECT_EQ(back.methods.at("replan").replans->size(), 1u);
}

// A loop row whose re-grasp faulted: no estimate and no loop on that grasp.
TEST(PairedTrialRecord, ALoopRowsFaultedRegraspHasNoEstimateNorLoop) {
  PairedTrialRecord r = EveryKindOfRow();
  MethodRowRecord& row = r.methods.at("paper+replan");
  ReplanRecord& last = row.replans->back();
  last.closing = sim::ClosingStatus::kSimFault;
  last.pad_contact = false;
  last.p.reset();
  last.iterations.clear();
  last.stop.reset();
  row.outcome = BranchOutcome::kSimFault;
  const json line = r;
  EXPECT_FALSE(line["methods"]["paper+replan"]["replans"][1].contains("p"));
  EXPECT_EQ(json(line.get<PairedTrialRecord>()).dump(), line.dump());
  json bad = line;
  bad["methods"]["paper+replan"]["replans"][1]["p"] = 0.2;
  GRASP_EXPECT_THROW_MESSAGE(bad.get<PairedTrialRecord>(), InputError,
                             "replans[1]: has fields the row 'paper+replan' does not write here");
}

TEST(PairedTrialRecord, EveryKindOfMethodRowReadsBackToItsBytesAndFields) {
  const PairedTrialRecord r = EveryKindOfRow();
  const json line = r;
  const PairedTrialRecord back = line.get<PairedTrialRecord>();
  EXPECT_EQ(json(back).dump(), line.dump());
  ASSERT_EQ(back.methods.size(), 6u);
  // The random row's b1 is null on the line and NaN in the record.
  const MethodRowRecord& random = back.methods.at("random");
  EXPECT_TRUE(line["methods"]["random"]["iterations"][0]["b1"].is_null());
  ASSERT_EQ(random.iterations.size(), 2u);
  EXPECT_TRUE(std::isnan(random.iterations[0].b1));
  EXPECT_EQ(random.stop, AdaptionStop::kIterationCap);
  EXPECT_EQ(random.initial_p, 0.3);
  // The oracle's tries, and no loop fields.
  const MethodRowRecord& oracle = back.methods.at("oracle");
  ASSERT_TRUE(oracle.tried.has_value());
  EXPECT_EQ(oracle.tried->at("approach+11mm"), BranchOutcome::kStable);
  EXPECT_FALSE(line["methods"]["oracle"].contains("stop"));
  // The re-plans, in order, with what each saw.
  const MethodRowRecord& paper_replan = back.methods.at("paper+replan");
  ASSERT_TRUE(paper_replan.replans.has_value());
  ASSERT_EQ(paper_replan.replans->size(), 2u);
  const ReplanRecord& none = (*paper_replan.replans)[0];
  EXPECT_EQ(none.plan.status, GraspPlanStatus::kNoCandidate);
  EXPECT_FALSE(none.closing.has_value());
  EXPECT_TRUE(none.pad_sums.empty());
  EXPECT_FALSE(line["methods"]["paper+replan"]["replans"][0].contains("pad_sums"));
  const ReplanRecord& regrasp = (*paper_replan.replans)[1];
  EXPECT_EQ(regrasp.prototype, 2);
  EXPECT_EQ(regrasp.closing, sim::ClosingStatus::kTouching);
  EXPECT_EQ(regrasp.pad_sums, (std::vector<double>{4.0, 0.5, 0.0, 0.0}));
  EXPECT_EQ(regrasp.p, 0.35);
  ASSERT_EQ(regrasp.iterations.size(), 1u);
  EXPECT_EQ(regrasp.iterations[0].action, "lateral+8mm");
  EXPECT_EQ(regrasp.stop, AdaptionStop::kStable);
  const MethodRowRecord& replan = back.methods.at("replan");
  EXPECT_EQ(replan.outcome, BranchOutcome::kSimFault);
  EXPECT_FALSE(replan.initial_p.has_value());  // it reads no estimate
  ASSERT_EQ(replan.replans->size(), 1u);
  EXPECT_EQ((*replan.replans)[0].closing, sim::ClosingStatus::kSimFault);
  EXPECT_FALSE((*replan.replans)[0].stop.has_value());  // the fault ended the row
  // The test lifts, in order, the move only after the one that led to a regrasp.
  const MethodRowRecord& lift = back.methods.at("test_lift");
  ASSERT_TRUE(lift.test_lifts.has_value());
  ASSERT_EQ(lift.test_lifts->size(), 2u);
  EXPECT_EQ((*lift.test_lifts)[0].estimate.turn, TurnClass::kRotation);
  EXPECT_EQ((*lift.test_lifts)[0].move_m, -0.04);
  EXPECT_EQ((*lift.test_lifts)[0].truth.com_side, -1);
  EXPECT_FALSE((*lift.test_lifts)[1].move_m.has_value());
  EXPECT_EQ((*lift.test_lifts)[1].truth.label, TurnClass::kNoSlip);
  // Every hand-made line too (rows lifted at once, without a plan, missing).
  for (const json& l : HandMadeTrialLines()) {
    EXPECT_EQ(json(l.get<PairedTrialRecord>()).dump(), l.dump());
  }
}

TEST(PairedTrialRecord, RejectsMethodRowsTheProgramNeverWrites) {
  const json line = EveryKindOfRow();
  const auto parse = [](const json& l) { return l.get<PairedTrialRecord>(); };
  json bad = line;
  bad["methods"]["visoin"] = bad["methods"]["naive"];
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods: unknown method row 'visoin'");
  bad = line;
  bad["methods"]["random"]["iterations"][0]["b1"] = 0.5;
  GRASP_EXPECT_THROW_MESSAGE(
      parse(bad), InputError,
      "trial 'B#000'.methods.random.iterations[0].b1: must be null: this row's chooser predicts");
  bad = line;
  bad["methods"]["naive"]["iterations"][0]["b1"] = nullptr;
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.naive.iterations[0].b1: must be a probability");
  bad = line;
  bad["methods"]["naive"]["replans"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(
      parse(bad), InputError,
      "trial 'B#000'.methods.naive.replans: the row 'naive' does not re-plan");
  bad = line;
  bad["methods"]["random"]["tried"] = line["methods"]["oracle"]["tried"];
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.random.tried: only the oracle tries");
  bad = line;
  bad["methods"]["test_lift"]["test_lifts"][0]["turn"] = "spin";
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.test_lift.test_lifts[0].turn: 'spin' is not a "
                             "turn class");
  bad = line;
  bad["methods"]["test_lift"].erase("test_lifts");
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.test_lift: missing field 'test_lifts'");
  bad = line;
  bad["methods"]["naive"]["test_lifts"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.naive: unknown field 'test_lifts'");
  bad = line;
  bad["methods"]["replan"]["initial_p"] = 0.3;  // the row reads no estimate
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.replan: unknown field 'initial_p'");
  bad = line;
  bad["methods"]["paper+replan"]["replans"][0]["prototype"] = 1;  // no plan, no grasp
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.paper+replan.replans[0]: a re-plan without a "
                             "plan grasps nothing");
  bad = line;
  bad["methods"]["paper+replan"]["replans"][1].erase("stop");
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods.paper+replan.replans[1]: missing field 'stop'");
  bad = line;
  bad["methods"] = json::object();
  GRASP_EXPECT_THROW_MESSAGE(parse(bad), InputError,
                             "trial 'B#000'.methods: a line without method rows has no");
  // A line of the format before the rows is refused by name, not as an unknown field.
  bad = line;
  bad.erase("methods");
  bad["baselines"] = json::object();
  GRASP_EXPECT_THROW_MESSAGE(
      parse(bad), InputError,
      "trial 'B#000'.baselines: a line of the format before the method rows");
}

}  // namespace
}  // namespace grasp::cli
