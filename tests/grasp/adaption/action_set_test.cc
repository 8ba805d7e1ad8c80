#include "grasp/adaption/action_set.h"

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

TEST(ActionSet, DefaultIsThePapersFourTranslations) {
  const ActionSet set;
  ASSERT_EQ(set.size(), 4);
  EXPECT_EQ(set[0].name, "approach+11mm");
  EXPECT_EQ(set[1].name, "approach-11mm");
  EXPECT_EQ(set[2].name, "lateral+8mm");
  EXPECT_EQ(set[3].name, "lateral-8mm");
  EXPECT_EQ(set[0].p_H, Eigen::Vector3d(0, 0, 0.011));
  EXPECT_EQ(set[1].p_H, Eigen::Vector3d(0, 0, -0.011));
  EXPECT_EQ(set[2].p_H, Eigen::Vector3d(0, 0.008, 0));
  EXPECT_EQ(set[3].p_H, Eigen::Vector3d(0, -0.008, 0));
  EXPECT_EQ(set.IndexOf("lateral-8mm"), 3);
  EXPECT_EQ(set.IndexOf("sideways"), -1);
  EXPECT_EQ(set.Find("lateral-8mm", "here"), 3);
  EXPECT_EQ(set.Names(), "approach+11mm, approach-11mm, lateral+8mm, lateral-8mm");
  GRASP_EXPECT_THROW_MESSAGE(
      set.Find("sideways", "grasp trial: --action"), InputError,
      "grasp trial: --action: unknown action 'sideways' (the action set: approach+11mm, "
      "approach-11mm, lateral+8mm, lateral-8mm)");
}

TEST(ActionSet, CustomStepsAndActions) {
  ActionSetSettings steps;
  steps.approach_step_m = 0.0105;
  steps.lateral_step_m = 0;
  const ActionSet two(steps);
  ASSERT_EQ(two.size(), 2);
  EXPECT_EQ(two[0].name, "approach+10.5mm");
  ActionSetSettings custom;
  custom.custom_actions = {{"squeeze", Eigen::Vector3d(0.002, 0, 0)}};
  const ActionSet one(custom);
  ASSERT_EQ(one.size(), 1);
  EXPECT_EQ(one[0].p_H, Eigen::Vector3d(0.002, 0, 0));
  EXPECT_EQ(
      nlohmann::json(custom).dump(),
      R"({"approach_step_m":0.011,"custom_actions":[{"name":"squeeze","p_H":[0.002,0.0,0.0]}],)"
      R"("lateral_step_m":0.008})");
}

TEST(ActionSet, BadValuesAreRejected) {
  ActionSetSettings s;
  s.approach_step_m = -0.011;
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{s}, std::invalid_argument, "approach_step_m = -0.011");
  s = {};
  s.lateral_step_m = 0.2;
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{s}, std::invalid_argument, "lateral_step_m = 0.2");
  s = {};
  s.approach_step_m = s.lateral_step_m = 0.0;
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{s}, std::invalid_argument, "would be empty");
  s = {};
  s.custom_actions = {{"a", Eigen::Vector3d(0, 0, 0.01)}, {"a", Eigen::Vector3d(0, 0.01, 0)}};
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{s}, std::invalid_argument, "duplicate name 'a'");
  s.custom_actions = {{"still", Eigen::Vector3d::Zero()}};
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{s}, std::invalid_argument, "'still': |p_H| = 0");
}

}  // namespace
}  // namespace grasp
