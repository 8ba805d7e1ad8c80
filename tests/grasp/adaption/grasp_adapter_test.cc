#include "grasp/adaption/grasp_adapter.h"

#include <nlohmann/json.hpp>

#include "adapter_fixture.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/common/error.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::BlobWorld;
using testing::CentredContactClassifier;

const ActionSet& Actions() { return testing::PaperActions(); }
const TactilePredictor& Predictor() { return testing::BlobAdapterPredictor(); }

GraspAdapterSettings Settings(int max_iterations = 5) {
  GraspAdapterSettings s;
  s.num_samples = 20;
  s.max_iterations = max_iterations;
  s.seed = 42;
  return s;
}

AdaptionResult RunInWorld(BlobWorld& world, const StabilityEstimator& classifier,
                          const GraspAdapterSettings& settings, int* calls = nullptr) {
  const GraspAdapter adapter(Actions(), Predictor(), classifier, settings);
  return adapter.Run(world.Read(), [&](const Action& a) {
    if (calls != nullptr) ++*calls;
    return world.Execute(a);
  });
}

TEST(GraspAdapter, PicksTheActionThatCentresTheContact) {
  const CentredContactClassifier classifier;
  // Contact 6.8 mm toward the finger tips (+x_P = +z_H): approaching 11 mm brings it to -4.2 mm.
  BlobWorld world(0.0068, 0.0, 1);
  const GraspAdapter adapter(Actions(), Predictor(), classifier, Settings());
  Rng rng(5);
  const AdaptionDecision decision = adapter.Decide(world.Read(), rng);
  ASSERT_EQ(decision.predicted_p.size(), 4u);
  EXPECT_EQ(Actions()[decision.best].name, "approach+11mm");
  // Contact 5 mm to the side (+y_P = +y_H on pad 0): moving the hand 8 mm toward it (+y_H)
  // leaves the contact 3 mm off centre on the other side.
  BlobWorld side(0.0, 0.005, 2);
  EXPECT_EQ(Actions()[adapter.Decide(side.Read(), rng).best].name, "lateral+8mm");
  BlobWorld other_side(0.0, -0.005, 2);
  EXPECT_EQ(Actions()[adapter.Decide(other_side.Read(), rng).best].name, "lateral-8mm");
}

TEST(GraspAdapter, WithoutSamplesScoresThePredictedMean) {
  const CentredContactClassifier classifier;
  GraspAdapterSettings settings = Settings();
  settings.num_samples = 0;
  const GraspAdapter adapter(Actions(), Predictor(), classifier, settings);
  BlobWorld world(0.0068, 0.0, 1);
  const TactileReading reading = world.Read();
  Rng rng(5);
  const AdaptionDecision decision = adapter.Decide(reading, rng);
  ASSERT_EQ(decision.predicted_p.size(), 4u);
  for (int k = 0; k < Actions().size(); ++k) {
    const ReadingPrediction prediction = Predictor().Predict(reading, Actions()[k]);
    const double q = prediction.p_contact_lost;
    EXPECT_GT(q, 0.0);  // Laplace's rule: never 0, even if no training transition lost contact
    EXPECT_NEAR(decision.predicted_p[static_cast<std::size_t>(k)],
                (1.0 - q) * classifier.ProbabilityStable(prediction.mean) +
                    q * classifier.ProbabilityStable(prediction.ContactLostFeatures()),
                1e-15);
  }
  EXPECT_EQ(Actions()[decision.best].name, "approach+11mm");
}

