#pragma once
/// @file
/// One paired test trial as a typed record: the plan, the initial reading's estimate, the branch
/// without corrections, the branch with them (the paper's method) and the other method rows
/// (records/method_row.h; the stable threshold it ran with is the run's, in run.json:
/// records/run_settings.h). trials/paired_trial.cc fills it,
/// `to_json` writes the trial line (docs/batch.md), and `from_json` reads a line back for the
/// summary, so the line's vocabulary exists once: outcomes are BranchOutcome's ToString, stop
/// reasons AdaptionStop's.
///
/// `to_json` writes exactly the bytes the lines have had since the method rows (issue 28; before
/// them a line had "baselines", which the reader refuses by name); a line the program did not
/// write (an unknown key, a misspelt outcome,
/// a probability outside [0, 1]) is an InputError naming the trial key and the field. Only
/// `timing` (run-dependent, dropped from canonical files) may also stand in a line.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/adaption/grasp_adapter.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/hand/hand_description.h"
#include "grasp_sim/scene/failure_anatomy.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "records/json_field.h"
#include "records/pose_record.h"
#include "records/test_lift_record.h"

namespace grasp::cli {

/// How a branch (or a method row, or one of the oracle's tries) ended.
enum class BranchOutcome {
  kStable,          ///< the lift test held (sim::GraspStatus::kStable)
  kSlipped,         ///< sim::GraspStatus::kSlipped
  kDropped,         ///< sim::GraspStatus::kDropped
  kNoContact,       ///< the last closing touched nothing, so nothing was lifted
  kSimFault,        ///< the simulation faulted: the pair is never counted
  kNoGraspPlanned,  ///< the planner found no grasp: both branches fail
  kNoneStable,      ///< the oracle and the ceiling only: no action of A lifted stable
                    ///< ("unstable")
};

/// "stable", "slipped", "dropped", "no_contact", "sim_fault" (sim::ToString's words),
/// "no_grasp_planned", "unstable".
std::string ToString(BranchOutcome outcome);
/// Inverse of ToString. Throws InputError naming `name` otherwise.
BranchOutcome BranchOutcomeFromString(const std::string& name);
/// The branch outcome of a trial's sim outcome.
BranchOutcome ToBranchOutcome(sim::GraspStatus status);

/// The planned grasp ("plan"): the fit's score, the planner's pose X_WA (key "X_WH") and the
/// prototype's preshape.
struct PlanRecord {
  double score = 0.0;      ///< the winning prototype's fit score (grasp_planner.h)
  PoseRecord X_WA;         ///< the planned pose of the planner's hand frame A in W
  double opening_m = 0.0;  ///< the prototype's preshape opening [m]
  GraspType grasp_type = GraspType::kPinch;  ///< the prototype's kind of grasp
  double wrist_travel_m = 0.0;  ///< how far the wrist may follow the fingertips while closing [m]
};

/// The planner's status and diagnostics ("plan_status" and "plan_diagnostics"): written by the
/// experience lines, and by a paired trial's line when no grasp was planned.
struct PlanStatusRecord {
  GraspPlanStatus status = GraspPlanStatus::kNoCandidate;
  int candidates = 0;     ///< geometric candidate poses searched
  int object_points = 0;  ///< segmented object points the fit used
  double score = 0.0;     ///< the best fit's score

  /// The status and diagnostics of `plan`.
  static PlanStatusRecord Of(const GraspPlan& plan);
};

/// Writes "plan_status" and "plan_diagnostics" {candidates, object_points, score} into `line`.
void AddPlanStatus(const PlanStatusRecord& plan, nlohmann::json& line);
/// Reads what AddPlanStatus wrote into `line`. @throws InputError naming the field.
PlanStatusRecord ReadPlanStatus(const JsonField& line);

/// The initial grasp ("initial"): its estimate p(stable | x_0), whether the hand closed on the
/// object, every pad's sum and the hand links that touch the object (both absent on a line
/// without a plan). A grasp with touching links but only zero sums touches with no pad.
struct InitialRecord {
  double p = 0.0;                               ///< p(stable | x_0)
  bool closed = false;                          ///< the closing touched the object
  std::optional<std::vector<double>> pad_sums;  ///< each pad's sum of taxel values, hand YAML order
  std::vector<std::string> touching_links;      ///< hand links in contact with the object at the
                                                ///< reading (a solver normal force on them)

