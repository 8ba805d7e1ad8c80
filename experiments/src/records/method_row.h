#pragma once
/// @file
/// The method rows of a paired test trial (docs/experiment.md, "Method rows"): a row is a named
/// policy run from the identical state after the initial grasp, with its own stop rules, then
/// lifted and judged like every branch. Every row is one MethodRow, run by one function
/// (trials/paired_trial.cc, RunRow); its record is a MethodRowRecord under the line's `methods`
/// (records/paired_trial_record.h), except the paper's, which the line keeps as `with`.
///
/// A row that reads the estimate (every policy but kNone) gates on it like the paper: on a
/// grasp predicted stable (p0 > stable_threshold) it lifts at once, so its outcome is the one
/// without corrections. A row with `replan_on_lost_contact` gives up a grasp whose reading has
/// no pad in contact (no taxel above adaption.contact_threshold, the adapter's stop rule 2):
/// it retracts the hand, takes a new depth image from the same camera, plans again on it with
/// the same planner and grasps, up to test.replan_attempts times; a loop row then runs its loop
/// again on the new grasp (with the new plan's prototype classifier). The method never sees the
/// simulator's truth: a re-plan uses only the new image.

#include <optional>
#include <string>
#include <vector>

#include "grasp/regrasp/test_lift.h"

namespace grasp::cli {

/// How a row chooses its actions.
enum class RowPolicy {
  kEq5,     ///< the adapter's loop with eq. 5 and the row's predictor (GraspAdapter::Run)
  kRandom,  ///< the adapter's loop with a uniformly random action (RandomActionChooser)
  /// Every single action of A executed physically from the identical state and lifted (the
  /// oracle: an upper bound that costs real grasps); stable when one held, or the grasp without
  /// an action did.
  kOracle,
  kNone,  ///< no action: the row's only move is the re-plan on lost contact
  /// The test lift (docs/test_lift.md): lift 1-2 cm, pause, sense the turn, set down; on a
  /// detected rotation regrasp along y_H by the row's RegraspRule and test again, up to
  /// test_lift.max_regrasps times; then the lift test. It lifts before it decides, unlike the
  /// paper's method, and a test lift that drops the object fails the row.
  kTestLift,
};

/// The predictor g of a kEq5 row.
enum class RowPredictor {
  kMethod,  ///< the method's (adaption.predictor: residual or shift)
  kNaive,   ///< the naive predictor x_{n+1} = x_n (naive_predictor.h)
};

/// One method row: its name on the line, in configs and in the summary, and what it does.
struct MethodRow {
  std::string name;
  RowPolicy policy = RowPolicy::kEq5;
  RowPredictor predictor = RowPredictor::kMethod;  ///< used by kEq5 only
  /// Re-plan when the row's grasp has no pad in contact (see the file comment).
  bool replan_on_lost_contact = false;
  /// The vision method (docs/vision.md; grasp/adaption/vision_adapter.h): the row's estimate is
  /// the vision classifier's p(stable | x, s) with the grasp's shape context from the view, and
  /// its loop chooses among A and the view's moves (kEq5: eq. 5 on that estimate; kRandom: at
  /// random among the same candidates).
  bool vision = false;
  /// How a kTestLift row chooses its regrasp (grasp/regrasp/test_lift.h).
  RegraspRule regrasp = RegraspRule::kWrench;

  /// Whether the row reads the classifier's estimate, and so gates on it (every policy but
  /// kNone and kTestLift).
  bool reads_estimate() const {
    return policy != RowPolicy::kNone && policy != RowPolicy::kTestLift;
  }
  /// Whether the row runs the adapter's loop (kEq5, kRandom): its record has iterations,
  /// final_p and stop.
  bool has_loop() const { return policy == RowPolicy::kEq5 || policy == RowPolicy::kRandom; }
};

/// The paper's method, the line's `with`: eq. 5 with the method's predictor, no re-plan. It
/// always runs and is no entry of `test.methods`.
MethodRow PaperRow();

/// Every row a config may list, in the order the summary and the report show them:
///   random        kRandom
///   naive         kEq5 with the naive predictor
///   oracle        kOracle
///   replan        kNone, re-plans on lost contact
///   paper+replan  kEq5 with the method's predictor (the paper's loop), re-plans on lost contact
///   vision        kEq5 on the vision estimate, among A and the view's moves
///   vision+replan vision, re-plans on lost contact
///   vision_random kRandom among vision's candidates, stopping on the vision estimate: the random
///                 row of the vision loop
///   vision_random+replan  vision_random, re-plans on lost contact
///   test_lift     kTestLift, regrasps to the centre of mass the wrist's load gives
///   test_lift_halfway  kTestLift, regrasps halfway to the end the turn sank to (Feng's rule)
///   test_lift_random   kTestLift, regrasps at random between the object's ends: the random row
///                 of the test-lift rows
const std::vector<MethodRow>& MethodRows();

/// The row of `name` among MethodRows(), or nullopt.
std::optional<MethodRow> FindMethodRow(const std::string& name);

/// The rows named by `names` (the config's test.methods), in that order. `where` names the list
/// in messages (e.g. "reproduce.yaml: field 'test.methods'").
/// @throws InputError "<where>[<i>] = '<name>': ..." for an unknown name (listing the known
///         ones), a name listed twice, or "with" (the paper's row always runs).
std::vector<MethodRow> MethodRowsOf(const std::vector<std::string>& names,
                                    const std::string& where);

/// The random row of `name`'s loop, the row it is tested against: "vision_random" for "vision",
/// "vision_random+replan" for "vision+replan", "test_lift_random" for the test-lift rows,
/// "random" for every other row (the paper's loop); empty for the random rows themselves.
std::string RandomRowOf(const std::string& name);

/// The names of `rows`, in order.
std::vector<std::string> NamesOf(const std::vector<MethodRow>& rows);

}  // namespace grasp::cli
