// summary.json's accounting (summary/build_summary.cc; docs/performance.md, "Accounting"): the
// trial stages' grasps, simulated seconds and CPU seconds, summed from their logs' timing.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>

#include "batch/trial_log.h"
#include "experiments/batch/batch_test_utilities.h"
#include "experiments/summary/summary_fixture.h"
#include "summary/build_summary.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace accounting {

using grasp::testing::ScratchDir;
using nlohmann::json;

// Appends one log line of `key` with `timing` to `log`.
void LogLine(const std::filesystem::path& log, const std::string& key, const json& timing) {
  std::ofstream(log, std::ios::app) << json({{"key", key}, {"timing", timing}}).dump() << "\n";
}

TEST(Accounting, SumsEachStagesLogAndDividesByTheJudgedGrasps) {
  ScratchDir dir;
  std::map<std::string, json> trials;
  for (const PairedTrialRecord& r : grasp::testing::HandMadeTrialRecords()) trials[r.key] = r;
  WriteCanonicalFile(dir.path() / "trials.jsonl", trials);
  const json one = {{"grasps", 3},
                    {"grasps_simulated", 2},
                    {"simulated_s", 20.0},
                    {"cpu_s", 1.0},
                    {"wall_s", 1.5}};
  for (const auto& [key, line] : trials) LogLine(dir.path() / "trials.log.jsonl", key, one);
  // A line logged twice (two runs resumed the same log) counts once.
  LogLine(dir.path() / "trials.log.jsonl", trials.begin()->first, one);
  // An exploration log of an older program: no grasp counts.
  LogLine(dir.path() / "exploration.log.jsonl", "proc_box_0000#000", {{"wall_s", 2.0}});

  SummaryOptions options;
  options.stable_threshold = 0.5;
  options.objects_dir = grasp::testing::SourceDir() / "assets" / "objects";
  const json a = BuildSummary(dir.path(), options)["accounting"];
  const double n = static_cast<double>(trials.size());
  const json& test = a["stages"]["trials"];
  EXPECT_EQ(test["trials"], trials.size());
  EXPECT_EQ(test["grasps"], 3 * static_cast<long>(trials.size()));
  EXPECT_EQ(test["grasps_simulated"], 2 * static_cast<long>(trials.size()));
  EXPECT_DOUBLE_EQ(test["simulated_s"].get<double>(), 20.0 * n);
  EXPECT_DOUBLE_EQ(test["cpu_s"].get<double>(), 1.0 * n);
  const json& exploration = a["stages"]["exploration"];
  EXPECT_EQ(exploration["trials"], 1);
  EXPECT_TRUE(exploration["grasps"].is_null());
  EXPECT_DOUBLE_EQ(exploration["wall_s"].get<double>(), 2.0);
  EXPECT_FALSE(a["stages"].contains("experience"));  // no log: not a stage of this folder
  // In all: a figure some stage lacks is unknown, and so are the rates that need it.
  EXPECT_EQ(a["all"]["trials"], trials.size() + 1);
  EXPECT_TRUE(a["all"]["grasps"].is_null());
  EXPECT_TRUE(a["all"]["cpu_s_per_grasp"].is_null());
  EXPECT_DOUBLE_EQ(a["all"]["wall_s"].get<double>(), 1.5 * n + 2.0);

  // With every stage's figures: CPU per judged grasp and simulated per CPU second.
  std::filesystem::remove(dir.path() / "exploration.log.jsonl");
  const json b = BuildSummary(dir.path(), options)["accounting"]["all"];
  EXPECT_DOUBLE_EQ(b["cpu_s_per_grasp"].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(b["real_time_factor"].get<double>(), 20.0);
}

}  // namespace accounting
}  // namespace grasp::cli
