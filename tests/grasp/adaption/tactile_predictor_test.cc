#include "grasp/adaption/tactile_predictor.h"

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::ParallelPadPoses;
using testing::WorldLayout;

const TactilePredictor& BlobPredictor() {
  static const TactilePredictor predictor =
      TactilePredictor::Train(WorldLayout(), testing::BlobTransitions(ActionSet(), 150, 7));
  return predictor;
}

// A reading with distinct random taxels in (0.1, 0.9) and the parallel pad poses.
TactileReading RandomReading(std::uint64_t seed) {
  Rng rng(seed);
  TactileReading r = TactileReading::Zero(WorldLayout());
  r.X_HP = ParallelPadPoses();
  for (auto& pad : r.pads) {
    for (Eigen::Index i = 0; i < pad.size(); ++i) pad(i) = rng.Uniform(0.1, 0.9);
  }
  r.proprioception[0] = 0.06;
  return r;
}

// Shifts pad images by whole taxels: next(r, c) = current(r + dr, c + dc); cells from outside get
// N(intercept + slope * edge, sd^2) with edge the nearest in-grid value.
TactileReading ShiftedTruth(const TactileReading& before, int dr, int dc, double gain_times_dn,
                            double noise_sd, double intercept, double slope, double sd, Rng& rng) {
  TactileReading after = before;
  const int rows = static_cast<int>(before.pads[0].rows());
  const int cols = static_cast<int>(before.pads[0].cols());
  for (std::size_t k = 0; k < before.pads.size(); ++k) {
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const int sr = r + dr, sc = c + dc;
        const double edge =
            before.pads[k](std::clamp(sr, 0, rows - 1), std::clamp(sc, 0, cols - 1));
        const bool inside = sr >= 0 && sr < rows && sc >= 0 && sc < cols;
        after.pads[k](r, c) = inside ? edge * (1.0 + gain_times_dn) + noise_sd * rng.Normal()
                                     : intercept + slope * edge + sd * rng.Normal();
      }
    }
  }
  return after;
}

TEST(TactilePredictor, IntegerShiftWithoutEnteringCellsIsExact) {
  const TactilePredictor& predictor = BlobPredictor();
  const TactileReading current = RandomReading(1);
  const double pitch = WorldLayout().pitch_m;
  // +2 pitches along z_H = +2 taxels along x_P on both pads: next(r, c) = current(r, c + 2).
  const ReadingPrediction prediction =
      predictor.Predict(current, {"approach+2taxels", Eigen::Vector3d(0, 0, 2 * pitch)});
  const TactileReading mean = prediction.MeanReading();
  for (int k = 0; k < 2; ++k) {
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c + 2 < 14; ++c) {
        EXPECT_EQ(mean.pads[k](r, c), current.pads[k](r, c + 2)) << k << " " << r << " " << c;
        EXPECT_EQ(prediction.variance[k * 84 + r * 14 + c],
                  predictor.TaxelVariance(current.pads[k](r, c + 2)));
      }
    }
  }
  // One pitch along y_H: rows move in opposite directions on the two pads (y_P1 = -y_H).
  const TactileReading lateral =
      predictor.Predict(current, {"lateral+1taxel", Eigen::Vector3d(0, pitch, 0)}).MeanReading();
  EXPECT_EQ(lateral.pads[0].topRows(5), current.pads[0].bottomRows(5));
  EXPECT_EQ(lateral.pads[1].bottomRows(5), current.pads[1].topRows(5));
}

