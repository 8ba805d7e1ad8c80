#include "grasp_sim/scene/grasp_executor.h"

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletDynamicsCommon.h>

#include "grasp/common/error.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/builtin_shapes.h"

namespace grasp::sim {
namespace {

// MoveHandTo's time scale for rotations (an arbitrary but fixed scale): turning by 1 rad takes as
// long as translating by this far, so a move at v m/s turns the hand at v / 0.1 rad/s.
constexpr double kMoveMetresPerRadian = 0.1;  // [m/rad]

}  // namespace

std::string ToString(GraspStatus status) {
  switch (status) {
    case GraspStatus::kStable: return "stable";
    case GraspStatus::kSlipped: return "slipped";
    case GraspStatus::kDropped: return "dropped";
    case GraspStatus::kNoContact: return "no_contact";
    case GraspStatus::kSimFault: return "sim_fault";
  }
  return "unknown";
}

std::string ToString(ClosingStatus status) {
  switch (status) {
    case ClosingStatus::kTouching: return "touching";
    case ClosingStatus::kNoContact: return "no_contact";
    case ClosingStatus::kSimFault: return "sim_fault";
  }
  return "unknown";
}

GraspStatus ClosingResult::UnliftedOutcome() const {
  switch (status) {
    case ClosingStatus::kNoContact: return GraspStatus::kNoContact;
    case ClosingStatus::kSimFault: return GraspStatus::kSimFault;
    case ClosingStatus::kTouching: break;
  }
  throw std::logic_error("ClosingResult::UnliftedOutcome: a touching closing must be lifted");
}

Eigen::Isometry3d TopDownGraspPose(const ObjectModel& model, const Eigen::Isometry3d& X_WO,
                                   const HandDescription& hand, double clearance_m,
                                   double tip_clearance_m) {
  if (tip_clearance_m < 0.0) tip_clearance_m = clearance_m;
  const Eigen::Vector3d u_O = X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double top_z = X_WO.translation().z() + ExtentAlongAxis(model, u_O);
  // The palm's face and the deepest reach of the open fingers along z_H.
  const PalmFaceFrame frame(hand);
  const double palm_face = frame.palm_face_m(), reach = frame.fingertip_z_m();
  Eigen::Vector3d x_W = X_WO.linear().col(0);
  x_W.z() = 0.0;
  if (x_W.norm() < 1e-6) x_W = Eigen::Vector3d::UnitX();
  x_W.normalize();
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z_W = -Eigen::Vector3d::UnitZ();
  X_WH.linear() << x_W, z_W.cross(x_W), z_W;
  X_WH.translation() = X_WO.translation();
  X_WH.translation().z() = std::max(top_z + palm_face + clearance_m, reach + tip_clearance_m);
  return X_WH;
}

GraspExecutor::GraspExecutor(World& world, Hand& hand, ObjectHandle object,
                             const ExecutorConfig& config)
    : world_(world), hand_(hand), object_(object), config_(config) {
  hand_.SetMotionForceLimit(config_.hand_max_force_n);
}

Eigen::Isometry3d GraspExecutor::PregraspPose(const Eigen::Isometry3d& X_WH_grasp) const {
  return X_WH_grasp * Eigen::Translation3d(0, 0, -config_.pregrasp_distance_m);
}

SimStatus GraspExecutor::MoveHandTo(const Eigen::Isometry3d& X_WH_goal, double speed_m_s,
                                    bool guard_table) {
  const Eigen::Isometry3d start = hand_.pose_target();
  const double distance = (X_WH_goal.translation() - start.translation()).norm();
  // The move lasts as long as its translation or its rotation needs, whichever is longer.
  const double angle = Eigen::AngleAxisd(start.linear().transpose() * X_WH_goal.linear()).angle();
  const double duration = std::max(distance, angle * kMoveMetresPerRadian) / speed_m_s;
  const long steps = std::max(1L, static_cast<long>(std::ceil(duration / world_.time_step_s())));
  const Eigen::Quaterniond q0(start.linear()), q1(X_WH_goal.linear());
  for (long i = 1; i <= steps; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(steps);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    X.translation() = (1.0 - s) * start.translation() + s * X_WH_goal.translation();
    hand_.SetPoseTarget(X);
    const SimStatus status = Step();
    if (status != SimStatus::kOk) return status;
    if (guard_table && TouchingTable()) return SimStatus::kOk;  // the target stays where it is
  }
  return SimStatus::kOk;
}

SimStatus GraspExecutor::Step() {
  const SimStatus status = world_.Step();
  if (watched_lift_ != nullptr && !watched_lift_->onset && status == SimStatus::kOk) {
    const Eigen::Isometry3d X_HO = ObjectInHand();
    if ((X_HO.translation() - X_HO_reading_.translation()).norm() >=
        config_.success_max_displacement_m) {
      const double t =
          static_cast<double>(world_.num_steps() - lift_start_step_) * world_.time_step_s();
      watched_lift_->onset = LiftFailureOnset{watched_phase_, t, X_HO};
    }
  }
  return status;
}

SimStatus GraspExecutor::Hold(double duration_s) { return HoldFor(duration_s, 0); }

bool GraspExecutor::AtRest() const {
  const double v = config_.hold_rest_speed_m_s, w = config_.hold_rest_angular_speed_rad_s;
  if (world_.object_linear_velocity(object_).norm() >= v ||
      world_.object_angular_velocity(object_).norm() >= w) {
    return false;
  }
  const btMultiBody& hand = *hand_.multibody();
  if (hand.getBaseVel().norm() >= v || hand.getBaseOmega().norm() >= w) return false;
  return hand_.joint_velocities().lpNorm<Eigen::Infinity>() < w && hand_.actuator_ramp_done();
}

SimStatus GraspExecutor::HoldUntilAtRest(double duration_s) {
  return HoldFor(duration_s, std::lround(config_.hold_rest_window_s / world_.time_step_s()));
}

SimStatus GraspExecutor::HoldFor(double duration_s, long rest_window_steps) {
  const long steps = std::lround(duration_s / world_.time_step_s());
  long at_rest = 0;
  for (long i = 0; i < steps; ++i) {
    const SimStatus status = Step();
    if (status != SimStatus::kOk) return status;
    if (rest_window_steps <= 0) continue;
    at_rest = AtRest() ? at_rest + 1 : 0;
    if (at_rest >= rest_window_steps) break;
  }
  return SimStatus::kOk;
}

SimStatus GraspExecutor::Close(bool& stalled) {
  const ActuatorSpec& a = hand_.description().actuator;
  hand_.CommandClose(a.closing_speed_rad_s);
  stalled = false;
  // Wrist compensation: follow the fingertips' rise along z_H, up to max_wrist_travel_m_.
  const Eigen::Isometry3d X_WH_start = hand_.pose_target();
  const HandDescription& d = hand_.description();
  const double depth_start = d.FingertipJointDepth(hand_.joint_positions());
  double travel = 0.0;
  const long max_steps = std::lround(config_.close_timeout_s / world_.time_step_s());
  const long stall_steps = std::max(1L, std::lround(a.stall_time_s / world_.time_step_s()));
  long slow_steps = 0;
  for (long i = 0; i < max_steps; ++i) {
    const SimStatus status = Step();
    if (status != SimStatus::kOk) return status;
    if (max_wrist_travel_m_ > 0.0 && !TouchingTable()) {
      const double rise = depth_start - d.FingertipJointDepth(hand_.joint_positions());
      travel = std::clamp(std::max(travel, rise), 0.0, max_wrist_travel_m_);
      hand_.SetPoseTarget(X_WH_start * Eigen::Translation3d(0, 0, travel));
    }
    if (hand_.actuator_position() >= a.closed_position_rad - 1e-3)
      return SimStatus::kOk;  // at the limit
    slow_steps = std::abs(hand_.actuator_velocity()) < a.stall_speed_rad_s ? slow_steps + 1 : 0;
    if (slow_steps >= stall_steps) {
      stalled = true;
      return SimStatus::kOk;
    }
  }
  return SimStatus::kOk;
}

SimStatus GraspExecutor::Shake() {
  const Eigen::Isometry3d base = hand_.pose_target();
  const double period = 1.0 / config_.shake_frequency_hz;
  const long steps = std::lround(config_.shake_cycles * period / world_.time_step_s());
  for (int axis = 0; axis < 2; ++axis) {  // x_W, then y_W
    for (long i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) * world_.time_step_s();
      Eigen::Isometry3d X = base;
      X.translation()[axis] +=
          config_.shake_amplitude_m * std::sin(2.0 * M_PI * config_.shake_frequency_hz * t);
      hand_.SetPoseTarget(X);
      const SimStatus status = Step();
      if (status != SimStatus::kOk) return status;
    }
    hand_.SetPoseTarget(base);
  }
  return SimStatus::kOk;
}

