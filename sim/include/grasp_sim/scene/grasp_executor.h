#pragma once
/// @file
/// The grasp protocol on a simulated hand and object (docs/protocol.md):
///
///   place   open to the preshape at the pre-grasp pose (grasp pose backed off along -z_H)
///   approach along z_H to the grasp pose; a hand link touching the table stops it (a guarded
///           move, as a robot with a wrist force sensor does)
///   close   actuator velocity control until the fingers stall at the torque limit (or the
///           actuator reaches its closed position, or close_timeout_s passes); with a wrist
///           travel > 0 the wrist moves along z_H by as much as the fingertips rise (the
///           proximal phalanges swing them back toward the palm), up to that travel and never
///           while a hand link touches the table, so a pinch from the table keeps its height
///   settle  hold still                             <- reading point (the tactile hook runs here)
///   lift    15 cm along +z_W, hold 2 s, shake (x_W then y_W), hold
///   decide  stable if the object is still between the fingers (touching both) and moved less
///           than 2 cm relative to the hand since the reading point.
///
/// The adaption action (paper III-C): open to the preshape, translate the hand by an offset in
/// its own frame H, close again until stall, settle.
///
/// Deterministic: the executor only steps the world; the same calls on a fresh world give a
/// bit-identical trajectory. Wall times are recorded but never feed back into the simulation.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/scene/sim_config.h"
#include "grasp_sim/world/world.h"

namespace grasp::sim {

/// Outcome of a grasp trial: the lift test's verdict, or why nothing was lifted.
enum class GraspStatus {
  kStable,     ///< held through lift, hold and shake, moved < success_max_displacement_m in H
  kSlipped,    ///< still between the fingers but moved too far relative to the hand
  kDropped,    ///< no longer between the fingers
  kNoContact,  ///< the closed fingers touched nothing (a grasp on empty air): nothing lifted
  kSimFault,   ///< the simulation faulted (NaN, explosion, tunnelling): never count the trial
};

/// "stable", "slipped", "dropped", "no_contact", "sim_fault".
std::string ToString(GraspStatus status);

/// How closing the hand (a grasp or an adaption action) ended.
enum class ClosingStatus {
  kTouching,   ///< the hand touches the object at the reading point: the grasp can be lifted
  kNoContact,  ///< the closed fingers touched nothing
  kSimFault,   ///< the simulation faulted
};

/// "touching", "no_contact", "sim_fault".
std::string ToString(ClosingStatus status);

/// Simulated and wall-clock duration of one phase.
struct PhaseTiming {
  std::string name;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
};

/// What placing (or opening and translating) and closing the hand produced: Grasp(), Adapt().
/// The hand ends at the reading point.
struct ClosingResult {
  ClosingStatus status = ClosingStatus::kSimFault;
  SimStatus sim_status = SimStatus::kOk;  ///< the fault when status == kSimFault
  std::vector<PhaseTiming> phases;
  bool stalled = false;                        ///< closing ended in a stall (not a timeout/limit)
  std::vector<int> contact_links_at_reading;   ///< hand links within contact_distance_m of the
                                               ///< object at the reading
  std::vector<int> pressing_links_at_reading;  ///< hand links the object pushes on at the
                                               ///< reading (Hand::LinksPressing)
  Eigen::Isometry3d X_HO_reading = Eigen::Isometry3d::Identity();  ///< object in H at the reading
  /// Ground truth for the failure anatomy (failure_anatomy.h), never for the method: the object
  /// in W when the call began and at the reading, and the measured hand pose at the reading.
  Eigen::Isometry3d X_WO_start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WO_reading = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WH_reading = Eigen::Isometry3d::Identity();

