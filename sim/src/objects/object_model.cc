#include "grasp_sim/objects/object_model.h"

#include <cmath>
#include <limits>

namespace grasp::sim {
namespace {

// Half sizes of the axis-aligned box (axes of O) around `part` centred at its origin, for the
// primitives; hulls are handled point by point.
Eigen::Vector3d PrimitiveHalfExtents_O(const ConvexPart& part) {
  const Eigen::Matrix3d R_OP = part.X_OP.linear();
  switch (part.kind) {
    case ConvexPart::Kind::kBox: return R_OP.cwiseAbs() * part.half_extents_m;
    case ConvexPart::Kind::kSphere: return Eigen::Vector3d::Constant(part.radius_m);
    case ConvexPart::Kind::kCylinder: {
      // A disc of radius r with unit normal a reaches r sqrt(1 - a_i^2) along axis i.
      const Eigen::Vector3d a = R_OP.col(2);
      Eigen::Vector3d out;
      for (int i = 0; i < 3; ++i) {
        out[i] = std::abs(a[i]) * part.half_height_m +
                 part.radius_m * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      }
      return out;
    }
    case ConvexPart::Kind::kHull: break;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

std::array<Eigen::Vector3d, 2> ObjectModel::CollisionBounds_O() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = Eigen::Vector3d::Constant(-kInf);
  for (const ConvexPart& part : parts) {
    if (part.kind == ConvexPart::Kind::kHull) {
      if (part.points_P.cols() == 0) continue;
      const Eigen::Matrix3Xd p_O = part.X_OP * part.points_P;
      lo = lo.cwiseMin(p_O.rowwise().minCoeff());
      hi = hi.cwiseMax(p_O.rowwise().maxCoeff());
    } else {
      const Eigen::Vector3d centre = part.X_OP.translation();
      const Eigen::Vector3d half = PrimitiveHalfExtents_O(part);
      lo = lo.cwiseMin(centre - half);
      hi = hi.cwiseMax(centre + half);
    }
  }
  if (lo.x() > hi.x()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  return {lo, hi};
}

}  // namespace grasp::sim