TEST(TactilePredictor, DisplacementIsExpressedInEachPadsFrame) {
  const TactilePredictor& predictor = BlobPredictor();
  TactileReading current = RandomReading(3);
  // Pad 0 turned about its normal: x_P = y_H, z_P = -x_H, so y_P = z_P x x_P = -z_H.
  current.X_HP[0].linear() << 0, 0, -1,  //
      1, 0, 0,                           //
      0, -1, 0;
  const double pitch = WorldLayout().pitch_m;
  // Approaching 2 pitches is d_P = (0, -2 pitch, 0) on pad 0: next(r, c) = current(r - 2, c);
  // on pad 1 (x_P = z_H) it is still next(r, c) = current(r, c + 2).
  const TactileReading mean =
      predictor.Predict(current, {"approach", Eigen::Vector3d(0, 0, 2 * pitch)}).MeanReading();
  EXPECT_EQ(mean.pads[0].bottomRows(4), current.pads[0].topRows(4));
  EXPECT_EQ(mean.pads[1].leftCols(12), current.pads[1].rightCols(12));
}

TEST(TactilePredictor, HalfTaxelShiftInterpolatesBilinearly) {
  const TactilePredictor& predictor = BlobPredictor();
  const TactileReading current = RandomReading(2);
  const double pitch = WorldLayout().pitch_m;
  const TactileReading mean =
      predictor.Predict(current, {"half", Eigen::Vector3d(0, 0, 0.5 * pitch)}).MeanReading();
  constexpr double kRoundOff = 1e-15;  // one multiply-add of values below 1
  for (int c = 0; c + 1 < 14; ++c) {
    EXPECT_NEAR(mean.pads[0](3, c), 0.5 * (current.pads[0](3, c) + current.pads[0](3, c + 1)),
                kRoundOff);
  }
}

TEST(TactilePredictor, EnteringCellsAreDrawnFromTheLearnedDistribution) {
  constexpr double kIntercept = 0.3, kSlope = 0.5, kSd = 0.05;
  Rng rng(11);
  std::vector<Transition> data;
  const double pitch = WorldLayout().pitch_m;
  for (int i = 0; i < 200; ++i) {
    Transition t;
    t.before = RandomReading(100 + i);
    const int dc = static_cast<int>(rng.UniformInt(5)) - 2;  // -2 .. 2 taxels along x_P
    t.action = {"shift", Eigen::Vector3d(0, 0, dc * pitch)};
    t.after = ShiftedTruth(t.before, 0, dc, 0.0, 0.01, kIntercept, kSlope, kSd, rng);
    data.push_back(std::move(t));
  }
  const TactilePredictor predictor = TactilePredictor::Train(WorldLayout(), data);
  // About 4000 entering cells: the regression's standard errors are below 0.003.
  constexpr double kFitTolerance = 0.02;
  EXPECT_NEAR(predictor.entering().intercept, kIntercept, kFitTolerance);
  EXPECT_NEAR(predictor.entering().slope, kSlope, kFitTolerance);
  EXPECT_NEAR(predictor.entering().variance, kSd * kSd, 0.1 * kSd * kSd);  // 10%: ~5 SE

  const TactileReading current = RandomReading(5);
  const ReadingPrediction prediction =
      predictor.Predict(current, {"approach+2", Eigen::Vector3d(0, 0, 2 * pitch)});
  constexpr int kDraws = 4000;
  Rng draw_rng(3);
  const Eigen::MatrixXd x = prediction.SampleFeatures(kDraws, draw_rng);
  // Cell (2, 13) of pad 0 enters next to the edge value current(2, 13).
  const Eigen::Index cell = 2 * 14 + 13;
  const double expected_mean =
      predictor.entering().intercept + predictor.entering().slope * current.pads[0](2, 13);
  EXPECT_DOUBLE_EQ(prediction.mean[cell], expected_mean);
  EXPECT_DOUBLE_EQ(prediction.variance[cell], predictor.entering().variance);
  const double sample_mean = x.row(cell).mean();
  const double sample_var = (x.row(cell).array() - sample_mean).square().sum() / (kDraws - 1);
  // Standard errors with 4000 draws: mean 0.05 / sqrt(4000) = 8e-4, variance 2.2% relative.
  EXPECT_NEAR(sample_mean, expected_mean, 5 * 8e-4);
  EXPECT_NEAR(sample_var, predictor.entering().variance, 0.11 * predictor.entering().variance);
}