namespace {

void MarkFault(ClosingResult& result) { result.status = ClosingStatus::kSimFault; }
void MarkFault(LiftResult& result) { result.status = GraspStatus::kSimFault; }
void MarkFault(TestLiftResult&) {}  // its sim_status says it

}  // namespace

template <typename Result>
SimStatus GraspExecutor::Timed(const std::string& name, Result& outcome,
                               const std::function<SimStatus()>& phase) {
  const long steps0 = world_.num_steps();
  const auto wall0 = std::chrono::steady_clock::now();
  const SimStatus status = phase();
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall0;
  outcome.phases.push_back({name,
                            static_cast<double>(world_.num_steps() - steps0) * world_.time_step_s(),
                            wall.count()});
  if (status != SimStatus::kOk) {
    MarkFault(outcome);
    outcome.sim_status = status;
  }
  return status;
}

Eigen::Isometry3d GraspExecutor::ObjectInHand() const {
  return hand_.X_WH().inverse() * world_.object_pose(object_);
}

int GraspExecutor::FingerOf(int hand_link) const {
  const HandDescription& d = hand_.description();
  int link = hand_link;
  while (link > 0 && d.joints[static_cast<size_t>(link - 1)].parent_link != 0) {
    link = d.joints[static_cast<size_t>(link - 1)].parent_link;
  }
  return link;
}

