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
}

TEST(ActionSet, FromJsonWithCustomStepsAndActions) {
  const auto steps = nlohmann::json::parse(R"({"approach_step_m": 0.0105, "lateral_step_m": 0})")
                         .get<ActionSetSettings>();
  const ActionSet two(steps);
  ASSERT_EQ(two.size(), 2);
  EXPECT_EQ(two[0].name, "approach+10.5mm");
  const auto custom =
      nlohmann::json::parse(R"({"custom_actions": [{"name": "squeeze", "p_H": [0.002, 0, 0]}]})")
          .get<ActionSetSettings>();
  const ActionSet one(custom);
  ASSERT_EQ(one.size(), 1);
  EXPECT_EQ(one[0].p_H, Eigen::Vector3d(0.002, 0, 0));
  const auto back = nlohmann::json(custom).get<ActionSetSettings>();
  EXPECT_EQ(back.custom_actions[0].name, "squeeze");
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
  GRASP_EXPECT_THROW_MESSAGE(
      nlohmann::json::parse(R"({"approach_step": 0.01})").get<ActionSetSettings>(), InputError,
      "unknown key 'approach_step'");
  GRASP_EXPECT_THROW_MESSAGE(
      nlohmann::json::parse(R"({"lateral_step_m": "8mm"})").get<ActionSetSettings>(), InputError,
      "lateral_step_m must be a number");
  GRASP_EXPECT_THROW_MESSAGE(
      nlohmann::json::parse(R"({"custom_actions": [{"name": "x", "p_H": [1, 2]}]})")
          .get<ActionSetSettings>(),
      InputError, "action must be");
}

}  // namespace
}  // namespace grasp
