#pragma once
/// @file
/// The physics_benchmark scene (a hand above an object on the table) rebuilt in MuJoCo from the
/// project's own descriptions, so that the MuJoCo row follows the hand files: links, collision
/// boxes, joints, limits and inertias from the HandDescription, the object's parts and mass from
/// its ObjectModel, the table, time step and gravity from the PhysicsConfig.
///
/// How the adaptive fingers (hand_description.h) are said in MJCF:
/// - curl theta_f = q_p + q_d: a fixed tendon with range [0, max_curl] (the parallel stop and the
///   inner stop);
/// - the torsion spring -k (preload + theta) on theta: an actuator on that tendon whose force is a
///   fixed affine bias (no control input);
/// - drive y_f = q_p + c theta = (1 + c) q_p + c q_d: a fixed tendon per finger; the fingers share
///   one motor: an equality y_f = y_0 (the gear train) and one actuator on the mean drive
///   coordinate, whose stroke ends at closed_position_rad (the tendon's upper limit);
/// - the motor: a position servo whose target ramps at closing_speed_rad_s, force bounded by the
///   stall torque (force_limit_n x L_p per finger, as in Hand). At stall it pushes with the bound,
///   as Bullet's drive row does.
/// - the palm is a free body welded to a mocap body at the commanded pose (Bullet holds it with a
///   stiff bounded constraint); gravity on the hand's links is cancelled by an applied force at
///   each COM (as Hand does).
/// - contacts are explicit pairs with Bullet's combined coefficients: friction mu_link x mu_object
///   (finger and palm pairs) and mu_table x mu_object; the finger pairs have condim 4 with the
///   skin's torsional friction length x mu and a softer reference (the skin); the table pair has
///   condim 4 with the table's spinning friction.
/// Mimic (<mimic>) hands are not supported here (throws std::invalid_argument).

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "grasp_sim/hand/hand_description.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/world/world.h"

struct mjModel_;
struct mjData_;

namespace grasp::bench {

/// Solver settings of the MuJoCo scene.
struct MujocoSettings {
  bool elliptic_cone = true;  ///< elliptic friction cones (else pyramidal)
  int iterations = 100;       ///< Newton iterations at most
  double tolerance = 1e-8;    ///< solver tolerance (MuJoCo's default)
  /// Ratio of the friction rows' impedance to the normal rows' (elliptic cones). MuJoCo's soft
  /// friction lets a held object creep: measured on the lifted box, 1.8 mm/s at 1 (the default),
  /// 0.2 mm/s at 10.
  double impratio = 10.0;
  /// Time constant of the skin's contact reference [s] (solref; MuJoCo needs >= 2 time steps).
  double skin_time_constant_s = 0.01;
  double motor_kp = 200.0;  ///< position gain of the motor servo [N m/rad]
  double motor_kv = 0.5;    ///< its damping [N m s/rad]
};

/// MJCF text of the scene: `hand` with its frame H at `X_WH`, fully open; `object` with its frame
/// O at `X_WO`; the table and solver of `physics`. Throws std::invalid_argument for a mimic hand or
/// an object part that is not a box, sphere or cylinder.
std::string MakeHandOnObjectMjcf(const sim::HandDescription& hand, const Eigen::Isometry3d& X_WH,
                                 const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                                 const sim::PhysicsConfig& physics,
                                 const MujocoSettings& settings = {});

/// The compiled scene and its state.
class MujocoHandScene {
 public:
  /// Compiles MakeHandOnObjectMjcf(...). Throws std::runtime_error with MuJoCo's message if the
  /// model does not compile.
  MujocoHandScene(const sim::HandDescription& hand, const Eigen::Isometry3d& X_WH,
                  const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                  const sim::PhysicsConfig& physics, const MujocoSettings& settings = {});
  ~MujocoHandScene();
  MujocoHandScene(const MujocoHandScene&) = delete;
  MujocoHandScene& operator=(const MujocoHandScene&) = delete;

  /// Starts closing at `speed_rad_s` of the drive coordinate (the servo's target ramps).
  void CommandClose(double speed_rad_s);
  /// One time step.
  void Step();
  /// Moves the palm's commanded pose (the mocap body) by `dz_m` along z_W (for the lift check).
  void MovePalm(double dz_m);

  double time_step_s() const;
  /// Object position in W [m] and the palm's (measured) position in W [m].
  Eigen::Vector3d object_position() const;
  Eigen::Vector3d palm_position() const;
  /// Mean drive coordinate of the fingers [rad] and the deepest contact penetration [m, >= 0].
  double actuator_position() const;
  double max_penetration_m() const;

 private:
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  int object_body_ = -1;
  int palm_body_ = -1;
  int palm_mocap_ = -1;
  int motor_ = -1;
  int drive_tendon_ = -1;
  double target_rad_ = 0.0;
  double speed_rad_s_ = 0.0;
  double closed_rad_ = 1.0;
};

}  // namespace grasp::bench
