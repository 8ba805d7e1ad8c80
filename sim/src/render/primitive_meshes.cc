#include "grasp_sim/render/primitive_meshes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::sim {
namespace {

void RequirePositive(double value, const char* function, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string(function) + ": " + name + " = " +
                                std::to_string(value) + " must be positive and finite");
  }
}

void RequireAtLeast(int value, int minimum, const char* function, const char* name) {
  if (value < minimum) {
    throw std::invalid_argument(std::string(function) + ": " + name + " = " +
                                std::to_string(value) + " must be >= " + std::to_string(minimum));
  }
}

// Builds a mesh from growing vertex/uv/triangle lists.
struct MeshBuilder {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector2d> uvs;
  std::vector<Eigen::Vector3i> triangles;

  int Add(const Eigen::Vector3d& p, const Eigen::Vector2d& uv) {
    vertices.push_back(p);
    uvs.push_back(uv);
    return static_cast<int>(vertices.size()) - 1;
  }
  void Triangle(int a, int b, int c) { triangles.emplace_back(a, b, c); }
  TriangleMesh Build(const Eigen::Vector3d& rgb) const {
    TriangleMesh mesh;
    const auto n = static_cast<Eigen::Index>(vertices.size());
    mesh.vertices_O.resize(3, n);
    mesh.uv.resize(2, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      mesh.vertices_O.col(i) = vertices[static_cast<std::size_t>(i)];
      mesh.uv.col(i) = uvs[static_cast<std::size_t>(i)];
    }
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      mesh.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
    }
    mesh.rgb = rgb;
    return mesh;
  }
};

// A flat disc of `segments` sides at height z facing +z (up = true) or -z.
void AddDisc(double radius, double z, int segments, bool up, MeshBuilder* b) {
  const int centre = b->Add({0, 0, z}, {0.5, 0.5});
  const int first = static_cast<int>(b->vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    b->Add({radius * std::cos(angle), radius * std::sin(angle), z},
           {0.5 + 0.5 * std::cos(angle), 0.5 + 0.5 * std::sin(angle)});
  }
  for (int i = 0; i < segments; ++i) {
    const int a = first + i;
    const int c = first + (i + 1) % segments;
    if (up)
      b->Triangle(centre, a, c);
    else
      b->Triangle(centre, c, a);
  }
}

}  // namespace

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& half_extents_m, const Eigen::Vector3d& rgb) {
  for (int i = 0; i < 3; ++i) RequirePositive(half_extents_m[i], "MakeBoxMesh", "half_extents_m");
  MeshBuilder b;
  // For each face: outward axis `axis` with sign `s`; (u_axis, v_axis) span it so that
  // u x v = s * e_axis (counter-clockwise seen from outside).
  for (int axis = 0; axis < 3; ++axis) {
    for (const double s : {1.0, -1.0}) {
      const int ua = (axis + 1) % 3;
      const int va = (axis + 2) % 3;
      const int first = static_cast<int>(b.vertices.size());
      for (int corner = 0; corner < 4; ++corner) {
        const double cu = (corner == 1 || corner == 2) ? 1.0 : -1.0;
        const double cv = (corner >= 2) ? 1.0 : -1.0;
        Eigen::Vector3d p;
        p[axis] = s * half_extents_m[axis];
        p[ua] = s * cu * half_extents_m[ua];  // mirrored on the negative face to keep winding
        p[va] = cv * half_extents_m[va];
        b.Add(p, {0.5 + 0.5 * cu, 0.5 + 0.5 * cv});
      }
      b.Triangle(first, first + 1, first + 2);
      b.Triangle(first, first + 2, first + 3);
    }
  }
  return b.Build(rgb);
}

TriangleMesh MakeCylinderMesh(double radius_m, double half_height_m, int segments,
                              const Eigen::Vector3d& rgb) {
  RequirePositive(radius_m, "MakeCylinderMesh", "radius_m");
  RequirePositive(half_height_m, "MakeCylinderMesh", "half_height_m");
  RequireAtLeast(segments, 3, "MakeCylinderMesh", "segments");
  MeshBuilder b;
  for (int i = 0; i <= segments; ++i) {  // seam duplicated for uv
    const double angle = 2.0 * std::numbers::pi * i / segments;
    const double x = radius_m * std::cos(angle);
    const double y = radius_m * std::sin(angle);
    const double u = static_cast<double>(i) / segments;
    b.Add({x, y, -half_height_m}, {u, 0.0});
    b.Add({x, y, half_height_m}, {u, 1.0});
  }
  for (int i = 0; i < segments; ++i) {
    const int a = 2 * i;
    b.Triangle(a, a + 2, a + 3);
    b.Triangle(a, a + 3, a + 1);
  }
  AddDisc(radius_m, half_height_m, segments, true, &b);
  AddDisc(radius_m, -half_height_m, segments, false, &b);
  return b.Build(rgb);
}

