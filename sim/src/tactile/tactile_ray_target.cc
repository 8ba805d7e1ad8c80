#include "grasp_sim/tactile/tactile_ray_target.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>

#include "world/bullet_conversions.h"

namespace grasp::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A face normal with |n_z| below this is treated as parallel to the rays.
constexpr double kParallelEps = 1e-12;

Eigen::Matrix4Xd BoxPlanes(const btVector3& half) {
  Eigen::Matrix4Xd planes(4, 6);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector4d plane = Eigen::Vector4d::Zero();
      plane[axis] = side == 0 ? 1.0 : -1.0;
      plane[3] = half[axis];
      planes.col(2 * axis + side) = plane;
    }
  }
  return planes;
}

// Face planes of the convex hull of `shape`'s points, pushed out by its collision margin.
Eigen::Matrix4Xd HullPlanes(const btConvexHullShape& shape) {
  const int n = shape.getNumPoints();
  std::vector<double> coords(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const btVector3 p = shape.getScaledPoint(i);
    for (int k = 0; k < 3; ++k) coords[3 * static_cast<std::size_t>(i) + k] = p[k];
  }
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), n, 0.0, 0.0);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) {
    centroid += Eigen::Vector3d(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  }
  centroid /= std::max(1, hull.vertices.size());
  Eigen::Matrix4Xd planes(4, hull.faces.size());
  int count = 0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Newell's method over the face loop: robust for faces with many vertices.
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = start;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d on_face = Eigen::Vector3d::Zero();
    do {
      const btVector3& a = hull.vertices[e->getSourceVertex()];
      const btVector3& b = hull.vertices[e->getTargetVertex()];
      normal +=
          Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                          (a.x() - b.x()) * (a.y() + b.y()));
      on_face = Eigen::Vector3d(a.x(), a.y(), a.z());
      e = e->getNextEdgeOfFace();
    } while (e != start);
    if (normal.norm() == 0.0) continue;
    normal.normalize();
    double d = normal.dot(on_face);
    if (normal.dot(centroid) > d) {
      normal = -normal;
      d = -d;
    }
    planes.col(count++) << normal, d + shape.getMargin();
  }
  return planes.leftCols(count);
}

}  // namespace

TactileRayTarget::TactileRayTarget(const btCollisionObject* object) : object_(object) {
  if (object == nullptr) throw std::invalid_argument("TactileRayTarget: object is null");
  if (object->getCollisionShape() == nullptr) {
    throw std::invalid_argument("TactileRayTarget: object has no collision shape");
  }
  AddShape(object->getCollisionShape(), Eigen::Isometry3d::Identity());
}

void TactileRayTarget::AddShape(const btCollisionShape* shape, const Eigen::Isometry3d& X_OS) {
  Piece piece;
  piece.X_OS = X_OS;
  switch (shape->getShapeType()) {
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto* compound = static_cast<const btCompoundShape*>(shape);
      for (int i = 0; i < compound->getNumChildShapes(); ++i) {
        AddShape(compound->getChildShape(i), X_OS * ToEigen(compound->getChildTransform(i)));
      }
      return;
    }
    case BOX_SHAPE_PROXYTYPE: {
      const btVector3 half = static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin();
      piece.planes_S = BoxPlanes(half);
      piece.bound_radius_m = half.length();
      break;
    }
    case SPHERE_SHAPE_PROXYTYPE:
      piece.kind = Piece::Kind::kSphere;
      piece.radius_m = static_cast<const btSphereShape*>(shape)->getRadius();
      piece.bound_radius_m = piece.radius_m;
      break;
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto* cylinder = static_cast<const btCylinderShape*>(shape);
      piece.kind = Piece::Kind::kCylinder;
      piece.axis = cylinder->getUpAxis();
      piece.radius_m = cylinder->getRadius();
      piece.half_height_m = cylinder->getHalfExtentsWithMargin()[piece.axis];
      piece.bound_radius_m = std::hypot(piece.radius_m, piece.half_height_m);
      break;
    }
    case CAPSULE_SHAPE_PROXYTYPE: AddCapsule(shape, X_OS); return;
    case CONVEX_HULL_SHAPE_PROXYTYPE: {
      const auto* hull = static_cast<const btConvexHullShape*>(shape);
      piece.planes_S = HullPlanes(*hull);
      double r = 0.0;
      for (int i = 0; i < hull->getNumPoints(); ++i)
        r = std::max(r, hull->getScaledPoint(i).length());
      piece.bound_radius_m = r + hull->getMargin();
      break;
    }
    default: {
      piece.kind = Piece::Kind::kRayTest;
      piece.shape = shape;
      btVector3 centre;
      btScalar radius = 0;
      shape->getBoundingSphere(centre, radius);
      piece.bound_radius_m = centre.length() + radius;
      break;
    }
  }
  pieces_.push_back(std::move(piece));
}

