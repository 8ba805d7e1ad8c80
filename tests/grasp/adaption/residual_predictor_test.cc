#include "grasp/adaption/residual_predictor.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "synthetic_world.h"
#include "test_utilities/bad_input.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using nlohmann::json;
using testing::BlobWorld;
using testing::ScratchFile;
using testing::WorldLayout;

// Blob transitions in which the object slips out of the grasp when the move would carry the
// contact beyond a pad's end along x_P: the next reading is then empty (noise below the contact
// threshold). Offsets along x_P are uniform over the pad, so about a quarter of the approach
// moves start near the end they move toward and lose contact.
std::vector<Transition> SlippingTransitions(int count, std::uint64_t seed) {
  Rng rng(seed);
  const ActionSet actions;
  const TactileLayout layout = WorldLayout();
  const double half_x = (layout.cols - 1) / 2.0 * layout.pitch_m;
  const double half_y = (layout.rows - 1) / 2.0 * layout.pitch_m;
  std::vector<Transition> data;
  for (int i = 0; i < count; ++i) {
    const double x_P = rng.Uniform(-half_x, half_x);
    BlobWorld world(x_P, rng.Uniform(-half_y, half_y), rng());
    Transition t;
    t.before = world.Read();
    t.action =
        actions[static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(actions.size())))];
    t.after = world.Execute(t.action);
    // Pad 0's x_P is z_H: the contact moves to x_P - p_H.z.
    if (std::abs(x_P - t.action.p_H.z()) > half_x) {
      for (auto& pad : t.after.pads) pad.setConstant(0.005);
    }
    data.push_back(std::move(t));
  }
  return data;
}

// k = 10 neighbours, 2 pseudo-counts toward the global rate (not the defaults, which were chosen
// on the simulator's data): the bounds below are computed for these.
const ResidualPredictor& SlippingPredictor() {
  static const ResidualPredictor predictor =
      ResidualPredictor::Train(WorldLayout(), SlippingTransitions(300, 11), {}, {10, 2.0});
  return predictor;
}

const Action& ApproachPlus() {
  static const ActionSet actions;
  return actions[actions.IndexOf("approach+11mm")];
}

TEST(ResidualPredictor, ContactAtThePadEndMovingOutwardsIsLost) {
  const ResidualPredictor& predictor = SlippingPredictor();
  const double half_x = (WorldLayout().cols - 1) / 2.0 * WorldLayout().pitch_m;
  // approach+11mm moves the contact toward -x_P: from -0.8 half_x it leaves the pad.
  BlobWorld at_end(-0.8 * half_x, 0.0, 3);
  BlobWorld centred(0.0, 0.0, 4);
  const double p_end = predictor.Predict(at_end.Read(), ApproachPlus()).p_contact_lost;
  const double p_centre = predictor.Predict(centred.Read(), ApproachPlus()).p_contact_lost;
  // With the global rate q ~ 0.15: all 10 neighbours lost gives (10 + 2 q) / 12 = 0.86, none
  // lost 0.03.
  EXPECT_GT(p_end, 0.7);
  EXPECT_LT(p_centre, 0.15);
  // The same contact at the other end moves inwards and keeps contact.
  BlobWorld other_end(0.8 * half_x, 0.0, 5);
  EXPECT_LT(predictor.Predict(other_end.Read(), ApproachPlus()).p_contact_lost, 0.15);
  // The shift model's per-action rate cannot tell them apart.
  const ReadingPrediction shift_end = predictor.shift().Predict(at_end.Read(), ApproachPlus());
  const ReadingPrediction shift_centre = predictor.shift().Predict(centred.Read(), ApproachPlus());
  EXPECT_EQ(shift_end.p_contact_lost, shift_centre.p_contact_lost);
}

TEST(ResidualPredictor, DrawsAreTheShiftPlusStoredResiduals) {
  const ResidualPredictor& predictor = SlippingPredictor();
  BlobWorld centred(0.0, 0.0, 4);
  const TactileReading current = centred.Read();
  const ReadingPrediction p = predictor.Predict(current, ApproachPlus());
  ASSERT_TRUE(p.has_draws());
  EXPECT_LE(p.draws.cols(), predictor.settings().num_neighbours);
  EXPECT_EQ(p.draws.rows(), WorldLayout().feature_dim());
  const Eigen::VectorXd mu = predictor.shift().Predict(current, ApproachPlus()).mean;
  const Eigen::Index num_taxels = 2 * WorldLayout().taxels_per_pad();
  // Each draw's proprioception is mu plus one stored residual (taxels may be clamped).
  for (Eigen::Index j = 0; j < p.draws.cols(); ++j) {
    const double r = p.draws(num_taxels, j) - mu[num_taxels];
    bool found = false;
    for (const ResidualEntry& e : predictor.entries()) {
      found = found || (!e.lost && e.action == ApproachPlus().name &&
                        std::abs(e.residual[num_taxels] - r) < 1e-12);
    }
    EXPECT_TRUE(found) << "draw " << j;
  }
  EXPECT_GE(p.draws.topRows(num_taxels).minCoeff(), 0.0);
  EXPECT_LE(p.draws.topRows(num_taxels).maxCoeff(), 1.0);
  // Eq. 4 with explicit draws averages the classifier over all of them, whatever z's columns.
  const testing::CentredContactClassifier classifier;
  double kept = 0.0;
  for (Eigen::Index j = 0; j < p.draws.cols(); ++j)
    kept += classifier.ProbabilityStable(p.draws.col(j));
  kept /= static_cast<double>(p.draws.cols());
  const double expected = (1.0 - p.p_contact_lost) * kept +
                          p.p_contact_lost * classifier.ProbabilityStable(p.ContactLostFeatures());
  constexpr double kSumTolerance = 1e-12;  // the same sum in the same order
  EXPECT_NEAR(p.ExpectedStability(classifier, Eigen::MatrixXd::Zero(p.mean.size(), 3)), expected,
              kSumTolerance);
}

