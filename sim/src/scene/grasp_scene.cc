#include "grasp_sim/scene/grasp_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "grasp/common/random.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/render/depth_camera.h"
#include "grasp_sim/render/renderer.h"
#include "grasp_sim/render/snapshot.h"
#include "grasp_sim/tactile/tactile_sensor.h"
#include "grasp_sim/world/world.h"
#include "scene/scene_render.h"

namespace grasp::sim {
namespace {

// The parked hand's palm sits this high above the table centre [m]: above the eyes of both
// default cameras (depth 0.55 m, colour 0.51 m above the table, both looking down), so it is out
// of their views. The depth image never draws the hand anyway (Observe renders table + object).
constexpr double kParkHeightM = 1.2;

bool SameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.near_m == b.near_m && a.far_m == b.far_m;
}

bool SameNoise(const DepthNoiseConfig& a, const DepthNoiseConfig& b) {
  return a.enabled == b.enabled && a.sigma_constant_m == b.sigma_constant_m &&
         a.sigma_quadratic_per_m == b.sigma_quadratic_per_m &&
         a.grazing_start_deg == b.grazing_start_deg && a.grazing_full_deg == b.grazing_full_deg &&
         a.random_dropout_probability == b.random_dropout_probability;
}

// One depth camera (and so one OSMesa context) per thread, reused by every scene on that thread
// and rebuilt only when a scene needs other intrinsics or noise.
DepthCamera& ThreadDepthCamera(const DepthCameraConfig& config) {
  thread_local std::unique_ptr<DepthCamera> camera;
  if (!camera || !SameIntrinsics(camera->config().intrinsics, config.intrinsics) ||
      !SameNoise(camera->config().noise, config.noise)) {
    camera = std::make_unique<DepthCamera>(config);
  }
  camera->set_pose(config.X_WC);
  return *camera;
}

// One colour renderer (context + texture cache) per thread.
Renderer& ThreadRenderer() {
  thread_local Renderer renderer;
  return renderer;
}

// Object frame O uniform in the placement box and yaw range, lowest point drop_height_m above
// the table. Draws x, y, yaw in that order.
Eigen::Isometry3d DrawPlacement(const ObjectModel& model, const PlacementConfig& p, Rng& rng) {
  const double x = rng.Uniform(-p.x_range_m, p.x_range_m);
  const double y = rng.Uniform(-p.y_range_m, p.y_range_m);
  const double yaw = rng.Uniform(-p.yaw_range_rad, p.yaw_range_rad);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(x, y, LowestPointBelowOrigin(model) + p.drop_height_m);
  return X_WO;
}

// X_WH_planned with the calibration error: a translation N(0, s_t^2) per world axis, and a
// rotation exp([w]x) about the hand origin, w ~ N(0, s_r^2) per world axis. Draws t then w.
Eigen::Isometry3d ApplyCalibrationError(const Eigen::Isometry3d& X_WH,
                                        const CalibrationErrorConfig& c, Rng& rng) {
  Eigen::Vector3d dp, w;
  for (int i = 0; i < 3; ++i) dp[i] = rng.Normal(0.0, c.translation_stddev_m);
  for (int i = 0; i < 3; ++i) w[i] = rng.Normal(0.0, c.rotation_stddev_rad);
  Eigen::Isometry3d out = X_WH;
  out.translation() += dp;
  if (w.norm() > 0.0) {
    out.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * X_WH.linear();
  }
  return out;
}

Eigen::Isometry3d ParkPose() {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WH.translation() = Eigen::Vector3d(0, 0, kParkHeightM);
  return X_WH;
}

}  // namespace