void TactileRayTarget::AddCapsule(const btCollisionShape* shape, const Eigen::Isometry3d& X_OS) {
  const auto* capsule = static_cast<const btCapsuleShape*>(shape);
  Piece cylinder;  // the capsule is a cylinder and two end spheres
  cylinder.kind = Piece::Kind::kCylinder;
  cylinder.X_OS = X_OS;
  cylinder.axis = capsule->getUpAxis();
  cylinder.radius_m = capsule->getRadius();
  cylinder.half_height_m = capsule->getHalfHeight();
  cylinder.bound_radius_m = std::hypot(cylinder.radius_m, cylinder.half_height_m);
  for (double side : {-1.0, 1.0}) {
    Piece cap;
    cap.kind = Piece::Kind::kSphere;
    cap.radius_m = cylinder.radius_m;
    cap.bound_radius_m = cylinder.radius_m;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    offset[cylinder.axis] = side * cylinder.half_height_m;
    cap.X_OS = X_OS * Eigen::Translation3d(offset);
    pieces_.push_back(std::move(cap));
  }
  pieces_.push_back(std::move(cylinder));
}

int TactileRayTarget::num_ray_test_pieces() const {
  int n = 0;
  for (const Piece& p : pieces_) n += p.kind == Piece::Kind::kRayTest ? 1 : 0;
  return n;
}

int TactileRayTarget::num_analytic_pieces() const {
  return static_cast<int>(pieces_.size()) - num_ray_test_pieces();
}

Eigen::ArrayXd TactileRayTarget::FirstEntry(const Eigen::Isometry3d& X_WF, const Eigen::ArrayXd& x,
                                            const Eigen::ArrayXd& y, double z_begin,
                                            double z_end) const {
  if (x.size() != y.size()) throw std::invalid_argument("TactileRayTarget: x and y differ in size");
  const Eigen::Index n = x.size();
  Eigen::ArrayXd entry = Eigen::ArrayXd::Constant(n, kInf);
  if (n == 0 || !(z_begin <= z_end)) return entry;
  RayBox box;
  box.centre << 0.5 * (x.minCoeff() + x.maxCoeff()), 0.5 * (y.minCoeff() + y.maxCoeff()),
      0.5 * (z_begin + z_end);
  box.half << 0.5 * (x.maxCoeff() - x.minCoeff()), 0.5 * (y.maxCoeff() - y.minCoeff()),
      0.5 * (z_end - z_begin);
  const Eigen::Isometry3d X_FO = X_WF.inverse() * ToEigen(object_->getWorldTransform());
  Eigen::ArrayXd lower(n), upper(n);
  for (const Piece& piece : pieces_) {
    const Eigen::Isometry3d X_FS = X_FO * piece.X_OS;
    // Skip a piece whose bounding sphere misses the rays' box.
    const Eigen::Vector3d gap =
        ((X_FS.translation() - box.centre).cwiseAbs() - box.half).cwiseMax(0.0);
    if (gap.norm() > piece.bound_radius_m) continue;
    if (piece.kind == Piece::Kind::kRayTest) {
      CastRayTest(piece, X_WF, x, y, z_begin, z_end, &entry);
      continue;
    }
    lower.setConstant(z_begin);
    upper.setConstant(z_end);
    if (piece.kind == Piece::Kind::kSphere) {
      const Eigen::Vector3d c = X_FS.translation();
      const double r2 = piece.radius_m * piece.radius_m;
      // h2 = r^2 - rho^2 >= 0 on the sphere's shadow; outside it the interval is emptied.
      const auto h2 = r2 - (x - c.x()).square() - (y - c.y()).square();
      lower = lower.max(c.z() - h2.max(0.0).sqrt());
      upper = (h2 >= 0.0).select(upper.min(c.z() + h2.max(0.0).sqrt()), -kInf);
    } else if (piece.kind == Piece::Kind::kCylinder) {
      CastCylinder(piece, X_FS, x, y, &lower, &upper);
    } else {
      CastPlanes(piece, X_FS, box, x, y, &lower, &upper);
    }
    entry = (lower <= upper).select(entry.min(lower), entry);
  }
  return entry;
}

