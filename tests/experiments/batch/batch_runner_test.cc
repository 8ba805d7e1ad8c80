#include "batch/batch_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "batch/trial_log.h"
#include "experiments/batch/batch_test_utilities.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::FakeTrial;
using grasp::testing::ReadBytes;
using grasp::testing::ScratchDir;

std::vector<TrialKey> TestKeys() {
  return MakeTrialKeys({"002_master_chef_can", "035_power_drill", "077_rubiks_cube", "011_banana"},
                       5);
}

BatchOptions Options(const std::filesystem::path& dir, const std::string& name, int jobs) {
  BatchOptions options;
  options.jobs = jobs;
  options.log_path = dir / (name + ".log.jsonl");
  options.canonical_path = dir / (name + ".jsonl");
  options.progress = ProgressStyle::kNone;
  // fsync guards against power loss, not process death (the kill test below turns it back on);
  // without it the tests take milliseconds instead of a second.
  options.sync_each_line = false;
  return options;
}

TEST(BatchRunner, MakesSortedZeroPaddedKeys) {
  const auto keys = MakeTrialKeys({"b", "a"}, 2);
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_EQ(keys[0].key, "a#000");
  EXPECT_EQ(keys[3].key, "b#001");
  EXPECT_EQ(keys[3].object, "b");
  EXPECT_EQ(keys[3].seed_index, 1);
  GRASP_EXPECT_THROW_MESSAGE(MakeTrialKeys({"a", "a"}, 1), InputError,
                             "duplicate trial key 'a#000'");
}

TEST(BatchRunner, JobsOneAndTwoGiveIdenticalCanonicalFiles) {
  ScratchDir dir;
  const auto one = Options(dir.path(), "one", 1);
  const auto two = Options(dir.path(), "two", 2);
  const BatchReport report = RunBatch(TestKeys(), FakeTrial, one);
  RunBatch(TestKeys(), FakeTrial, two);
  EXPECT_EQ(report.selected, 20);
  EXPECT_EQ(report.ran, 20);
  const std::string bytes = ReadBytes(one.canonical_path);
  EXPECT_EQ(bytes, ReadBytes(two.canonical_path));
  EXPECT_EQ(std::count(bytes.begin(), bytes.end(), '\n'), 20);
  EXPECT_EQ(bytes.find("timing"), std::string::npos);                    // Timings are dropped...
  EXPECT_NE(ReadBytes(one.log_path).find("wall_s"), std::string::npos);  // ...but logged.
  EXPECT_EQ(bytes.substr(0, 18),
            "{\"initial\":{\"p\":0.");  // Sorted fields; first key sorts first.
  EXPECT_NE(bytes.find("\"key\":\"002_master_chef_can#000\""), std::string::npos);
}

TEST(BatchRunner, RerunSkipsEverythingDone) {
  ScratchDir dir;
  const auto options = Options(dir.path(), "run", 2);
  RunBatch(TestKeys(), FakeTrial, options);
  const std::string first = ReadBytes(options.canonical_path);
  std::atomic<int> calls{0};
  const BatchReport again = RunBatch(
      TestKeys(),
      [&](const TrialKey& key) {
        ++calls;
        return FakeTrial(key);
      },
      options);
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(again.already_done, 20);
  EXPECT_EQ(ReadBytes(options.canonical_path), first);
}

