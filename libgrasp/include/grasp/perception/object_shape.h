#pragma once
/// @file
/// What one depth image tells about the object's bulk, and where a hand pose sits relative to it:
/// the shape context of the `vision` method (issue 28; docs/vision.md). The paper's future work:
/// "integrate vision ... to help guide grasp adaptations in a more global way".
///
/// The solid: the segmented object points are binned on a grid of `cell_m` cells in the support
/// plane; each seen cell is a column from the plane up to its highest point (a 2.5D solid, what a
/// single view allows: the unseen back is missing and overhangs are filled). Its volume is the sum
/// of the columns, its centroid their volume-weighted centre (each column's centre at half its
/// height): the centre of mass of a uniform object, as far as the view shows it. The principal
/// axis is the major eigenvector of the columns' volume-weighted covariance in the plane; extent
/// and width are the solid's spans along it and across it.
///
/// The context of a grasp at hand pose X_WH (the pose the robot believes: planned pose and its
/// own forward kinematics, never the true one) with grasp centre c (in H; GraspCentre_H), r the
/// solid's centroid minus c in W, x_H, y_H the hand axes in W, u the plane's up normal:
///
///   lever_m       |(r x (-u)) . x_H|  gravity's moment arm about the closing axis through c [m]
///   offset_y_m    |r . y_H|          the centroid's offset along y_H [m]
///   offset_axis_m |r . a|            ... along the object's principal axis a [m]
///   extent_m, width_m, height_m      the solid's spans [m]
///   volume_l      the solid's volume [litres]: with a density, a weight
///   torque_l_m    lever_m x volume_l: the gravity torque a grasp must hold, at unit density
///
/// An action moves the hand by p_H in H: the context after it is the context at X_WH * T(p_H)
/// exactly (the solid does not move with the hand; ShapeContext::Features at the moved pose).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/perception/plane_segmentation.h"
#include "grasp/perception/point_cloud.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// The seen object as a 2.5D solid on the support plane (see the file comment).
struct ObjectShape {
  bool valid = false;                                    ///< false: no object point above the plane
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  ///< the solid's centroid [m]
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();     ///< principal axis, in the plane, unit
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();       ///< the support plane's normal
  double extent_m = 0.0;                                 ///< span along axis_W [m]
  /// Where the solid begins and ends along axis_W, from the centroid [m] (lo <= 0 <= hi, hi - lo
  /// = extent_m): a long object's two ends.
  double axis_lo_m = 0.0;
  double axis_hi_m = 0.0;
  double width_m = 0.0;    ///< span across it, in the plane [m]
  double height_m = 0.0;   ///< highest point above the plane [m]
  double volume_m3 = 0.0;  ///< the columns' volume [m^3]
};

/// The 2.5D solid of `objects_W` (points above `table`) on cells of `cell_m`.
/// Throws std::invalid_argument if cell_m is not positive or the cloud is invalid.
ObjectShape EstimateObjectShape(const PointCloud& objects_W, const Plane& table,
                                double cell_m = 0.004);

/// The grasp centre in H of `reading`: the mean position of the pads that read something (a pad
/// sum above 0), else of all pads (a grasp that reads nothing has no centre of its own).
Eigen::Vector3d GraspCentre_H(const TactileReading& reading);

/// The shape context features of a grasp (see the file comment), in this order.
class ShapeContext {
 public:
  static constexpr int kDim = 8;
  /// "lever_m", "offset_y_m", "offset_axis_m", "extent_m", "width_m", "height_m", "volume_l",
  /// "torque_l_m".
  static std::vector<std::string> Names();

  ShapeContext() = default;
  explicit ShapeContext(ObjectShape shape) : shape_(std::move(shape)) {}

  /// The features at hand pose X_WH with grasp centre c_H; all zero when the shape is not valid
  /// (no object seen: nothing to be relative to).
  Eigen::VectorXd Features(const Eigen::Isometry3d& X_WH, const Eigen::Vector3d& c_H) const;
  /// The centroid's signed offset from c along y_H [m]: the move along y_H that puts c level
  /// with the centroid (0 when the shape is not valid).
  double SignedOffsetY(const Eigen::Isometry3d& X_WH, const Eigen::Vector3d& c_H) const;
  /// Where the solid begins and ends along y_H, as signed offsets from c [m], smaller first: how
  /// far a move along y_H can go before it leaves the object ({0, 0} when the shape is not
  /// valid). The footprint is taken as a rectangle: extent_m along the principal axis (from
  /// axis_lo_m to axis_hi_m), width_m across it, projected on y_H.
  std::pair<double, double> EndsAlongY(const Eigen::Isometry3d& X_WH,
                                       const Eigen::Vector3d& c_H) const;

  const ObjectShape& shape() const { return shape_; }

 private:
  ObjectShape shape_;
};

/// [x; s]: a reading's feature vector with a context appended (the vision classifier's input).
Eigen::VectorXd WithContext(const Eigen::VectorXd& x, const Eigen::VectorXd& s);

}  // namespace grasp