  /// The grasp touches with a pad (grasp::TouchesWithPads of pad_sums; false without them).
  bool touches_with_pads() const { return pad_sums && TouchesWithPads(*pad_sums); }
};

/// One executed action of an adapting branch ("iterations[]"): Fig. 6's a, b1, b2.
struct StepRecord {
  double a = 0.0;  ///< p(stable | x_n) before the action
  /// The chooser's prediction of it after the action (eq. 4); NaN (null on the line) for a
  /// chooser that predicts nothing (the random row).
  double b1 = 0.0;
  double b2 = 0.0;                  ///< p(stable | x_{n+1}) on the reading after it
  std::string action;               ///< the action's name (action_set.h)
  std::vector<double> predicted_p;  ///< every action's eq. 4 score at this decision
};

/// One predictor's error against the true next reading (PredictionMetrics); NaN stands for null.
struct PredictionCheckRecord {
  double rmse_taxels = 0.0;                 ///< of the predicted mean against the truth
  double log_likelihood_per_feature = 0.0;  ///< of the truth under the prediction
  double p_predicted = 0.0;                 ///< eq. 4 on the prediction
  double p_at_mean = 0.0;                   ///< the estimate at the predicted mean
  double p_truth = 0.0;                     ///< the estimate on the true next reading
};

/// Why one lift did not hold ("anatomy", on every lift of a branch whose outcome is not stable):
/// sim::FailureAnatomy from the simulator's truth, angles in degrees and links by name. For the
/// summary's decomposition only; no method reads it.
struct AnatomyRecord {
  sim::FailureCategory category = sim::FailureCategory::kHeld;  ///< the rule's category
  std::string failed_in;      ///< "closing", "lift", "hold" or "shake"
  double rotation_deg = 0.0;  ///< the object's turn in H, reading to the failure's onset
  Eigen::Vector3d rotation_axis_H = Eigen::Vector3d::UnitX();     ///< ... about this axis
  Eigen::Vector3d com_translation_H_m = Eigen::Vector3d::Zero();  ///< its COM's move in H [m]
  double turn_share = 0.0;  ///< how much of the COM's move the turn about x_H explains
  Eigen::Vector3d com_from_grasp_H_m = Eigen::Vector3d::Zero();  ///< COM - grasp centre [m]
  double lever_arm_m = 0.0;                 ///< gravity's moment arm about the closing axis [m]
  double pushed_m = 0.0;                    ///< the object's move in W while the hand closed [m]
  double pushed_deg = 0.0;                  ///< ... and its turn
  std::vector<std::string> touching_links;  ///< links the object pushes on at the reading
  std::vector<double> pad_sums;             ///< every pad's sum at the reading

