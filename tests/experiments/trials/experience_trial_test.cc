#include "trials/experience_trial.h"

#include <gtest/gtest.h>

#include <vector>

#include "experiments/trials/box_trials.h"
#include "records/experience_record.h"

namespace grasp::cli {
namespace {

using grasp::testing::BoxTrials;
using nlohmann::json;

// A pad pose X_HP of a reading is read back as a rotation matrix (PoseFromJson) and written
// again from it (PoseToJson): the quaternion's numbers may move by an ulp or two on the way.
constexpr double kPadPoseRoundTrip = 1e-15;

// `line` without its readings' pad poses, and those poses' numbers in order.
json WithoutPadPoses(json line, std::vector<double>* numbers) {
  for (const char* x : {"x0", "x1"}) {
    if (!line.contains(x)) continue;
    for (const json& pose : line[x]["X_HP"]) {
      for (const char* part : {"p", "q"}) {
        for (const json& v : pose[part]) numbers->push_back(v.get<double>());
      }
    }
    line[x].erase("X_HP");
  }
  return line;
}

// The round trip to_json(ReadExperienceRecord(line)) == line: byte for byte but for the pad
// poses, which agree to kPadPoseRoundTrip.
void ExpectRoundTrip(const json& line) {
  const json again = ReadExperienceRecord(line, "experience.jsonl");
  std::vector<double> written;
  std::vector<double> reread;
  EXPECT_EQ(WithoutPadPoses(again, &reread).dump(), WithoutPadPoses(line, &written).dump());
  ASSERT_EQ(reread.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_NEAR(reread[k], written[k], kPadPoseRoundTrip) << "pad pose number " << k;
  }
}

TEST(ExperienceTrial, TheLinesReadBackThroughTheTypedReader) {
  const BoxTrials& box = BoxTrials::Get();
  ASSERT_EQ(box.experience_lines().size(),
            static_cast<std::size_t>(grasp::testing::kExperienceTrials));
  for (std::size_t i = 0; i < box.experience_lines().size(); ++i) {
    const json& line = box.experience_lines()[i];
    const ExperienceRecord r = ReadExperienceRecord(line, "experience.jsonl");
    ExpectRoundTrip(line);
    const TrialKey key = BoxTrials::Key(static_cast<int>(i));
    EXPECT_EQ(r.header.key, key.key);
    EXPECT_EQ(r.header.seed, StageSeed(box.setup(), "experience", key));
    ASSERT_EQ(r.header.status, "ok");
    EXPECT_EQ(r.plan_status.status, GraspPlanStatus::kOk);
    ASSERT_TRUE(r.plan.has_value());
    EXPECT_EQ(r.plan->prototype, 0);  // the dictionary has one prototype
    ASSERT_TRUE(r.initial.has_value());
    EXPECT_EQ(r.initial->x.ToFeatureVector().size(), box.assets().tactile_layout().feature_dim());
    // The fixture trained its predictors on these lines' transitions: each executed an action.
    ASSERT_TRUE(r.action.has_value());
    EXPECT_GE(box.actions().IndexOf(*r.action), 0) << *r.action;
    ASSERT_TRUE(r.after.has_value());
    EXPECT_EQ(r.after->x.ToFeatureVector().size(), box.assets().tactile_layout().feature_dim());
  }
}

TEST(ExperienceTrial, NoPlanWritesTheStatusAlone) {
  // A planner that accepts no fit: every score (a fraction minus penalties) is below 2.
  GraspPlannerSettings refusing = PlannerSettings();
  refusing.min_score = 2.0;
  const GraspPlanner planner(BoxTrials::Get().dictionary(), refusing);
  const json line = ExperienceTrial(BoxTrials::Get().setup(), planner, BoxTrials::Key(0));
  const ExperienceRecord r = ReadExperienceRecord(line, "experience.jsonl");
  EXPECT_EQ(json(r).dump(), line.dump());
  EXPECT_EQ(r.header.status, "no_grasp_planned");
  EXPECT_EQ(r.plan_status.status, GraspPlanStatus::kNoCandidate);
  EXPECT_FALSE(r.plan.has_value());
  EXPECT_FALSE(r.initial.has_value());
  EXPECT_FALSE(r.action.has_value());
  EXPECT_FALSE(r.after.has_value());
}

}  // namespace
}  // namespace grasp::cli