SimStatus SettleObject(World& world, ObjectHandle object, const PlacementConfig& p) {
  const double dt = world.time_step_s();
  const long min_steps = std::lround(p.settle_time_s / dt);
  const long max_steps = std::max(min_steps, std::lround(p.max_settle_time_s / dt));
  const long window = std::max(1L, std::lround(p.rest_window_s / dt));
  long steps_at_rest = 0;
  for (long i = 0; i < max_steps && (i < min_steps || steps_at_rest < window); ++i) {
    const SimStatus status = world.Step();
    if (status != SimStatus::kOk) return status;
    const bool at_rest = world.object_linear_velocity(object).norm() < p.rest_linear_speed_m_s &&
                         world.object_angular_velocity(object).norm() < p.rest_angular_speed_rad_s;
    steps_at_rest = at_rest ? steps_at_rest + 1 : 0;
  }
  return SimStatus::kOk;
}

struct GraspScene::Impl {
  Impl(const SceneAssets& a, const ObjectModel& m, std::uint64_t seed)
      : assets(a),
        model(m),
        world(a.sim.physics),
        camera_rng(DeriveSeed(seed, "camera", 0)),
        meshes(internal::MakeSceneMeshes(m, a.hand, a.sim.physics.table_half_extents_m)) {}

  // (Re)builds the hand at X_WH with the actuator at `actuator_rad`, its executor and one
  // tactile sensor per pad on the pad link's collider. Members are destroyed sensors first.
  void BuildHand(const Eigen::Isometry3d& X_WH, double actuator_rad) {
    sensors.clear();
    executor.reset();
    hand.reset();
    hand = std::make_unique<Hand>(world, assets.hand, X_WH, actuator_rad);
    executor = std::make_unique<GraspExecutor>(world, *hand, object, assets.sim.executor);
    for (std::size_t k = 0; k < assets.pads.size(); ++k) {
      const int link = assets.hand.pads[k].link;
      // The collider frame is the link's principal frame Cm (HandLink::X_LCm).
      const Eigen::Isometry3d X_CL = assets.hand.links[link].X_LCm().inverse();
      sensors.push_back(std::make_unique<TactileSensor>(
          assets.pads[k], world.bullet_world(), hand->collider(link), world.time_step_s(), X_CL));
      sensors.back()->SetObject(world.object_body(object));
    }
  }

  const SceneAssets& assets;
  const ObjectModel& model;
  World world;  // declared before the hand: destroyed after it
  ObjectHandle object;
  Eigen::Isometry3d X_WO_initial = Eigen::Isometry3d::Identity();
  SimStatus placement_status = SimStatus::kOk;
  std::unique_ptr<Hand> hand;
  std::unique_ptr<GraspExecutor> executor;
  std::vector<std::unique_ptr<TactileSensor>> sensors;
  Rng camera_rng;
  internal::SceneMeshes meshes;
  std::uint64_t num_placements = 0;  // index k of the calibration stream
  std::uint64_t num_retracts = 0;    // index r of the camera stream
  std::uint64_t num_readings = 0;    // index k of the tactile stream
  std::uint64_t num_test_lifts = 0;  // index k of the wrist stream
  bool grasped = false;              // a Grasp() has placed the hand
  double preshape_rad = 0.0;         // actuator preshape of the last Grasp()
};

GraspScene::GraspScene(const SceneAssets& assets, const ObjectModel& object, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(assets, object, seed)), seed_(seed) {
  Rng placement(DeriveSeed(seed, "placement", 0));
  impl_->object =
      impl_->world.AddObject(object, DrawPlacement(object, assets.placement, placement));
  impl_->placement_status = SettleObject(impl_->world, impl_->object, assets.placement);
  impl_->X_WO_initial = impl_->world.object_pose(impl_->object);
  impl_->BuildHand(ParkPose(), assets.hand.actuator.open_position_rad);
}

