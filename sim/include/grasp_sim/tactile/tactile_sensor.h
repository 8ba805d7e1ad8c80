#pragma once
/// @file
/// Simulated tactile pad on a Bullet link collider.
///
/// The model, per sensing step (docs/tactile.md):
/// 1. Geometry. From every taxel centre a ray runs along the pad normal z_P, from z_P = -t_in to
///    z_P = +t_out, against the object's collision geometry only. The first entry z_P = g gives
///    the compression at that taxel, d = clamp(t_out - g, 0, t_out + t_in). Two cases of one rule:
///    a layer of thickness t_out modelled on a rigid collider (t_in = t_out: a surface in rigid
///    contact, g ~ 0, compresses it by t_out), or a soft collider that the object really sinks
///    into (the hand's skin: t_out = 0, d = the penetration -g, what Bullet's contact stiffness
///    produces).
/// 2. Pressure shape. w = d^n (n = pressure_exponent; n = 1 is a Winkler foundation).
/// 3. Scale. F_n is the normal force the solver applied between the pad's link and the object in
///    the last step: the sum over their manifold points of the applied impulse / dt, projected on
///    -z_P. Pressure p = F_n w / (sum(w) pitch^2), so sum(p) pitch^2 = F_n: Bullet's at most four
///    contact points per pair set the total, the geometry sets the image.
/// 4. Digitise. counts = clamp(round(p / p_sat (2^bits - 1) + noise), 0, 2^bits - 1), noise
///    ~ N(0, noise_stddev_counts^2) from the caller's grasp::Rng, counts <= deadband read 0; the
///    output is counts / (2^bits - 1) in [0, 1].
/// No force (F_n = 0) gives zero pressure, even when the object is within t of the pad; force with
/// no taxel compressed (contact outside the sensed area) gives zero pressure too.

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp_sim/tactile/tactile_pad_config.h"
#include "grasp_sim/tactile/tactile_ray_target.h"

class btCollisionObject;
class btCollisionShape;
class btCollisionWorld;

namespace grasp::sim {

/// One tactile pad on a link collider, sensing one object at a time.
class TactileSensor {
 public:
  /// `world` (whose dispatcher holds the contact manifolds) and `pad_collider` (the collision
  /// object of the pad's link, e.g. a btMultiBodyLinkCollider) are kept by pointer and must
  /// outlive the sensor. `time_step_s` is the world's fixed step [s]. `X_CL` is the URDF link frame
  /// in the collider frame (Bullet's URDF import puts the collider at the link's inertial frame,
  /// so X_CL is the inverse of the URDF <inertial><origin>). Validates `config`; throws
  /// InputError for a bad config and std::invalid_argument for null pointers or a step <= 0.
  TactileSensor(TactilePadConfig config, btCollisionWorld* world,
                const btCollisionObject* pad_collider, double time_step_s,
                const Eigen::Isometry3d& X_CL = Eigen::Isometry3d::Identity());

  /// Chooses the object to sense (its collision shape is prepared once here); call again when the
  /// object or its shape changes. nullptr senses nothing. Throws std::invalid_argument if the
  /// object has no collision shape.
  void SetObject(const btCollisionObject* object);

  const TactilePadConfig& config() const { return config_; }
  /// Pad frame P in the world, from the collider's current transform.
  Eigen::Isometry3d X_WP() const;

  /// Normal force [N] the solver applied between the pad's link and the object in the last step,
  /// pressing along -z_P (0 when they are apart or pulling).
  double MeasureNormalForce() const;
  /// Layer compression d per taxel [m], rows x cols (geometry only, no force).
  Eigen::MatrixXd ComputeCompression() const;
  /// Noise-free pressure per taxel [Pa], scaled so that sum * pitch^2 = MeasureNormalForce().
  Eigen::MatrixXd ComputePressure() const;
  /// One reading: rows x cols in [0, 1] (counts / (2^bits - 1)), with noise from `rng`.
  /// Draws the same number of values from `rng` whatever the contact state (see Digitise).
  Eigen::MatrixXd Sense(Rng& rng) const;
  /// Step 4 of the model alone: pressure [Pa] to normalised counts. The noise is Box-Muller
  /// pairs (both the cosine and the sine branch) in row-major taxel order: it draws
  /// 2 ceil(rows cols / 2) uniforms from `rng`. Throws std::invalid_argument on a size mismatch.
  Eigen::MatrixXd Digitise(const Eigen::MatrixXd& pressure_pa, Rng& rng) const;

 private:
  TactilePadConfig config_;
  btCollisionWorld* world_;
  const btCollisionObject* pad_collider_;
  double time_step_s_;
  Eigen::Isometry3d X_CP_;
  Eigen::ArrayXd taxel_x_P_;  // taxel centres, index r * cols + c
  Eigen::ArrayXd taxel_y_P_;
  const btCollisionObject* object_ = nullptr;
  std::optional<TactileRayTarget> target_;
};

/// The normal force [N] a normalised image stands for: sum(image) p_sat pitch^2 (counts lost to
/// the deadband, saturation and quantisation are not recovered).
double SensedNormalForce(const Eigen::MatrixXd& image, const TactilePadConfig& config);

}  // namespace grasp::sim