TEST(TactilePredictor, LearnsNormalGainAndVarianceAndProprioception) {
  constexpr double kGain = 40.0;     // relative pressure change per metre along z_P
  constexpr double kNoiseSd = 0.01;  // taxel noise of the known cells
  constexpr double kOpeningPerM = 2.0;
  Rng rng(21);
  std::vector<Transition> data;
  const double pitch = WorldLayout().pitch_m;
  for (int i = 0; i < 200; ++i) {
    Transition t;
    t.before = RandomReading(500 + i);
    const int dc = static_cast<int>(rng.UniformInt(5)) - 2;
    const double x_H = rng.Uniform(-0.0025, 0.0025);  // keeps s (1 + k d_n) below 1
    t.action = {"mixed", Eigen::Vector3d(x_H, 0, dc * pitch)};
    // Pad 0's normal is -x_H and pad 1's +x_H: the two pads get opposite normal motions.
    Transition t1 = t;
    t.after = ShiftedTruth(t.before, 0, dc, -kGain * x_H, kNoiseSd, 0.2, 0.0, 0.03, rng);
    t1.after = ShiftedTruth(t.before, 0, dc, kGain * x_H, kNoiseSd, 0.2, 0.0, 0.03, rng);
    t.after.pads[1] = t1.after.pads[1];
    t.after.proprioception[0] =
        t.before.proprioception[0] + kOpeningPerM * x_H + 3e-3 * rng.Normal();
    data.push_back(std::move(t));
  }
  const TactilePredictor predictor = TactilePredictor::Train(WorldLayout(), data);
  // Standard error of the gain ~0.1 /m (33600 cells, |s d_n| ~ 7e-4, noise 0.01).
  EXPECT_NEAR(predictor.normal_gain_per_m(), kGain, 0.6);
  for (Eigen::Index b = 0; b < predictor.taxel_variance_by_level().size(); ++b) {
    // Every bin holds thousands of cells or takes the pooled value: 10% is > 5 SE.
    EXPECT_NEAR(predictor.taxel_variance_by_level()[b], kNoiseSd * kNoiseSd,
                0.1 * kNoiseSd * kNoiseSd)
        << "bin " << b;
  }
  // SE of the slope: 3e-3 / (sqrt(200) * 1.4e-3) = 0.15.
  EXPECT_NEAR(predictor.proprioception_coefficients()(0, 1), kOpeningPerM, 0.6);
  // 200 residuals: the variance's standard error is 10%; 35% is 3.5 SE.
  EXPECT_NEAR(predictor.proprioception_variance()[0], 9e-6, 0.35 * 9e-6);
}

TEST(TactilePredictor, SampleIsClampedAndSeeded) {
  const TactilePredictor& predictor = BlobPredictor();
  testing::BlobWorld world(0.004, 0.0, 3);
  const ReadingPrediction prediction = predictor.Predict(world.Read(), ActionSet()[0]);
  Rng a(9), b(9);
  const std::vector<TactileReading> first = prediction.Sample(50, a);
  const std::vector<TactileReading> second = prediction.Sample(50, b);
  ASSERT_EQ(first.size(), 50u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(first[i].pads[k], second[i].pads[k]);
      EXPECT_GE(first[i].pads[k].minCoeff(), 0.0);
      EXPECT_LE(first[i].pads[k].maxCoeff(), 1.0);
    }
  }
  GRASP_EXPECT_THROW_MESSAGE(prediction.Sample(0, a), std::invalid_argument, "m = 0");
}

