#include "grasp_sim/primitive_meshes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace grasp::sim {
namespace {

TriangleMesh Assemble(const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<Eigen::Vector3i>& triangles) {
  TriangleMesh mesh;
  mesh.vertices_O.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    mesh.vertices_O.col(static_cast<Eigen::Index>(i)) = vertices[i];
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    mesh.triangles.col(static_cast<Eigen::Index>(i)) = triangles[i];
  }
  return mesh;
}

}  // namespace

TriangleMesh BoxMesh(const Eigen::Vector3d& half_extents_m) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
    v.emplace_back((i & 1) ? half_extents_m.x() : -half_extents_m.x(),
                   (i & 2) ? half_extents_m.y() : -half_extents_m.y(),
                   (i & 4) ? half_extents_m.z() : -half_extents_m.z());
  }
  const std::vector<Eigen::Vector3i> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // -z, +z
                                          {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // -y, +y
                                          {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // -x, +x
  return Assemble(v, t);
}

TriangleMesh CylinderMesh(double radius_m, double half_height_m, int segments) {
  if (segments < 3) throw std::invalid_argument("CylinderMesh: segments must be >= 3");
  std::vector<Eigen::Vector3d> v = {{0, 0, -half_height_m}, {0, 0, half_height_m}};
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    v.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), -half_height_m);
    v.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), half_height_m);
  }
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < segments; ++i) {
    const int b0 = 2 + 2 * i, t0 = b0 + 1;
    const int b1 = 2 + 2 * ((i + 1) % segments), t1 = b1 + 1;
    t.emplace_back(0, b1, b0);
    t.emplace_back(1, t0, t1);
    t.emplace_back(b0, b1, t0);
    t.emplace_back(t0, b1, t1);
  }
  return Assemble(v, t);
}

TriangleMesh EllipsoidMesh(const Eigen::Vector3d& semi_axes_m, int rings, int segments) {
  if (rings < 2 || segments < 3) throw std::invalid_argument("EllipsoidMesh: rings >= 2, segments >= 3");
  std::vector<Eigen::Vector3d> v = {{0, 0, -semi_axes_m.z()}, {0, 0, semi_axes_m.z()}};
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * r / rings;  // from the -z pole
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      v.emplace_back(semi_axes_m.x() * std::sin(polar) * std::cos(a),
                     semi_axes_m.y() * std::sin(polar) * std::sin(a),
                     -semi_axes_m.z() * std::cos(polar));
    }
  }
  const auto at = [segments](int ring, int s) { return 2 + (ring - 1) * segments + s % segments; };
  std::vector<Eigen::Vector3i> t;
  for (int s = 0; s < segments; ++s) {
    t.emplace_back(0, at(1, s + 1), at(1, s));
    t.emplace_back(1, at(rings - 1, s), at(rings - 1, s + 1));
    for (int r = 1; r + 1 < rings; ++r) {
      t.emplace_back(at(r, s), at(r, s + 1), at(r + 1, s));
      t.emplace_back(at(r + 1, s), at(r, s + 1), at(r + 1, s + 1));
    }
  }
  return Assemble(v, t);
}

}  // namespace grasp::sim
