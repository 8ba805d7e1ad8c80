#pragma once
/// @file
/// The Bullet world: a btMultiBodyDynamicsWorld in double precision, z up, SI units, a static table
/// whose top face is the plane z_W = 0, and a fixed time step.
///
/// Determinism: the world is single threaded, steps exactly one fixed step per Step() call (no
/// internal sub-stepping or time accumulation) and adds bodies in call order, so the same sequence
/// of calls on a fresh World gives a bit-identical trajectory.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/objects/object_model.h"

class btCollisionObject;
class btMultiBodyDynamicsWorld;
class btRigidBody;

namespace grasp::sim {

/// Physical parameters of the world (assets/configs/sim.yaml, section `physics`).
struct PhysicsConfig {
  double time_step_s = 1.0 / 480.0;  ///< fixed step [s]
  int solver_iterations = 60;        ///< sequential-impulse iterations per step
  double gravity_m_s2 = -9.81;       ///< gravity along z_W [m/s^2]
  double erp = 0.2;                  ///< contact/joint error reduction per step [-]
  double mimic_erp = 2.0;            ///< position feedback of the mimic gear constraints [-]
  /// Share of the last step's impulse that every multibody contact row (the fingers' contacts)
  /// starts from, Bullet's articulated warm starting; 0 turns it off [0, 1]. Without it the
  /// grip is rebuilt from zero in every step and takes about 100 iterations (docs/performance.md).
  double articulated_warmstarting = 1.0;
  Eigen::Vector3d table_half_extents_m{0.5, 0.5, 0.05};  ///< table box; top at z_W = 0 [m]
  double table_friction = 0.8;                           ///< table Coulomb friction [-]
  /// Torsional friction length of the table's contacts [m]: the largest spin moment is it x mu N
  /// (a rigid-rigid contact patch of about 2 mm).
  double table_spinning_friction_m = 0.001;
  /// Rolling resistance length of every object [m] (a ball on the table: about 0.1 mm). Bullet
  /// solves spinning friction of rigid-rigid contacts only when their rolling friction is > 0.
  double object_rolling_friction_m = 0.0001;
  double fault_max_speed_m_s = 20.0;  ///< faster than this is a simulation fault [m/s]
  double fault_min_z_m = -0.02;       ///< an object centre below this z_W fell through [m]

  /// Throws InputError naming the field when a value is out of range.
  void Validate() const;
};

/// Health of the simulation, checked after every step.
enum class SimStatus {
  kOk,                 ///< all states finite and plausible
  kNonFinite,          ///< a NaN or infinite position or velocity
  kExplodingVelocity,  ///< a body faster than PhysicsConfig::fault_max_speed_m_s
  kBelowTable,         ///< an object's centre below PhysicsConfig::fault_min_z_m
};

/// Name of a status ("ok", "non_finite", ...).
std::string ToString(SimStatus status);

/// Handle of an object added to the world (index in insertion order).
struct ObjectHandle {
  int index = -1;
};

/// Collision groups (Bullet filter bits) used by every body of the project.
namespace collision_group {
inline constexpr int kStatic = 1 << 6;  ///< the table
inline constexpr int kObject = 1 << 7;  ///< grasped objects
inline constexpr int kHand = 1 << 8;    ///< the hand's links (no self-collision)
}  // namespace collision_group

/// Steps every World on the calling thread has taken since the thread began: what a trial
/// simulated is the difference over it (a run's accounting, docs/performance.md). A count, so
/// that the difference does not depend on the thread's history.
long ThreadSimulatedSteps();

/// A saved World (World::SaveState), to be put back into a fresh World built the same way
/// (World::RestoreState): every body's pose and velocity (objects, the hands' bases and joints),
/// every contact point with the impulses the solver cached on it (its warm start), the step
/// count and the table-penetration watch. What a body is and how it is driven (shapes, masses,
/// constraints, the hand's targets) is not in it: the World it goes into is built with those.
/// Immutable; copies share the data.
class WorldState {
 public:
  WorldState();
  ~WorldState();
  WorldState(const WorldState&);
  WorldState& operator=(const WorldState&);

  /// A hash of every saved value, the contact points in a canonical order (not the dispatcher's,
  /// which depends on the world's history): two states with the same digest continue alike.
  std::uint64_t Digest() const;

  struct Data;