TEST(ReadingPrediction, ExpectedStabilityIsEq4MixedWithContactLoss) {
  testing::BlobWorld world(0.004, 0.0, 3);
  ReadingPrediction prediction = BlobPredictor().Predict(world.Read(), ActionSet()[0]);
  prediction.p_contact_lost = 0.25;
  const testing::CentredContactClassifier classifier;
  Rng rng(4);
  const Eigen::MatrixXd z =
      ReadingPrediction::StandardNormals(static_cast<int>(prediction.mean.size()), 7, rng);
  const Eigen::MatrixXd x = prediction.SampleFeatures(z);
  double kept = 0.0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) kept += classifier.ProbabilityStable(x.col(j));
  const double lost = classifier.ProbabilityStable(prediction.ContactLostFeatures());
  EXPECT_NEAR(prediction.ExpectedStability(classifier, z), 0.75 * kept / 7 + 0.25 * lost, 1e-15);
  const Eigen::MatrixXd none(prediction.mean.size(), 0);  // m = 0: the mean itself
  EXPECT_NEAR(prediction.ExpectedStability(classifier, none),
              0.75 * classifier.ProbabilityStable(prediction.mean) + 0.25 * lost, 1e-15);
  GRASP_EXPECT_THROW_MESSAGE(prediction.ExpectedStability(classifier, Eigen::MatrixXd(3, 2)),
                             std::invalid_argument, "draws have 3 rows");
}

TEST(ReadingPrediction, StandardNormalsHaveUnitMoments) {
  Rng rng(12);
  const Eigen::MatrixXd z = ReadingPrediction::StandardNormals(101, 99, rng);  // odd size
  const double n = static_cast<double>(z.size());
  const double mean = z.mean();
  const double var = (z.array() - mean).square().sum() / (n - 1);
  // 9999 draws: standard errors 0.01 (mean) and 0.014 (variance); 5 SE.
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(var, 1.0, 0.07);
  // Neighbouring entries (a Box-Muller pair) are uncorrelated.
  double pair_sum = 0.0;
  for (Eigen::Index i = 0; i + 1 < z.size(); i += 2) pair_sum += z.data()[i] * z.data()[i + 1];
  EXPECT_NEAR(pair_sum / (n / 2), 0.0, 0.07);  // SE of the mean product: 1 / sqrt(5000)
}

TEST(TactilePredictor, LearnsHowOftenEachActionLosesContact) {
  // Blob transitions, with every "approach+11mm" after-reading emptied: the object left the grasp.
  const ActionSet actions;
  std::vector<Transition> data = testing::BlobTransitions(actions, 150, 7);
  int approach = 0;
  for (Transition& t : data) {
    if (t.action.name != "approach+11mm") continue;
    for (auto& pad : t.after.pads) pad.setZero();
    ++approach;
  }
  const TactilePredictor predictor = TactilePredictor::Train(WorldLayout(), data);
  const ContactLossCount& lost = predictor.contact_loss().at("approach+11mm");
  EXPECT_EQ(lost.transitions, approach);
  EXPECT_EQ(lost.lost, approach);
  EXPECT_DOUBLE_EQ(predictor.ContactLossProbability("approach+11mm"),
                   (approach + 1.0) / (approach + 2.0));
  const ContactLossCount& kept = predictor.contact_loss().at("lateral+8mm");
  EXPECT_EQ(kept.lost, 0);
  EXPECT_DOUBLE_EQ(predictor.ContactLossProbability("lateral+8mm"), 1.0 / (kept.transitions + 2.0));
  // An action the data never had: the rate over all of them.
  int all = 0;
  for (const auto& [name, count] : predictor.contact_loss()) all += count.transitions;
  EXPECT_DOUBLE_EQ(predictor.ContactLossProbability("twist"), (approach + 1.0) / (all + 2.0));
  // The prediction carries it, and eq. 4 mixes in the classifier's view of an empty reading.
  testing::BlobWorld world(0.0, 0.0, 1);
  const ReadingPrediction p = predictor.Predict(world.Read(), actions[0]);
  EXPECT_EQ(p.p_contact_lost, predictor.ContactLossProbability(actions[0].name));
  EXPECT_TRUE(p.ContactLostFeatures().head(p.layout.num_pads * p.layout.taxels_per_pad()).isZero());
  EXPECT_EQ(p.ContactLostFeatures().tail(p.layout.num_proprioception),
            p.mean.tail(p.layout.num_proprioception));
}