bool GraspExecutor::TouchingTable() const {
  return !hand_.LinksTouching(world_.table(), config_.contact_distance_m).empty();
}

bool GraspExecutor::HeldBetweenFingers() const {
  std::set<int> fingers;
  for (int link : hand_.LinksTouching(world_.object_body(object_), config_.contact_distance_m)) {
    if (FingerOf(link) > 0) fingers.insert(FingerOf(link));
  }
  return fingers.size() >= 2;
}

ClosingResult GraspExecutor::FinishReach(ClosingResult outcome) {
  outcome.contact_links_at_reading =
      hand_.LinksTouching(world_.object_body(object_), config_.contact_distance_m);
  outcome.pressing_links_at_reading = hand_.LinksPressing(world_.object_body(object_));
  outcome.status = outcome.contact_links_at_reading.empty() ? ClosingStatus::kNoContact
                                                            : ClosingStatus::kTouching;
  X_HO_reading_ = ObjectInHand();
  outcome.X_HO_reading = X_HO_reading_;
  outcome.X_WO_reading = world_.object_pose(object_);
  outcome.X_WH_reading = hand_.X_WH();
  return outcome;
}

ClosingResult GraspExecutor::Grasp(const Eigen::Isometry3d& X_WH_grasp, double preshape_rad,
                                   double max_wrist_travel_m) {
  ClosingResult out;
  out.X_WO_start = world_.object_pose(object_);
  max_wrist_travel_m_ = max_wrist_travel_m;
  const double preshape_s = config_.preshape_time_s;
  auto place = [&] {
    hand_.CommandPosition(preshape_rad);
    const SimStatus s = MoveHandTo(PregraspPose(X_WH_grasp), config_.approach_speed_m_s);
    return s != SimStatus::kOk ? s : Hold(preshape_s);
  };
  if (Timed("place", out, place) != SimStatus::kOk) return out;
  auto approach = [&] { return MoveHandTo(X_WH_grasp, config_.approach_speed_m_s, true); };
  if (Timed("approach", out, approach) != SimStatus::kOk) return out;
  if (Timed("close", out, [&] { return Close(out.stalled); }) != SimStatus::kOk) return out;
  if (Timed("settle", out, [&] { return Hold(config_.settle_time_s); }) != SimStatus::kOk)
    return out;
  return FinishReach(std::move(out));
}

ClosingResult GraspExecutor::Adapt(const Eigen::Vector3d& p_H, double preshape_rad) {
  ClosingResult out;
  out.X_WO_start = world_.object_pose(object_);
  auto open = [&] {
    hand_.CommandPosition(preshape_rad);
    return Hold(config_.preshape_time_s);
  };
  if (Timed("open", out, open) != SimStatus::kOk) return out;
  const Eigen::Isometry3d goal = hand_.pose_target() * Eigen::Translation3d(p_H);
  if (Timed("translate", out, [&] { return MoveHandTo(goal, config_.adapt_speed_m_s); }) !=
      SimStatus::kOk)
    return out;
  if (Timed("close", out, [&] { return Close(out.stalled); }) != SimStatus::kOk) return out;
  if (Timed("settle", out, [&] { return Hold(config_.settle_time_s); }) != SimStatus::kOk)
    return out;
  return FinishReach(std::move(out));
}

SimStatus GraspExecutor::LiftPhase(const std::string& phase, LiftResult& out,
                                   const std::function<SimStatus()>& body) {
  watched_phase_ = phase;
  const SimStatus status = Timed(phase, out, body);
  if (status == SimStatus::kOk)
    out.phase_ends.push_back({phase, HeldBetweenFingers(), ObjectInHand()});
  return status;
}

