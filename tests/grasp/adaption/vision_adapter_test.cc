#include "grasp/adaption/vision_adapter.h"

#include <cmath>
#include <stdexcept>

#include "adapter_fixture.h"
#include "grasp/adaption/naive_predictor.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::BlobWorld;
using testing::WorldLayout;

// A long box (300 x 40 x 30 mm) lying along x_W on the table z = 0, seen from above.
ShapeContext LongBoxView() {
  PointCloud cloud;
  for (double x = -0.149; x < 0.15; x += 0.002) {
    for (double y = -0.019; y < 0.02; y += 0.002)
      cloud.Append({x, y, 0.03}, Eigen::Vector3d::UnitZ());
  }
  return ShapeContext(EstimateObjectShape(cloud, {Eigen::Vector3d::UnitZ(), 0.0}, 0.004));
}

// A top-down grasp across the box (x_H = y_W), y_H along the box, `along_m` from its centroid.
// The blob world's pads sit 0.1 m along z_H: the grasp centre is 0.1 m below the hand.
Eigen::Isometry3d TopDown(double along_m) {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear() << 0, 1, 0,  //
      1, 0, 0,               //
      0, 0, -1;
  X_WH.translation() = Eigen::Vector3d(along_m, 0.0, 0.115);
  return X_WH;
}

// Stable when the gravity lever arm about the closing axis is short: p = sigmoid(2 - lever / 1 cm).
class LeverClassifier final : public StabilityEstimator {
 public:
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    return 1.0 / (1.0 + std::exp(-(2.0 - x[x.size() - 1] / 0.01)));
  }
  int feature_dim() const override { return WorldLayout().feature_dim() + 1; }
};

const NaivePredictor& Naive() {
  static const NaivePredictor naive = NaivePredictor::Train(
      WorldLayout(), testing::BlobTransitions(testing::PaperActions(), 150, 7));
  return naive;
}

GraspAdapterSettings Loop() {
  GraspAdapterSettings s;
  s.num_samples = 10;
  s.seed = 3;
  return s;
}

VisionAdapter Adapter(const StabilityEstimator& classifier) {
  return VisionAdapter(testing::PaperActions(), testing::BlobAdapterPredictor(), Naive(),
                       classifier, {"lever_m"}, LongBoxView(), Loop());
}

TEST(VisionAdapter, CandidatesAreThePapersThenTheViewsMoves) {
  const LeverClassifier classifier;
  BlobWorld world(0.0, 0.0, 1);
  const std::vector<Action> c = Adapter(classifier).Candidates({world.Read(), TopDown(0.06)});
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c[0].name, "approach+11mm");
  EXPECT_EQ(c[4].name, "centroid1.00:-60mm");  // y_H = +x_W: the centroid lies at -60 mm
  EXPECT_NEAR(c[4].p_H.y(), -0.06, 1e-3);
  EXPECT_EQ(c[5].name, "centroid0.50:-30mm");
  EXPECT_EQ(c[6].name, "deeper+25mm");
  EXPECT_EQ(c[6].p_H, Eigen::Vector3d(0, 0, 0.025));
  // At the centroid there is no move to make toward it.
  EXPECT_EQ(Adapter(classifier).Candidates({world.Read(), TopDown(0.0)}).size(), 5u);
}

// A grasp 6 cm off the centroid: the context says it turns; the whole move removes the lever arm,
// and the loop stops stable after it.
TEST(VisionAdapter, MovesToTheCentroidWhenTheLeverArmIsLong) {
  const LeverClassifier classifier;
  const VisionAdapter adapter = Adapter(classifier);
  BlobWorld world(0.0, 0.0, 1);
  Eigen::Isometry3d X_WH = TopDown(0.06);
  EXPECT_NEAR(adapter.Context(world.Read(), X_WH)[0], 0.06, 1e-3);
  EXPECT_LT(adapter.Estimate(world.Read(), X_WH), 0.5);
  int calls = 0;
  const AdaptionResult result = adapter.Run({world.Read(), X_WH}, [&](const Action& a) {
    ++calls;
    X_WH.translate(a.p_H);  // the object long enough that the pads read the same
    return VisionGrasp{world.Read(), X_WH};
  });
  ASSERT_EQ(result.num_iterations(), 1);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(result.steps[0].action.name, "centroid1.00:-60mm");
  EXPECT_EQ(result.steps[0].predicted_p.size(), 7u);
  EXPECT_GT(result.steps[0].b2, 0.5);
  EXPECT_EQ(result.stop, AdaptionStop::kStable);
  EXPECT_NEAR(adapter.Context(world.Read(), X_WH)[0], 0.0, 1e-3);
}

TEST(VisionAdapter, TheRandomLoopChoosesAmongTheSameCandidatesWithTheSameStops) {
  const LeverClassifier classifier;
  const VisionAdapter adapter = Adapter(classifier);
  BlobWorld world(0.0, 0.0, 1);
  const auto run = [&](std::uint64_t seed) {
    Eigen::Isometry3d X_WH = TopDown(0.06);
    return adapter.RunRandom(
        {world.Read(), X_WH},
        [&](const Action& a) {
          X_WH.translate(a.p_H);
          return VisionGrasp{world.Read(), X_WH};
        },
        seed);
  };
  const AdaptionResult a = run(11), b = run(11);
  ASSERT_GE(a.num_iterations(), 1);
  ASSERT_EQ(a.num_iterations(), b.num_iterations());
  for (int i = 0; i < a.num_iterations(); ++i) {
    EXPECT_EQ(a.steps[i].action.name, b.steps[i].action.name);  // seeded
    EXPECT_TRUE(std::isnan(a.steps[i].b1));
  }
  EXPECT_NE(a.stop, AdaptionStop::kNoImprovingAction);
}

TEST(VisionAdapter, BadSetupIsAClearError) {
  const LeverClassifier classifier;
  GRASP_EXPECT_THROW_MESSAGE(VisionAdapter(testing::PaperActions(), testing::BlobAdapterPredictor(),
                                           Naive(), classifier, {"weight"}, LongBoxView(), Loop()),
                             std::invalid_argument, "unknown shape context feature 'weight'");
  GRASP_EXPECT_THROW_MESSAGE(
      VisionAdapter(testing::PaperActions(), testing::BlobAdapterPredictor(), Naive(), classifier,
                    {"lever_m", "volume_l"}, LongBoxView(), Loop()),
      std::invalid_argument, "the classifier expects");
  VisionActionSettings moves;
  moves.centroid_fractions = {1.5};
  GRASP_EXPECT_THROW_MESSAGE(moves.Validate(), std::invalid_argument, "centroid_fractions");
}

}  // namespace
}  // namespace grasp