TEST(BatchRunner, ResumeAfterACutLineEqualsAnUninterruptedRun) {
  ScratchDir dir;
  const auto reference = Options(dir.path(), "reference", 1);
  RunBatch(TestKeys(), FakeTrial, reference);
  // Simulate a kill during a write: keep 7 full lines and half of the 8th.
  const std::string log = ReadBytes(reference.log_path);
  std::size_t cut = 0;
  for (int i = 0; i < 7; ++i) cut = log.find('\n', cut) + 1;
  const std::size_t half = cut + (log.find('\n', cut) - cut) / 2;
  const auto resumed = Options(dir.path(), "resumed", 2);
  std::ofstream(resumed.log_path, std::ios::binary) << log.substr(0, half);
  std::atomic<int> calls{0};
  const BatchReport report = RunBatch(
      TestKeys(),
      [&](const TrialKey& key) {
        ++calls;
        return FakeTrial(key);
      },
      resumed);
  EXPECT_EQ(report.already_done, 7);
  EXPECT_EQ(calls.load(), 13);  // Nothing finished is repeated, the cut trial reruns.
  EXPECT_EQ(ReadBytes(resumed.canonical_path), ReadBytes(reference.canonical_path));
  const TrialLogContents contents = ReadTrialLog(resumed.log_path);  // The cut is gone.
  EXPECT_FALSE(contents.dropped_partial_line);
  EXPECT_EQ(contents.trials.size(), 20u);
}

TEST(BatchRunner, ResumeAfterAKilledProcessEqualsAnUninterruptedRun) {
  ScratchDir dir;
  const auto reference = Options(dir.path(), "reference", 1);
  RunBatch(TestKeys(), FakeTrial, reference);
  auto killed = Options(dir.path(), "killed", 2);
  killed.sync_each_line = true;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child dies abruptly (no unwinding, no flushing) in the middle of its 9th trial while
    // the other worker may be writing. Any later start exits too: `_Exit` is not instant (slow
    // under ASan), and the other worker must not finish a 10th trial meanwhile.
    std::atomic<int> started{0};
    RunBatch(
        TestKeys(),
        [&](const TrialKey& key) {
          if (++started >= 9) std::_Exit(9);
          return FakeTrial(key);
        },
        killed);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 9);
  EXPECT_FALSE(std::filesystem::exists(killed.canonical_path));
  const std::size_t finished = ReadTrialLog(killed.log_path).trials.size();
  EXPECT_GE(finished, 7u);  // 8 trials started before the kill; one may have been in flight.
  EXPECT_LE(finished, 8u);
  std::atomic<int> calls{0};
  RunBatch(
      TestKeys(),
      [&](const TrialKey& key) {
        ++calls;
        return FakeTrial(key);
      },
      killed);
  EXPECT_EQ(static_cast<std::size_t>(calls.load()), 20u - finished);
  EXPECT_EQ(ReadBytes(killed.canonical_path), ReadBytes(reference.canonical_path));
}

TEST(BatchRunner, AThrowingTrialStopsTheBatchAndKeepsFinishedTrials) {
  ScratchDir dir;
  const auto options = Options(dir.path(), "run", 1);
  auto failing = [](const TrialKey& key) -> nlohmann::json {
    if (key.key == "035_power_drill#002") throw std::runtime_error("solver blew up");
    return FakeTrial(key);
  };
  EXPECT_THROW(RunBatch(TestKeys(), failing, options), std::runtime_error);
  // With one job the trials run in key order: the 5 + 5 + 2 keys before the failing one
  // (002_*, 011_*, then 035_*#000 and #001) are kept.
  EXPECT_EQ(ReadTrialLog(options.log_path).trials.size(), 12u);
  EXPECT_FALSE(std::filesystem::exists(options.canonical_path));
}

TEST(BatchRunner, ShardsPartitionTheKeysAndMergeEqualsOneRun) {
  ScratchDir dir;
  const auto whole = Options(dir.path(), "whole", 2);
  RunBatch(TestKeys(), FakeTrial, whole);
  std::vector<std::filesystem::path> shard_files;
  int total = 0;
  for (int i = 0; i < 3; ++i) {
    auto options = Options(dir.path(), "shard" + std::to_string(i), 1);
    options.shard = {i, 3};
    const BatchReport report = RunBatch(TestKeys(), FakeTrial, options);
    EXPECT_GT(report.selected, 0) << "shard " << i << " is empty: the hash rule is unbalanced";
    total += report.selected;
    shard_files.push_back(options.log_path);  // Logs (with timings) merge as well as canonicals.
  }
  EXPECT_EQ(total, 20);
  const std::filesystem::path merged = dir.path() / "merged.jsonl";
  WriteCanonicalFile(merged, MergeTrialFiles(shard_files));
  EXPECT_EQ(ReadBytes(merged), ReadBytes(whole.canonical_path));
}