GraspScene::GraspScene(const SceneAssets& assets, const ObjectModel& object,
                       const SceneState& state)
    : impl_(std::make_unique<Impl>(assets, object, state.seed)), seed_(state.seed) {
  if (object.id != state.object_id) {
    throw std::invalid_argument("GraspScene: a state of object '" + state.object_id +
                                "' cannot be restored into a scene of '" + object.id + "'");
  }
  Impl& s = *impl_;
  s.object = s.world.AddObject(object, state.X_WO_initial);
  s.BuildHand(state.hand.X_WH_target, state.hand_actuator_rad);
  s.world.RestoreState(state.world);
  s.hand->SetControl(state.hand);
  s.executor->SetMemory(state.executor);
  s.X_WO_initial = state.X_WO_initial;
  s.placement_status = state.placement_status;
  s.num_placements = state.num_placements;
  s.num_retracts = state.num_retracts;
  s.num_readings = state.num_readings;
  s.num_test_lifts = state.num_test_lifts;
  s.grasped = state.grasped;
  s.preshape_rad = state.preshape_rad;
  s.camera_rng = state.camera_rng;
}

GraspScene::~GraspScene() = default;

SceneState GraspScene::Save() const {
  const Impl& s = *impl_;
  SceneState state;
  state.seed = seed_;
  state.object_id = s.model.id;
  state.world = s.world.SaveState();
  state.hand = s.hand->control();
  state.hand_actuator_rad = s.hand->actuator_position();
  state.executor = s.executor->memory();
  state.X_WO_initial = s.X_WO_initial;
  state.placement_status = s.placement_status;
  state.num_placements = s.num_placements;
  state.num_retracts = s.num_retracts;
  state.num_readings = s.num_readings;
  state.num_test_lifts = s.num_test_lifts;
  state.grasped = s.grasped;
  state.preshape_rad = s.preshape_rad;
  state.camera_rng = s.camera_rng;
  return state;
}

int GraspScene::lost_contact_points() const { return impl_->world.lost_contact_points(); }

std::uint64_t SceneState::Digest() const {
  std::uint64_t h = HashString(object_id, Mix64(seed ^ world.Digest()));
  const auto mix = [&h](double x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    h = Mix64(h ^ bits);
  };
  for (const Eigen::Isometry3d* X : {&hand.X_WH_target, &executor.X_HO_reading, &X_WO_initial}) {
    for (int i = 0; i < 16; ++i) mix(X->matrix().data()[i]);
  }
  for (double x : hand.command) mix(x);
  for (double x : {hand.position_goal_rad, hand.position_now_rad, hand_actuator_rad,
                   executor.max_wrist_travel_m, preshape_rad}) {
    mix(x);
  }
  for (std::uint64_t n :
       {num_placements, num_retracts, num_readings, num_test_lifts,
        static_cast<std::uint64_t>(placement_status), static_cast<std::uint64_t>(grasped),
        static_cast<std::uint64_t>(hand.position_mode)}) {
    h = Mix64(h ^ n);
  }
  Rng camera = camera_rng;  // its next draw stands for its state
  h = Mix64(h ^ camera());
  return h;
}

DepthImage GraspScene::Observe() {
  const RenderScene scene = internal::TableAndObject(impl_->meshes, X_WO_true());
  return ThreadDepthCamera(impl_->assets.camera.depth).Render(scene, impl_->camera_rng);
}

GraspAttempt GraspScene::Grasp(const Eigen::Isometry3d& X_WH_planned, double opening_m,
                               double max_wrist_travel_m) {
  Impl& s = *impl_;
  Rng calibration(DeriveSeed(seed_, "calibration", s.num_placements++));
  GraspAttempt attempt;
  attempt.X_WH_commanded = ApplyCalibrationError(X_WH_planned, s.assets.calibration, calibration);
  s.preshape_rad = s.assets.ActuatorForOpening(opening_m);
  s.grasped = true;
  if (s.placement_status != SimStatus::kOk) {  // the object faulted while settling
    attempt.closing.status = ClosingStatus::kSimFault;
    attempt.closing.sim_status = s.placement_status;
    attempt.reading = TactileReading::Zero(s.assets.tactile_layout());
    return attempt;
  }
  // The move from the park pose through free space is not simulated: the hand is rebuilt at
  // the pre-grasp pose, already at the preshape (docs/protocol.md).
  s.BuildHand(s.executor->PregraspPose(attempt.X_WH_commanded), s.preshape_rad);
  attempt.closing = s.executor->Grasp(attempt.X_WH_commanded, s.preshape_rad, max_wrist_travel_m);
  attempt.reading = attempt.closing.status == ClosingStatus::kSimFault
                        ? TactileReading::Zero(s.assets.tactile_layout())
                        : Read();
  return attempt;
}

