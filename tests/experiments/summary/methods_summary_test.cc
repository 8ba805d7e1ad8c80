// The summary's methods block (summary.h: every method row alike, per object class, with exact
// McNemar p against "without" and the random row) on six hand-made trials whose counts are
// worked out below, and the table `grasp summarize` prints of it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "records/method_row.h"
#include "records/paired_trial_record.h"
#include "summary/class_summary.h"
#include "summary/summary.h"

namespace grasp::cli {
namespace methods_summary_test {  // named: the unity build joins this file with summary_test.cc

using nlohmann::json;

constexpr double kThreshold = 0.5;
// Exact binomial tails of a few pairs: sums of a few powers of 2, far below 1e-12.
constexpr double kPTolerance = 1e-12;

// One trial of object `key` (before '#'), predicted unstable (p 0.3), with each row's outcome:
// the random row adapted (no step), the replan row re-planned once when its outcome differs
// from "without" (a sim fault in that re-plan for kSimFault).
PairedTrialRecord Trial(const std::string& key, BranchOutcome without, BranchOutcome with,
                        BranchOutcome random, BranchOutcome replan) {
  PairedTrialRecord r;
  r.key = key;
  r.object = key.substr(0, key.find('#'));
  r.seed = 7;
  r.prototype = 0;
  r.plan = PlanRecord{0.6, PoseRecord::Of(Eigen::Isometry3d::Identity()), 0.07};
  r.initial = {0.3, true, std::vector<double>{0.0, 0.0, 0.0, 0.0}, {"palm"}};
  r.without = without;
  r.with.outcome = with;
  r.with.final_p = 0.3;
  r.with.stop = AdaptionStop::kLostContact;
  r.with.replay_identical = true;
  r.with.prediction_checks.emplace();
  MethodRowRecord& rnd = r.methods["random"];
  rnd.outcome = random;
  rnd.initial_p = 0.3;
  rnd.final_p = 0.3;
  rnd.stop = AdaptionStop::kLostContact;
  MethodRowRecord& re = r.methods["replan"];
  re.outcome = replan;
  re.replans.emplace();
  if (replan != without) {
    ReplanRecord attempt;
    attempt.plan = {GraspPlanStatus::kOk, 10, 500, 0.6};
    attempt.prototype = 0;
    attempt.closing = replan == BranchOutcome::kSimFault ? sim::ClosingStatus::kSimFault
                                                         : sim::ClosingStatus::kTouching;
    attempt.pad_sums = {1.0, 1.0, 0.0, 0.0};
    attempt.pad_contact = replan != BranchOutcome::kSimFault;
    re.replans->push_back(attempt);
  }
  return r;
}

// Objects A (a box) and C (a flat tool), three trials each:
//   trial   without     with        random      replan
//   A#000   stable      stable      stable      stable
//   A#001   dropped     stable      dropped     stable
//   A#002   no_contact  no_contact  no_contact  stable
//   C#000   slipped     slipped     stable      slipped
//   C#001   stable      stable      slipped     stable
//   C#002   no_contact  no_contact  no_contact  sim_fault (left out of the replan row)
std::vector<PairedTrialRecord> Trials() {
  using O = BranchOutcome;
  return {Trial("A#000", O::kStable, O::kStable, O::kStable, O::kStable),
          Trial("A#001", O::kDropped, O::kStable, O::kDropped, O::kStable),
          Trial("A#002", O::kNoContact, O::kNoContact, O::kNoContact, O::kStable),
          Trial("C#000", O::kSlipped, O::kSlipped, O::kStable, O::kSlipped),
          Trial("C#001", O::kStable, O::kStable, O::kSlipped, O::kStable),
          Trial("C#002", O::kNoContact, O::kNoContact, O::kNoContact, O::kSimFault)};
}

std::string ClassOf(const std::string& id) { return id == "A" ? "box" : "flat_tool"; }

json Summary() { return ComputeSummary(Trials(), kThreshold, 0.95, ClassOf); }

void ExpectMcNemar(const json& m, int only_a, int only_b, double p) {
  EXPECT_EQ(m["only_a"], only_a) << m;
  EXPECT_EQ(m["only_b"], only_b) << m;
  EXPECT_NEAR(m["p_value"].get<double>(), p, kPTolerance) << m;
}

TEST(MethodsSummary, TheLinesRoundTripAndEveryRowIsAColumn) {
  for (const PairedTrialRecord& t : Trials()) {
    const json line = t;
    EXPECT_EQ(json(line.get<PairedTrialRecord>()).dump(), line.dump()) << t.key;
  }
  const json methods = Summary()["methods"];
  ASSERT_EQ(methods.size(), 3u);  // with, random, replan
  EXPECT_EQ(Summary()["decomposition"]["rows"], json({"with", "random", "replan"}));
  EXPECT_FALSE(Summary()["baselines"].contains("replan"));  // the baselines block keeps its three
  EXPECT_TRUE(Summary()["baselines"].contains("random"));
}

TEST(MethodsSummary, CountsAndMcNemarByHand) {
  const json methods = Summary()["methods"];
  // with: 3/6 (A#000, A#001, C#001); against without only A#001 differs: p = 2 * 1/2 = 1.
  const json& with = methods["with"];
  EXPECT_EQ(with["total"]["stable"], 3);
  EXPECT_EQ(with["total"]["n"], 6);
  ExpectMcNemar(with["mcnemar_vs_without"], 1, 0, 1.0);
  // with against random: only with A#001, C#001; only random C#000: p = 2 (1 + 3) / 8 = 1.
  ExpectMcNemar(with["mcnemar_vs_random"], 2, 1, 1.0);
  EXPECT_FALSE(with.contains("mcnemar_vs_with"));
  // random: 2/6; C#000 only random, C#001 only without: p = 1. No test against itself.
  const json& random = methods["random"];
  EXPECT_EQ(random["total"]["stable"], 2);
  ExpectMcNemar(random["mcnemar_vs_without"], 1, 1, 1.0);
  EXPECT_FALSE(random.contains("mcnemar_vs_random"));
  // replan: C#002's sim fault is left out: 4/5. Against without: A#001 and A#002 only replan,
  // p = 2 * 1/4 = 0.5. Against random: A#001, A#002, C#001 only replan, C#000 only random,
  // p = 2 * (1 + 4) / 16 = 0.625.
  const json& replan = methods["replan"];
  EXPECT_EQ(replan["total"]["stable"], 4);
  EXPECT_EQ(replan["total"]["n"], 5);
  EXPECT_EQ(replan["excluded_sim_fault"], 1);
  EXPECT_EQ(replan["missing"], 0);
  ExpectMcNemar(replan["mcnemar_vs_without"], 2, 0, 0.5);
  ExpectMcNemar(replan["mcnemar_vs_random"], 3, 1, 0.625);
  ExpectMcNemar(replan["mcnemar_vs_with"], 1, 0, 1.0);  // A#002
  // Per class: the box (A) 3/3 for replan, both tests over its three pairs.
  const json& box = replan["per_class"]["box"];
  EXPECT_EQ(box["stable"], 3);
  EXPECT_EQ(box["n"], 3);
  EXPECT_EQ(box["rate"], 1.0);
  ExpectMcNemar(box["mcnemar_vs_without"], 2, 0, 0.5);
  ExpectMcNemar(box["mcnemar_vs_random"], 2, 0, 0.5);
  const json& tools = replan["per_class"]["flat_tool"];  // C#000, C#001 (C#002 a sim fault)
  EXPECT_EQ(tools["stable"], 1);
  EXPECT_EQ(tools["n"], 2);
  ExpectMcNemar(tools["mcnemar_vs_without"], 0, 0, 1.0);
  ExpectMcNemar(tools["mcnemar_vs_random"], 1, 1, 1.0);
  // Every class has a cell, empty ones with a null rate.
  EXPECT_EQ(replan["per_class"]["cylinder"]["n"], 0);
  EXPECT_TRUE(replan["per_class"]["cylinder"]["rate"].is_null());
  EXPECT_FALSE(replan["per_class"].contains("unknown"));
}

TEST(MethodsSummary, ARowMissingFromSomeLinesIsLeftOutThere) {
  std::vector<PairedTrialRecord> trials = Trials();
  trials[0].methods.erase("replan");  // A#000: a line of a config without the row
  const json replan = ComputeSummary(trials, kThreshold, 0.95, ClassOf)["methods"]["replan"];
  EXPECT_EQ(replan["missing"], 1);
  EXPECT_EQ(replan["total"]["n"], 4);
  EXPECT_EQ(replan["total"]["stable"], 3);
}

TEST(MethodsSummary, SummarizePrintsAMethodsByClassTable) {
  json summary = Summary();
  summary["per_class"] = PerClassJson(PerObjectTallies(Trials(), ClassOf));
  const std::string text = FormatMethodsTable(summary);
  // row, box, cylinder, sphere_fruit, flat_tool, open_container, total, p(without), p(random).
  EXPECT_NE(
      text.find("without                          1/3            0/0            0/0            1/3"
                "            0/0       2/6            -            -"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("replan                           3/3            0/0            0/0            1/2"
                "            0/0       4/5          0.5        0.625"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("random                           1/3"), std::string::npos) << text;
  EXPECT_LT(text.find("with  "), text.find("random  "));  // the summary's order
  EXPECT_EQ(FormatMethodsTable(json::object()), "");
}

// Each row's own estimate over the initial grasps touching a pad, as trial_stats.py computes the
// paper's: with A#000 and A#001 touching, the paper's estimates 0.3 (without: stable) and 0.3
// (dropped) tie: AUC 0.5; a vision row estimating 0.9 and 0.2 ranks them right: AUC 1.
TEST(MethodsSummary, EveryRowsEstimateAndItsOwnRandomRow) {
  std::vector<PairedTrialRecord> trials = Trials();
  for (int i : {0, 1}) trials[static_cast<std::size_t>(i)].initial.pad_sums = {1.0, 1.0, 0.0, 0.0};
  for (PairedTrialRecord& t : trials) {
    t.methods["vision"] = t.methods["random"];
    t.methods["vision"].initial_p = t.key == "A#000" ? 0.9 : 0.2;
    t.methods["vision_random"] = t.methods["random"];
    t.methods["vision_random"].outcome = t.without;
  }
  const json methods = ComputeSummary(trials, kThreshold, 0.95, ClassOf)["methods"];
  EXPECT_EQ(methods["with"]["estimate"]["touching"], 2);
  EXPECT_EQ(methods["with"]["estimate"]["roc_auc"], 0.5);
  EXPECT_NEAR(methods["with"]["estimate"]["ece"].get<double>(), 0.2, 1e-12);  // |0.3 - 0.5|
  EXPECT_EQ(methods["with"]["estimate"]["clustered"], 0);  // two alike are no cluster
  EXPECT_EQ(methods["vision"]["estimate"]["roc_auc"], 1.0);
  EXPECT_NEAR(methods["vision"]["estimate"]["ece"].get<double>(), (0.1 + 0.2) / 2, 1e-12);
  EXPECT_EQ(methods["replan"]["estimate"]["touching"], 0);  // it reads no estimate
  EXPECT_TRUE(methods["replan"]["estimate"]["roc_auc"].is_null());
  EXPECT_EQ(methods["vision"]["random_row"], "vision_random");
  EXPECT_EQ(methods["with"]["random_row"], "random");
  EXPECT_FALSE(methods["vision_random"].contains("mcnemar_vs_random"));
  EXPECT_EQ(RandomRowOf("vision+replan"), "vision_random+replan");
  EXPECT_EQ(RandomRowOf("paper+replan"), "random");
  EXPECT_EQ(RandomRowOf("vision_random+replan"), "");
}

// The test-lift rows' block: their test lifts, regrasps, drops and the detector against the
// truth; the family's own random row; the table grasp summarize prints.
TEST(MethodsSummary, TheTestLiftRowsCountTheirTestLiftsAndAreTestedAgainstTheirRandomRow) {
  std::vector<PairedTrialRecord> trials = Trials();
  TestLiftRecord turned;
  turned.estimate.turn = TurnClass::kRotation;
  turned.move_m = 0.03;
  turned.truth.held = true;
  turned.truth.label = TurnClass::kRotation;
  TestLiftRecord dropped;
  dropped.estimate.turn = TurnClass::kNoSlip;
  dropped.truth.held = false;
  dropped.truth.label = TurnClass::kTranslation;
  for (PairedTrialRecord& t : trials) {
    MethodRowRecord& lift = t.methods["test_lift"];
    lift.outcome = t.without;
    lift.test_lifts = std::vector<TestLiftRecord>{turned, dropped};
    t.methods["test_lift_random"] = lift;
  }
  json summary = ComputeSummary(trials, kThreshold, 0.95, ClassOf);
  summary["per_class"] = PerClassJson(PerObjectTallies(trials, ClassOf));
  const json& block = summary["methods"]["test_lift"]["test_lift"];
  const int n = static_cast<int>(trials.size());
  EXPECT_EQ(block["trials"], n);
  EXPECT_EQ(block["test_lifts"], 2 * n);
  EXPECT_EQ(block["regrasps"], n);
  EXPECT_EQ(block["dropped_in_test_lift"], n);
  EXPECT_EQ(block["confusion"].dump(),
            "[[0,0,0],[0," + std::to_string(n) + ",0],[" + std::to_string(n) + ",0,0]]");
  EXPECT_EQ(block["rotation_f1"], 1.0);
  EXPECT_EQ(summary["methods"]["test_lift"]["random_row"], "test_lift_random");
  EXPECT_FALSE(summary["methods"].at("random").contains("test_lift"));
  const std::string table = FormatMethodsTable(summary);
  EXPECT_NE(table.find("they lift 1-2 cm before they decide"), std::string::npos) << table;
}

}  // namespace methods_summary_test
}  // namespace grasp::cli