  /// True when the hand touches the object (kTouching): the grasp can be lifted.
  bool touching() const { return status == ClosingStatus::kTouching; }
  /// The trial's outcome when this closing is not lifted: kNoContact or kSimFault. Throws
  /// std::logic_error for a touching closing, whose outcome only the lift test can tell.
  GraspStatus UnliftedOutcome() const;
};

/// Where the object was at the end of one phase of the lift test ("lift", "hold", "shake").
struct LiftPhaseEnd {
  std::string phase;
  bool held = false;                                       ///< still touching links of two fingers
  Eigen::Isometry3d X_HO = Eigen::Isometry3d::Identity();  ///< object in H
};

/// The first simulation step of the lift test at which the object's centre of mass had moved
/// success_max_displacement_m in H since the reading (the lift test's own criterion): where a
/// failure began.
struct LiftFailureOnset {
  std::string phase;    ///< "lift", "hold" or "shake"
  double time_s = 0.0;  ///< simulated time since the lift began [s]
  Eigen::Isometry3d X_HO = Eigen::Isometry3d::Identity();  ///< object in H at that step
};

/// What the lift test produced: LiftAndEvaluate().
struct LiftResult {
  GraspStatus status = GraspStatus::kSimFault;  ///< kStable, kSlipped, kDropped or kSimFault
  SimStatus sim_status = SimStatus::kOk;        ///< the fault when status == kSimFault
  std::vector<PhaseTiming> phases;
  Eigen::Isometry3d X_HO_reading = Eigen::Isometry3d::Identity();  ///< object in H at the reading
  Eigen::Isometry3d X_HO_final = Eigen::Isometry3d::Identity();    ///< object in H at the decision
  double displacement_m = 0.0;           ///< |p_HO_final - p_HO_reading| [m]
  double rotation_rad = 0.0;             ///< rotation of the object in H since the reading [rad]
  double max_table_penetration_m = 0.0;  ///< deepest hand link penetration of the table [m]
  /// Ground truth for the failure anatomy (failure_anatomy.h): each phase's end, in order, and
  /// the failure's onset (absent when the object never moved that far).
  std::vector<LiftPhaseEnd> phase_ends;
  std::optional<LiftFailureOnset> onset;
};

/// A six-axis wrench in H: force [N] then torque [N m] about H's origin.
using Wrench = Eigen::Matrix<double, 6, 1>;

/// What a test lift did (GraspExecutor::TestLift): the ideal wrist sensor's mean wrench before
/// and at the top, and, for labels and the failure accounting only, the object's true motion in
/// the hand.
struct TestLiftResult {
  SimStatus sim_status = SimStatus::kOk;  ///< the first fault, else kOk
  std::vector<PhaseTiming> phases;
  Wrench wrench_rest = Wrench::Zero();  ///< mean over the rest window before the lift
  Wrench wrench_top = Wrench::Zero();   ///< mean over the second half of the pause at the top
  // Ground truth, never for the method:
  bool held_at_top = false;  ///< still touching links of two fingers at the top
  /// The object in H before and at the top (O's origin is the object's centre of mass).
  Eigen::Isometry3d X_HO_before = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_HO_top = Eigen::Isometry3d::Identity();
};

/// One whole trial (GraspExecutor::Run): the closing and, when it touched the object, the lift.
struct GraspTrialResult {
  ClosingResult closing;
  std::optional<LiftResult> lift;  ///< absent when the closing did not touch the object

  /// The lift's status, else the closing's UnliftedOutcome().
  GraspStatus status() const { return lift ? lift->status : closing.UnliftedOutcome(); }
};

/// The default grasp of `model` resting at `X_WO`: top down (z_H = -z_W), x_H along the object's
/// x axis projected on the table, the palm centred above the object's centre at the height where
/// its face clears the object's top by `clearance_m` and the open fingertips clear the table by
/// `tip_clearance_m` (negative: `clearance_m`), whichever is higher.
Eigen::Isometry3d TopDownGraspPose(const ObjectModel& model, const Eigen::Isometry3d& X_WO,
                                   const HandDescription& hand, double clearance_m = 0.015,
                                   double tip_clearance_m = -1.0);

/// Runs at the reading point with the settled world and hand (e.g. to take a tactile reading).
using ReadingHook = std::function<void(const World&, const Hand&)>;

/// What a GraspExecutor carries from one call to the next (GraspExecutor::memory): the last
/// reading point, from which a lift test judges the object's motion, and the wrist travel the
/// grasp allows its actions.
struct ExecutorMemory {
  Eigen::Isometry3d X_HO_reading = Eigen::Isometry3d::Identity();
  double max_wrist_travel_m = 0.0;
};

class GraspExecutor {
 public:
  /// `world`, `hand` and the object must outlive the executor.
  GraspExecutor(World& world, Hand& hand, ObjectHandle object, const ExecutorConfig& config);

  /// The pre-grasp pose of `X_WH_grasp`: backed off by pregrasp_distance_m along -z_H.
  Eigen::Isometry3d PregraspPose(const Eigen::Isometry3d& X_WH_grasp) const;