  /// The record of `anatomy`, links named from `hand`.
  static AnatomyRecord Of(const sim::FailureAnatomy& anatomy, const sim::HandDescription& hand);
};

/// The paper's branch ("with"): the adaption loop, or the lift at once when the initial grasp is
/// predicted stable.
struct AdaptedBranchRecord {
  BranchOutcome outcome = BranchOutcome::kSimFault;  ///< of the final grasp's lift
  std::vector<StepRecord> iterations;                ///< the executed actions, in order
  double final_p = 0.0;                              ///< the estimate of the grasp that was lifted
  /// Why the loop stopped; nullopt when nothing ran because no grasp was planned (written as
  /// "no_grasp_planned").
  std::optional<AdaptionStop> stop;
  /// Whether the branch's replay of the initial grasp read the same as branch A (when adapted).
  std::optional<bool> replay_identical;
  /// Per executed action, each predictor's check by name (the method's branch only).
  std::optional<std::vector<std::map<std::string, PredictionCheckRecord>>> prediction_checks;
  /// Why its own lift did not hold (absent when it held, or when the branch did not adapt: it
  /// then lifted the grasp of "without", whose anatomy the line has).
  std::optional<AnatomyRecord> anatomy;
};

/// One re-plan of a method row ("replans[]", MethodRow::replan_on_lost_contact): the row's grasp
/// had no pad in contact, so the hand retracted, the camera took a new view, the planner planned
/// on it and, when it found a grasp, the hand grasped again.
struct ReplanRecord {
  /// The new plan's status and diagnostics (on the line: "plan_status", "plan_diagnostics").
  PlanStatusRecord plan;
  int prototype = -1;  ///< the new plan's prototype (-1 without a plan)
  /// How the new closing ended (nullopt without a plan); a simulation fault ends the row.
  std::optional<sim::ClosingStatus> closing;
  std::vector<double> pad_sums;  ///< each pad's sum at the new reading (empty without a plan)
  /// Some pad of the new reading has a taxel above adaption.contact_threshold (the adapter's
  /// stop rule 2): false asks for the next re-plan.
  bool pad_contact = false;
  std::optional<double> p;  ///< the new grasp's estimate, by its prototype's classifier (rows
                            ///< that read the estimate, with a plan)
  std::vector<StepRecord> iterations;  ///< the row's loop on the new grasp (loop rows)
  /// Why that loop stopped (loop rows, with a plan whose closing did not fault).
  std::optional<AdaptionStop> stop;
};

/// One method row of a trial (the line's "methods.<name>", records/method_row.h). What a row
/// holds follows its policy: a loop row (kEq5, kRandom) has initial_p, iterations, final_p and
/// stop; the oracle initial_p, and `tried` where it tried; a re-planning row `replans`. A row
/// that lifted the initial grasp at once (predicted stable; or, re-planning without a loop, a
/// grasp with a pad in contact) has the outcome and anatomy of "without": it is that lift. On a
/// trial without a plan a row has only its outcome, "no_grasp_planned".
struct MethodRowRecord {
  BranchOutcome outcome = BranchOutcome::kSimFault;  ///< of the row's lift (oracle: kStable or
                                                     ///< kNoneStable where it tried)
  /// The row's own estimate of the initial grasp (rows that read one): the paper's classifier
  /// today, so initial.p; a row with another classifier writes its own.
  std::optional<double> initial_p;
  std::vector<StepRecord> iterations;  ///< loop rows: the actions executed on the initial grasp
  std::optional<double> final_p;       ///< loop rows: the estimate of the grasp that was lifted
  std::optional<AdaptionStop> stop;    ///< loop rows: why the loop on the initial grasp stopped
  std::optional<std::map<std::string, BranchOutcome>> tried;  ///< the oracle where it tried:
                                                              ///< each action's lift, by name
  std::optional<std::vector<ReplanRecord>> replans;           ///< re-planning rows, in order
  /// Test-lift rows: every test lift, in order (the last one's grasp was lifted, unless it
  /// dropped the object).
  std::optional<std::vector<TestLiftRecord>> test_lifts;
  std::optional<AnatomyRecord> anatomy;  ///< why the row's lift did not hold (not where the
                                         ///< oracle tried: no one lift is its own)
};

/// One try of the action set's ceiling: a sequence of actions from the identical state, then the
/// lift.
struct CeilingTryRecord {
  std::vector<std::string> actions;  ///< the actions' names, in the order executed
  BranchOutcome outcome = BranchOutcome::kSimFault;
  sim::FailureCategory category = sim::FailureCategory::kHeld;  ///< the lift's anatomy category
};

/// The action set's ceiling ("ceiling", on every trial whose branch without corrections fails):
/// every sequence of 1 to `depth` actions of A tried physically from the identical state,
/// whatever the estimate said. Its outcome is kStable when one of them lifted stable.
struct CeilingRecord {
  int depth = 0;                                       ///< the longest sequence tried
  BranchOutcome outcome = BranchOutcome::kNoneStable;  ///< kStable or kNoneStable
  std::optional<int> rescued_at;        ///< the shortest length of a sequence that lifted stable
  std::vector<CeilingTryRecord> tries;  ///< shortest first, each length in action-set order
};

/// One paired test trial (docs/batch.md, "Trial line schema").
struct PairedTrialRecord {
  std::string key;         ///< "<object>#<seed index>" (batch_runner.h)
  std::string object;      ///< the test object's id
  int seed_index = 0;      ///< which of the object's seeds
  std::uint64_t seed = 0;  ///< the trial's seed (StageSeed "test")
  /// "ok" for every trial the program ran; the summary excludes a line of any other status (and
  /// reads nothing else from it).
  std::string status = "ok";
  std::optional<std::string> config_hash;  ///< stamped by the batch runner
  int prototype = -1;
  std::optional<PlanRecord> plan;               ///< the planned grasp, or
  std::optional<PlanStatusRecord> plan_status;  ///< why there is none (exactly one is set)
  InitialRecord initial;
  BranchOutcome without = BranchOutcome::kSimFault;  ///< "without": {"outcome", "anatomy"}
  std::optional<AnatomyRecord> without_anatomy;      ///< when "without" was lifted and failed
  AdaptedBranchRecord with;
  /// The config's method rows (test.methods) by name; empty (no "methods" on the line) when it
  /// lists none.
  std::map<std::string, MethodRowRecord> methods;
  std::optional<CeilingRecord> ceiling;  ///< when "without" fails (test.ceiling_depth > 0)
};

/// The trial line of `record`.
void to_json(nlohmann::json& j, const PairedTrialRecord& record);
/// Reads a trial line.
/// @throws InputError "trial '<key>'.<field>: <problem>" for a line the program would not write.
void from_json(const nlohmann::json& j, PairedTrialRecord& record);

/// Reads every line into a record.
/// @throws InputError as from_json.
std::vector<PairedTrialRecord> ParsePairedTrialRecords(const std::vector<nlohmann::json>& lines);

}  // namespace grasp::cli
