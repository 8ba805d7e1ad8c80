#include "grasp/adaption/naive_predictor.h"

#include <unistd.h>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

TEST(NaivePredictor, PredictsTheCurrentReadingWithLearnedVariance) {
  // Transitions whose next reading is the current one plus N(0, 0.02^2) on every taxel.
  constexpr double kSd = 0.02;
  Rng rng(3);
  std::vector<Transition> data;
  for (int i = 0; i < 100; ++i) {
    testing::BlobWorld world(rng.Uniform(-0.01, 0.01), 0.0, rng(), 0.0);
    Transition t;
    t.before = world.Read();
    t.action = ActionSet()[0];
    t.after = t.before;
    for (auto& pad : t.after.pads) {
      for (Eigen::Index j = 0; j < pad.size(); ++j) pad(j) += kSd * rng.Normal();
    }
    data.push_back(std::move(t));
  }
  const NaivePredictor naive = NaivePredictor::Train(testing::WorldLayout(), data);
  for (Eigen::Index b = 0; b < naive.taxel_variance_by_level().size(); ++b) {
    // 16800 residuals, the sparsest bin has hundreds: 15% is > 4 SE.
    EXPECT_NEAR(naive.taxel_variance_by_level()[b], kSd * kSd, 0.15 * kSd * kSd) << "bin " << b;
  }
  const TactileReading current = data[0].before;
  const ReadingPrediction p = naive.Predict(current, ActionSet()[2]);
  EXPECT_EQ(p.mean, current.ToFeatureVector());
  EXPECT_EQ(p.variance[5], naive.TaxelVariance(current.pads[0](0, 5)));
}

TEST(NaivePredictor, SaveLoadRoundTripAndCorruptFile) {
  const NaivePredictor naive =
      NaivePredictor::Train(testing::WorldLayout(), testing::BlobTransitions(ActionSet(), 20, 5));
  const auto path = std::filesystem::temp_directory_path() /
                    ("grasp_naive_predictor_test_" + std::to_string(::getpid()) + ".json");
  naive.Save(path);
  EXPECT_EQ(NaivePredictor::Load(path).ToJson().dump(), naive.ToJson().dump());
  nlohmann::json j = naive.ToJson();
  j["proprioception_variance"] = {0.0};
  EXPECT_NO_THROW(NaivePredictor::FromJson(naive.ToJson(), "ok"));
  GRASP_EXPECT_THROW_MESSAGE(NaivePredictor::FromJson(j, "model.json"), InputError,
                             "model.json: proprioception_variance[0]");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace grasp
