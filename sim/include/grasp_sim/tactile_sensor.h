#pragma once
/// @file
/// Simulated tactile pad on a Bullet link collider.
///
/// The model, per sensing step (docs/tactile.md):
/// 1. Geometry. From every taxel centre a ray runs along the pad normal z_P, from z_P = -t to
///    z_P = +t (t = compliant layer thickness), against the object's collision geometry only. The
///    first entry z_P = g gives the layer's compression at that taxel, d = clamp(t - g, 0, 2t):
///    the layer is modelled as lying on the rigid collider, so a surface in rigid contact
///    (g ~ 0) compresses it fully and a surface curving away within t compresses it less.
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
#include "grasp_sim/tactile_pad_config.h"

class btCollisionObject;
class btCollisionShape;
class btCollisionWorld;

namespace grasp::sim {

/// An object's collision geometry prepared for casting many parallel rays cheaply.
///
/// Boxes, spheres, cylinders, capsules and convex hulls (alone or in compounds) are cast in closed
/// form: a box or hull as the intersection of its face half-spaces (a hull's grown by its
/// collision margin), so edges are sharp rather than rounded by the margin; a cylinder with its
/// margin-inclusive extents; a capsule as a cylinder and two spheres. Any other shape (e.g. a
/// triangle mesh) falls back to Bullet's single-object GJK ray test (slower; a convex shape is
/// missed by a ray that starts inside it). Pieces whose bounding sphere misses the box spanned by
/// the rays are skipped, and so are the face planes that do not cut that box.
class TactileRayTarget {
 public:
  /// Prepares `object` (kept by pointer: it must outlive this). Throws std::invalid_argument if
  /// `object` is null or has no collision shape.
  explicit TactileRayTarget(const btCollisionObject* object);

  /// For rays p_F(z) = (x[i], y[i], z), z in [z_begin, z_end], in a frame F posed at X_WF: the z
  /// where ray i first is inside the object (z_begin if it starts inside), or +infinity when it
  /// misses. `x` and `y` have the same size.
  Eigen::ArrayXd FirstEntry(const Eigen::Isometry3d& X_WF, const Eigen::ArrayXd& x,
                            const Eigen::ArrayXd& y, double z_begin, double z_end) const;

  const btCollisionObject* object() const { return object_; }
  /// Number of convex pieces cast analytically / by Bullet's ray test.
  int num_analytic_pieces() const;
  int num_ray_test_pieces() const;

  /// A convex piece in the object frame O.
  struct Piece {
    enum class Kind { kPlanes, kSphere, kCylinder, kRayTest };
    Kind kind = Kind::kPlanes;
    Eigen::Isometry3d X_OS = Eigen::Isometry3d::Identity();  ///< piece frame S in O
    Eigen::Matrix4Xd planes_S;   ///< kPlanes: columns (n, d), inside where n . p_S <= d
    double radius_m = 0.0;       ///< kSphere, kCylinder
    double half_height_m = 0.0;  ///< kCylinder, along axis `axis` of S
    int axis = 2;                ///< kCylinder
    double bound_radius_m = std::numeric_limits<double>::infinity();  ///< about S's origin
    const btCollisionShape* shape = nullptr;                          ///< kRayTest
  };

 private:
  void AddShape(const btCollisionShape* shape, const Eigen::Isometry3d& X_OS);
  void AddCapsule(const btCollisionShape* shape, const Eigen::Isometry3d& X_OS);
  /// The rays' bounding box in F: centre and half sizes.
  struct RayBox {
    Eigen::Vector3d centre, half;
  };
  static void CastPlanes(const Piece& piece, const Eigen::Isometry3d& X_FS, const RayBox& box,
                         const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd* lower,
                         Eigen::ArrayXd* upper);
  static void CastCylinder(const Piece& piece, const Eigen::Isometry3d& X_FS,
                           const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd* lower,
                           Eigen::ArrayXd* upper);
  void CastRayTest(const Piece& piece, const Eigen::Isometry3d& X_WF, const Eigen::ArrayXd& x,
                   const Eigen::ArrayXd& y, double z_begin, double z_end,
                   Eigen::ArrayXd* entry) const;

  const btCollisionObject* object_;
  std::vector<Piece> pieces_;
};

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