  /// Place, approach, close, settle: the hand ends at the reading point.
  /// `max_wrist_travel_m`: how far the wrist may follow the fingertips' rise while closing (0:
  /// it stays); kept for the adaption actions of this grasp.
  ClosingResult Grasp(const Eigen::Isometry3d& X_WH_grasp, double preshape_rad,
                      double max_wrist_travel_m = 0.0);
  /// The adaption action from the current grasp: open to `preshape_rad`, translate by `p_H`
  /// (in the current hand frame H), close, settle.
  ClosingResult Adapt(const Eigen::Vector3d& p_H, double preshape_rad);
  /// Lift, hold, shake and decide, from the reading point of the last Grasp()/Adapt().
  LiftResult LiftAndEvaluate();
  /// The test lift (docs/protocol.md, "Test lift"): from the reading point, hold still for
  /// `rest_window_s` (the wrench at rest), lift `height_m` along +z_W at the lift speed, pause
  /// `pause_s` (the wrench at the top: the mean of its second half), run `at_top`, then lower the
  /// hand back to where it was and hold settle_time_s: the object is set back on the table. The
  /// reading point stays the one before: a later LiftAndEvaluate() judges the object's motion
  /// since then, the test lift's included.
  TestLiftResult TestLift(double height_m, double pause_s, double rest_window_s,
                          const std::function<void()>& at_top);
  /// Lets go of the grasp: opens to `open_rad` (holding preshape_time_s), then backs the hand off
  /// along -z_H by pregrasp_distance_m at the approach speed, the way it came in. Returns the
  /// first fault or kOk.
  SimStatus Withdraw(double open_rad);
  /// Grasp(), then, if it touches the object, the hook and LiftAndEvaluate(): one whole trial.
  GraspTrialResult Run(const Eigen::Isometry3d& X_WH_grasp, double preshape_rad,
                       const ReadingHook& hook = {}, double max_wrist_travel_m = 0.0);

  // Phase primitives (each steps the world; returns the first fault or kOk).
  /// Moves the hand's target linearly (slerp for rotation) to `X_WH_goal` at `speed_m_s`, a
  /// rotation of 1 rad taking as long as 0.1 m of translation; with `guard_table`, stops where a
  /// hand link first touches the table.
  SimStatus MoveHandTo(const Eigen::Isometry3d& X_WH_goal, double speed_m_s,
                       bool guard_table = false);
  /// Keeps the current targets for `duration_s`.
  SimStatus Hold(double duration_s);
  /// The lift test's hold: keeps the targets for `duration_s`, or until everything has been at
  /// rest (AtRest) for hold_rest_window_s, when that is > 0 (docs/protocol.md, "Ending the hold
  /// early").
  SimStatus HoldUntilAtRest(double duration_s);
  /// The object and the hand at rest: the object, the palm and the joints slower than
  /// hold_rest_speed_m_s and hold_rest_angular_speed_rad_s, and the actuator at its goal.
  bool AtRest() const;
  /// Closes until stall, the closing limit or the timeout; sets `stalled`.
  SimStatus Close(bool& stalled);

  ExecutorMemory memory() const { return {X_HO_reading_, max_wrist_travel_m_}; }
  void SetMemory(const ExecutorMemory& memory) {
    X_HO_reading_ = memory.X_HO_reading;
    max_wrist_travel_m_ = memory.max_wrist_travel_m;
  }

  /// Object pose in the measured hand frame.
  Eigen::Isometry3d ObjectInHand() const;
  /// True if the object touches links of at least two different fingers.
  bool HeldBetweenFingers() const;
  /// True if a hand link is within contact_distance_m of the table.
  bool TouchingTable() const;

 private:
  // Keeps the targets for `duration_s`, or until everything has been at rest for
  // `rest_window_steps` steps in a row (when > 0).
  SimStatus HoldFor(double duration_s, long rest_window_steps);
  // One world step; during the lift test it also watches for the failure's onset.
  SimStatus Step();
  // The lift phase `phase`, timed, with its end recorded in `out.phase_ends`.
  SimStatus LiftPhase(const std::string& phase, LiftResult& out,
                      const std::function<SimStatus()>& body);
  template <typename Result>
  SimStatus Timed(const std::string& name, Result& result, const std::function<SimStatus()>& phase);
  ClosingResult FinishReach(ClosingResult result);
  SimStatus Shake();
  int FingerOf(int hand_link) const;

  World& world_;
  Hand& hand_;
  ObjectHandle object_;
  ExecutorConfig config_;
  Eigen::Isometry3d X_HO_reading_ = Eigen::Isometry3d::Identity();
  double max_wrist_travel_m_ = 0.0;
  LiftResult* watched_lift_ = nullptr;  // the lift test in progress (Step watches its onset)
  std::string watched_phase_;
  long lift_start_step_ = 0;
};

}  // namespace grasp::sim
