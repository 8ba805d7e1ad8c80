#include "grasp/planner/grasp_planner.h"

#include <cmath>
#include <numbers>

#include "grasp/planner/prototype_learner.h"
#include "test_utilities/planner_training.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::ClosingLineToAxis;
using testing::PerceiveSynthetic;
using testing::RenderDepth;
using testing::SceneCylinder;
using testing::StandardCamera;
using testing::SyntheticScene;

// The test cylinder (not among the training shapes): r = 32 mm, 14 cm tall, off-centre.
const Eigen::Vector2d kAxis(0.03, -0.02);
SyntheticScene PlannerTestCylinder() {
  SyntheticScene s;
  s.cylinders.push_back(SceneCylinder{kAxis, 0.032, 0.14});
  return s;
}

const PrototypeDictionary& Dictionary() {
  static const PrototypeDictionary dictionary = [] {
    PrototypeLearner learner{testing::CompactTestHand()};
    testing::AddSyntheticExperience(learner, 3, 40);
    Rng rng(3);
    return learner.Learn(4, rng).dictionary;
  }();
  return dictionary;
}

DepthImage TestImage(const SyntheticScene& s, std::uint64_t seed) {
  Rng noise(seed);
  return RenderDepth(s, StandardCamera(0.8), testing::TestIntrinsics(), 0.001, &noise);
}

TEST(GraspPlanner, GraspOnACylinderIsCentredAndClosesAcrossIt) {
  const GraspPlanner planner(Dictionary());
  Rng rng(8);
  const GraspPlan plan = planner.Plan(TestImage(PlannerTestCylinder(), 31), rng);
  ASSERT_EQ(plan.status, GraspPlanStatus::kOk) << ToString(plan.status);
  EXPECT_GE(plan.prototype_id, 0);
  EXPECT_GT(plan.score, planner.settings().min_score);
  // The closing line must pass the axis well inside the radius (32 mm) for the pads to squeeze
  // the cylinder rather than its rim; 12 mm is the training label's 8 mm plus fitting error.
  constexpr double kCentringTolerance = 0.012;
  EXPECT_LT(ClosingLineToAxis(plan.X_WA, planner.dictionary().hand(), kAxis), kCentringTolerance);
  // Across the vertical axis: closing axis within 25 degrees of horizontal.
  EXPECT_LT(std::abs(plan.X_WA.linear().col(0).z()), std::sin(25.0 * std::numbers::pi / 180));
  EXPECT_GT(plan.preshape_opening_m, 2 * 0.032);  // opens wider than the cylinder
}

TEST(GraspPlanner, SameSeedSamePlan) {
  const GraspPlanner planner(Dictionary());
  const DepthImage image = TestImage(PlannerTestCylinder(), 32);
  Rng rng1(77);
  Rng rng2(77);
  const GraspPlan a = planner.Plan(image, rng1);
  const GraspPlan b = planner.Plan(image, rng2);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.prototype_id, b.prototype_id);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.X_WA.matrix(), b.X_WA.matrix());
}

TEST(GraspPlanner, EmptyTableGivesNoCandidate) {
  const GraspPlanner planner(Dictionary());
  Rng rng(1);
  const GraspPlan plan = planner.Plan(TestImage(SyntheticScene{}, 33), rng);
  EXPECT_EQ(plan.status, GraspPlanStatus::kNoCandidate);
  EXPECT_EQ(plan.prototype_id, -1);
}

TEST(GraspPlanner, BlankImageGivesEmptyCloud) {
  const GraspPlanner planner(Dictionary());
  DepthImage image;
  image.intrinsics = testing::TestIntrinsics();
  image.depth_m = Eigen::MatrixXf::Zero(image.intrinsics.height, image.intrinsics.width);
  Rng rng(1);
  EXPECT_EQ(planner.Plan(image, rng).status, GraspPlanStatus::kEmptyCloud);
}

TEST(GraspPlanner, ShapeInSeenEmptySpaceScoresBelowOneOnTheObject) {
  // A prototype shape placed where the camera sees empty table scores below one on the object.
  const GraspPlanner planner(Dictionary());
  const PerceivedScene scene = PerceiveSynthetic(PlannerTestCylinder(), StandardCamera(0.8), 34);
  const PointGrid objects(scene.objects_W.points_W, planner.settings().match_radius_m);
  const Prototype& p = planner.dictionary().prototype(0);
  Eigen::Isometry3d X_WP_on = Eigen::Isometry3d::Identity();
  X_WP_on.translation() << kAxis.x(), kAxis.y(), 0.12;
  Eigen::Isometry3d X_WP_off = X_WP_on;
  X_WP_off.translation() << -0.25, 0.2, 0.06;  // floating above empty table, in view
  EXPECT_LT(planner.Score(scene, objects, p.id, X_WP_off), 0.0);
  EXPECT_GT(planner.Score(scene, objects, p.id, X_WP_on),
            planner.Score(scene, objects, p.id, X_WP_off));
}

}  // namespace
}  // namespace grasp
