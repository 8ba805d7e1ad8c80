#include <cmath>
#include <limits>
#include <stdexcept>

#include <btBulletCollisionCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include "grasp_sim/tactile_sensor.h"

namespace grasp::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A face normal with |n_z| below this is treated as parallel to the rays.
constexpr double kParallelEps = 1e-12;

Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.linear()(i, j) = b[i][j];
    X.translation()[i] = t.getOrigin()[i];
  }
  return X;
}

btTransform ToBullet(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                          R(2, 2));
  const Eigen::Vector3d& p = X.translation();
  return btTransform(basis, btVector3(p.x(), p.y(), p.z()));
}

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
      normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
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
    case BOX_SHAPE_PROXYTYPE:
      piece.planes_S = BoxPlanes(static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin());
      break;
    case SPHERE_SHAPE_PROXYTYPE:
      piece.kind = Piece::Kind::kSphere;
      piece.radius_m = static_cast<const btSphereShape*>(shape)->getRadius();
      break;
    case CONVEX_HULL_SHAPE_PROXYTYPE:
      piece.planes_S = HullPlanes(*static_cast<const btConvexHullShape*>(shape));
      break;
    default:
      piece.kind = Piece::Kind::kRayTest;
      piece.shape = shape;
      break;
  }
  pieces_.push_back(std::move(piece));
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
  const Eigen::Isometry3d X_FO = X_WF.inverse() * ToEigen(object_->getWorldTransform());
  for (const Piece& piece : pieces_) {
    const Eigen::Isometry3d X_FS = X_FO * piece.X_OS;
    Eigen::ArrayXd lower = Eigen::ArrayXd::Constant(n, z_begin);
    Eigen::ArrayXd upper = Eigen::ArrayXd::Constant(n, z_end);
    if (piece.kind == Piece::Kind::kRayTest) {
      CastRayTest(piece, X_WF, x, y, z_begin, z_end, &entry);
      continue;
    }
    if (piece.kind == Piece::Kind::kSphere) {
      const Eigen::Vector3d c = X_FS.translation();
      const Eigen::ArrayXd h2 = piece.radius_m * piece.radius_m - (x - c.x()).square() -
                                (y - c.y()).square();
      const Eigen::ArrayXd h = h2.max(0.0).sqrt();
      lower = lower.max(c.z() - h);
      upper = (h2 >= 0.0).select(upper.min(c.z() + h), -kInf);
    } else {
      const Eigen::Matrix3Xd n_F = X_FS.linear() * piece.planes_S.topRows<3>();
      const Eigen::RowVectorXd d_F =
          piece.planes_S.row(3) + X_FS.translation().transpose() * n_F;
      for (Eigen::Index j = 0; j < n_F.cols(); ++j) {
        const double nz = n_F(2, j);
        const Eigen::ArrayXd r = d_F[j] - n_F(0, j) * x - n_F(1, j) * y;
        if (nz < -kParallelEps) {
          lower = lower.max(r / nz);
        } else if (nz > kParallelEps) {
          upper = upper.min(r / nz);
        } else {
          upper = (r < 0.0).select(-kInf, upper);
        }
      }
    }
    entry = (lower <= upper).select(entry.min(lower), entry);
  }
  return entry;
}

void TactileRayTarget::CastRayTest(const Piece& piece, const Eigen::Isometry3d& X_WF,
                                   const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                   double z_begin, double z_end, Eigen::ArrayXd* entry) const {
  const btTransform X_WS = object_->getWorldTransform() * ToBullet(piece.X_OS);
  // Bullet's ray test API takes a mutable object but does not modify it.
  auto* object = const_cast<btCollisionObject*>(object_);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d from = X_WF * Eigen::Vector3d(x[i], y[i], z_begin);
    const Eigen::Vector3d to = X_WF * Eigen::Vector3d(x[i], y[i], z_end);
    const btVector3 from_bt(from.x(), from.y(), from.z());
    const btVector3 to_bt(to.x(), to.y(), to.z());
    btCollisionWorld::ClosestRayResultCallback hit(from_bt, to_bt);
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
