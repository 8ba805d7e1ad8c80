#include "grasp_sim/objects/mass_properties.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace grasp::sim {
namespace {

Eigen::Matrix3d InertiaFromCovariance(const Eigen::Matrix3d& C) {
  return C.trace() * Eigen::Matrix3d::Identity() - C;
}

// Covariance about the centroid from an inertia about the centroid: C = tr(I)/2 1 - I.
Eigen::Matrix3d CovarianceFromInertia(const Eigen::Matrix3d& I) {
  return 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
}

}  // namespace

MassProperties MeshMassProperties(const Eigen::Matrix3Xd& vertices,
                                  const Eigen::Matrix3Xi& triangles) {
  if (vertices.cols() == 0) throw std::invalid_argument("MeshMassProperties: no vertices");
  if (triangles.size() > 0 &&
      (triangles.minCoeff() < 0 || triangles.maxCoeff() >= vertices.cols())) {
    throw std::invalid_argument("MeshMassProperties: triangle index out of range (" +
                                std::to_string(vertices.cols()) + " vertices)");
  }
  // Integrate about a reference point inside the cloud to keep the sums well conditioned.
  const Eigen::Vector3d r = vertices.rowwise().mean();
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    Eigen::Matrix3d A;
    for (int k = 0; k < 3; ++k) A.col(k) = vertices.col(triangles(k, t)) - r;
    const double v = A.determinant() / 6.0;
    const Eigen::Vector3d s = A.rowwise().sum();
    volume += v;
    first_moment += v * s / 4.0;
    covariance += v / 20.0 * (A * A.transpose() + s * s.transpose());
  }
  MassProperties out;
  out.volume_m3 = volume;
  if (volume == 0.0) return out;
  const Eigen::Vector3d c = first_moment / volume;
  out.p_Mcm = r + c;
  out.I_cm_unit = InertiaFromCovariance(covariance - volume * c * c.transpose());
  return out;
}

HullMesh ConvexHullMesh(const Eigen::Matrix3Xd& points) {
  HullMesh mesh;
  if (points.cols() < 4) return mesh;
  btConvexHullComputer hull;
  const Eigen::Matrix3Xd copy = points;  // contiguous column-major: stride 3 doubles
  hull.compute(copy.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(copy.cols()),
               0.0, 0.0);
  if (hull.vertices.size() < 4 || hull.faces.size() < 4) return mesh;
  // btConvexHullComputer works on quantised coordinates (its output vertices are off by ~1e-4 of
  // the extent): keep its faces but snap every hull vertex back onto the nearest input point.
  mesh.vertices.resize(3, hull.vertices.size());
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const Eigen::Vector3d v(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
    Eigen::Index nearest = 0;
    (points.colwise() - v).colwise().squaredNorm().minCoeff(&nearest);
    mesh.vertices.col(i) = points.col(nearest);
  }
  const Eigen::Vector3d centre = mesh.vertices.rowwise().mean();  // inside a convex hull
  std::vector<Eigen::Vector3i> triangles;
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Each face is a convex polygon given as a ring of edges: fan-triangulate it.
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int v0 = first->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
         e->getTargetVertex() != v0; e = e->getNextEdgeOfFace()) {
      Eigen::Vector3i tri(v0, e->getSourceVertex(), e->getTargetVertex());
      const Eigen::Vector3d a = mesh.vertices.col(tri[0]), b = mesh.vertices.col(tri[1]),
                            c = mesh.vertices.col(tri[2]);
      if ((b - a).cross(c - a).dot(a - centre) < 0.0) std::swap(tri[1], tri[2]);
      triangles.push_back(tri);
    }
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    mesh.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  }
  return mesh;
}

MassProperties HullMassProperties(const Eigen::Matrix3Xd& points) {
  const HullMesh mesh = ConvexHullMesh(points);
  if (mesh.triangles.cols() == 0) {
    throw std::invalid_argument("HullMassProperties: the " + std::to_string(points.cols()) +
                                " points span no volume");
  }
  MassProperties props = MeshMassProperties(mesh.vertices, mesh.triangles);
  if (!(props.volume_m3 > 0.0)) {
    throw std::invalid_argument("HullMassProperties: degenerate hull (volume " +
                                std::to_string(props.volume_m3) + " m^3)");
  }
  return props;
}

