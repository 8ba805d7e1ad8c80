// Meshes of the GraspScene views (scene_render.h).
#include "scene/scene_render.h"

#include <algorithm>
#include <string>

#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/render/primitive_meshes.h"

namespace grasp::sim::internal {
namespace {

const Eigen::Vector3d kTableRgb{0.62, 0.5, 0.38};     // wood-like table top, in [0, 1]
const Eigen::Vector3d kPalmRgb{0.35, 0.37, 0.42};     // dark grey palm
const Eigen::Vector3d kFingerRgb{0.55, 0.58, 0.64};   // lighter grey fingers
const Eigen::Vector3d kTouchingRgb{0.2, 0.75, 0.35};  // a link that touches the object: green

TriangleMesh PartMesh(const ConvexPart& part) {
  switch (part.kind) {
    case ConvexPart::Kind::kBox: return MakeBoxMesh(part.half_extents_m);
    case ConvexPart::Kind::kSphere: return MakeSphereMesh(part.radius_m);
    case ConvexPart::Kind::kCylinder: return MakeCylinderMesh(part.radius_m, part.half_height_m);
    case ConvexPart::Kind::kHull: break;
  }
  const HullMesh hull = ConvexHullMesh(part.points_P);
  TriangleMesh mesh;
  mesh.vertices_O = hull.vertices;
  mesh.triangles = hull.triangles;
  return mesh;
}

}  // namespace

TriangleMesh ObjectRenderMesh(const ObjectModel& model) {
  if (model.visual.vertices_O.cols() > 0 && model.visual.triangles.cols() > 0) return model.visual;
  TriangleMesh mesh;
  mesh.vertices_O.resize(3, 0);
  mesh.triangles.resize(3, 0);
  mesh.rgb = model.visual.rgb;
  for (const ConvexPart& part : model.parts) {
    TriangleMesh piece = PartMesh(part);
    piece.uv.resize(2, 0);  // parts of mixed kinds: drop uv rather than mix
    AppendMesh(piece, part.X_OP, &mesh);
  }
  mesh.uv.resize(2, 0);
  return mesh;
}

SceneMeshes MakeSceneMeshes(const ObjectModel& model, const HandDescription& hand,
                            const Eigen::Vector3d& table_half_extents_m) {
  SceneMeshes out;
  out.table = std::make_shared<const TriangleMesh>(MakeBoxMesh(table_half_extents_m, kTableRgb));
  out.X_WTable = Eigen::Translation3d(0, 0, -table_half_extents_m.z());
  out.object = std::make_shared<const TriangleMesh>(ObjectRenderMesh(model));
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (hand.links[l].boxes.empty() && hand.links[l].parts.empty()) {
      out.hand_links.push_back(nullptr);
      out.hand_links_touching.push_back(nullptr);
      continue;
    }
    TriangleMesh link;
    link.vertices_O.resize(3, 0);
    link.triangles.resize(3, 0);
    link.rgb = l == 0 ? kPalmRgb : kFingerRgb;
    for (const HandBox& box : hand.links[l].boxes) {
      TriangleMesh piece = MakeBoxMesh(box.half_extents_m);
      piece.uv.resize(2, 0);
      AppendMesh(piece, box.X_LG, &link);
    }
    for (const ConvexPart& part : hand.links[l].parts) {
      TriangleMesh piece = PartMesh(part);
      piece.uv.resize(2, 0);
      AppendMesh(piece, part.X_OP, &link);
    }
    link.uv.resize(2, 0);
    TriangleMesh touching = link;
    touching.rgb = kTouchingRgb;
    out.hand_links.push_back(std::make_shared<const TriangleMesh>(std::move(link)));
    out.hand_links_touching.push_back(std::make_shared<const TriangleMesh>(std::move(touching)));
  }
  return out;
}

RenderScene TableAndObject(const SceneMeshes& meshes, const Eigen::Isometry3d& X_WO) {
  RenderScene scene;
  scene.AddItem("table", meshes.table, meshes.X_WTable);
  scene.AddItem("object", meshes.object, X_WO);
  return scene;
}

void AddHandLinks(const SceneMeshes& meshes, const Eigen::Isometry3d& X_WH,
                  const std::vector<Eigen::Isometry3d>& X_HL, const std::vector<int>& touching,
                  RenderScene* scene) {
  for (std::size_t l = 0; l < meshes.hand_links.size() && l < X_HL.size(); ++l) {
    if (meshes.hand_links[l] == nullptr) continue;
    const bool touches =
        std::find(touching.begin(), touching.end(), static_cast<int>(l)) != touching.end();
    scene->AddItem("hand_link_" + std::to_string(l),
                   touches ? meshes.hand_links_touching[l] : meshes.hand_links[l], X_WH * X_HL[l]);
  }
}

}  // namespace grasp::sim::internal