GraspAttempt GraspScene::ExecuteAction(const Eigen::Vector3d& p_H) {
  Impl& s = *impl_;
  if (!s.grasped) throw std::invalid_argument("GraspScene::ExecuteAction: called before Grasp()");
  if (!p_H.allFinite()) throw std::invalid_argument("GraspScene::ExecuteAction: p_H is not finite");
  GraspAttempt attempt;
  attempt.closing = s.executor->Adapt(p_H, s.preshape_rad);
  attempt.X_WH_commanded = s.hand->pose_target();
  attempt.reading = attempt.closing.status == ClosingStatus::kSimFault
                        ? TactileReading::Zero(s.assets.tactile_layout())
                        : Read();
  return attempt;
}

SimStatus GraspScene::Retract() {
  Impl& s = *impl_;
  if (!s.grasped) throw std::invalid_argument("GraspScene::Retract: no grasp to retract from");
  const double open_rad = s.assets.hand.actuator.open_position_rad;
  SimStatus status = s.executor->Withdraw(open_rad);
  // As for the approach, the move through free space to the park pose is not simulated.
  s.BuildHand(ParkPose(), open_rad);
  s.grasped = false;
  if (status == SimStatus::kOk) status = SettleObject(s.world, s.object, s.assets.placement);
  s.camera_rng = Rng(DeriveSeed(seed_, "camera", ++s.num_retracts));
  return status;
}

TestLiftObservation GraspScene::TestLift(const TestLiftConfig& config) {
  Impl& s = *impl_;
  if (!s.grasped) throw std::invalid_argument("GraspScene::TestLift: called before Grasp()");
  TestLiftObservation out;
  out.truth = s.executor->TestLift(config.height_m, config.pause_s, config.rest_window_s,
                                   [&] { out.top = Read(); });
  if (out.top.pads.empty()) out.top = TactileReading::Zero(s.assets.tactile_layout());
  // The sensor's errors: one bias for both readings, then each reading's noise.
  Rng rng(DeriveSeed(seed_, "wrist", s.num_test_lifts++));
  Wrench bias;
  for (int i = 0; i < 6; ++i)
    bias[i] = rng.Normal(0.0, i < 3 ? config.force_bias_n : config.torque_bias_n_m);
  for (Wrench* w : {&out.wrench_rest, &out.wrench_top}) {
    const Wrench& truth = w == &out.wrench_rest ? out.truth.wrench_rest : out.truth.wrench_top;
    for (int i = 0; i < 6; ++i) {
      (*w)[i] = truth[i] + bias[i] +
                rng.Normal(0.0, i < 3 ? config.force_noise_n : config.torque_noise_n_m);
    }
  }
  return out;
}

LiftResult GraspScene::Lift() {
  if (!impl_->grasped) throw std::invalid_argument("GraspScene::Lift: called before Grasp()");
  return impl_->executor->LiftAndEvaluate();
}

TactileReading GraspScene::Read() {
  Impl& s = *impl_;
  Rng rng(DeriveSeed(seed_, "tactile", s.num_readings++));
  TactileReading reading;
  for (const auto& sensor : s.sensors) reading.pads.push_back(sensor->Sense(rng));
  reading.X_HP = s.hand->PadPosesInHand();
  reading.proprioception = s.hand->proprioception();
  return reading;
}