TriangleMesh MakeSphereMesh(double radius_m, int rings, int segments, const Eigen::Vector3d& rgb) {
  RequirePositive(radius_m, "MakeSphereMesh", "radius_m");
  RequireAtLeast(rings, 2, "MakeSphereMesh", "rings");
  RequireAtLeast(segments, 3, "MakeSphereMesh", "segments");
  MeshBuilder b;
  for (int r = 0; r <= rings; ++r) {
    const double polar = std::numbers::pi * r / rings;  // 0 at +z
    for (int i = 0; i <= segments; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / segments;
      b.Add(radius_m * Eigen::Vector3d(std::sin(polar) * std::cos(angle),
                                       std::sin(polar) * std::sin(angle), std::cos(polar)),
            {static_cast<double>(i) / segments, 1.0 - static_cast<double>(r) / rings});
    }
  }
  const int stride = segments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int i = 0; i < segments; ++i) {
      const int a = r * stride + i;  // upper left
      const int c = a + stride;      // lower left
      if (r > 0) b.Triangle(a, c, a + 1);
      if (r < rings - 1) b.Triangle(a + 1, c, c + 1);
    }
  }
  return b.Build(rgb);
}

TriangleMesh MakeConeMesh(double radius_m, double height_m, int segments,
                          const Eigen::Vector3d& rgb) {
  RequirePositive(radius_m, "MakeConeMesh", "radius_m");
  RequirePositive(height_m, "MakeConeMesh", "height_m");
  RequireAtLeast(segments, 3, "MakeConeMesh", "segments");
  MeshBuilder b;
  for (int i = 0; i < segments; ++i) {  // one apex per side keeps the side normals sensible
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const double u0 = static_cast<double>(i) / segments;
    const double u1 = static_cast<double>(i + 1) / segments;
    const int p = b.Add({radius_m * std::cos(a0), radius_m * std::sin(a0), 0.0}, {u0, 0.0});
    const int q = b.Add({radius_m * std::cos(a1), radius_m * std::sin(a1), 0.0}, {u1, 0.0});
    const int apex = b.Add({0.0, 0.0, height_m}, {0.5 * (u0 + u1), 1.0});
    b.Triangle(p, q, apex);
  }
  AddDisc(radius_m, 0.0, segments, false, &b);
  return b.Build(rgb);
}

TriangleMesh MakeArrowMesh(double length_m, double shaft_radius_m, double head_radius_m,
                           double head_length_m, const Eigen::Vector3d& rgb) {
  RequirePositive(length_m, "MakeArrowMesh", "length_m");
  RequirePositive(head_length_m, "MakeArrowMesh", "head_length_m");
  if (!(length_m > head_length_m)) {
    throw std::invalid_argument("MakeArrowMesh: length_m = " + std::to_string(length_m) +
                                " must exceed head_length_m = " + std::to_string(head_length_m));
  }
  const double shaft_length = length_m - head_length_m;
  TriangleMesh arrow = MakeCylinderMesh(shaft_radius_m, 0.5 * shaft_length, 16, rgb);
  for (Eigen::Index i = 0; i < arrow.vertices_O.cols(); ++i) {
    arrow.vertices_O(2, i) += 0.5 * shaft_length;
  }
  const Eigen::Isometry3d X_MHead(Eigen::Translation3d(0, 0, shaft_length));
  AppendMesh(MakeConeMesh(head_radius_m, head_length_m, 24, rgb), X_MHead, &arrow);
  return arrow;
}

Eigen::Isometry3d ArrowPose(const Eigen::Vector3d& p_WTail, const Eigen::Vector3d& p_WTip) {
  const Eigen::Vector3d d = p_WTip - p_WTail;
  if (!(d.norm() > 0.0)) throw std::invalid_argument("ArrowPose: tail and tip coincide");
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  X_WM.translation() = p_WTail;
  return X_WM;
}

void AppendMesh(const TriangleMesh& part, const Eigen::Isometry3d& X_MP, TriangleMesh* mesh) {
  const Eigen::Index n0 = mesh->vertices_O.cols();
  const Eigen::Index n1 = part.vertices_O.cols();
  const bool keep_uv = (mesh->uv.cols() == n0 && part.uv.cols() == n1);
  mesh->vertices_O.conservativeResize(3, n0 + n1);
  mesh->vertices_O.rightCols(n1) = X_MP * part.vertices_O;
  if (keep_uv) {
    mesh->uv.conservativeResize(2, n0 + n1);
    mesh->uv.rightCols(n1) = part.uv;
  } else {
    mesh->uv.resize(2, 0);
    mesh->texture_file.clear();
  }
  const Eigen::Index t0 = mesh->triangles.cols();
  mesh->triangles.conservativeResize(3, t0 + part.triangles.cols());
  mesh->triangles.rightCols(part.triangles.cols()) = part.triangles.array() + static_cast<int>(n0);
}

TriangleMesh MakeEllipsoidMesh(const Eigen::Vector3d& semi_axes_m, int rings, int segments,
                               const Eigen::Vector3d& rgb) {
  if (!(semi_axes_m.minCoeff() > 0.0)) {
    throw std::invalid_argument("MakeEllipsoidMesh: semi-axes must be positive");
  }
  TriangleMesh mesh = MakeSphereMesh(1.0, rings, segments, rgb);
  mesh.vertices_O = semi_axes_m.asDiagonal() * mesh.vertices_O;
  return mesh;
}

}  // namespace grasp::sim
