#include "grasp/tactile/tactile_reading.h"

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

TactileLayout SmallLayout() {
  TactileLayout l;
  l.num_pads = 2;
  l.rows = 2;
  l.cols = 3;
  l.num_proprioception = 2;
  return l;
}

TEST(TactileReading, FeatureVectorIsRowMajorPadsThenProprioception) {
  TactileReading r = TactileReading::Zero(SmallLayout());
  r.pads[0] << 1, 2, 3, 4, 5, 6;
  r.pads[1] << 7, 8, 9, 10, 11, 12;
  r.proprioception << 13, 14;
  const Eigen::VectorXd x = r.ToFeatureVector();
  ASSERT_EQ(x.size(), SmallLayout().feature_dim());
  for (int i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], i + 1);
  const TactileReading back = TactileReading::FromFeatureVector(x, SmallLayout());
  EXPECT_EQ(back.pads[1], r.pads[1]);
  EXPECT_EQ(back.proprioception, r.proprioception);
}

TEST(TactileReading, RejectsWrongFeatureDim) {
  GRASP_EXPECT_THROW_MESSAGE(
      TactileReading::FromFeatureVector(Eigen::VectorXd::Zero(5), SmallLayout()),
      std::invalid_argument, "needs 14");
}

TEST(TactileReading, JsonRoundTripIsExact) {
  TactileReading r = TactileReading::Zero(SmallLayout());
  r.pads[0](1, 2) = 0.1234567890123;
  r.pads[1](0, 0) = 1.0 / 3.0;
  r.proprioception << 0.7, -1e-9;
  r.X_HP[1].translation() = Eigen::Vector3d(0.01, -0.02, 0.1);
  r.X_HP[1].linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::string text = nlohmann::json(r).dump();
  const TactileReading back = nlohmann::json::parse(text).get<TactileReading>();
  EXPECT_EQ(back.pads[0], r.pads[0]);
  EXPECT_EQ(back.pads[1], r.pads[1]);
  EXPECT_EQ(back.proprioception, r.proprioception);
  EXPECT_TRUE(testing::PosesNear(back.X_HP[1], r.X_HP[1], 1e-15, 1e-12));
}

TEST(TactileReading, MalformedJsonIsInputError) {
  GRASP_EXPECT_THROW_MESSAGE(nlohmann::json::parse(R"({"pads": []})").get<TactileReading>(),
                             InputError, "proprioception");
  GRASP_EXPECT_THROW_MESSAGE(
      PoseFromJson(nlohmann::json::parse(R"({"p": [0, 0], "q": [1, 0, 0, 0]})")), InputError,
      "pose must be");
}

}  // namespace
}  // namespace grasp
