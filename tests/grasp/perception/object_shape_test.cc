#include "grasp/perception/object_shape.h"

#include <cmath>
#include <stdexcept>

#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

// The top face of a box lying on the table z = 0, sampled every 2 mm: what a camera above sees.
PointCloud TopFace(double length_x, double width_y, double height, double x0 = 0.0) {
  PointCloud cloud;
  for (double x = -length_x / 2 + 0.001; x < length_x / 2; x += 0.002) {
    for (double y = -width_y / 2 + 0.001; y < width_y / 2; y += 0.002) {
      cloud.Append({x0 + x, y, height}, Eigen::Vector3d::UnitZ());
    }
  }
  return cloud;
}

Plane Table() { return {Eigen::Vector3d::UnitZ(), 0.0}; }

TEST(ObjectShape, ABoxSeenFromAboveIsItsColumns) {
  const ObjectShape s = EstimateObjectShape(TopFace(0.2, 0.04, 0.03), Table(), 0.004);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.volume_m3, 0.2 * 0.04 * 0.03, 0.2 * 0.04 * 0.03 * 0.05);
  EXPECT_NEAR(s.centroid_W.x(), 0.0, 1e-3);
  EXPECT_NEAR(s.centroid_W.y(), 0.0, 1e-3);
  EXPECT_NEAR(s.centroid_W.z(), 0.015, 1e-9);      // half the columns' height
  EXPECT_NEAR(std::abs(s.axis_W.x()), 1.0, 1e-6);  // along the box's length
  EXPECT_NEAR(s.extent_m, 0.2, 0.005);
  EXPECT_NEAR(s.width_m, 0.04, 0.005);
  EXPECT_NEAR(s.height_m, 0.03, 1e-12);
}

TEST(ObjectShape, NothingAboveThePlaneIsNotValid) {
  PointCloud below;
  below.Append({0, 0, -0.01}, Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(EstimateObjectShape(below, Table()).valid);
  EXPECT_FALSE(EstimateObjectShape(PointCloud{}, Table()).valid);
  EXPECT_EQ(ShapeContext(EstimateObjectShape(below, Table()))
                .Features(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero()),
            Eigen::VectorXd::Zero(ShapeContext::kDim));
  GRASP_EXPECT_THROW_MESSAGE(EstimateObjectShape(below, Table(), 0.0), std::invalid_argument,
                             "cell_m");
}

// A top-down grasp (z_H down, closing along x_W) 5 cm along the box from its centroid: the lever
// arm about the closing axis is 5 cm, and moving the hand by the signed offset along y_H removes
// it exactly.
TEST(ObjectShape, ContextOfATopDownGraspOffTheCentroid) {
  const ShapeContext context(EstimateObjectShape(TopFace(0.2, 0.04, 0.03), Table(), 0.004));
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  // x_H = x_W... no: close across the box's width (y_W), so y_H runs along its length (x_W).
  X_WH.linear() << 0, 1, 0,  //
      1, 0, 0,               //
      0, 0, -1;              // z_H points down
  X_WH.translation() = Eigen::Vector3d(0.05, 0.0, 0.15);
  const Eigen::Vector3d c_H(0.0, 0.0, 0.13);  // the grasp centre 13 cm below the wrist
  const Eigen::VectorXd s = context.Features(X_WH, c_H);
  ASSERT_EQ(s.size(), ShapeContext::kDim);
  EXPECT_NEAR(s[0], 0.05, 1e-3);  // lever_m
  EXPECT_NEAR(s[1], 0.05, 1e-3);  // offset_y_m
  EXPECT_NEAR(s[2], 0.05, 1e-3);  // offset_axis_m
  EXPECT_NEAR(s[6], 0.24, 0.02);  // volume_l
  EXPECT_NEAR(s[7], s[0] * s[6], 1e-12);
  const double dy = context.SignedOffsetY(X_WH, c_H);
  EXPECT_NEAR(dy, -0.05, 1e-3);
  Eigen::Isometry3d moved = X_WH;
  moved.translate(Eigen::Vector3d(0.0, dy, 0.0));  // the action along y_H, in H
  EXPECT_NEAR(context.Features(moved, c_H)[0], 0.0, 1e-9);
  EXPECT_EQ(ShapeContext::Names().size(), static_cast<std::size_t>(ShapeContext::kDim));
}

TEST(ObjectShape, TheEndsAlongYAreTheFootprintsSpanFromTheGrasp) {
  // A 20 x 4 cm bar along x_W; a top-down hand 5 cm from its middle along it, y_H along x_W.
  const ShapeContext context(EstimateObjectShape(TopFace(0.2, 0.04, 0.03), Table(), 0.004));
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear() << 0, 1, 0, -1, 0, 0, 0, 0, -1;  // x_H = -y_W, y_H = x_W, z_H = -z_W
  X_WH.translation() = Eigen::Vector3d(0.05, 0.0, 0.15);
  const auto [lo, hi] = context.EndsAlongY(X_WH, Eigen::Vector3d(0, 0, 0.12));
  EXPECT_NEAR(lo, -0.15, 0.005);
  EXPECT_NEAR(hi, 0.05, 0.005);
  // Turned a quarter, y_H runs across the bar: its width.
  X_WH.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X_WH.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  const auto [lo2, hi2] = context.EndsAlongY(X_WH, Eigen::Vector3d(0, 0, 0.12));
  EXPECT_NEAR(lo2, -0.02, 0.005);
  EXPECT_NEAR(hi2, 0.02, 0.005);
  EXPECT_EQ(ShapeContext().EndsAlongY(X_WH, Eigen::Vector3d::Zero()), std::make_pair(0.0, 0.0));
}

TEST(ObjectShape, GraspCentreIsThePadsThatRead) {
  TactileLayout layout;
  layout.num_pads = 2;
  layout.rows = 2;
  layout.cols = 2;
  layout.num_proprioception = 1;
  TactileReading r = TactileReading::Zero(layout);
  r.X_HP = {Eigen::Isometry3d(Eigen::Translation3d(0.02, 0, 0.1)),
            Eigen::Isometry3d(Eigen::Translation3d(-0.02, 0, 0.2))};
  EXPECT_TRUE(GraspCentre_H(r).isApprox(Eigen::Vector3d(0, 0, 0.15)));  // none reads: all pads
  r.pads[1](0, 0) = 0.5;
  EXPECT_TRUE(GraspCentre_H(r).isApprox(Eigen::Vector3d(-0.02, 0, 0.2)));
}

}  // namespace
}  // namespace grasp
