#pragma once
/// @file
/// Many parallel rays against one object's collision geometry, cast in closed form where the
/// shape allows it: the geometry step of the tactile pad model (tactile_sensor.h).

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

class btCollisionObject;
class btCollisionShape;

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

}  // namespace grasp::sim