MassProperties CombineMassProperties(const MassProperties& a, const MassProperties& b) {
  MassProperties out;
  out.volume_m3 = a.volume_m3 + b.volume_m3;
  if (out.volume_m3 == 0.0) return out;
  out.p_Mcm = (a.volume_m3 * a.p_Mcm + b.volume_m3 * b.p_Mcm) / out.volume_m3;
  // Parallel-axis theorem on the covariances: C_about_p = C_cm + V d d^T, d = cm - p.
  const Eigen::Vector3d da = a.p_Mcm - out.p_Mcm, db = b.p_Mcm - out.p_Mcm;
  const Eigen::Matrix3d C = CovarianceFromInertia(a.I_cm_unit) + a.volume_m3 * da * da.transpose() +
                            CovarianceFromInertia(b.I_cm_unit) + b.volume_m3 * db * db.transpose();
  out.I_cm_unit = InertiaFromCovariance(C);
  return out;
}

MassProperties Translated(const MassProperties& props, const Eigen::Vector3d& offset) {
  MassProperties out = props;
  out.p_Mcm += offset;
  return out;
}

MassProperties Transformed(const MassProperties& props_P, const Eigen::Isometry3d& X_MP) {
  MassProperties out = props_P;
  const Eigen::Matrix3d R_MP = X_MP.linear();
  out.p_Mcm = X_MP * props_P.p_Mcm;
  out.I_cm_unit = R_MP * props_P.I_cm_unit * R_MP.transpose();
  return out;
}

BodyMass WithDensity(const MassProperties& props, double density_kg_m3) {
  if (!(std::isfinite(density_kg_m3) && density_kg_m3 > 0.0)) {
    throw std::invalid_argument("WithDensity: density " + std::to_string(density_kg_m3) +
                                " kg/m^3 must be finite and > 0");
  }
  if (!(props.volume_m3 > 0.0)) {
    throw std::invalid_argument("WithDensity: volume " + std::to_string(props.volume_m3) +
                                " m^3 must be > 0");
  }
  return {.mass_kg = density_kg_m3 * props.volume_m3,
          .p_Mcm = props.p_Mcm,
          .I_cm = density_kg_m3 * props.I_cm_unit};
}

BodyMass CombineBodyMasses(const BodyMass& a, const BodyMass& b) {
  BodyMass out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  if (out.mass_kg == 0.0) return out;
  out.p_Mcm = (a.mass_kg * a.p_Mcm + b.mass_kg * b.p_Mcm) / out.mass_kg;
  // Parallel-axis theorem: about a point at -d from its centre of mass a body of mass m has the
  // inertia I + m (|d|^2 1 - d d^T).
  const auto shifted = [&](const BodyMass& part) -> Eigen::Matrix3d {
    const Eigen::Vector3d d = part.p_Mcm - out.p_Mcm;
    return part.I_cm +
           part.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  out.I_cm = shifted(a) + shifted(b);
  return out;
}

MassProperties BoxMassProperties(const Eigen::Vector3d& half_extents_m) {
  const Eigen::Vector3d size = 2.0 * half_extents_m;
  MassProperties out;
  out.volume_m3 = size.prod();
  const Eigen::Vector3d sq = size.cwiseAbs2();
  out.I_cm_unit.diagonal() << sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y();
  out.I_cm_unit *= out.volume_m3 / 12.0;
  return out;
}

MassProperties SphereMassProperties(double radius_m) {
  return EllipsoidMassProperties(Eigen::Vector3d::Constant(radius_m));
}

MassProperties CylinderMassProperties(double radius_m, double half_height_m) {
  MassProperties out;
  const double h = 2.0 * half_height_m, r2 = radius_m * radius_m;
  out.volume_m3 = std::numbers::pi * r2 * h;
  const double transverse = out.volume_m3 * (3.0 * r2 + h * h) / 12.0;
  out.I_cm_unit.diagonal() << transverse, transverse, out.volume_m3 * r2 / 2.0;
  return out;
}

MassProperties EllipsoidMassProperties(const Eigen::Vector3d& semi_axes_m) {
  MassProperties out;
  out.volume_m3 = 4.0 / 3.0 * std::numbers::pi * semi_axes_m.prod();
  const Eigen::Vector3d sq = semi_axes_m.cwiseAbs2();
  out.I_cm_unit.diagonal() << sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y();
  out.I_cm_unit *= out.volume_m3 / 5.0;
  return out;
}

}  // namespace grasp::sim
