#include "grasp_sim/objects/mesh_loading.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <assimp/config.h>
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
// Without aiProcess_JoinIdenticalVertices, which joins vertices closer than 1e-4 of the mesh's
// bounding-box diagonal whose normals agree: for splitting a file into shells only exactly
// coincident vertices are welded (SplitShells), so that no two shells are joined by rounding.
constexpr unsigned kUnjoinedImportFlags = aiProcess_Triangulate | aiProcess_SortByPType;

const aiScene* Import(Assimp::Importer& importer, const fs::path& file,
                      unsigned flags = kImportFlags) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": mesh file not found");
  const aiScene* scene = importer.ReadFile(file.string(), flags);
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

// The root of `v` in a union-find forest (path halving).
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
  auto welded_of = [&](Eigen::Index t, int k) {
    return welded[static_cast<std::size_t>(mesh.triangles(k, t))];
  };
  // The triangles on each undirected edge, with the edge's direction in each (+1: low -> high).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> on_edge;
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = welded_of(t, k), b = welded_of(t, (k + 1) % 3);
      if (a == b) continue;
      on_edge[{std::min(a, b), std::max(a, b)}].emplace_back(static_cast<int>(t), a < b ? 1 : -1);
    }
  }
  // Union-find over triangles: joined across every manifold edge (exactly two triangles, opposite
  // directions). Shells that merely touch (a shared vertex, or an edge of four triangles) stay
  // apart.
  std::vector<int> parent(static_cast<std::size_t>(mesh.triangles.cols()));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [edge, sides] : on_edge) {
    if (sides.size() != 2 || sides[0].second == sides[1].second) continue;
    const int a = FindRoot(parent, sides[0].first), b = FindRoot(parent, sides[1].first);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  // The shell of each triangle, numbered in the order of first appearance.
  std::map<int, int> shell_of_root;
  std::vector<int> shell_of_triangle(static_cast<std::size_t>(mesh.triangles.cols()));
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const int root = FindRoot(parent, static_cast<int>(t));
    shell_of_triangle[static_cast<std::size_t>(t)] =
        shell_of_root.emplace(root, static_cast<int>(shell_of_root.size())).first->second;
  }
  if (shell_of_root.size() <= 1) return {mesh};
  // Positions by welded index (the first vertex that had each position).
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(index_of.size()));
  for (const auto& [key, i] : index_of) positions.col(i) << key[0], key[1], key[2];
  std::vector<std::vector<Eigen::Vector3i>> triangles(shell_of_root.size());
  std::vector<std::vector<int>> vertices(shell_of_root.size());  // welded indices per shell
  // Index in shell s of each welded vertex (a vertex two shells touch at is in both).
  std::vector<std::map<int, int>> local(shell_of_root.size());
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const auto s = static_cast<std::size_t>(shell_of_triangle[static_cast<std::size_t>(t)]);
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      const int w = welded_of(t, k);
      const auto [it, inserted] = local[s].emplace(w, static_cast<int>(vertices[s].size()));
      if (inserted) vertices[s].push_back(w);
      tri[k] = it->second;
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

std::vector<HullMesh> LoadClosedShells(const fs::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = Import(importer, file, kUnjoinedImportFlags);
  HullMesh raw;
  MergeMeshes(*scene, file, &raw.vertices, &raw.triangles, nullptr);
  std::vector<HullMesh> shells = SplitShells(raw);
  if (shells.size() == 1) return {LoadClosedMesh(file)};  // as read before shells were split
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
