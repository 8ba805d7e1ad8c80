#pragma once
/// @file
/// What the depth camera and the colour renderer draw: a list of posed triangle meshes,
/// independent of Bullet (the world fills it from its bodies' poses each frame).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// Geometry derived once from a TriangleMesh for drawing; all in the mesh frame M.
struct RenderGeometry {
  Eigen::Matrix3Xd face_normals_M;    ///< unit outward normal per triangle (zero if degenerate)
  Eigen::Matrix3Xd vertex_normals_M;  ///< area-weighted unit normal per vertex (smooth shading)
  Eigen::Matrix3Xf corners_M;         ///< triangle corners unshared: column 3t + k = corner k of t
};

/// One drawable thing: a mesh posed in the world.
struct RenderItem {
  std::string name;                                ///< e.g. "table", "object", "finger_0_distal"
  std::shared_ptr<const TriangleMesh> mesh;        ///< vertices in the item's mesh frame M
  std::shared_ptr<const RenderGeometry> geometry;  ///< derived from `mesh` by RenderScene
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< mesh frame in the world
  bool visible_to_depth = true;  ///< false for annotations (arrows) the depth camera must not see
};

/// A list of posed meshes. Item indices are stable (items are never removed); the depth camera
/// labels pixel hits with `index + 1` (0 = nothing), so a scene holds at most kMaxItems items.
class RenderScene {
 public:
  static constexpr int kMaxItems = 255;

  /// Adds a mesh at pose X_WM and returns its index. Throws std::invalid_argument naming the item
  /// if the mesh is null or malformed (non-finite vertices, triangle index out of range, uv count
  /// not matching the vertex count) or the scene is full.
  int AddItem(std::string name, std::shared_ptr<const TriangleMesh> mesh,
              const Eigen::Isometry3d& X_WM, bool visible_to_depth = true);
  /// Convenience overload that takes the mesh by value.
  int AddItem(std::string name, TriangleMesh mesh, const Eigen::Isometry3d& X_WM,
              bool visible_to_depth = true);

  /// Moves item `index`. Throws std::out_of_range for a bad index.
  void SetPose(int index, const Eigen::Isometry3d& X_WM);
  /// Index of the first item called `name`, or -1.
  int FindItem(const std::string& name) const;

  const std::vector<RenderItem>& items() const { return items_; }
  int num_items() const { return static_cast<int>(items_.size()); }

 private:
  std::vector<RenderItem> items_;
};

/// Computes the derived geometry of `mesh` (no validation; RenderScene::AddItem validates).
RenderGeometry ComputeRenderGeometry(const TriangleMesh& mesh);

}  // namespace grasp::sim