TEST(GraspAdapter, StopsWhenStable) {
  const CentredContactClassifier classifier;  // p = 0.70 at the centre
  int calls = 0;
  BlobWorld centred(0.0, 0.0, 1);
  const AdaptionResult at_once = RunInWorld(centred, classifier, Settings(), &calls);
  EXPECT_EQ(at_once.stop, AdaptionStop::kStable);
  EXPECT_EQ(at_once.num_iterations(), 0);
  EXPECT_EQ(calls, 0);
  // 11 mm off: one approach step centres it.
  BlobWorld off(0.011, 0.0, 1);
  const AdaptionResult one_step = RunInWorld(off, classifier, Settings(), &calls);
  EXPECT_EQ(one_step.stop, AdaptionStop::kStable);
  ASSERT_EQ(one_step.num_iterations(), 1);
  const AdaptionStep& step = one_step.steps[0];
  EXPECT_EQ(step.action.name, "approach+11mm");
  EXPECT_LT(step.a, 0.5);
  EXPECT_GT(step.b1, step.a);
  EXPECT_GT(step.b2, 0.5);
  EXPECT_EQ(step.b2, one_step.final_p);
  EXPECT_EQ(step.predicted_p[static_cast<std::size_t>(step.action_index)], step.b1);
}

TEST(GraspAdapter, StopsWhenNoActionImproves) {
  const CentredContactClassifier pessimist(-0.5);  // p = 0.38 at the centre, less elsewhere
  int calls = 0;
  BlobWorld centred(0.0, 0.0, 1);
  const AdaptionResult result = RunInWorld(centred, pessimist, Settings(), &calls);
  EXPECT_EQ(result.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_EQ(calls, 0);
  ASSERT_EQ(result.rejected_predicted_p.size(), 4u);
  for (const double p : result.rejected_predicted_p) EXPECT_LE(p, result.initial_p);
}

TEST(GraspAdapter, StopsAtTheIterationCap) {
  const CentredContactClassifier classifier;
  // 20 mm off: two approach steps are needed (to 9 mm, then -2 mm).
  BlobWorld capped_world(0.020, 0.0, 1);
  const AdaptionResult capped = RunInWorld(capped_world, classifier, Settings(1));
  EXPECT_EQ(capped.stop, AdaptionStop::kIterationCap);
  EXPECT_EQ(capped.num_iterations(), 1);
  BlobWorld free_world(0.020, 0.0, 1);
  const AdaptionResult uncapped = RunInWorld(free_world, classifier, Settings(5));
  EXPECT_EQ(uncapped.stop, AdaptionStop::kStable);
  EXPECT_EQ(uncapped.num_iterations(), 2);
  BlobWorld zero_world(0.020, 0.0, 1);
  EXPECT_EQ(RunInWorld(zero_world, classifier, Settings(0)).stop, AdaptionStop::kIterationCap);
}

TEST(GraspAdapter, StopsOnLostContact) {
  const CentredContactClassifier classifier;
  const GraspAdapter adapter(Actions(), Predictor(), classifier, Settings());
  BlobWorld world(0.011, 0.0, 1);
  TactileReading no_pad = world.Read();
  no_pad.pads[0].setZero();
  no_pad.pads[1].setZero();
  int calls = 0;
  const AdaptionResult at_start = adapter.Run(no_pad, [&](const Action& a) {
    ++calls;
    return world.Execute(a);
  });
  EXPECT_EQ(at_start.stop, AdaptionStop::kLostContact);
  EXPECT_EQ(calls, 0);
  // The action pushes the object away: the reading after it has no contact at all.
  const AdaptionResult after_push = adapter.Run(world.Read(), [&](const Action& a) {
    TactileReading r = world.Execute(a);
    r.pads[0].setZero();
    r.pads[1].setZero();
    return r;
  });
  EXPECT_EQ(after_push.stop, AdaptionStop::kLostContact);
  EXPECT_EQ(after_push.num_iterations(), 1);
}

TEST(GraspAdapter, SameSeedGivesSameDecisions) {
  const CentredContactClassifier classifier;
  BlobWorld w1(0.020, 0.003, 8), w2(0.020, 0.003, 8);
  const std::string first = nlohmann::json(RunInWorld(w1, classifier, Settings())).dump();
  const std::string second = nlohmann::json(RunInWorld(w2, classifier, Settings())).dump();
  EXPECT_EQ(first, second);
  const AdaptionResult back = nlohmann::json::parse(first).get<AdaptionResult>();
  EXPECT_EQ(nlohmann::json(back).dump(), first);
}

// A choice of action `k` without predictions.
ActionChoice ActionIndex(int k) {
  ActionChoice choice;
  choice.action_index = k;
  return choice;
}

TEST(GraspAdapter, AnotherChooserKeepsTheStopRules) {
  const CentredContactClassifier classifier;
  const GraspAdapter adapter(Actions(), Predictor(), classifier, Settings(3));
  // The default chooser is eq. 5: the same run as with ChooseBestPredicted passed explicitly.
  BlobWorld w1(0.020, 0.003, 8), w2(0.020, 0.003, 8);
  const AdaptionResult by_default = RunInWorld(w1, classifier, Settings(3));
  const AdaptionResult explicit_eq5 = adapter.Run(
      w2.Read(), [&](const Action& a) { return w2.Execute(a); },
      [&](const TactileReading& x, double p, int n) {
        return adapter.ChooseBestPredicted(x, p, n);
      });
  EXPECT_EQ(nlohmann::json(explicit_eq5).dump(), nlohmann::json(by_default).dump());
  // A chooser that declines stops the loop by rule 4 before anything is executed.
  BlobWorld world(0.020, 0.003, 8);
  int calls = 0;
  const AdaptionResult declined = adapter.Run(
      world.Read(),
      [&](const Action& a) {
        ++calls;
        return world.Execute(a);
      },
      [](const TactileReading&, double, int) { return ActionChoice{}; });
  EXPECT_EQ(declined.stop, AdaptionStop::kNoImprovingAction);
  EXPECT_EQ(calls, 0);
  // Always the first action: the iteration cap (rule 3) ends it.
  const AdaptionResult capped = adapter.Run(
      world.Read(), [&](const Action& a) { return world.Execute(a); },
      [](const TactileReading&, double, int) { return ActionIndex(0); });
  EXPECT_EQ(capped.stop, AdaptionStop::kIterationCap);
  EXPECT_EQ(capped.num_iterations(), 3);
  GRASP_EXPECT_THROW_MESSAGE(adapter.Run(
                                 world.Read(), [&](const Action& a) { return world.Execute(a); },
                                 [](const TactileReading&, double, int) { return ActionIndex(7); }),
                             std::invalid_argument, "returned action 7 of 4");
}

TEST(GraspAdapter, BadInputIsReported) {
  const CentredContactClassifier classifier;
  GraspAdapterSettings bad = Settings();
  bad.num_samples = -1;
  GRASP_EXPECT_THROW_MESSAGE(GraspAdapter(Actions(), Predictor(), classifier, bad),
                             std::invalid_argument, "num_samples = -1");
  bad = Settings();
  bad.stable_threshold = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(GraspAdapter(Actions(), Predictor(), classifier, bad),
                             std::invalid_argument, "stable_threshold = 1.5");
  const GraspAdapter adapter(Actions(), Predictor(), classifier, Settings());
  TactileReading wrong = TactileReading::Zero(testing::WorldLayout());
  wrong.pads.pop_back();
  GRASP_EXPECT_THROW_MESSAGE(adapter.Run(wrong, [](const Action&) { return TactileReading(); }),
                             std::invalid_argument, "initial reading: has 1 pads");
  BlobWorld world(0.011, 0.0, 1);
  GRASP_EXPECT_THROW_MESSAGE(
      adapter.Run(world.Read(), [](const Action&) { return TactileReading(); }),
      std::invalid_argument, "reading after 'approach+11mm'");
  GRASP_EXPECT_THROW_MESSAGE(AdaptionStopFromString("done"), InputError, "'done'");
}

}  // namespace
}  // namespace grasp
