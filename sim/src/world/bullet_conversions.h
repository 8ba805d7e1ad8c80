#pragma once
/// @file
/// Conversions between Eigen and Bullet types (Bullet is built in double precision, so these are
/// exact copies).

#include <LinearMath/btTransform.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

inline btVector3 ToBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

inline btMatrix3x3 ToBullet(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}

inline btTransform ToBullet(const Eigen::Isometry3d& X) {
  return btTransform(ToBullet(Eigen::Matrix3d(X.linear())),
                     ToBullet(Eigen::Vector3d(X.translation())));
}

inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline Eigen::Matrix3d ToEigen(const btMatrix3x3& R) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = R[r][c];
  }
  return out;
}

inline Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(X.getBasis());
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

}  // namespace grasp::sim