 private:
  friend class World;
  std::shared_ptr<const Data> data_;
};

/// The simulated scene. Not copyable; owns every Bullet object it creates.
class World {
 public:
  /// Builds the world and the table. Throws InputError if `config` is invalid.
  explicit World(const PhysicsConfig& config = PhysicsConfig{});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const PhysicsConfig& config() const { return config_; }
  double time_step_s() const { return config_.time_step_s; }
  /// Simulated time since construction [s] (number of steps x time step).
  double time_s() const { return static_cast<double>(num_steps_) * config_.time_step_s; }
  long num_steps() const { return num_steps_; }

  /// Adds `model` as a dynamic rigid body whose object frame O is at `X_WO`. The collision shape
  /// is a compound of the model's convex parts; the body frame is the principal-axis frame of
  /// I_O (the rotation goes into the compound's child transforms). Throws InputError if the model
  /// has no parts, a non-positive mass, a non-positive-definite inertia or a bad part.
  ObjectHandle AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO);

  int num_objects() const { return static_cast<int>(objects_.size()); }
  /// Pose of the object frame O in the world.
  Eigen::Isometry3d object_pose(ObjectHandle handle) const;
  /// Velocity of the object's centre of mass in W [m/s].
  Eigen::Vector3d object_linear_velocity(ObjectHandle handle) const;
  /// Angular velocity of the object in W [rad/s].
  Eigen::Vector3d object_angular_velocity(ObjectHandle handle) const;
  /// Teleports an object (pose and zero velocity); for scene setup only.
  void SetObjectPose(ObjectHandle handle, const Eigen::Isometry3d& X_WO);
  /// The Bullet body of an object (for contact queries by the sensors).
  btRigidBody* object_body(ObjectHandle handle) const;

  /// Registers `callback` to run before every step (forces that must be re-applied each step,
  /// e.g. gravity compensation). Returns an id for RemovePreStepCallback.
  int AddPreStepCallback(std::function<void()> callback);
  void RemovePreStepCallback(int id);
  /// Registers `callback` to run in every step after collision detection and before the
  /// constraint solve, when this step's contact points exist (e.g. to set their friction).
  /// Returns an id for RemovePreSolveCallback.
  int AddPreSolveCallback(std::function<void()> callback);
  void RemovePreSolveCallback(int id);

  /// Advances exactly one fixed time step and returns the health of the scene afterwards.
  SimStatus Step();
  /// Steps `n` times, stopping at the first fault; returns the last status.
  SimStatus StepN(long n);
  /// The world's state (WorldState) after the last step.
  WorldState SaveState() const;
  /// Puts `state` back: this World must never have stepped and hold the same bodies as the one
  /// saved (the same objects, then the same hands, added in the same order; the table). It
  /// sets every body, runs one collision pass (no time passes) so that the contact manifolds
  /// exist, and gives each the saved points of the same bodies and shape children. Two fresh
  /// Worlds built alike and restored from one state step bit-identically; they continue the
  /// saved world up to the order in which Bullet visits the contacts. A state with non-finite
  /// values (a faulted world) is put back without the collision pass, to be destroyed, not
  /// stepped. Throws std::invalid_argument when the bodies do not match or the world has
  /// stepped.
  void RestoreState(const WorldState& state);
  /// The saved contact points the last RestoreState() could not put back: its collision pass
  /// found no contact of the same bodies and shape children there (the saved world's points
  /// were ones it kept from earlier steps). They start cold, as a new contact does.
  int lost_contact_points() const { return lost_contact_points_; }

  /// Health check of every object and multibody without stepping.
  SimStatus CheckHealth() const;

  /// The underlying Bullet world (for the hand, sensors and renderer inside grasp::sim).
  btMultiBodyDynamicsWorld* bullet_world() const;
  /// The table's collision object.
  const btCollisionObject* table() const;
  /// Deepest penetration of a multibody link (the hand) into the table over the steps since
  /// construction or the last ResetTablePenetration() [m, >= 0].
  double max_table_penetration_m() const { return max_table_penetration_m_; }
  void ResetTablePenetration() { max_table_penetration_m_ = 0.0; }

 private:
  struct Impl;
  PhysicsConfig config_;
  std::unique_ptr<Impl> impl_;
  struct ObjectEntry {
    btRigidBody* body = nullptr;
    Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();  ///< object frame in body frame
  };
  std::vector<ObjectEntry> objects_;
  std::vector<std::pair<int, std::function<void()>>> pre_step_;
  int next_callback_id_ = 0;
  long num_steps_ = 0;
  double max_table_penetration_m_ = 0.0;
  int lost_contact_points_ = 0;

  void TrackTablePenetration();

  const ObjectEntry& entry(ObjectHandle handle) const;
};

}  // namespace grasp::sim
