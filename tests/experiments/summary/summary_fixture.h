#pragma once
/// @file
/// A hand-made set of paired trials whose summary is worked out by hand in summary_test.cc, also
/// used to drive the report script. Built from the producer's own types (PairedTrialRecord,
/// BranchOutcome, AdaptionStop), so its lines hold only the vocabulary the program writes.

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/paired_trial_record.h"
#include "summary/class_summary.h"

namespace grasp::testing {

/// b1 of a step whose chooser predicts nothing (the random row).
inline constexpr double kNoPrediction = std::numeric_limits<double>::quiet_NaN();

/// Eight trials: seven counted (two predicted stable, four adapted, one without a plan) and one
/// with a simulation fault; the method rows random, naive and oracle on A (lifted at once), B
/// (adapted) and E (no plan), none on C and D (the rows' `missing`: lines of a config without
/// them). Every failed lift has its
/// anatomy, and every planned trial whose branch without fails its ceiling (depth 2): A#001 slid
/// out and no sequence rescues it; B#000 turned out and one action rescues it, B#001 turned out
/// and two do; C#001 missed; D#001's one action would, but its pair is a sim fault.
inline std::vector<cli::PairedTrialRecord> HandMadeTrialRecords() {
  using cli::BranchOutcome;
  using sim::FailureCategory;
  // The anatomy of a failed lift: its category, where it began, and gravity's lever arm [m].
  auto anatomy = [](FailureCategory category, const std::string& failed_in, double lever_arm_m) {
    cli::AnatomyRecord a;
    a.category = category;
    a.failed_in = failed_in;
    a.lever_arm_m = lever_arm_m;
    a.com_from_grasp_H_m = Eigen::Vector3d(0.0, lever_arm_m, 0.0);
    a.pad_sums = {2.0, 3.0};
    return a;
  };
  // A ceiling of depth 2 over `tries` (actions, outcome, category), rescued_at as they say.
  auto ceiling = [](std::vector<cli::CeilingTryRecord> tries) {
    cli::CeilingRecord c;
    c.depth = 2;
    for (const cli::CeilingTryRecord& t : tries) {
      const int length = static_cast<int>(t.actions.size());
      if (t.outcome == BranchOutcome::kStable && !c.rescued_at) c.rescued_at = length;
    }
    c.outcome = c.rescued_at ? BranchOutcome::kStable : BranchOutcome::kNoneStable;
    c.tries = std::move(tries);
    return c;
  };
  auto trial = [](const std::string& key, double p, BranchOutcome without) {
    cli::PairedTrialRecord r;
    r.key = key;
    r.object = key.substr(0, key.find('#'));
    r.seed = 7;
    r.prototype = 3;
    r.plan = cli::PlanRecord{0.6, cli::PoseRecord::Of(Eigen::Isometry3d::Identity()), 0.07};
    r.initial = {p,
                 without != BranchOutcome::kNoContact,
                 std::vector<double>{2.0, 3.0},
                 {"finger_0_distal", "finger_1_distal"}};
    r.without = without;
    r.with.final_p = p;
    r.with.stop = AdaptionStop::kStable;
    return r;
  };
  // An adapted branch with `steps` (a, b1, b2); the method's own branch (`checked`) also checks
  // both predictors against every executed action, as paired_trial.cc does.
  auto adapted = [](BranchOutcome outcome, std::vector<cli::StepRecord> steps, double final_p,
                    AdaptionStop stop, bool checked = true) {
    cli::AdaptedBranchRecord b;
    b.outcome = outcome;
    if (checked) b.prediction_checks.emplace();
    for (cli::StepRecord& s : steps) {
      s.action = "approach+11mm";
      s.predicted_p = {s.b1, s.a, s.a, s.a};
      if (checked) {
        const cli::PredictionCheckRecord check{0.1, 0.5, s.b1, s.b1, s.b2};
        b.prediction_checks->push_back({{"shift", check}, {"naive", check}});
      }
    }
    b.iterations = std::move(steps);
    b.final_p = final_p;
    b.stop = stop;
    b.replay_identical = true;
    return b;
  };
  // A loop row (random, naive): its outcome, estimates, steps and anatomy, as paired_trial.cc
  // writes them; the random row's steps predict nothing (b1 NaN).
  auto row = [](BranchOutcome outcome, double initial_p, std::vector<cli::StepRecord> steps,
                double final_p, AdaptionStop stop, std::optional<cli::AnatomyRecord> failure) {
    cli::MethodRowRecord r;
    r.outcome = outcome;
    r.initial_p = initial_p;
    for (cli::StepRecord& s : steps) {
      s.action = "approach+11mm";
      if (!std::isnan(s.b1)) s.predicted_p = {s.b1, s.a, s.a, s.a};
    }
    r.iterations = std::move(steps);
    r.final_p = final_p;
    r.stop = stop;
    r.anatomy = std::move(failure);
    return r;
  };
  auto oracle = [](BranchOutcome outcome, double initial_p,
                   std::map<std::string, BranchOutcome> tried) {
    cli::MethodRowRecord r;
    r.outcome = outcome;
    r.initial_p = initial_p;
    if (!tried.empty()) r.tried = std::move(tried);
    return r;
  };
  // The random, naive and oracle rows of a trial predicted stable: each lifted at once, so each
  // has the outcome and anatomy of "without".
  auto at_once = [&](cli::PairedTrialRecord& t) {
    for (const char* name : {"random", "naive"}) {
      t.methods[name] =
          row(t.without, t.initial.p, {}, t.initial.p, AdaptionStop::kStable, t.without_anatomy);
    }
    t.methods["oracle"] = oracle(t.without, t.initial.p, {});
    t.methods["oracle"].anatomy = t.without_anatomy;
  };
  std::vector<cli::PairedTrialRecord> trials;
  trials.push_back(trial("A#000", 0.8, BranchOutcome::kStable));
  trials.back().with.outcome = BranchOutcome::kStable;
  at_once(trials.back());
  trials.push_back(trial("A#001", 0.9, BranchOutcome::kSlipped));
  trials.back().with.outcome = BranchOutcome::kSlipped;
  trials.back().without_anatomy = anatomy(FailureCategory::kSlidOut, "lift", 0.01);
  at_once(trials.back());
  trials.back().ceiling = ceiling(
      {{{"approach+11mm"}, BranchOutcome::kSlipped, FailureCategory::kSlidOut},
       {{"approach+11mm", "lateral+8mm"}, BranchOutcome::kDropped, FailureCategory::kSlidOut}});
  trials.push_back(trial("B#000", 0.3, BranchOutcome::kDropped));
  trials.back().without_anatomy = anatomy(FailureCategory::kTurnedOut, "lift", 0.06);
  trials.back().with =
      adapted(BranchOutcome::kStable, {{0.3, 0.6, 0.55, "", {}}}, 0.55, AdaptionStop::kStable);
  trials.back().methods["random"] =
      row(BranchOutcome::kDropped, 0.3,
          {{0.3, kNoPrediction, 0.25, "", {}}, {0.25, kNoPrediction, 0.2, "", {}}}, 0.2,
          AdaptionStop::kIterationCap, anatomy(FailureCategory::kTurnedOut, "lift", 0.07));
  trials.back().methods["naive"] =
      row(BranchOutcome::kSlipped, 0.3, {{0.3, 0.5, 0.4, "", {}}}, 0.4, AdaptionStop::kLostContact,
          anatomy(FailureCategory::kSlidOut, "hold", 0.02));
  trials.back().methods["oracle"] =
      oracle(BranchOutcome::kStable, 0.3, {{"approach+11mm", BranchOutcome::kStable}});
  trials.back().ceiling =
      ceiling({{{"approach+11mm"}, BranchOutcome::kStable, FailureCategory::kHeld},
               {{"lateral+8mm"}, BranchOutcome::kDropped, FailureCategory::kTurnedOut}});
  trials.push_back(trial("B#001", 0.2, BranchOutcome::kSlipped));
  trials.back().without_anatomy = anatomy(FailureCategory::kTurnedOut, "hold", -0.08);
  trials.back().with =
      adapted(BranchOutcome::kStable, {{0.2, 0.4, 0.35, "", {}}, {0.35, 0.7, 0.6, "", {}}}, 0.6,
              AdaptionStop::kStable);
  trials.back().methods["random"] =
      row(BranchOutcome::kStable, 0.2,
          {{0.2, kNoPrediction, 0.3, "", {}}, {0.3, kNoPrediction, 0.7, "", {}}}, 0.7,
          AdaptionStop::kStable, std::nullopt);
  trials.back().methods["naive"] = row(BranchOutcome::kStable, 0.2, {{0.2, 0.6, 0.7, "", {}}}, 0.7,
                                       AdaptionStop::kStable, std::nullopt);
  trials.back().methods["oracle"] =
      oracle(BranchOutcome::kStable, 0.2, {{"approach+11mm", BranchOutcome::kNoContact}});
  trials.back().ceiling = ceiling(
      {{{"approach+11mm"}, BranchOutcome::kNoContact, FailureCategory::kMissed},
       {{"approach+11mm", "approach+11mm"}, BranchOutcome::kStable, FailureCategory::kHeld}});
  trials.push_back(trial("C#000", 0.4, BranchOutcome::kStable));
  trials.back().with = adapted(BranchOutcome::kDropped, {{0.4, 0.5, 0.45, "", {}}}, 0.45,
                               AdaptionStop::kNoImprovingAction);
  trials.back().with.anatomy = anatomy(FailureCategory::kSlidOut, "shake", 0.03);
  trials.push_back(trial("C#001", 0.1, BranchOutcome::kNoContact));
  trials.back().without_anatomy = anatomy(FailureCategory::kMissed, "closing", 0.0);
  trials.back().with = adapted(BranchOutcome::kNoContact, {}, 0.1, AdaptionStop::kLostContact);
  trials.back().with.anatomy = trials.back().without_anatomy;
  trials.back().ceiling =
      ceiling({{{"approach+11mm"}, BranchOutcome::kNoContact, FailureCategory::kMissed}});
  trials.push_back(trial("D#001", 0.3, BranchOutcome::kSimFault));
  trials.back().without_anatomy = anatomy(FailureCategory::kSimFault, "lift", 0.0);
  trials.back().with = adapted(BranchOutcome::kStable, {}, 0.3, AdaptionStop::kLostContact);
  trials.back().ceiling =
      ceiling({{{"approach+11mm"}, BranchOutcome::kStable, FailureCategory::kHeld}});
  // No grasp planned: both branches fail; the trial counts.
  cli::PairedTrialRecord none = trial("E#000", 0.0, BranchOutcome::kNoGraspPlanned);
  none.prototype = -1;
  none.plan.reset();
  none.plan_status = cli::PlanStatusRecord{GraspPlanStatus::kNoCandidate, 0, 120, 0.0};
  none.initial = {0.0, false, std::nullopt, {}};
  none.with.outcome = BranchOutcome::kNoGraspPlanned;
  none.with.final_p = 0.0;
  none.with.stop.reset();
  for (const char* name : {"random", "naive", "oracle"}) {
    none.methods[name].outcome = BranchOutcome::kNoGraspPlanned;
  }
  trials.push_back(none);
  return trials;
}

/// The classes of the hand-made objects (and of a few training ids the class tests use); E is
/// in no set.
inline std::string HandMadeClass(const std::string& id) {
  const std::map<std::string, std::string> classes = {{"A", "box"},
                                                      {"B", "box"},
                                                      {"C", "flat_tool"},
                                                      {"D", "cylinder"},
                                                      {"031_spoon", "flat_tool"},
                                                      {"proc_box_0012", "box"},
                                                      {"073-e_lego_duplo", "box"}};
  const auto it = classes.find(id);
  return it == classes.end() ? std::string(cli::kUnknownClass) : it->second;
}

/// The lines of HandMadeTrialRecords (what the program writes for them).
inline std::vector<nlohmann::json> HandMadeTrialLines() {
  std::vector<nlohmann::json> lines;
  for (const cli::PairedTrialRecord& r : HandMadeTrialRecords()) lines.emplace_back(r);
  return lines;
}

}  // namespace grasp::testing
