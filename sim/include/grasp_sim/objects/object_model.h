#pragma once
/// @file
/// An object as the simulator knows it: geometry, mass properties and appearance, independent of
/// Bullet. Loaders (YCB mirror, stand-ins, procedural shapes) produce it; World::AddObject turns it
/// into a rigid body.
///
/// Frames: M is the mesh frame the data comes in (for YCB, the scan frame); O is the object's body
/// frame: origin at the centre of mass, axes parallel to M (so X_MO is a pure translation by
/// p_MOcm). Everything stored here is in O.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

/// A triangle mesh in the object frame O.
struct TriangleMesh {
  Eigen::Matrix3Xd vertices_O;         ///< [m], one column per vertex
  Eigen::Matrix3Xi triangles;          ///< vertex indices, counter-clockwise seen from outside
  Eigen::Matrix2Xd uv;                 ///< texture coordinates per vertex (empty if untextured)
  std::string texture_file;            ///< absolute path of the diffuse texture, or empty
  Eigen::Vector3d rgb{0.7, 0.7, 0.7};  ///< diffuse colour when untextured, in [0, 1]
};

/// One convex collision part: either a primitive or the hull of a point set, posed in O.
struct ConvexPart {
  enum class Kind { kHull, kBox, kSphere, kCylinder };
  Kind kind = Kind::kHull;
  Eigen::Isometry3d X_OP = Eigen::Isometry3d::Identity();  ///< part frame in the object frame
  Eigen::Matrix3Xd points_P;                ///< hull points [m] in the part frame (kHull)
  Eigen::Vector3d half_extents_m{0, 0, 0};  ///< box half sizes (kBox)
  double radius_m = 0.0;                    ///< sphere / cylinder radius (kSphere, kCylinder)
  double half_height_m = 0.0;               ///< cylinder half height along z_P (kCylinder)
};

/// Everything the world needs to simulate and draw one object.
struct ObjectModel {
  std::string id;            ///< e.g. "006_mustard_bottle" or "proc_box_0003"
  bool is_stand_in = false;  ///< true for built-in primitive stand-ins of YCB objects
  double mass_kg = 0.0;
  Eigen::Vector3d p_MOcm{0, 0, 0};                ///< centre of mass in the mesh frame M [m]
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();  ///< inertia about the COM, in O [kg m^2]
  std::vector<ConvexPart> parts;                  ///< collision geometry in O
  TriangleMesh visual;    ///< appearance in O (may be empty for procedural shapes)
  double friction = 0.8;  ///< Coulomb friction coefficient against the fingers/table
  std::string material;   ///< free text, e.g. "cardboard", used to pick friction

  /// Axis-aligned bounding box of the collision parts in O: {min, max}.
  std::array<Eigen::Vector3d, 2> CollisionBounds_O() const;
};

}  // namespace grasp::sim
