#pragma once
/// @file
/// Triangle meshes of primitives, centred at the origin (for drawing stand-ins and procedural
/// shapes, and as the hull points of ellipsoids). Triangles are counter-clockwise seen from outside.

#include <Eigen/Core>

#include "grasp_sim/object_model.h"

namespace grasp::sim {

/// A box with the given half sizes [m]: 8 vertices, 12 triangles.
TriangleMesh BoxMesh(const Eigen::Vector3d& half_extents_m);

/// A cylinder along z: `segments` (>= 3) around, capped.
TriangleMesh CylinderMesh(double radius_m, double half_height_m, int segments = 32);

/// An ellipsoid with semi-axes along x, y, z: a latitude-longitude mesh with `rings` (>= 2) bands
/// from pole to pole and `segments` (>= 3) around.
TriangleMesh EllipsoidMesh(const Eigen::Vector3d& semi_axes_m, int rings = 12, int segments = 24);

}  // namespace grasp::sim
