#pragma once
// Private helpers of GraspScene (grasp_scene.cc): the meshes its depth and colour views draw.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/render/render_scene.h"

namespace grasp::sim::internal {

/// The meshes of one scene, built once: the table (frame at the table box's centre), the object
/// (frame O) and each hand link (frame L; nullptr for a link without collision boxes).
struct SceneMeshes {
  std::shared_ptr<const TriangleMesh> table;
  Eigen::Isometry3d X_WTable = Eigen::Isometry3d::Identity();
  std::shared_ptr<const TriangleMesh> object;
  std::vector<std::shared_ptr<const TriangleMesh>> hand_links;
  std::vector<std::shared_ptr<const TriangleMesh>> hand_links_touching;  ///< the contact colour
};

/// The object's visual mesh, or, when it has none (built-in primitives), a mesh of its collision
/// parts (boxes, spheres, cylinders and convex hulls), in the object frame O.
TriangleMesh ObjectRenderMesh(const ObjectModel& model);

/// Builds the table, object and hand-link meshes. The table's top face is z_W = 0.
SceneMeshes MakeSceneMeshes(const ObjectModel& model, const HandDescription& hand,
                            const Eigen::Vector3d& table_half_extents_m);

/// A scene of the table and the object at `X_WO` (what the depth camera sees).
RenderScene TableAndObject(const SceneMeshes& meshes, const Eigen::Isometry3d& X_WO);

/// Adds every hand link at X_WH X_HL[l] (X_HL from forward kinematics) to `scene`, the links
/// listed in `touching` (description indices) in the contact colour.
void AddHandLinks(const SceneMeshes& meshes, const Eigen::Isometry3d& X_WH,
                  const std::vector<Eigen::Isometry3d>& X_HL, const std::vector<int>& touching,
                  RenderScene* scene);

}  // namespace grasp::sim::internal
