#pragma once
/// @file
/// One grasping trial's world as the method meets it: a table, one object resting at a random
/// pose, the hand, its two tactile pads and the depth camera. It hands the method only what a
/// robot would have: a depth image, tactile + proprioceptive readings (with the pad poses from
/// forward kinematics), and the outcome of the lift test. The object's true pose is available
/// for logging and snapshots only (`X_WO_true()`), never for the method.
///
/// Randomness: every source draws from its own stream derived from the trial seed, so that the
/// same seed gives the same placement, the same image, the same calibration error and the same
/// readings, and so that two GraspScenes built with the same seed and driven by the same calls
/// are bit-identical. This is how a trial branches (with / without corrections): replay.
///   placement   Rng(DeriveSeed(seed, "placement", 0))
///   camera      Rng(DeriveSeed(seed, "camera", r))        views after the r-th Retract() (r = 0:
///                                                         before any), one stream per period
///   calibration Rng(DeriveSeed(seed, "calibration", k))   k-th hand placement
///   tactile     Rng(DeriveSeed(seed, "tactile", k))       k-th reading
///   wrist       Rng(DeriveSeed(seed, "wrist", k))         k-th test lift's sensor errors
/// So a scene that replays a grasp and then retracts sees a view with noise of its own whether
/// or not it observed before, and its next grasp draws a new calibration error, as a real arm
/// placed again would.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/depth_image.h"
#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/render/render_scene.h"
#include "grasp_sim/render/rgb_image.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/scene_assets.h"

namespace grasp::sim {

/// Lets a dropped object come to rest: at least p.settle_time_s, then until it has been at rest
/// (both speeds below p's thresholds) for p.rest_window_s, or p.max_settle_time_s has passed.
/// Returns the first fault, else kOk.
SimStatus SettleObject(World& world, ObjectHandle object, const PlacementConfig& p);

/// The test lift's protocol and the wrist sensor's errors (reproduce.yaml's `test_lift` block;
/// docs/protocol.md, "Test lift").
struct TestLiftConfig {
  double height_m = 0.015;          ///< how far the hand lifts along +z_W [m]
  double pause_s = 0.5;             ///< the pause at the top; its second half is sensed [s]
  double rest_window_s = 0.1;       ///< the still hold before the lift, sensed [s]
  double force_noise_n = 0.1;       ///< per-axis stddev of a mean force reading [N]
  double torque_noise_n_m = 0.005;  ///< per-axis stddev of a mean torque reading [N m]
  double force_bias_n = 0.5;        ///< per-axis stddev of the offset common to one test lift's
                                    ///< two readings (the tare's drift) [N]
  double torque_bias_n_m = 0.02;    ///< the same for torque [N m]
};

/// What a test lift gave the robot (GraspScene::TestLift): the pads at the top and the wrist
/// sensor's two readings with their errors; and the truth, for labels and accounting only.
struct TestLiftObservation {
  TactileReading top;                   ///< the reading at the top of the lift
  Wrench wrench_rest = Wrench::Zero();  ///< the sensor at rest, with bias and noise
  Wrench wrench_top = Wrench::Zero();   ///< the sensor at the top, with bias and noise
  TestLiftResult truth;                 ///< never for the method
};

/// The result of placing the hand and closing it (a grasp or an adaption action).
struct GraspAttempt {
  ClosingResult closing;   ///< touching() when the hand closed on the object
  TactileReading reading;  ///< the reading at the reading point
  Eigen::Isometry3d X_WH_commanded = Eigen::Isometry3d::Identity();  ///< with calibration error
};

/// A saved GraspScene (GraspScene::Save): the world (WorldState), how the hand is driven, what
/// the executor remembers, and the scene's own counters and streams. A scene restored from it
/// (the restoring constructor) continues as the saved one would, and every scene restored from
/// one state is bit-identical to every other: the trial's branches start from it
/// (docs/protocol.md, "One saved state").
struct SceneState {
  std::uint64_t seed = 0;
  std::string object_id;  ///< ObjectModel::id of the scene's object
  WorldState world;
  HandControl hand;
  double hand_actuator_rad = 0.0;  ///< the hand's actuator at the save (to build it)
  ExecutorMemory executor;
  Eigen::Isometry3d X_WO_initial = Eigen::Isometry3d::Identity();
  SimStatus placement_status = SimStatus::kOk;
  std::uint64_t num_placements = 0, num_retracts = 0, num_readings = 0, num_test_lifts = 0;
  bool grasped = false;
  double preshape_rad = 0.0;
  Rng camera_rng{0};

