#pragma once
/// @file
/// Test helpers for the convex decomposition: small closed meshes written as OBJ text.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace grasp::testing {

/// OBJ text of a closed mesh (vertices one per column, outward counter-clockwise triangles).
inline std::string ObjText(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles) {
  std::string text = "# test mesh\n";
  for (Eigen::Index v = 0; v < vertices.cols(); ++v) {
    text += "v " + std::to_string(vertices(0, v)) + " " + std::to_string(vertices(1, v)) + " " +
            std::to_string(vertices(2, v)) + "\n";
  }
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    text += "f " + std::to_string(triangles(0, t) + 1) + " " + std::to_string(triangles(1, t) + 1) +
            " " + std::to_string(triangles(2, t) + 1) + "\n";
  }
  return text;
}

/// The closed, outward-oriented boundary of the voxels (x, y, z) in [0, n) for which
/// `solid(x, y, z)` holds, voxels `cell_m` wide, corner at the origin (a face per exposed side,
/// two triangles each, shared vertices joined).
template <typename Solid>
void VoxelMesh(const Eigen::Vector3i& n, Solid solid_voxel, double cell_m,
               Eigen::Matrix3Xd* vertices, Eigen::Matrix3Xi* triangles) {
  const int nx = n.x(), ny = n.y(), nz = n.z();
  auto solid = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return false;
    return static_cast<bool>(solid_voxel(x, y, z));
  };
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> tris;
  auto vertex = [&](const Eigen::Vector3d& p) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if ((points[i] - p).norm() < 1e-12) return static_cast<int>(i);
    }
    points.push_back(p);
    return static_cast<int>(points.size() - 1);
  };
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      for (int z = 0; z < nz; ++z) {
        if (!solid(x, y, z)) continue;
        for (int axis = 0; axis < 3; ++axis) {
          for (int side = 0; side < 2; ++side) {
            Eigen::Vector3i normal = Eigen::Vector3i::Zero();
            normal[axis] = side == 0 ? -1 : 1;
            if (solid(x + normal.x(), y + normal.y(), z + normal.z())) continue;
            // The face's corners: the voxel's corners on that side, ordered counter-clockwise
            // seen from outside (u x v = n).
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            Eigen::Vector3d base(x, y, z);  // the face's corner with the smallest coordinates
            base[axis] += side;
            Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
            du[u] = 1.0;
            dv[v] = 1.0;
            int c[4] = {vertex(base * cell_m), vertex((base + du) * cell_m),
                        vertex((base + du + dv) * cell_m), vertex((base + dv) * cell_m)};
            if (side == 0) std::swap(c[1], c[3]);
            tris.emplace_back(c[0], c[1], c[2]);
            tris.emplace_back(c[0], c[2], c[3]);
          }
        }
      }
    }
  }
  vertices->resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    vertices->col(static_cast<Eigen::Index>(i)) = points[i];
  triangles->resize(3, static_cast<Eigen::Index>(tris.size()));
  for (std::size_t i = 0; i < tris.size(); ++i)
    triangles->col(static_cast<Eigen::Index>(i)) = tris[i];
}

/// A U-shaped (concave) block: 6 x 2 x 4 voxels with the notch x in [2, 4), z in [2, 4) removed.
inline void UMesh(double cell_m, Eigen::Matrix3Xd* vertices, Eigen::Matrix3Xi* triangles) {
  VoxelMesh(
      {6, 2, 4}, [](int x, int, int z) { return !(x >= 2 && x < 4 && z >= 2); }, cell_m, vertices,
      triangles);
}

/// A box of nx x ny x nz voxels (a subdivided box mesh).
inline void BoxVoxelMesh(const Eigen::Vector3i& n, double cell_m, Eigen::Matrix3Xd* vertices,
                         Eigen::Matrix3Xi* triangles) {
  VoxelMesh(
      n, [](int, int, int) { return true; }, cell_m, vertices, triangles);
}

}  // namespace grasp::testing
