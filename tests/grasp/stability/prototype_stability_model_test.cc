#include "grasp/stability/prototype_stability_model.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/klr_synthetic.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

// Prototype 1: 40 circle examples (own model). Prototype 2: 10 examples (too few: pooled).
// Prototype 3: 40 examples, all stable (one class: pooled).
std::vector<StabilitySample> Samples() {
  std::vector<StabilitySample> samples;
  const auto add = [&](int id, const testing::LabelledData& d, bool force_stable) {
    for (Eigen::Index i = 0; i < d.X.rows(); ++i) {
      samples.push_back(
          {id, testing::Row(d.X, i), force_stable || d.stable[static_cast<std::size_t>(i)], ""});
    }
  };
  add(1, testing::CircleData(40, 1), false);
  add(2, testing::CircleData(10, 2), false);
  add(3, testing::CircleData(40, 3), true);
  return samples;
}

PrototypeStabilitySettings FastSettings() {
  PrototypeStabilitySettings s;
  s.klr.kernel_widths = {0.3, 1.0};
  s.klr.regularizations = {1e-3, 1e-2};
  s.klr.folds = 3;
  s.min_examples = 30;
  s.min_per_class = 5;
  return s;
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("grasp_psm_test_" +
               std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(PrototypeStabilityModel, RuleChoosesPooledForScarceOrOneClassPrototypes) {
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  EXPECT_FALSE(model.UsesPooled(1));
  EXPECT_TRUE(model.UsesPooled(2));   // 10 < min_examples
  EXPECT_TRUE(model.UsesPooled(3));   // no unstable example < min_per_class
  EXPECT_TRUE(model.UsesPooled(99));  // never seen
  EXPECT_EQ(&model.ForPrototype(2), &model.pooled());
  EXPECT_NE(&model.ForPrototype(1), &model.pooled());
  EXPECT_EQ(model.pooled().klr().training_report().num_examples, 90);
  const auto infos = model.prototypes();
  ASSERT_EQ(infos.size(), 3u);
  EXPECT_EQ(infos[2].num_stable, 40);
  EXPECT_EQ(model.feature_dim(), 2);
}

TEST(PrototypeStabilityModel, SaveLoadRoundTripsExactly) {
  const TempDir dir;
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  const fs::path file = dir.path() / "model.json";
  model.Save(file);
  const auto back = PrototypeStabilityModel::Load(file);
  const auto probe = testing::CircleData(50, 9);
  for (int id : {1, 2, 3, 99}) {
    for (Eigen::Index i = 0; i < probe.X.rows(); ++i) {
      const Eigen::VectorXd x = testing::Row(probe.X, i);
      ASSERT_EQ(model.ForPrototype(id).ProbabilityStable(x),
                back.ForPrototype(id).ProbabilityStable(x));
    }
  }
  back.Save(dir.path() / "again.json");
  EXPECT_EQ(ReadWholeFile(file), ReadWholeFile(dir.path() / "again.json"));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));  // no temporaries left behind
}

TEST(PrototypeStabilityModel, SaveIntoMissingDirectoryNamesTheFile) {
  const TempDir dir;
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  GRASP_EXPECT_THROW_MESSAGE(model.Save(dir.path() / "no_such_dir" / "m.json"), InputError,
                             "m.json: cannot create temporary file");
}

TEST(PrototypeStabilityModel, SameSeedSameBytes) {
  const auto a = PrototypeStabilityModel::Train(Samples(), FastSettings()).ToJson().dump();
  EXPECT_EQ(a, PrototypeStabilityModel::Train(Samples(), FastSettings()).ToJson().dump());
}

TEST(PrototypeStabilityModel, LoadReportsBrokenFiles) {
  const TempDir dir;
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  const std::string text = model.ToJson().dump();
  const fs::path truncated = dir.path() / "truncated.json";
  WriteFileAtomically(truncated, text.substr(0, text.size() / 2));
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Load(truncated), InputError,
                             "truncated.json: not valid JSON");
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Load(dir.path() / "missing.json"), InputError,
                             "missing.json: cannot open");
  nlohmann::json j = model.ToJson();
  j["version"] = 7;
  WriteFileAtomically(dir.path() / "v7.json", j.dump());
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Load(dir.path() / "v7.json"), InputError,
                             "v7.json: field 'version': unsupported version 7");
  j = model.ToJson();
  j["prototypes"][0]["classifier"]["alpha"].erase(0);
  WriteFileAtomically(dir.path() / "alpha.json", j.dump());
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Load(dir.path() / "alpha.json"), InputError,
                             "alpha.json: prototypes[0]: classifier: field 'import_points'");
  j = model.ToJson();
  j["format"] = "something else";
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::FromJson(j, "f.json"), InputError,
                             "f.json: field 'format'");
}