void TactileRayTarget::CastPlanes(const Piece& piece, const Eigen::Isometry3d& X_FS,
                                  const RayBox& box, const Eigen::ArrayXd& x,
                                  const Eigen::ArrayXd& y, Eigen::ArrayXd* lower,
                                  Eigen::ArrayXd* upper) {
  for (Eigen::Index j = 0; j < piece.planes_S.cols(); ++j) {
    const Eigen::Vector3d nrm = X_FS.linear() * piece.planes_S.col(j).head<3>();
    const double d = piece.planes_S(3, j) + nrm.dot(X_FS.translation());
    // The plane's half-space contains the whole box: it cannot bound any ray segment.
    const double centre_side = nrm.dot(box.centre) - d;
    const double reach = nrm.cwiseAbs().dot(box.half);
    if (centre_side + reach <= 0.0) continue;
    if (centre_side - reach > 0.0) {  // the box is wholly outside: the piece is missed
      upper->setConstant(-kInf);
      return;
    }
    // Inside where nx x + ny y + nz z <= d.
    if (nrm.z() < -kParallelEps) {
      *lower = lower->max((d - nrm.x() * x - nrm.y() * y) / nrm.z());
    } else if (nrm.z() > kParallelEps) {
      *upper = upper->min((d - nrm.x() * x - nrm.y() * y) / nrm.z());
    } else {
      *upper = (nrm.x() * x + nrm.y() * y > d).select(-kInf, *upper);
    }
  }
}

void TactileRayTarget::CastCylinder(const Piece& piece, const Eigen::Isometry3d& X_FS,
                                    const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                    Eigen::ArrayXd* lower, Eigen::ArrayXd* upper) {
  // Ray p(z) = (x, y, 0) + z e_z; w = p(0) - c. Inside the infinite cylinder where
  // |perp(w + z e_z)|^2 <= R^2 (a quadratic a z^2 + 2 b z + k <= 0), between the caps where
  // |u . (w + z e_z)| <= h.
  const Eigen::Vector3d u = X_FS.linear().col(piece.axis);
  const Eigen::Vector3d c = X_FS.translation();
  const Eigen::Vector3d e_perp = Eigen::Vector3d::UnitZ() - u.z() * u;
  const double a = e_perp.squaredNorm();
  const Eigen::ArrayXd wx = x - c.x(), wy = y - c.y();
  const double wz = -c.z();
  const Eigen::ArrayXd wu = u.x() * wx + u.y() * wy + u.z() * wz;
  const Eigen::ArrayXd px = wx - wu * u.x(), py = wy - wu * u.y(), pz = wz - wu * u.z();
  const Eigen::ArrayXd b = e_perp.x() * px + e_perp.y() * py + e_perp.z() * pz;
  const Eigen::ArrayXd k =
      px.square() + py.square() + pz.square() - piece.radius_m * piece.radius_m;
  if (a > kParallelEps) {
    const Eigen::ArrayXd disc = b.square() - a * k;
    const Eigen::ArrayXd root = disc.max(0.0).sqrt();
    *lower = lower->max((-b - root) / a);
    *upper = (disc >= 0.0).select(upper->min((-b + root) / a), -kInf);
  } else {
    *upper = (k > 0.0).select(-kInf, *upper);
  }
  const double h = piece.half_height_m;
  if (std::abs(u.z()) > kParallelEps) {
    const Eigen::ArrayXd z0 = (-h - wu) / u.z(), z1 = (h - wu) / u.z();
    *lower = lower->max(z0.min(z1));
    *upper = upper->min(z0.max(z1));
  } else {
    *upper = (wu.abs() > h).select(-kInf, *upper);
  }
}

void TactileRayTarget::CastRayTest(const Piece& piece, const Eigen::Isometry3d& X_WF,
                                   const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, double z_begin,
                                   double z_end, Eigen::ArrayXd* entry) const {
  const btTransform X_WS = object_->getWorldTransform() * ToBullet(piece.X_OS);
  // Bullet's ray test API takes a mutable object but does not modify it.
  auto* object = const_cast<btCollisionObject*>(object_);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d from = X_WF * Eigen::Vector3d(x[i], y[i], z_begin);
    const Eigen::Vector3d to = X_WF * Eigen::Vector3d(x[i], y[i], z_end);
    const btVector3 from_bt(from.x(), from.y(), from.z());
    const btVector3 to_bt(to.x(), to.y(), to.z());
    btCollisionWorld::ClosestRayResultCallback hit(from_bt, to_bt);
    // Bullet's default sub-simplex convex ray cast misplaces hits (seen here: a ray entering a
    // capsule at z = 3 mm reported at 23 mm, or missed when it ends inside); GJK is closer.
    hit.m_flags = btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    btCollisionWorld::rayTestSingle(btTransform(btMatrix3x3::getIdentity(), from_bt),
                                    btTransform(btMatrix3x3::getIdentity(), to_bt), object,
                                    piece.shape, X_WS, hit);
    if (hit.hasHit()) {
      const double z = z_begin + hit.m_closestHitFraction * (z_end - z_begin);
      (*entry)[i] = std::min((*entry)[i], z);
    }
  }
}

}  // namespace grasp::sim
