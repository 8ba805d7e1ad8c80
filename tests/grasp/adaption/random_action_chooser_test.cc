#include "grasp/adaption/random_action_chooser.h"

#include <vector>

#include <gtest/gtest.h>

#include "adapter_fixture.h"
#include "grasp/adaption/tactile_predictor.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::BlobWorld;
using testing::CentredContactClassifier;

const ActionSet& ChooserActions() { return testing::PaperActions(); }
const TactilePredictor& ChooserPredictor() { return testing::BlobAdapterPredictor(); }

// The random baseline as it was written before it became an action chooser (its own copy of the
// stop rules): the names of the actions it executes.
std::vector<std::string> OwnLoop(BlobWorld& world, const StabilityEstimator& classifier,
                                 const GraspAdapterSettings& s, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::string> executed;
  TactileReading reading = world.Read();
  double p = classifier.ProbabilityStable(reading.ToFeatureVector());
  while (p <= s.stable_threshold && reading.AnyPadInContact(s.contact_threshold) &&
         static_cast<int>(executed.size()) < s.max_iterations) {
    const Action& action =
        ChooserActions()[static_cast<int>(rng.UniformInt(ChooserActions().size()))];
    reading = world.Execute(action);
    p = classifier.ProbabilityStable(reading.ToFeatureVector());
    executed.push_back(action.name);
  }
  return executed;
}

TEST(RandomActionChooser, KeepsTheAdaptersStopRulesAndTheOldActionStream) {
  const CentredContactClassifier classifier;
  GraspAdapterSettings settings;
  settings.max_iterations = 4;
  const GraspAdapter adapter(ChooserActions(), ChooserPredictor(), classifier, settings);
  int stopped_by_cap = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    BlobWorld own_world(0.020, 0.003, seed), chooser_world(0.020, 0.003, seed);
    const std::vector<std::string> own = OwnLoop(own_world, classifier, settings, seed);
    std::vector<std::string> executed;
    const AdaptionResult result = adapter.Run(
        chooser_world.Read(),
        [&](const Action& a) {
          executed.push_back(a.name);
          return chooser_world.Execute(a);
        },
        RandomActionChooser(ChooserActions().size(), seed));
    EXPECT_EQ(executed, own);
    EXPECT_EQ(result.num_iterations(), static_cast<int>(own.size()));
    EXPECT_NE(result.stop, AdaptionStop::kNoImprovingAction);  // it always moves
    stopped_by_cap += result.stop == AdaptionStop::kIterationCap ? 1 : 0;
  }
  EXPECT_GT(stopped_by_cap, 0);  // the cap really was reached on some seeds
}

TEST(RandomActionChooser, RejectsAnEmptyActionSet) {
  GRASP_EXPECT_THROW_MESSAGE(RandomActionChooser(0, 1), std::invalid_argument, "num_actions = 0");
}

}  // namespace
}  // namespace grasp
