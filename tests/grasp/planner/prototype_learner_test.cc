#include "grasp/planner/prototype_learner.h"

#include <nlohmann/json.hpp>

#include "grasp/perception/scene_perception.h"
#include "grasp/planner/candidate_grasps.h"
#include "test_utilities/planner_training.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::PerceiveSynthetic;
using testing::SceneBox;
using testing::SceneCylinder;
using testing::StandardCamera;
using testing::SyntheticScene;

// A top-down grasp on the object standing at the origin, closing along `closing_W`, placed by
// the geometric generator on the segmented cloud.
void AddTopGrasp(PrototypeLearner& learner, const SyntheticScene& s, double azimuth,
                 const Eigen::Vector3d& top_W, const Eigen::Vector3d& closing_W,
                 std::uint64_t seed) {
  const PerceivedScene scene = PerceiveSynthetic(s, StandardCamera(azimuth), seed);
  const CandidateGraspGenerator generator{testing::CompactTestHand()};
  const auto grasp = generator.Place(
      scene.objects_W, top_W, HandRotation(-Eigen::Vector3d::UnitZ(), closing_W), scene.table);
  ASSERT_TRUE(grasp.has_value());
  ASSERT_TRUE(learner.AddExample(scene.objects_W, grasp->X_WA, grasp->opening_m));
}

SyntheticScene Cylinder(double r) {
  SyntheticScene s;
  s.cylinders.push_back(SceneCylinder{{0.0, 0.0}, r, 0.12});
  return s;
}

// Examples 0-2: cylinder r = 30 mm, 3-5: r = 33 mm, 6-8: a 110 x 25 mm slab across its thin side.
// Built once (nine perceptions) and shared by the tests that only read it.
PrototypeLearner BuildThreeParts() {
  PrototypeLearner learner{testing::CompactTestHand()};
  SyntheticScene slab;
  slab.boxes.push_back(SceneBox{{0.0, 0.0}, 0.0, {0.025, 0.11, 0.12}});
  std::uint64_t seed = 100;
  for (const double azimuth : {0.0, 1.5, 3.0}) {
    AddTopGrasp(learner, Cylinder(0.030), azimuth, {0, 0, 0.12}, Eigen::Vector3d::UnitX(), ++seed);
  }
  for (const double azimuth : {0.5, 2.0, 3.5}) {
    AddTopGrasp(learner, Cylinder(0.033), azimuth, {0, 0, 0.12}, Eigen::Vector3d::UnitY(), ++seed);
  }
  for (const double azimuth : {0.3, 1.8, 3.3}) {
    AddTopGrasp(learner, slab, azimuth, {0, 0, 0.12}, Eigen::Vector3d::UnitX(), ++seed);
  }
  return learner;
}
const PrototypeLearner& ThreeParts() {
  static const PrototypeLearner learner = BuildThreeParts();
  return learner;
}

TEST(PrototypeLearner, SimilarPartsShareAPrototypeADifferentPartGetsAnother) {
  const PrototypeLearner& learner = ThreeParts();
  Rng rng(5);
  const LearnedPrototypes learned = learner.Learn(2, rng);
  const std::vector<int>& a = learned.example_prototype;
  for (int i = 1; i < 6; ++i) EXPECT_EQ(a[i], a[0]) << "cylinder example " << i;
  for (int i = 6; i < 9; ++i) EXPECT_NE(a[i], a[0]) << "slab example " << i;
  EXPECT_EQ(learned.dictionary.prototype(a[0]).num_members, 6);
  EXPECT_EQ(learned.dictionary.prototype(a[6]).num_members, 3);
  // The merged cylinder shape covers more than any single view.
  EXPECT_GT(learned.dictionary.prototype(a[0]).shape_P.size(),
            learner.examples()[0].shape_P.size());
}

TEST(PrototypeLearner, SameSeedSameDictionary) {
  const PrototypeLearner& learner = ThreeParts();
  Rng rng1(9);
  Rng rng2(9);
  EXPECT_EQ(learner.Learn(3, rng1).dictionary.ToJson().dump(),
            learner.Learn(3, rng2).dictionary.ToJson().dump());
}

// ThreeParts' examples again, through AddExample on a learner of `threads` threads: each shape
// in its part frame P, as a cloud grasped at X_PA, lies in its own shape box.
PrototypeLearner CopyOfThreeParts(int threads) {
  PrototypeLearnerSettings settings;
  settings.num_threads = threads;
  PrototypeLearner learner(testing::CompactTestHand(), settings);
  for (const PrototypeExample& e : ThreeParts().examples()) {
    PointCloud cloud;
    for (const Eigen::Vector3d& p : e.shape_P) cloud.Append(p, Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(learner.AddExample(cloud, e.X_PA, e.opening_m, e.type));
  }
  return learner;
}

TEST(PrototypeLearner, ThreadsDoNotChangeTheDictionary) {
  Rng rng(9);
  const LearnedPrototypes expected = CopyOfThreeParts(1).Learn(3, rng);
  for (const int threads : {2, 4, 0}) {
    Rng again(9);
    const LearnedPrototypes learned = CopyOfThreeParts(threads).Learn(3, again);
    EXPECT_EQ(learned.dictionary.ToJson().dump(), expected.dictionary.ToJson().dump())
        << threads << " threads";
    EXPECT_EQ(learned.example_prototype, expected.example_prototype);
    EXPECT_EQ(learned.total_cost, expected.total_cost);
  }
}

TEST(PrototypeLearner, RejectsBadInput) {
  PrototypeLearner learner{testing::CompactTestHand()};
  PointCloud far_away;
  for (int i = 0; i < 50; ++i)
    far_away.Append({5.0 + 0.001 * i, 5.0, 5.0}, Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(learner.AddExample(far_away, Eigen::Isometry3d::Identity(), 0.05));
  GRASP_EXPECT_THROW_MESSAGE((void)learner.AddExample(far_away, Eigen::Isometry3d::Identity(), 0.5),
                             std::invalid_argument, "opening_m = 0.5");
  Rng rng(1);
  GRASP_EXPECT_THROW_MESSAGE(learner.Learn(1, rng), std::invalid_argument, "num_prototypes = 1");
}

}  // namespace
}  // namespace grasp
