#include "grasp_sim/objects/mesh_loading.h"

#include <functional>
#include <string>
#include <vector>

#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

// No aiProcess_FindDegenerates: the visual mesh keeps every triangle of the file.
constexpr unsigned kImportFlags =
    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;

const aiScene* Import(Assimp::Importer& importer, const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": mesh file not found");
  const aiScene* scene = importer.ReadFile(file.string(), kImportFlags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(file.string() + ": cannot read mesh: " + importer.GetErrorString());
  }
  return scene;
}

std::string Trim(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// Appends the triangles of `mesh` (offset by the vertices already merged) to `triangles`.
void AppendTriangles(const aiMesh& mesh, int offset, std::vector<Eigen::Vector3i>* triangles) {
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines after SortByPType
    triangles->emplace_back(offset + static_cast<int>(face.mIndices[0]),
                            offset + static_cast<int>(face.mIndices[1]),
                            offset + static_cast<int>(face.mIndices[2]));
  }
}

Eigen::Matrix3Xi ToMatrix(const std::vector<Eigen::Vector3i>& triangles) {
  Eigen::Matrix3Xi out(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    out.col(static_cast<Eigen::Index>(t)) = triangles[t];
  }
  return out;
}

// The merged vertices and triangles of every mesh of `scene`; uv filled if every mesh has them.
void MergeMeshes(const aiScene& scene, const fs::path& file, Eigen::Matrix3Xd* vertices,
                 Eigen::Matrix3Xi* triangles, Eigen::Matrix2Xd* uv) {
  Eigen::Index total = 0;
  bool all_uv = scene.mNumMeshes > 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    total += scene.mMeshes[m]->mNumVertices;
    all_uv = all_uv && scene.mMeshes[m]->HasTextureCoords(0);
  }
  vertices->resize(3, total);
  if (uv != nullptr) uv->resize(2, all_uv ? total : 0);
  std::vector<Eigen::Vector3i> tris;
  int offset = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      vertices->col(offset + v) << p.x, p.y, p.z;
      if (uv != nullptr && all_uv) {
        uv->col(offset + v) << mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y;
      }
    }
    AppendTriangles(mesh, offset, &tris);
    offset += static_cast<int>(mesh.mNumVertices);
  }
  if (tris.empty()) throw InputError(file.string() + ": mesh has no triangles");
  *triangles = ToMatrix(tris);
}

// Texture (absolute path) or diffuse colour from the materials of `scene`.
void ReadAppearance(const aiScene& scene, const fs::path& file, TriangleMesh* mesh) {
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    const aiMaterial& material = *scene.mMaterials[m];
    aiString name;
    if (material.GetTexture(aiTextureType_DIFFUSE, 0, &name) == AI_SUCCESS) {
      const std::string relative = Trim(name.C_Str());
      if (relative.empty()) continue;
      const fs::path texture = fs::absolute(file.parent_path() / relative);
      if (!fs::is_regular_file(texture)) {
        throw InputError(file.string() + ": texture file '" + relative + "' not found (" +
                         texture.string() + ")");
      }
      mesh->texture_file = texture.lexically_normal().string();
      return;
    }
  }
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    aiColor3D colour;
    if (scene.mMaterials[m]->Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS) {
      mesh->rgb << colour.r, colour.g, colour.b;
      return;
    }
  }
}

}  // namespace

TriangleMesh LoadVisualMesh(const fs::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = Import(importer, file);
  TriangleMesh mesh;
  MergeMeshes(*scene, file, &mesh.vertices_O, &mesh.triangles, &mesh.uv);
  ReadAppearance(*scene, file, &mesh);
  return mesh;
}

HullMesh LoadClosedMesh(const fs::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = Import(importer, file);
  HullMesh mesh;
  MergeMeshes(*scene, file, &mesh.vertices, &mesh.triangles, nullptr);
  return mesh;
}

}  // namespace grasp::sim

namespace grasp::sim {

HullMesh LoadPlacedMesh(const fs::path& file) {
  Assimp::Importer importer;
  // A URDF mesh's axes are its link's: keep a COLLADA file's axes as written (assimp would turn a
  // Z_UP file to Y_UP), but honour its <unit>, which assimp puts on the root node.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = Import(importer, file);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  const std::function<void(const aiNode&, const aiMatrix4x4&)> visit =
      [&](const aiNode& node, const aiMatrix4x4& X_parent) {
        const aiMatrix4x4 X = X_parent * node.mTransformation;
        for (unsigned k = 0; k < node.mNumMeshes; ++k) {
          const aiMesh& mesh = *scene->mMeshes[node.mMeshes[k]];
          const int offset = static_cast<int>(vertices.size());
          for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = X * mesh.mVertices[v];
            vertices.emplace_back(p.x, p.y, p.z);
          }
          AppendTriangles(mesh, offset, &triangles);
        }
        for (unsigned c = 0; c < node.mNumChildren; ++c) visit(*node.mChildren[c], X);
      };
  visit(*scene->mRootNode, aiMatrix4x4());
  if (triangles.empty()) throw InputError(file.string() + ": mesh has no triangles");
  HullMesh out;
  out.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    out.vertices.col(static_cast<Eigen::Index>(i)) = vertices[i];
  out.triangles = ToMatrix(triangles);
  return out;
}

}  // namespace grasp::sim