TEST(BatchRunner, MergeRejectsDisagreeingDuplicates) {
  ScratchDir dir;
  const auto a = dir.path() / "a.jsonl";
  const auto b = dir.path() / "b.jsonl";
  std::ofstream(a) << "{\"key\":\"x#000\",\"p\":0.5,\"timing\":{\"wall_s\":1}}\n";
  std::ofstream(b) << "{\"key\":\"x#000\",\"p\":0.5,\"timing\":{\"wall_s\":2}}\n";
  EXPECT_EQ(MergeTrialFiles({a, b}).size(), 1u);  // Same result, different timing: fine.
  std::ofstream(b) << "{\"key\":\"x#000\",\"p\":0.6}\n";
  GRASP_EXPECT_THROW_MESSAGE(MergeTrialFiles({a, b}), InputError, "trial \"x#000\" disagrees");
  std::ofstream(b) << "{\"key\":\"y#000\",\"p\":0.6}\n{\"key\":\"y#001\"";
  GRASP_EXPECT_THROW_MESSAGE(MergeTrialFiles({a, b}), InputError, "partial line");
}

TEST(BatchRunner, ParsesShards) {
  EXPECT_EQ(ParseShard("3/8").index, 3);
  EXPECT_EQ(ParseShard("3/8").count, 8);
  for (const char* bad : {"8/8", "1", "/2", "a/2", "-1/2", "1/0", "1/2/3", ""}) {
    GRASP_EXPECT_THROW_MESSAGE(ParseShard(bad), InputError, "--shard");
  }
}

TEST(BatchRunner, RejectsAMalformedLogNamingTheLine) {
  ScratchDir dir;
  const auto options = Options(dir.path(), "bad", 1);
  std::ofstream(options.log_path) << "{\"key\":\"a#000\"}\nnot json\n";
  GRASP_EXPECT_THROW_MESSAGE(RunBatch(TestKeys(), FakeTrial, options), InputError,
                             "bad.log.jsonl:2: not valid JSON");
  std::ofstream(options.log_path) << "{\"nokey\":1}\n";
  GRASP_EXPECT_THROW_MESSAGE(RunBatch(TestKeys(), FakeTrial, options), InputError,
                             "bad.log.jsonl:1: missing or empty string field \"key\"");
}

TEST(BatchRunner, RejectsALogOfAnotherConfig) {
  ScratchDir dir;
  auto options = Options(dir.path(), "run", 1);
  options.config_hash = "aaaa";
  RunBatch(TestKeys(), FakeTrial, options);
  options.config_hash = "bbbb";
  GRASP_EXPECT_THROW_MESSAGE(RunBatch(TestKeys(), FakeTrial, options), InputError,
                             "was run with config \"aaaa\"");
}

TEST(BatchRunner, RejectsBadTrialResults) {
  ScratchDir dir;
  const auto options = Options(dir.path(), "run", 1);
  GRASP_EXPECT_THROW_MESSAGE(
      RunBatch(
          TestKeys(), [](const TrialKey&) { return nlohmann::json(3); }, options),
      InputError, "did not return a JSON object");
  GRASP_EXPECT_THROW_MESSAGE(RunBatch(
                                 TestKeys(),
                                 [](const TrialKey&) {
                                   return nlohmann::json{{"key", "other"}};
                                 },
                                 options),
                             InputError, "returned a line with key \"other\"");
}

}  // namespace
}  // namespace grasp::cli