  /// A hash of the whole state (WorldState::Digest and the rest): equal digests, equal futures.
  std::uint64_t Digest() const;
};

class GraspScene {
 public:
  /// Builds the world, puts `object` on the table at a random pose from the seed's placement
  /// stream, lets it settle, and adds the hand parked out of view, open. `assets` and `object`
  /// must outlive the scene.
  GraspScene(const SceneAssets& assets, const ObjectModel& object, std::uint64_t seed);
  /// A scene in the saved state `state` (Save) of a scene of the same `assets` and `object`:
  /// the world built anew (table, object, hand) and restored (World::RestoreState), no time
  /// simulated. Throws std::invalid_argument when `state` is of another object or hand.
  GraspScene(const SceneAssets& assets, const ObjectModel& object, const SceneState& state);
  ~GraspScene();
  GraspScene(const GraspScene&) = delete;
  GraspScene& operator=(const GraspScene&) = delete;

  /// The depth image of the scene (object + table; the hand is parked out of view), with noise
  /// from the camera stream. Needs an OSMesa context on this thread (created on first use).
  DepthImage Observe();

  /// Moves the hand to the planned grasp `X_WH_planned` (plus the calibration error), opened to
  /// `opening_m`, approaches, closes (the wrist following the fingertips' rise by up to
  /// `max_wrist_travel_m`, GraspExecutor::Grasp), settles and reads the pads.
  GraspAttempt Grasp(const Eigen::Isometry3d& X_WH_planned, double opening_m,
                     double max_wrist_travel_m = 0.0);

  /// The adaption action: open to the last grasp's opening, translate by `p_H` in the hand
  /// frame, close, settle, read.
  GraspAttempt ExecuteAction(const Eigen::Vector3d& p_H);

  /// The test lift (GraspExecutor::TestLift) with a reading at the top (the next tactile
  /// stream) and the wrist sensor's errors from Rng(DeriveSeed(seed, "wrist", k)), the scene's
  /// k-th test lift. The object is set back down and still held; the reading point is unchanged.
  TestLiftObservation TestLift(const TestLiftConfig& config);

  /// Lift 15 cm, hold, shake, decide (from the current reading point).
  LiftResult Lift();

  /// Gives up the current grasp: opens the hand fully, withdraws it along -z_H by the
  /// pre-grasp distance (GraspExecutor::Withdraw), parks it out of view, open, as at
  /// construction, and lets the object settle (SettleObject) where the grasp left it. Observe()
  /// then sees the object at rest and no hand, from the next camera stream; the next Grasp()
  /// places the hand anew (its own calibration draw). Returns the first fault, else kOk; after
  /// a fault the scene must not be used but to be destroyed.
  /// Throws std::invalid_argument when called before Grasp() or twice without one between.
  [[nodiscard]] SimStatus Retract();

  /// The scene's whole state, to start other scenes from (SceneState).
  SceneState Save() const;
  /// Saved contact points the restore of this scene could not put back
  /// (World::lost_contact_points; 0 for a scene not restored).
  int lost_contact_points() const;

  /// A fresh tactile + proprioceptive reading of the current state (next tactile stream).
  TactileReading Read();

  /// A colour snapshot of the current scene (object, table, hand) from the colour camera, with
  /// an optional action arrow from the palm centre along `arrow_p_H` (hand frame, metres), drawn
  /// at least 5 cm long and on top of the scene so that it shows over the palm.
  /// Hand links touching the object are drawn green.
  RgbImage RenderColour(const std::optional<Eigen::Vector3d>& arrow_p_H = std::nullopt);
  /// A close-up of the grasp with the colour camera's intrinsics, from a camera placed by the
  /// hand pose: it looks along y_H at the point between the fingertip pads, from the side where
  /// the palm does not hide the contact, with the palm at the top of the image and the distance
  /// chosen so that the opening, the fingers and the object's part between them fill the view.
  /// Touching links green, the action arrow as in RenderColour.
  RgbImage RenderCloseUp(const std::optional<Eigen::Vector3d>& arrow_p_H = std::nullopt);

  /// True pose of the object: for logs and pictures only, never for the method.
  Eigen::Isometry3d X_WO_true() const;
  /// The object as placed after settling (for logs).
  const Eigen::Isometry3d& X_WO_initial() const;
  /// The measured hand pose.
  Eigen::Isometry3d X_WH() const;
  std::uint64_t seed() const { return seed_; }

 private:
  struct Impl;
  RenderScene ColourScene(const std::optional<Eigen::Vector3d>& arrow_p_H) const;
  std::unique_ptr<Impl> impl_;
  std::uint64_t seed_;
};

}  // namespace grasp::sim