TEST(TactilePredictor, SaveLoadRoundTripIsExact) {
  const TactilePredictor& predictor = BlobPredictor();
  const auto path = std::filesystem::temp_directory_path() /
                    ("grasp_tactile_predictor_test_" + std::to_string(::getpid()) + ".json");
  predictor.Save(path);
  const TactilePredictor loaded = TactilePredictor::Load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(loaded.ToJson().dump(), predictor.ToJson().dump());
  testing::BlobWorld world(0.005, 0.002, 4);
  const TactileReading current = world.Read();
  const ActionSet actions;
  for (const Action& action : actions.actions()) {
    const ReadingPrediction p = predictor.Predict(current, action);
    const ReadingPrediction q = loaded.Predict(current, action);
    EXPECT_EQ(p.mean, q.mean);
    EXPECT_EQ(p.variance, q.variance);
  }
}

TEST(TactilePredictor, BadInputIsReported) {
  const TactileLayout layout = WorldLayout();
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Train(layout, {}), std::invalid_argument,
                             "no transitions");
  std::vector<Transition> data = testing::BlobTransitions(ActionSet(), 3, 1);
  data[2].after.pads.pop_back();
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Train(layout, data), std::invalid_argument,
                             "transition 2: after: has 1 pads");
  data = testing::BlobTransitions(ActionSet(), 3, 1);
  data[1].before.pads[0](0, 0) = std::nan("");
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Train(layout, data), std::invalid_argument,
                             "transition 1: before: pad 0 has a non-finite taxel");
  data = testing::BlobTransitions(ActionSet(), 3, 1);
  for (auto& t : data) t.action.p_H.setZero();  // nothing ever enters a pad
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Train(layout, data), InputError,
                             "0 cells entered a pad");
  PredictorSettings bad;
  bad.min_variance = 0.0;
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Train(layout, data, bad), std::invalid_argument,
                             "min_variance");
  TactileReading wrong = TactileReading::Zero(layout);
  wrong.proprioception.resize(3);
  GRASP_EXPECT_THROW_MESSAGE(BlobPredictor().Predict(wrong, ActionSet()[0]), std::invalid_argument,
                             "3 proprioception values");
}

TEST(TactilePredictor, CorruptFilesAreInputErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto path = dir / ("grasp_tactile_predictor_bad_" + std::to_string(::getpid()) + ".json");
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError, "cannot open");
  const auto write = [&path](const std::string& text) { std::ofstream(path) << text; };
  write("{ not json");
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError, "not valid JSON");
  nlohmann::json j = BlobPredictor().ToJson();
  j["version"] = 99;
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError, "version 99");
  j = BlobPredictor().ToJson();
  j["taxel_variance_by_level"][3] = -1.0;
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError,
                             "taxel_variance_by_level[3]");
  j = BlobPredictor().ToJson();
  j["proprioception"]["variance"] = nlohmann::json::array();
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError,
                             "proprioception.variance: has 0 entries, expected 1");
  j = BlobPredictor().ToJson();
  j["contact_loss"]["approach+11mm"]["lost"] = 1000;
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError,
                             "contact_loss.approach+11mm: more lost than transitions");
  j = BlobPredictor().ToJson();
  j["contact_loss"]["approach+11mm"]["transitions"] = -1;
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError,
                             "contact_loss.approach+11mm: \"transitions\" must be an integer");
  j = BlobPredictor().ToJson();
  j["version"] = 1;  // before the contact-loss counts
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError, "version 1");
  j = BlobPredictor().ToJson();
  j["format"] = "grasp.naive_predictor";
  write(j.dump());
  GRASP_EXPECT_THROW_MESSAGE(TactilePredictor::Load(path), InputError,
                             "not a grasp.tactile_predictor");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace grasp
