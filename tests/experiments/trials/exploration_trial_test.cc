#include "trials/exploration_trial.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/trials/box_trials.h"
#include "records/exploration_record.h"

namespace grasp::cli {
namespace {

using grasp::testing::BoxTrials;
using grasp::testing::kExplorationGrasps;
using nlohmann::json;

TEST(ExplorationTrial, TheLineReadsBackThroughTheTypedReader) {
  const BoxTrials& box = BoxTrials::Get();
  const json& line = box.exploration_line();
  const ExplorationRecord r = ReadExplorationRecord(line, "exploration.jsonl");
  EXPECT_EQ(json(r).dump(), line.dump());
  EXPECT_EQ(r.header.key, BoxTrials::Key(0).key);
  EXPECT_EQ(r.header.object, grasp::testing::kBoxId);
  EXPECT_EQ(r.header.seed, StageSeed(box.setup(), "explore", BoxTrials::Key(0)));
  EXPECT_EQ(r.header.status, "ok");
  ASSERT_GT(r.num_candidates, 0u);
  EXPECT_EQ(r.grasps.size(),
            std::min(r.num_candidates, static_cast<std::size_t>(kExplorationGrasps)));
  for (const ExplorationGraspRecord& g : r.grasps) {
    EXPECT_GT(g.opening_m, 0.0);
    EXPECT_LE(g.opening_m, box.setup().planner_hand().max_opening_m);
    EXPECT_NE(g.outcome, sim::GraspStatus::kSimFault);
  }
}

TEST(ExplorationTrial, TheViewAndItsCandidatesDependOnTheKeyAlone) {
  // No grasp executed: the same key's view gives the same candidates as the fixture's trial.
  const BoxTrials& box = BoxTrials::Get();
  const json line = ExplorationTrial(box.setup(), BoxTrials::Key(0), 0);
  const ExplorationRecord r = ReadExplorationRecord(line, "exploration.jsonl");
  EXPECT_EQ(json(r).dump(), line.dump());
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_EQ(r.num_candidates,
            ReadExplorationRecord(box.exploration_line(), "fixture").num_candidates);
}

}  // namespace
}  // namespace grasp::cli
