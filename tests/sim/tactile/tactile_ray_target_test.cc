#include <cmath>
#include <limits>
#include <memory>

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "grasp_sim/tactile_sensor.h"
#include "test_utilities/tactile_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The analytic casts are closed-form: they agree to rounding of millimetre-sized coordinates.
constexpr double kAnalyticTol = 1e-12;

// A 5 x 5 grid of rays 4 mm apart, centred on the frame origin.
void Grid(Eigen::ArrayXd* x, Eigen::ArrayXd* y) {
  x->resize(25);
  y->resize(25);
  for (int i = 0; i < 25; ++i) {
    (*x)[i] = (i % 5 - 2) * 0.004;
    (*y)[i] = (i / 5 - 2) * 0.004;
  }
}

btCollisionObject MakeObject(btCollisionShape* shape, const Eigen::Isometry3d& X_WO) {
  btCollisionObject object;
  object.setCollisionShape(shape);
  object.setWorldTransform(testing::ToBtTransform(X_WO));
  return object;
}

Eigen::Isometry3d TiltedPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.001, -0.002, 0.011);
  return X;
}

TEST(TactileRayTarget, BoxSeenFromBelowGivesItsLowerFace) {
  btBoxShape box(btVector3(0.006, 0.006, 0.01));
  const btCollisionObject object =
      MakeObject(&box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.012)));
  const TactileRayTarget target(&object);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd entry = target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  for (int i = 0; i < 25; ++i) {
    const bool under = std::abs(x[i]) < 0.006 && std::abs(y[i]) < 0.006;
    if (under) {
      EXPECT_NEAR(entry[i], 0.002, kAnalyticTol);
    } else {
      EXPECT_EQ(entry[i], kInf);
    }
  }
}

TEST(TactileRayTarget, HullOfBoxCornersMatchesTheBox) {
  btBoxShape box(btVector3(0.007, 0.005, 0.009));
  btConvexHullShape hull;
  for (int i = 0; i < 8; ++i) {
    hull.addPoint(btVector3(i & 1 ? 0.007 : -0.007, i & 2 ? 0.005 : -0.005, i & 4 ? 0.009 : -0.009),
                  false);
  }
  hull.recalcLocalAabb();
  hull.setMargin(0.0);  // the box's extents already include its margin
  const btCollisionObject a = MakeObject(&box, TiltedPose());
  const btCollisionObject b = MakeObject(&hull, TiltedPose());
  const TactileRayTarget ta(&a), tb(&b);
  EXPECT_EQ(tb.num_analytic_pieces(), 1);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd ea = ta.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  const Eigen::ArrayXd eb = tb.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  int hits = 0;
  for (int i = 0; i < 25; ++i) {
    EXPECT_EQ(std::isinf(ea[i]), std::isinf(eb[i])) << "ray " << i;
    if (std::isinf(ea[i])) continue;
    ++hits;
    EXPECT_NEAR(ea[i], eb[i], kAnalyticTol) << "ray " << i;
  }
  EXPECT_GT(hits, 5);
}

TEST(TactileRayTarget, CompoundTakesTheNearestChild) {
  btSphereShape low(0.004), high(0.004);
  btCompoundShape compound;
  compound.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.004, 0, 0.005)),
                         &low);
  compound.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.004, 0, 0.007)),
                         &high);
  const btCollisionObject object = MakeObject(&compound, Eigen::Isometry3d::Identity());
  const TactileRayTarget target(&object);
  const Eigen::ArrayXd entry = target.FirstEntry(
      Eigen::Isometry3d::Identity(), Eigen::Array2d(0.004, 0.02), Eigen::Array2d(0, 0), -0.01, 0.01);
  EXPECT_NEAR(entry[0], 0.001, kAnalyticTol);  // the lower sphere's bottom
  EXPECT_EQ(entry[1], kInf);
}

TEST(TactileRayTarget, OtherShapesFallBackToBulletsRayTest) {
  btCylinderShapeZ cylinder(btVector3(0.008, 0.008, 0.01));
  const btCollisionObject object =
      MakeObject(&cylinder, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.013)));
  const TactileRayTarget target(&object);
  EXPECT_EQ(target.num_ray_test_pieces(), 1);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd entry = target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  // Bullet's GJK-based convex ray cast converges to about 1e-4 m.
  constexpr double kRayTestTol = 1e-4;
  for (int i = 0; i < 25; ++i) {
    if (std::hypot(x[i], y[i]) < 0.0075) {
      EXPECT_NEAR(entry[i], 0.003, kRayTestTol) << "ray " << i;
    } else if (std::hypot(x[i], y[i]) > 0.0085) {
      EXPECT_EQ(entry[i], kInf) << "ray " << i;
    }
  }
}

TEST(TactileRayTarget, RejectsNullObject) {
  EXPECT_THROW(TactileRayTarget{nullptr}, std::invalid_argument);
  btCollisionObject no_shape;
  EXPECT_THROW(TactileRayTarget{&no_shape}, std::invalid_argument);
}

}  // namespace
}  // namespace grasp::sim