LiftResult GraspExecutor::LiftAndEvaluate() {
  LiftResult out;
  out.X_HO_reading = X_HO_reading_;
  watched_lift_ = &out;
  lift_start_step_ = world_.num_steps();
  struct Unwatch {  // the watch ends with the lift test, however it returns
    LiftResult*& watched;
    ~Unwatch() { watched = nullptr; }
  } unwatch{watched_lift_};
  Eigen::Isometry3d lifted = hand_.pose_target();
  lifted.translation().z() += config_.lift_height_m;
  if (LiftPhase("lift", out, [&] { return MoveHandTo(lifted, config_.lift_speed_m_s); }) !=
      SimStatus::kOk)
    return out;
  if (LiftPhase("hold", out, [&] { return HoldUntilAtRest(config_.hold_time_s); }) !=
      SimStatus::kOk)
    return out;
  auto shake = [&] {
    const SimStatus s = Shake();
    return s != SimStatus::kOk ? s : Hold(config_.post_shake_time_s);
  };
  if (LiftPhase("shake", out, shake) != SimStatus::kOk) return out;
  out.X_HO_final = ObjectInHand();
  out.displacement_m = (out.X_HO_final.translation() - X_HO_reading_.translation()).norm();
  out.rotation_rad =
      Eigen::AngleAxisd(X_HO_reading_.linear().transpose() * out.X_HO_final.linear()).angle();
  if (!out.phase_ends.back().held) {
    out.status = GraspStatus::kDropped;
  } else {
    out.status = out.displacement_m < config_.success_max_displacement_m ? GraspStatus::kStable
                                                                         : GraspStatus::kSlipped;
  }
  out.max_table_penetration_m = world_.max_table_penetration_m();
  return out;
}

TestLiftResult GraspExecutor::TestLift(double height_m, double pause_s, double rest_window_s,
                                       const std::function<void()>& at_top) {
  TestLiftResult out;
  out.X_HO_before = ObjectInHand();
  // Holds for `duration_s`, averaging the wrist wrench over the last `window_s` of it.
  auto hold_and_sense = [&](double duration_s, double window_s, Wrench& mean) {
    const long steps = std::max(1L, std::lround(duration_s / world_.time_step_s()));
    const long window = std::clamp(std::lround(window_s / world_.time_step_s()), 1L, steps);
    mean.setZero();
    for (long i = 0; i < steps; ++i) {
      const SimStatus status = Step();
      if (status != SimStatus::kOk) return status;
      if (i >= steps - window) mean += hand_.WristWrench();
    }
    mean /= static_cast<double>(window);
    return SimStatus::kOk;
  };
  // The arm first holds where the hand is: a closing with wrist travel can leave the target
  // below the palm (the fingertips pressed on the table), and a lift of the target by 1-2 cm
  // would then only ease that press.
  const Eigen::Isometry3d rest = hand_.X_WH();
  hand_.SetPoseTarget(rest);
  Eigen::Isometry3d top = rest;
  top.translation().z() += height_m;
  const std::vector<std::pair<std::string, std::function<SimStatus()>>> up = {
      {"test_rest", [&] { return hold_and_sense(rest_window_s, rest_window_s, out.wrench_rest); }},
      {"test_lift", [&] { return MoveHandTo(top, config_.lift_speed_m_s); }},
      {"test_pause", [&] { return hold_and_sense(pause_s, pause_s / 2.0, out.wrench_top); }},
  };
  for (const auto& [name, phase] : up) {
    out.sim_status = Timed(name, out, phase);
    if (out.sim_status != SimStatus::kOk) return out;
  }
  out.held_at_top = HeldBetweenFingers();
  out.X_HO_top = ObjectInHand();
  if (at_top) at_top();
  auto lower = [&] {
    const SimStatus s = MoveHandTo(rest, config_.lift_speed_m_s);
    return s != SimStatus::kOk ? s : Hold(config_.settle_time_s);
  };
  out.sim_status = Timed("test_lower", out, lower);
  return out;
}

SimStatus GraspExecutor::Withdraw(double open_rad) {
  hand_.CommandPosition(open_rad);
  const SimStatus opened = Hold(config_.preshape_time_s);
  if (opened != SimStatus::kOk) return opened;
  return MoveHandTo(PregraspPose(hand_.pose_target()), config_.approach_speed_m_s);
}

GraspTrialResult GraspExecutor::Run(const Eigen::Isometry3d& X_WH_grasp, double preshape_rad,
                                    const ReadingHook& hook, double max_wrist_travel_m) {
  GraspTrialResult trial;
  trial.closing = Grasp(X_WH_grasp, preshape_rad, max_wrist_travel_m);
  if (!trial.closing.touching()) return trial;
  if (hook) hook(world_, hand_);
  trial.lift = LiftAndEvaluate();
  return trial;
}

}  // namespace grasp::sim
