#include "grasp_sim/objects/mesh_loading.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "grasp/common/error.h"
#include "grasp_sim/render/texture_io.h"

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
      // Its header now, so that a texture the renderer could not read fails the load, not the
      // first snapshot.
      try {
        CheckTexture(texture);
      } catch (const InputError& e) {
        throw InputError(file.string() + ": texture '" + relative + "': " + e.what());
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

// Union-find over vertex indices (path halving).
int FindRoot(std::vector<int>& parent, int v) {
  while (parent[static_cast<std::size_t>(v)] != v) {
    parent[static_cast<std::size_t>(v)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    v = parent[static_cast<std::size_t>(v)];
  }
  return v;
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

std::vector<HullMesh> SplitShells(const HullMesh& mesh) {
  // Weld: one index per distinct position.
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> welded(static_cast<std::size_t>(mesh.vertices.cols()));
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v) {
    const std::array<double, 3> key{mesh.vertices(0, v), mesh.vertices(1, v), mesh.vertices(2, v)};
    welded[static_cast<std::size_t>(v)] =
        index_of.emplace(key, static_cast<int>(index_of.size())).first->second;
  }
  std::vector<int> parent(index_of.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto welded_of = [&](Eigen::Index t, int k) {
    return welded[static_cast<std::size_t>(mesh.triangles(k, t))];
  };
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const int a = FindRoot(parent, welded_of(t, 0));
    for (int k = 1; k < 3; ++k) {
      const int b = FindRoot(parent, welded_of(t, k));
      if (a != b) parent[static_cast<std::size_t>(b)] = a;
    }
  }
  // The shell of each triangle, numbered in the order of first appearance.
  std::map<int, int> shell_of_root;
  std::vector<int> shell_of_triangle(static_cast<std::size_t>(mesh.triangles.cols()));
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const int root = FindRoot(parent, welded_of(t, 0));
    shell_of_triangle[static_cast<std::size_t>(t)] =
        shell_of_root.emplace(root, static_cast<int>(shell_of_root.size())).first->second;
  }
  if (shell_of_root.size() <= 1) return {mesh};
  // Positions by welded index (the first vertex that had each position).
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(index_of.size()));
  for (const auto& [key, i] : index_of) positions.col(i) << key[0], key[1], key[2];
  std::vector<std::vector<Eigen::Vector3i>> triangles(shell_of_root.size());
  std::vector<std::vector<int>> vertices(shell_of_root.size());  // welded indices per shell
  std::vector<int> local(index_of.size(), -1);  // index in its shell, by welded index
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const auto s = static_cast<std::size_t>(shell_of_triangle[static_cast<std::size_t>(t)]);
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      const int w = welded_of(t, k);
      int& l = local[static_cast<std::size_t>(w)];
      if (l < 0) {
        l = static_cast<int>(vertices[s].size());
        vertices[s].push_back(w);
      }
      tri[k] = l;
    }
    triangles[s].push_back(tri);
  }
  std::vector<HullMesh> shells(shell_of_root.size());
  for (std::size_t s = 0; s < shells.size(); ++s) {
    shells[s].vertices.resize(3, static_cast<Eigen::Index>(vertices[s].size()));
    for (std::size_t i = 0; i < vertices[s].size(); ++i) {
      shells[s].vertices.col(static_cast<Eigen::Index>(i)) = positions.col(vertices[s][i]);
    }
    shells[s].triangles = ToMatrix(triangles[s]);
  }
  return shells;
}

int CountUnpairedEdges(const HullMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;  // (from, to) -> how many triangles have it
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{mesh.triangles(k, t), mesh.triangles((k + 1) % 3, t)}];
    }
  }
  int unpaired = 0;
  for (const auto& [edge, count] : directed) {
    const auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++unpaired;
  }
  return unpaired;
}

}  // namespace grasp::sim
