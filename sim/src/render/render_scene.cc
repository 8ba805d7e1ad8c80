#include "grasp_sim/render/render_scene.h"

#include <stdexcept>

namespace grasp::sim {
namespace {

void ValidateMesh(const std::string& name, const TriangleMesh& mesh) {
  const std::string where = "RenderScene: item '" + name + "': ";
  if (!mesh.vertices_O.allFinite()) throw std::invalid_argument(where + "non-finite vertex");
  const int n = static_cast<int>(mesh.vertices_O.cols());
  if (mesh.triangles.size() > 0 &&
      (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= n)) {
    throw std::invalid_argument(where + "triangle index outside [0, " + std::to_string(n) + ")");
  }
  if (mesh.uv.cols() != 0 && mesh.uv.cols() != n) {
    throw std::invalid_argument(where + "uv has " + std::to_string(mesh.uv.cols()) +
                                " columns but the mesh has " + std::to_string(n) + " vertices");
  }
  if (!mesh.texture_file.empty() && mesh.uv.cols() == 0) {
    throw std::invalid_argument(where + "texture '" + mesh.texture_file + "' but no uv");
  }
  if (!mesh.rgb.allFinite() || mesh.rgb.minCoeff() < 0.0 || mesh.rgb.maxCoeff() > 1.0) {
    throw std::invalid_argument(where + "rgb outside [0, 1]");
  }
}

}  // namespace

RenderGeometry ComputeRenderGeometry(const TriangleMesh& mesh) {
  const auto num_triangles = mesh.triangles.cols();
  RenderGeometry g;
  g.face_normals_M.setZero(3, num_triangles);
  g.vertex_normals_M.setZero(3, mesh.vertices_O.cols());
  g.corners_M.resize(3, 3 * num_triangles);
  for (Eigen::Index t = 0; t < num_triangles; ++t) {
    const Eigen::Vector3d a = mesh.vertices_O.col(mesh.triangles(0, t));
    const Eigen::Vector3d b = mesh.vertices_O.col(mesh.triangles(1, t));
    const Eigen::Vector3d c = mesh.vertices_O.col(mesh.triangles(2, t));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);  // |.| = twice the area
    const double norm = area_normal.norm();
    if (norm > 0.0) g.face_normals_M.col(t) = area_normal / norm;
    for (int k = 0; k < 3; ++k) {
      g.vertex_normals_M.col(mesh.triangles(k, t)) += area_normal;
      g.corners_M.col(3 * t + k) = mesh.vertices_O.col(mesh.triangles(k, t)).cast<float>();
    }
  }
  for (Eigen::Index v = 0; v < g.vertex_normals_M.cols(); ++v) {
    const double norm = g.vertex_normals_M.col(v).norm();
    if (norm > 0.0) g.vertex_normals_M.col(v) /= norm;
  }
  return g;
}

int RenderScene::AddItem(std::string name, std::shared_ptr<const TriangleMesh> mesh,
                         const Eigen::Isometry3d& X_WM, bool visible_to_depth) {
  if (mesh == nullptr) throw std::invalid_argument("RenderScene: item '" + name + "': null mesh");
  if (num_items() >= kMaxItems) {
    throw std::invalid_argument("RenderScene: item '" + name + "': the scene already holds " +
                                std::to_string(kMaxItems) + " items");
  }
  if (!X_WM.matrix().allFinite()) {
    throw std::invalid_argument("RenderScene: item '" + name + "': non-finite pose");
  }
  ValidateMesh(name, *mesh);
  RenderItem item;
  item.name = std::move(name);
  item.geometry = std::make_shared<const RenderGeometry>(ComputeRenderGeometry(*mesh));
  item.mesh = std::move(mesh);
  item.X_WM = X_WM;
  item.visible_to_depth = visible_to_depth;
  items_.push_back(std::move(item));
  return num_items() - 1;
}

int RenderScene::AddItem(std::string name, TriangleMesh mesh, const Eigen::Isometry3d& X_WM,
                         bool visible_to_depth) {
  return AddItem(std::move(name), std::make_shared<const TriangleMesh>(std::move(mesh)), X_WM,
                 visible_to_depth);
}

void RenderScene::SetPose(int index, const Eigen::Isometry3d& X_WM) {
  if (index < 0 || index >= num_items()) {
    throw std::out_of_range("RenderScene::SetPose: no item " + std::to_string(index));
  }
  items_[static_cast<std::size_t>(index)].X_WM = X_WM;
}

int RenderScene::FindItem(const std::string& name) const {
  for (int i = 0; i < num_items(); ++i) {
    if (items_[static_cast<std::size_t>(i)].name == name) return i;
  }
  return -1;
}

}  // namespace grasp::sim
