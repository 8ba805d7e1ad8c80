// The snapshot stage's replays must be the counted trials byte for byte: a replay that differs
// fails the run (pipeline/stages.h, SnapshotStage and CheckReplaysMatch).
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/summary/summary_fixture.h"
#include "experiments/trials/box_trials.h"
#include "grasp/common/atomic_file.h"
#include "pipeline/stages.h"
#include "records/run_settings.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::BoxTrials;
using grasp::testing::HandMadeTrialLines;
using grasp::testing::HandMadeTrialRecords;
using grasp::testing::ScopedTempDir;
using nlohmann::json;

// How many bytes of `a` and `b` differ (their sizes must be equal).
std::size_t DifferingBytes(const std::string& a, const std::string& b) {
  EXPECT_EQ(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i] ? 1 : 0;
  return n;
}

TEST(CheckReplaysMatch, IdenticalReplaysPass) {
  const std::vector<json> counted = HandMadeTrialLines();
  EXPECT_NO_THROW(CheckReplaysMatch(counted, counted, "snapshots"));
  // A replay of some of the trials (--snapshots N) compares those only.
  const std::vector<json> first_two(counted.begin(), counted.begin() + 2);
  EXPECT_NO_THROW(CheckReplaysMatch(first_two, counted, "snapshots"));
}

TEST(CheckReplaysMatch, OneByteOfAReplayedBranchFailsNamingTheKey) {
  const std::vector<json> counted = HandMadeTrialLines();
  std::vector<PairedTrialRecord> records = HandMadeTrialRecords();
  ASSERT_EQ(records[2].key, "B#000");
  ASSERT_EQ(records[2].with.final_p, 0.55);
  records[2].with.final_p = 0.56;  // the branch "with" of the replay ends one digit higher
  std::vector<json> replayed;
  for (const PairedTrialRecord& r : records) replayed.emplace_back(r);
  ASSERT_EQ(DifferingBytes(replayed[2].dump(), counted[2].dump()), 1u);
  GRASP_EXPECT_THROW_MESSAGE(CheckReplaysMatch(replayed, counted, "snapshots.jsonl"),
                             std::runtime_error,
                             "snapshots.jsonl: 1 of 8 replayed trials differ from their counted "
                             "lines: B#000 (");
}

TEST(CheckReplaysMatch, AReplayOfAnUncountedTrialFails) {
  std::vector<json> counted = HandMadeTrialLines();
  counted.erase(counted.begin());  // A#000 is not in trials.jsonl
  GRASP_EXPECT_THROW_MESSAGE(CheckReplaysMatch(HandMadeTrialLines(), counted, "snapshots.jsonl"),
                             std::runtime_error, ": A#000 (not counted) (");
}

// A pipeline of the box alone (box_trials.h): one test trial, the fixture's models with a
// constant classifier (p = 0.1, so branch "with" replays the grasp), stand-ins whatever
// GRASP_YCB_DIR says, quiet and on one thread.
struct BoxPipeline {
  explicit BoxPipeline(const std::filesystem::path& out)
      : ctx(Config(), sim::SceneAssets::LoadDefaults(grasp::testing::SourceDir() / "assets")) {
    const BoxTrials& box = BoxTrials::Get();
    ctx.library = std::make_unique<sim::ObjectLibrary>(
        std::nullopt, grasp::testing::SourceDir() / "assets" / "objects");
    ctx.actions = box.actions();
    ctx.out_dir = out;
    ctx.batch.jobs = 1;
    ctx.batch.progress = ProgressStyle::kNone;
    ctx.test_objects = {grasp::testing::kBoxId};
    models.dictionary = box.dictionary();
    models.stability =
        grasp::testing::ConstantStabilityModel(ctx.assets.tactile_layout(), /*stable=*/false);
    models.predictor = box.shift();
    models.naive = box.naive();
  }

  static ReproduceConfig Config() {
    ReproduceConfig config;
    config.base_seed = BoxTrials::kBaseSeed;
    config.test_seeds = 1;
    config.methods.clear();
    config.adaption = grasp::testing::TestAdaptionSettings();
    config.method_predictor = "shift";  // the fixture trains no residual predictor
    return config;
  }

  PipelineContext ctx;
  MethodModels models;
};

TEST(SnapshotStage, AReplayedBranchThatDiffersByOneByteFailsTheRun) {
  const ScopedTempDir out;
  const BoxPipeline pipeline(out.path());
  ASSERT_EQ(TestStage(pipeline.ctx, pipeline.models).size(), 1u);
  const std::string trials = ReadWholeFile(out.path() / "trials.jsonl");
  // The replay with snapshots is the counted trial: the stage passes and draws the sheet.
  SnapshotStage(pipeline.ctx, pipeline.models, 1);
  EXPECT_TRUE(
      std::filesystem::exists(SnapshotDir(out.path(), BoxTrials::Key(0).key) / "sheet.png"));
  // One byte of the replayed branch "with" changed in the snapshot log: a rerun resumes from
  // the log (nothing is replayed again) and finds its line differing from trials.jsonl.
  const std::filesystem::path log = out.path() / "snapshots.log.jsonl";
  std::string text = ReadWholeFile(log);
  const std::string with = "\"with\":{\"final_p\":0.1,";  // the constant p, keys sorted
  const std::size_t at = text.find(with);
  ASSERT_NE(at, std::string::npos) << text;
  text[at + with.size() - 2] = '2';  // 0.1 -> 0.2
  grasp::testing::WriteTextFile(log, text);
  GRASP_EXPECT_THROW_MESSAGE(
      SnapshotStage(pipeline.ctx, pipeline.models, 1), std::runtime_error,
      "1 of 1 replayed trials differ from their counted lines: " + BoxTrials::Key(0).key);
  EXPECT_EQ(ReadWholeFile(out.path() / "trials.jsonl"), trials);  // the counted trials stay as run
}

}  // namespace
}  // namespace grasp::cli
