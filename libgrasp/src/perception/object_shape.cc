// The 2.5D solid of a segmented view and a grasp's shape context (perception/object_shape.h).
#include "grasp/perception/object_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "voxel_key.h"

namespace grasp {

ObjectShape EstimateObjectShape(const PointCloud& objects_W, const Plane& table, double cell_m) {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw std::invalid_argument("EstimateObjectShape: cell_m = " + std::to_string(cell_m) +
                                " must be positive");
  }
  objects_W.Validate();
  ObjectShape shape;
  shape.up_W = table.normal_W.normalized();
  // A basis (e1, e2) of the plane; cells are keyed by the coordinates along it.
  const Eigen::Vector3d e1 = shape.up_W.unitOrthogonal();
  const Eigen::Vector3d e2 = shape.up_W.cross(e1);
  struct Column {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();  // of the points' plane coordinates
    int count = 0;
    double top = 0.0;  // highest point above the plane [m]
  };
  std::map<std::uint64_t, Column>
      columns;  // ordered: the sums below do not depend on the input order
  for (const Eigen::Vector3d& p : objects_W.points_W) {
    const double h = table.SignedDistance(p);
    if (!(h > 0.0)) continue;
    const Eigen::Vector2d q(e1.dot(p), e2.dot(p));
    Column& c = columns[internal::VoxelKey(internal::VoxelIndex(q.x(), cell_m),
                                           internal::VoxelIndex(q.y(), cell_m), 0)];
    c.sum += q;
    ++c.count;
    c.top = std::max(c.top, h);
  }
  if (columns.empty()) return shape;
  // The columns' volume-weighted moments in the plane and along the normal.
  const double area = cell_m * cell_m;
  double volume = 0.0, height_moment = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Vector2d> centres;  // each column's centre in the plane
  for (const auto& [key, c] : columns) {
    const Eigen::Vector2d q = c.sum / c.count;
    const double v = area * c.top;
    volume += v;
    height_moment += v * c.top / 2.0;
    first += v * q;
    second += v * q * q.transpose();
    centres.push_back(q);
    shape.height_m = std::max(shape.height_m, c.top);
  }
  const Eigen::Vector2d mean = first / volume;
  const Eigen::Matrix2d covariance = second / volume - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);  // eigenvalues ascend
  const Eigen::Vector2d minor(-major.y(), major.x());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, lo2 = lo, hi2 = -lo;
  for (const Eigen::Vector2d& q : centres) {
    const Eigen::Vector2d d = q - mean;
    lo = std::min(lo, d.dot(major));
    hi = std::max(hi, d.dot(major));
    lo2 = std::min(lo2, d.dot(minor));
    hi2 = std::max(hi2, d.dot(minor));
  }
  shape.valid = true;
  shape.volume_m3 = volume;
  // The plane point of the mean, lifted by the mean height (the plane: up . p + offset = 0).
  shape.centroid_W = mean.x() * e1 + mean.y() * e2 - table.offset_m * shape.up_W +
                     (height_moment / volume) * shape.up_W;
  shape.axis_W = (major.x() * e1 + major.y() * e2).normalized();
  shape.extent_m = hi - lo + cell_m;  // the outermost columns' full cells
  shape.width_m = hi2 - lo2 + cell_m;
  shape.axis_lo_m = lo - cell_m / 2.0;
  shape.axis_hi_m = hi + cell_m / 2.0;
  return shape;
}

Eigen::Vector3d GraspCentre_H(const TactileReading& reading) {
  Eigen::Vector3d touched = Eigen::Vector3d::Zero(), all = Eigen::Vector3d::Zero();
  int num_touched = 0;
  for (std::size_t k = 0; k < reading.X_HP.size(); ++k) {
    const Eigen::Vector3d p = reading.X_HP[k].translation();
    all += p;
    if (k < reading.pads.size() && reading.PadSum(static_cast<int>(k)) > 0.0) {
      touched += p;
      ++num_touched;
    }
  }
  if (num_touched > 0) return touched / num_touched;
  return reading.X_HP.empty() ? Eigen::Vector3d::Zero()
                              : Eigen::Vector3d(all / static_cast<double>(reading.X_HP.size()));
}

std::vector<std::string> ShapeContext::Names() {
  return {"lever_m", "offset_y_m", "offset_axis_m", "extent_m",
          "width_m", "height_m",   "volume_l",      "torque_l_m"};
}

Eigen::VectorXd ShapeContext::Features(const Eigen::Isometry3d& X_WH,
                                       const Eigen::Vector3d& c_H) const {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(kDim);
  if (!shape_.valid) return s;
  const Eigen::Vector3d r = shape_.centroid_W - X_WH * c_H;
  const Eigen::Matrix3d R = X_WH.linear();
  const double lever = std::abs(r.cross(-shape_.up_W).dot(R.col(0)));
  const double volume_l = shape_.volume_m3 * 1e3;
  s << lever, std::abs(r.dot(R.col(1))), std::abs(r.dot(shape_.axis_W)), shape_.extent_m,
      shape_.width_m, shape_.height_m, volume_l, lever * volume_l;
  return s;
}

double ShapeContext::SignedOffsetY(const Eigen::Isometry3d& X_WH,
                                   const Eigen::Vector3d& c_H) const {
  if (!shape_.valid) return 0.0;
  return (shape_.centroid_W - X_WH * c_H).dot(X_WH.linear().col(1));
}

std::pair<double, double> ShapeContext::EndsAlongY(const Eigen::Isometry3d& X_WH,
                                                   const Eigen::Vector3d& c_H) const {
  if (!shape_.valid) return {0.0, 0.0};
  // The solid's footprint as a rectangle: extent_m along the axis (from axis_lo_m to axis_hi_m
  // of the centroid), width_m across it, centred across on the centroid; its span along y_H.
  const Eigen::Vector3d y_W = X_WH.linear().col(1);
  const Eigen::Vector3d across = shape_.up_W.cross(shape_.axis_W).normalized();
  const Eigen::Vector3d centre =
      shape_.centroid_W + 0.5 * (shape_.axis_lo_m + shape_.axis_hi_m) * shape_.axis_W;
  const double half = 0.5 * (std::abs(y_W.dot(shape_.axis_W)) * shape_.extent_m +
                             std::abs(y_W.dot(across)) * shape_.width_m);
  const double mid = (centre - X_WH * c_H).dot(y_W);
  return {mid - half, mid + half};
}

Eigen::VectorXd WithContext(const Eigen::VectorXd& x, const Eigen::VectorXd& s) {
  Eigen::VectorXd xs(x.size() + s.size());
  xs << x, s;
  return xs;
}

}  // namespace grasp
