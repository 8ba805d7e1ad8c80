#pragma once
/// @file
/// Triangle meshes of primitive shapes (table, hand links, stand-in objects, annotation arrows).
/// All are closed, wound counter-clockwise seen from outside, centred on their frame M unless
/// said otherwise, and carry per-vertex uv so a texture can be applied. Sharp edges get
/// duplicated vertices so smooth shading keeps them sharp.
/// Every function throws std::invalid_argument naming the argument when a size is not positive
/// and finite or a resolution is too small.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// Box with half sizes `half_extents_m` along x_M, y_M, z_M [m]; each face maps uv [0, 1]^2.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& half_extents_m,
                         const Eigen::Vector3d& rgb = {0.7, 0.7, 0.7});

/// Cylinder about z_M of radius `radius_m`, from z = -half_height_m to +half_height_m, with
/// `segments` >= 3 sides and flat caps; the side maps u around, v along z.
TriangleMesh MakeCylinderMesh(double radius_m, double half_height_m, int segments = 32,
                              const Eigen::Vector3d& rgb = {0.7, 0.7, 0.7});

/// UV sphere of radius `radius_m` with `rings` >= 2 latitude bands and `segments` >= 3 sides.
TriangleMesh MakeSphereMesh(double radius_m, int rings = 16, int segments = 32,
                            const Eigen::Vector3d& rgb = {0.7, 0.7, 0.7});

/// Ellipsoid with semi-axes `semi_axes_m` along x_M, y_M, z_M: the UV sphere scaled per axis.
TriangleMesh MakeEllipsoidMesh(const Eigen::Vector3d& semi_axes_m, int rings = 16,
                               int segments = 32, const Eigen::Vector3d& rgb = {0.7, 0.7, 0.7});

/// Cone about z_M: base disc of radius `radius_m` at z = 0, apex at z = height_m.
TriangleMesh MakeConeMesh(double radius_m, double height_m, int segments = 32,
                          const Eigen::Vector3d& rgb = {0.7, 0.7, 0.7});

/// Arrow along +z_M from the origin: a shaft of `shaft_radius_m` then a cone head of
/// `head_radius_m` and `head_length_m`; total length `length_m` (> head_length_m).
TriangleMesh MakeArrowMesh(double length_m, double shaft_radius_m, double head_radius_m,
                           double head_length_m, const Eigen::Vector3d& rgb = {0.9, 0.1, 0.1});

/// Pose X_WM that places an arrow made by MakeArrowMesh (along +z_M) with its tail at `p_WTail`
/// pointing at `p_WTip`. Throws std::invalid_argument if the two points coincide.
Eigen::Isometry3d ArrowPose(const Eigen::Vector3d& p_WTail, const Eigen::Vector3d& p_WTip);

/// Appends `part` (in its frame P) to `mesh` (frame M) placed at X_MP. The uv of both are kept
/// only if both have uv; `mesh`'s colour and texture are kept.
void AppendMesh(const TriangleMesh& part, const Eigen::Isometry3d& X_MP, TriangleMesh* mesh);

}  // namespace grasp::sim