// The scene of a colour view: table, object, hand (touching links green) and the action arrow.
RenderScene GraspScene::ColourScene(const std::optional<Eigen::Vector3d>& arrow_p_H) const {
  const Impl& s = *impl_;
  RenderScene scene = internal::TableAndObject(s.meshes, X_WO_true());
  const Eigen::Isometry3d X_WH_now = X_WH();
  const std::vector<int> touching = s.hand->LinksTouching(s.world.object_body(s.object),
                                                          s.assets.sim.executor.contact_distance_m);
  internal::AddHandLinks(s.meshes, X_WH_now,
                         s.assets.hand.LinkPosesInHand(s.hand->joint_positions()), touching,
                         &scene);
  if (arrow_p_H.has_value() && arrow_p_H->norm() > 0.0) {
    // Actions are ~1 cm: drawn at their true length they would be a few pixels.
    constexpr double kMinArrowLength_m = 0.05;
    const Eigen::Vector3d p_H =
        arrow_p_H->normalized() * std::max(arrow_p_H->norm(), kMinArrowLength_m);
    AddActionArrow(&scene, X_WH_now.translation(), X_WH_now * p_H);
  }
  return scene;
}

RgbImage GraspScene::RenderColour(const std::optional<Eigen::Vector3d>& arrow_p_H) {
  return ThreadRenderer().Render(ColourScene(arrow_p_H), impl_->assets.camera.colour);
}

RgbImage GraspScene::RenderCloseUp(const std::optional<Eigen::Vector3d>& arrow_p_H) {
  const Impl& s = *impl_;
  const Eigen::Isometry3d X_WH_now = X_WH();
  const std::vector<Eigen::Isometry3d> X_HP = s.hand->PadPosesInHand();
  // The view spans from the palm centre (top) to kBelowPadsM below the fingertip pads' middle
  // (pads 0 and 1) and across their opening plus kMarginM on each side.
  constexpr double kBelowPadsM = 0.07, kMarginM = 0.05;
  const Eigen::Vector3d p_HPads = 0.5 * (X_HP[0].translation() + X_HP[1].translation());
  const double down = p_HPads.z() + kBelowPadsM;
  const Eigen::Vector3d p_HA(p_HPads.x(), p_HPads.y(), 0.5 * down);
  // The camera sits on the side of +-y_H that points up in W (never under the table), looks back
  // along y_H; image down (y_C) is +z_H (the palm at the top), x_C = y_C x z_C.
  const double side = (X_WH_now.linear() * Eigen::Vector3d::UnitY()).z() >= 0.0 ? 1.0 : -1.0;
  Eigen::Matrix3d R_HC;
  R_HC.col(1) = Eigen::Vector3d::UnitZ();
  R_HC.col(2) = -side * Eigen::Vector3d::UnitY();
  R_HC.col(0) = R_HC.col(1).cross(R_HC.col(2));
  const double across =
      std::abs(X_HP[0].translation().x() - X_HP[1].translation().x()) + 2.0 * kMarginM;
  ColorCameraConfig camera = s.assets.camera.colour;
  const CameraIntrinsics& k = camera.intrinsics;
  const double distance = std::max(across * k.fx / k.width, down * k.fy / k.height);
  Eigen::Isometry3d X_HC = Eigen::Isometry3d::Identity();
  X_HC.linear() = R_HC;
  X_HC.translation() = p_HA + side * distance * Eigen::Vector3d::UnitY();
  camera.X_WC = X_WH_now * X_HC;
  return ThreadRenderer().Render(ColourScene(arrow_p_H), camera);
}

Eigen::Isometry3d GraspScene::X_WO_true() const { return impl_->world.object_pose(impl_->object); }

const Eigen::Isometry3d& GraspScene::X_WO_initial() const { return impl_->X_WO_initial; }

Eigen::Isometry3d GraspScene::X_WH() const { return impl_->hand->X_WH(); }

}  // namespace grasp::sim
