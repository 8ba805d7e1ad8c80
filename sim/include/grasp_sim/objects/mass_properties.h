#pragma once
/// @file
/// Exact mass properties of closed triangle meshes, convex hulls and primitives, at unit density.
///
/// For a closed, outward-oriented triangle mesh the divergence theorem turns the volume integrals
/// into a sum over signed tetrahedra (reference point r, triangle a, b, c):
///   V_t = det[a-r, b-r, c-r] / 6,   first moment V_t (a+b+c+r) / 4 (about the origin),
///   C_t = V_t / 20 (A A^T + s s^T)  with A = [a-r b-r c-r], s = (a-r)+(b-r)+(c-r)
/// (the covariance integral of the tetrahedron about r). Summing gives the volume V, the centroid
/// c and the covariance C about c; the inertia at unit density is I = tr(C) 1 - C. Scaling to a
/// mass m multiplies I by m / V (uniform density).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

/// Volume, centroid and unit-density inertia of a solid. The centroid is in whatever frame the
/// geometry was given in (call it M); the inertia is about the centroid, axes of M.
struct MassProperties {
  double volume_m3 = 0.0;          ///< [m^3], > 0 for a valid solid
  Eigen::Vector3d p_Mcm{0, 0, 0};  ///< centroid [m]
  Eigen::Matrix3d I_cm_unit =
      Eigen::Matrix3d::Zero();  ///< inertia about the centroid at 1 kg/m^3 [m^5]

  /// Inertia about the centroid for a uniform solid of `mass_kg` [kg m^2].
  Eigen::Matrix3d InertiaForMass(double mass_kg) const { return I_cm_unit * (mass_kg / volume_m3); }
};

/// Mass properties of a closed triangle mesh (vertices one per column, triangles counter-clockwise
/// seen from outside). An inside-out mesh gives a negative volume; callers check the sign.
/// @throws std::invalid_argument if a triangle index is out of range.
MassProperties MeshMassProperties(const Eigen::Matrix3Xd& vertices,
                                  const Eigen::Matrix3Xi& triangles);

/// A closed triangle mesh: the boundary of a convex hull.
struct HullMesh {
  Eigen::Matrix3Xd vertices;   ///< hull vertices [m]
  Eigen::Matrix3Xi triangles;  ///< outward-oriented triangles
};

/// The convex hull of `points` (one per column), triangulated with outward normals (Bullet's
/// btConvexHullComputer). Returns an empty mesh when the points span no volume.
HullMesh ConvexHullMesh(const Eigen::Matrix3Xd& points);

/// Mass properties of the convex hull of `points`.
/// @throws std::invalid_argument when the hull has no volume (fewer than 4 non-coplanar points).
MassProperties HullMassProperties(const Eigen::Matrix3Xd& points);

/// The union of disjoint solids: volumes add, the centroid is the volume-weighted mean, the
/// inertias are shifted to the common centroid (parallel-axis theorem) and added. Overlaps are
/// counted twice (for CoACD parts they are small; see docs/objects.md).
MassProperties CombineMassProperties(const MassProperties& a, const MassProperties& b);

/// Re-expresses `props` with the centroid shifted by `offset` (a pure translation of the frame).
MassProperties Translated(const MassProperties& props, const Eigen::Vector3d& offset);

/// `props_P`, given in a part frame P, expressed in M where the part sits at X_MP: the centroid
/// becomes X_MP p_Pcm and the inertia R I R^T (R = the rotation of X_MP).
MassProperties Transformed(const MassProperties& props_P, const Eigen::Isometry3d& X_MP);

/// The mass, centre of mass and inertia of a solid (or a union of solids) of any density: what
/// CombineMassProperties cannot say for parts of different densities, since it weights volumes.
struct BodyMass {
  double mass_kg = 0.0;
  Eigen::Vector3d p_Mcm{0, 0, 0};                  ///< centre of mass [m]
  Eigen::Matrix3d I_cm = Eigen::Matrix3d::Zero();  ///< inertia about p_Mcm, axes of M [kg m^2]
};

/// The solid `props` filled at `density_kg_m3`: mass = density x volume, the centroid, and the
/// unit-density inertia times the density.
/// @throws std::invalid_argument if the density is not finite and > 0 or the volume not > 0.
BodyMass WithDensity(const MassProperties& props, double density_kg_m3);

/// The union of disjoint bodies: masses add, the centre of mass is the mass-weighted mean, the
/// inertias are shifted to it (parallel-axis theorem: I + m (|d|^2 1 - d d^T), d the shift) and
/// added. Overlaps are counted twice, as in CombineMassProperties.
BodyMass CombineBodyMasses(const BodyMass& a, const BodyMass& b);

/// Solid box with the given half sizes, centred at the origin.
MassProperties BoxMassProperties(const Eigen::Vector3d& half_extents_m);
/// Solid sphere, centred at the origin.
MassProperties SphereMassProperties(double radius_m);
/// Solid cylinder along z, centred at the origin.
MassProperties CylinderMassProperties(double radius_m, double half_height_m);
/// Solid ellipsoid with semi-axes `semi_axes_m` along x, y, z, centred at the origin.
MassProperties EllipsoidMassProperties(const Eigen::Vector3d& semi_axes_m);

}  // namespace grasp::sim
