#include "grasp/regrasp/test_lift.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "grasp/common/random.h"

namespace grasp {
namespace {

constexpr double kPitch = 0.0034;

TEST(ContactPatch, IsTheWeightedCentroidAndTheMajorAxisOfTheTaxelsAboveTheThreshold) {
  Eigen::MatrixXd pad = Eigen::MatrixXd::Zero(6, 14);
  // A line of three taxels along the pad's columns (x_P), one column right of the centre.
  pad(2, 7) = pad(2, 8) = pad(2, 9) = 0.5;
  pad(0, 0) = 0.01;  // below the threshold: not in the patch
  const ContactPatch p = PatchOf(pad, kPitch, 0.02);
  EXPECT_DOUBLE_EQ(p.area, 3.0);
  EXPECT_DOUBLE_EQ(p.sum, 1.5);
  EXPECT_NEAR(p.u_m, (8.0 - 6.5) * kPitch, 1e-12);
  EXPECT_NEAR(p.v_m, (2.0 - 2.5) * kPitch, 1e-12);
  EXPECT_NEAR(p.angle, 0.0, 1e-12);
  // The same line turned along the rows: a quarter turn.
  Eigen::MatrixXd turned = Eigen::MatrixXd::Zero(6, 14);
  turned(1, 5) = turned(2, 5) = turned(3, 5) = 0.5;
  EXPECT_NEAR(std::abs(PatchOf(turned, kPitch, 0.02).angle), M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(PatchOf(Eigen::MatrixXd::Zero(6, 14), kPitch, 0.02).area, 0.0);
}

TEST(CentreOfMassOffset, PutsAStaticWeightsCentreOnTheLineOfItsMoment) {
  // 5 N along +z_H at r = (0.01, -0.06, 0.14): tau = r x f.
  const Eigen::Vector3d f(0.0, 0.0, 5.0), r(0.01, -0.06, 0.14);
  WristLoad load;
  load << f, r.cross(f);
  const std::optional<Eigen::Vector3d> c = CentreOfMassOffset(load, 0.5);
  ASSERT_TRUE(c);
  // Along f the line leaves r unknown; across it, r.
  EXPECT_NEAR(c->x(), r.x(), 1e-12);
  EXPECT_NEAR(c->y(), r.y(), 1e-12);
  EXPECT_NEAR(c->z(), 0.0, 1e-12);
  load.head<3>() *= 0.01;  // 50 mN: nothing to weigh
  EXPECT_FALSE(CentreOfMassOffset(load, 0.5));
}

TEST(TurnFeatures, HasOneBlockPerPadAndTheLoadWithItsLever) {
  TestLiftReading r;
  r.rest = TactileReading::Zero(
      {.num_pads = 2, .rows = 6, .cols = 14, .pitch_m = kPitch, .num_proprioception = 0});
  r.top = r.rest;
  r.rest.pads[0](2, 7) = 0.5;
  r.top.pads[0](2, 8) = 0.4;
  r.load_top << 0.0, 0.0, 5.0, -0.3, 0.0, 0.0;  // the centre of mass 6 cm toward -y_H
  const Eigen::VectorXd z = TurnFeatures(r, kPitch, 0.02, 0.5);
  ASSERT_EQ(z.size(), static_cast<Eigen::Index>(TurnFeatureNames(2).size()));
  EXPECT_DOUBLE_EQ(z[0], 0.5);                 // pad0_sum at rest
  EXPECT_NEAR(z[2], -0.1, 1e-12);              // pad0_d_sum
  EXPECT_NEAR(z[4], kPitch, 1e-12);            // pad0_d_u_m: one taxel along x_P
  EXPECT_NEAR(z[z.size() - 2], -0.06, 1e-12);  // com_y_m
  TestLiftReading bad = r;
  bad.top.pads.pop_back();
  EXPECT_THROW(TurnFeatures(bad, kPitch, 0.02, 0.5), std::invalid_argument);
}

TEST(TurnInputs, AppendTheMagnitudesOfTheSignedChanges) {
  const int pads = 2;
  Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(
      static_cast<Eigen::Index>(TurnFeatureNames(pads).size()), -12.0, 11.0);
  EXPECT_EQ(TurnInputsOf(z, TurnInputs::kSigned), z);
  const Eigen::VectorXd with = TurnInputsOf(z, TurnInputs::kWithMagnitudes);
  // Per pad the five changes, then f_x, f_y, tau (3) and the lever (3): 2 * 5 + 8.
  ASSERT_EQ(with.size(), z.size() + 18);
  EXPECT_EQ(with.head(z.size()), z);
  EXPECT_DOUBLE_EQ(with[z.size()], std::abs(z[2]));                    // pad0_d_sum
  EXPECT_DOUBLE_EQ(with[z.size() + 5], std::abs(z[9]));                // pad1_d_sum
  EXPECT_DOUBLE_EQ(with[with.size() - 1], std::abs(z[z.size() - 1]));  // com_z_m
  EXPECT_THROW(TurnInputsOf(Eigen::VectorXd::Zero(4), TurnInputs::kWithMagnitudes),
               std::invalid_argument);
}

// Synthetic test lifts of a two-pad hand (TurnFeatures' 24 entries, the rest 0): rotations where
// z[0] is large, translations where z[1] is, the centre of mass's side the sign of z[2].
std::vector<TurnExample> Synthetic(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<TurnExample> examples;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(24);
    z.head<3>() << rng.Uniform(0.0, 1.0), rng.Uniform(0.0, 1.0), rng.Uniform(-1.0, 1.0);
    const TurnClass c = z[0] > 0.6   ? TurnClass::kRotation
                        : z[1] > 0.6 ? TurnClass::kTranslation
                                     : TurnClass::kNoSlip;
    examples.push_back({z, c, i % 5, z[2] > 0 ? 1 : -1});
  }
  return examples;
}

TEST(TurnDetector, LearnsTheClassesAndTheSenseAndRoundTripsThroughJson) {
  TurnDetectorSettings settings;
  settings.klr.folds = 3;
  const TurnDetector detector = TurnDetector::Train(Synthetic(150, 1), settings);
  int right = 0, sense_right = 0, rotations = 0;
  const std::vector<TurnExample> test = Synthetic(100, 2);
  for (const TurnExample& e : test) {
    const TurnEstimate t = detector.Classify(e.z);
    right += t.turn == e.truth;
    if (e.truth == TurnClass::kRotation) {
      ++rotations;
      sense_right += t.sense == e.com_side;
    }
  }
  EXPECT_GE(right, 85);
  EXPECT_GE(sense_right, rotations * 8 / 10);
  const TurnDetector loaded = TurnDetector::FromJson(detector.ToJson(), "t");
  for (const TurnExample& e : test) {
    EXPECT_EQ(loaded.Classify(e.z).p_rotation, detector.Classify(e.z).p_rotation);
  }
  nlohmann::json bad = detector.ToJson();
  bad.erase("sense");
  EXPECT_THROW(TurnDetector::FromJson(bad, "t"), InputError);
  bad = detector.ToJson();
  bad["inputs"] = "raw";
  EXPECT_THROW(TurnDetector::FromJson(bad, "t"), InputError);
  // The signed inputs alone learn it too (the train stage picks between them).
  settings.inputs = TurnInputs::kSigned;
  EXPECT_EQ(TurnDetector::Train(Synthetic(150, 1), settings).settings().inputs,
            TurnInputs::kSigned);
  EXPECT_THROW(TurnDetector::Train({}, settings), std::invalid_argument);
}

TEST(RegraspMove, EachRuleMovesAlongTheObjectAndStaysInsideItsEnds) {
  TurnEstimate turn;
  turn.turn = TurnClass::kRotation;
  turn.sense = -1;
  WristLoad load;  // hanging free: the centre of mass 6 cm toward -y_H
  load << 0.0, 0.0, 5.0, -0.3, 0.0, 0.0;
  const std::pair<double, double> ends{-0.15, 0.05};
  EXPECT_NEAR(RegraspMove(RegraspRule::kWrench, turn, load, 0.5, ends, -0.02, 0.01, 0.0), -0.06,
              1e-12);
  EXPECT_NEAR(RegraspMove(RegraspRule::kHalfway, turn, load, 0.5, ends, -0.02, 0.01, 0.0), -0.075,
              1e-12);
  // A load too light to weigh: the view's centroid, when it lies on the sensed side.
  WristLoad light = load * 0.01;
  EXPECT_NEAR(RegraspMove(RegraspRule::kWrench, turn, light, 0.5, ends, -0.02, 0.01, 0.0), -0.02,
              1e-12);
  // A lever on the other side than the sense: halfway instead.
  WristLoad other = load;
  other[3] = 0.3;
  EXPECT_NEAR(RegraspMove(RegraspRule::kWrench, turn, other, 0.5, ends, 0.02, 0.01, 0.0), -0.075,
              1e-12);
  // Random: uniform between the ends less the margin.
  EXPECT_NEAR(RegraspMove(RegraspRule::kRandom, turn, load, 0.5, ends, 0.0, 0.01, 0.0), -0.14,
              1e-12);
  EXPECT_NEAR(RegraspMove(RegraspRule::kRandom, turn, load, 0.5, ends, 0.0, 0.01, 1.0), 0.04,
              1e-12);
  // Never past an end: a lever of 30 cm is clamped.
  WristLoad far = load;
  far[3] = -1.5;
  EXPECT_NEAR(RegraspMove(RegraspRule::kWrench, turn, far, 0.5, ends, 0.0, 0.01, 0.0), -0.14,
              1e-12);
}

}  // namespace
}  // namespace grasp

namespace grasp {
namespace {

TEST(TurnConfusion, CountsVerdictsAgainstTheTruthAndScoresRotation) {
  TurnConfusion c;
  EXPECT_FALSE(c.accuracy().has_value());
  EXPECT_FALSE(c.rotation_f1().has_value());
  c.Add(TurnClass::kRotation, TurnClass::kRotation);
  c.Add(TurnClass::kRotation, TurnClass::kNoSlip);
  c.Add(TurnClass::kNoSlip, TurnClass::kRotation);
  c.Add(TurnClass::kNoSlip, TurnClass::kNoSlip);
  c.Add(TurnClass::kTranslation, TurnClass::kNoSlip);
  EXPECT_EQ(c.total(), 5);
  EXPECT_DOUBLE_EQ(*c.accuracy(), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(*c.rotation_precision(), 0.5);
  EXPECT_DOUBLE_EQ(*c.rotation_recall(), 0.5);
  EXPECT_DOUBLE_EQ(*c.rotation_f1(), 0.5);
  EXPECT_EQ(c.ToJson()["counts"].dump(), "[[1,1,0],[1,1,0],[1,0,0]]");
}

}  // namespace
}  // namespace grasp