TEST(PrototypeStabilityModel, WrongFeatureSizeIsAClearError) {
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  GRASP_EXPECT_THROW_MESSAGE(model.ForPrototype(1).ProbabilityStable(Eigen::VectorXd::Zero(174)),
                             std::invalid_argument, "feature vector has size 174, expected 2");
  auto samples = Samples();
  samples[3].x = Eigen::VectorXd::Zero(5);
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Train(samples, FastSettings()),
                             std::invalid_argument, "samples[3].x has size 5, expected 2");
}

// Readings of a 3 x 4 two-pad layout on 12 objects: a blob of random strength at a random place;
// stable iff the blob is strong. The pad summary sees the strength wherever the blob sits.
std::vector<StabilitySample> ReadingSamples(const TactileLayout& layout) {
  Rng rng(21);
  std::vector<StabilitySample> samples;
  for (int i = 0; i < 120; ++i) {
    TactileReading r = TactileReading::Zero(layout);
    const double strength = rng.Uniform();
    const int row = static_cast<int>(rng.UniformInt(3)), col = static_cast<int>(rng.UniformInt(4));
    for (int k = 0; k < 2; ++k) r.pads[static_cast<std::size_t>(k)](row, col) = strength;
    r.proprioception << rng.Uniform();
    samples.push_back({1, r.ToFeatureVector(), strength > 0.5, "object" + std::to_string(i % 12)});
  }
  return samples;
}

TEST(PrototypeStabilityModel, PadSummaryModelReadsRawReadingsAndRoundTrips) {
  TactileLayout layout;
  layout.rows = 3;
  layout.cols = 4;
  layout.num_proprioception = 1;
  PrototypeStabilitySettings s = FastSettings();
  s.klr.fit.width_rule = KernelWidthRule::kMedianDistance;
  s.features = TactileFeatureMap(TactileFeatureSet::kPadSummary, layout);
  const auto samples = ReadingSamples(layout);
  const auto model = PrototypeStabilityModel::Train(samples, s);
  EXPECT_EQ(model.feature_dim(), layout.feature_dim());
  EXPECT_EQ(model.pooled().klr().feature_dim(), 2 * TactileFeatureMap::kPerPad + 1);
  EXPECT_TRUE(model.pooled().klr().training_report().grouped_folds);
  EXPECT_EQ(model.settings_json()["features"], "pad_summary");
  // A strong and a weak blob.
  TactileReading strong = TactileReading::Zero(layout), weak = strong;
  strong.pads[0](1, 2) = strong.pads[1](1, 2) = 0.93;
  weak.pads[0](1, 2) = weak.pads[1](1, 2) = 0.07;
  EXPECT_GT(model.ForPrototype(1).ProbabilityStable(strong.ToFeatureVector()), 0.7);
  EXPECT_LT(model.ForPrototype(1).ProbabilityStable(weak.ToFeatureVector()), 0.3);
  const auto back = PrototypeStabilityModel::FromJson(model.ToJson(), "m.json");
  EXPECT_EQ(back.ToJson().dump(), model.ToJson().dump());
  for (const auto& sample : samples) {
    ASSERT_EQ(back.ForPrototype(1).ProbabilityStable(sample.x),
              model.ForPrototype(1).ProbabilityStable(sample.x));
  }
  GRASP_EXPECT_THROW_MESSAGE(model.ForPrototype(1).ProbabilityStable(Eigen::VectorXd::Zero(3)),
                             std::invalid_argument, "expected 25");
  auto wrong = Samples();  // 2 features, the map expects 25
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::Train(wrong, s), std::invalid_argument,
                             "the feature map expects 25");
}

TEST(PrototypeStabilityModel, VersionOneFilesLoadAsRawTaxels) {
  const auto model = PrototypeStabilityModel::Train(Samples(), FastSettings());
  nlohmann::json j = model.ToJson();
  j["version"] = 1;
  j.erase("features");
  const auto old = PrototypeStabilityModel::FromJson(j, "old.json");
  EXPECT_EQ(old.features().set(), TactileFeatureSet::kRawTaxels);
  const Eigen::Vector2d x(0.1, -0.2);
  EXPECT_EQ(old.ForPrototype(1).ProbabilityStable(x), model.ForPrototype(1).ProbabilityStable(x));
  j["version"] = 2;
  GRASP_EXPECT_THROW_MESSAGE(PrototypeStabilityModel::FromJson(j, "new.json"), InputError,
                             "new.json: field 'features': missing");
}

}  // namespace
}  // namespace grasp