TEST(ResidualPredictor, SaveLoadRoundTripPredictsTheSame) {
  const ResidualPredictor& predictor = SlippingPredictor();
  const ScratchFile file("residual.json", "");
  predictor.Save(file.path());
  const ResidualPredictor loaded = ResidualPredictor::Load(file.path());
  EXPECT_EQ(loaded.ToJson(), predictor.ToJson());
  BlobWorld world(0.004, 0.002, 9);
  const TactileReading current = world.Read();
  const ReadingPrediction a = predictor.Predict(current, ApproachPlus());
  const ReadingPrediction b = loaded.Predict(current, ApproachPlus());
  EXPECT_EQ(a.draws, b.draws);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.variance, b.variance);
  EXPECT_EQ(a.p_contact_lost, b.p_contact_lost);
}

TEST(ResidualPredictor, TrainingIsDeterministic) {
  const auto data = SlippingTransitions(120, 21);
  const std::string a = ResidualPredictor::Train(WorldLayout(), data).ToJson().dump();
  const std::string b = ResidualPredictor::Train(WorldLayout(), data).ToJson().dump();
  EXPECT_EQ(a, b);
}

TEST(ResidualPredictor, RejectsBadSettingsAndData) {
  const auto data = SlippingTransitions(60, 2);
  ResidualPredictorSettings s;
  s.num_neighbours = 0;
  EXPECT_THROW(ResidualPredictor::Train(WorldLayout(), data, {}, s), std::invalid_argument);
  s = {};
  s.loss_prior_weight = -1.0;
  EXPECT_THROW(ResidualPredictor::Train(WorldLayout(), data, {}, s), std::invalid_argument);
  // No transition starts in contact.
  auto empty = data;
  for (Transition& t : empty) {
    for (auto& pad : t.before.pads) pad.setZero();
  }
  GRASP_EXPECT_THROW_NAMING(ResidualPredictor::Train(WorldLayout(), empty), InputError,
                            "residual predictor training", "in contact");
  TactileReading wrong = data[0].before;
  wrong.pads.pop_back();
  EXPECT_THROW(SlippingPredictor().Predict(wrong, ApproachPlus()), std::invalid_argument);
}

void ExpectRejected(const std::string& contents, const std::string& field) {
  const ScratchFile file("residual.json", contents);
  GRASP_EXPECT_THROW_NAMING(ResidualPredictor::Load(file.path()), InputError, file.path().string(),
                            field);
}

TEST(ResidualPredictorBadInput, MalformedFiles) {
  const json valid = SlippingPredictor().ToJson();
  const std::string text = valid.dump();
  ExpectRejected("", "not valid JSON");
  ExpectRejected(text.substr(0, text.size() / 2), "not valid JSON");
  ExpectRejected(valid["shift"].dump(), "not a grasp.residual_predictor file");
  json j = valid;
  j["version"] = 2;
  ExpectRejected(j.dump(), "version 2");
  j = valid;
  j["settings"]["num_neighbours"] = 2.5;
  ExpectRejected(j.dump(), "num_neighbours");
  j = valid;
  j["settings"]["loss_prior_weight"] = -1;
  ExpectRejected(j.dump(), "loss_prior_weight");
  j = valid;
  j["entries"] = json::array();
  ExpectRejected(j.dump(), "\"entries\"");
  j = valid;
  j["shift"]["entering"]["variance"] = 0.0;
  ExpectRejected(j.dump(), "shift: entering.variance");
  j = valid;
  j["color"] = "blue";
  ExpectRejected(j.dump(), "unknown key \"color\"");
  // An entry that kept contact with a short residual, and a lost one with a residual.
  j = valid;
  std::size_t kept = 0, lost = 0;
  while (j["entries"][kept]["lost"].get<bool>()) ++kept;
  while (!j["entries"][lost]["lost"].get<bool>()) ++lost;
  j["entries"][kept]["residual"].erase(0);
  ExpectRejected(j.dump(), "entries[" + std::to_string(kept) + "]: residual");
  j = valid;
  j["entries"][lost]["residual"] = j["entries"][kept]["residual"];
  ExpectRejected(j.dump(), "entries[" + std::to_string(lost) + "]: a lost transition");
  j = valid;
  j["entries"][kept]["descriptor"][0] = "near";
  ExpectRejected(j.dump(), "descriptor[0]: not a number");
}

}  // namespace
}  // namespace grasp
