// Bad input to the action set: out-of-range settings (ActionSetSettings::Validate, which ActionSet
// runs) and malformed actions in JSON (from_json(Action), as AdaptionStep records carry them).
// Each is an error whose message names the field.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/adaption/action_set.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using nlohmann::json;

Action ParseAction(const std::string& text) { return json::parse(text).get<Action>(); }

ActionSetSettings Steps(double approach_step_m, double lateral_step_m) {
  ActionSetSettings s;
  s.approach_step_m = approach_step_m;
  s.lateral_step_m = lateral_step_m;
  return s;
}

ActionSetSettings Custom(std::vector<Action> actions) {
  ActionSetSettings s;
  s.custom_actions = std::move(actions);
  return s;
}

TEST(ActionBadInput, WrongTypes) {
  for (const char* text : {"[]", "null", R"({"name": 3, "p_H": [0, 0, 0.01]})", R"({"name": "a"})",
                           R"({"name": "a", "p_H": [0, 0]})"}) {
    GRASP_EXPECT_THROW_MESSAGE(ParseAction(text), InputError, "action must be");
  }
  GRASP_EXPECT_THROW_MESSAGE(ParseAction(R"({"name": "a", "p_H": [0, "0", 1]})"), InputError,
                             "action 'a': p_H is not numeric");
}

TEST(ActionSetSettingsBadInput, OutOfRangeSteps) {
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Steps(-0.011, 0.008)}, std::invalid_argument,
                             "approach_step_m = -0.011");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Steps(0.011, 0.5)}, std::invalid_argument,
                             "lateral_step_m = 0.5");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Steps(0, 1e308)}, std::invalid_argument, "lateral_step_m");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Steps(0, 0)}, std::invalid_argument,
                             "the action set would be empty");
}

TEST(ActionSetSettingsBadInput, OutOfRangeCustomActions) {
  const Eigen::Vector3d forward(0, 0, 0.01);
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Custom({{"", forward}})}, std::invalid_argument,
                             "custom_actions[0]: empty name");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Custom({{"a", forward}, {"a", {0, 0.01, 0}}})},
                             std::invalid_argument, "custom_actions[1]: duplicate name 'a'");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Custom({{"still", {0, 0, 0}}})}, std::invalid_argument,
                             "custom_actions[0] 'still': |p_H|");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Custom({{"far", {0, 0, 0.2}}})}, std::invalid_argument,
                             "custom_actions[0] 'far': |p_H|");
  GRASP_EXPECT_THROW_MESSAGE(ActionSet{Custom({{"huge", {1e200, 1e200, 0}}})},
                             std::invalid_argument, "'huge': |p_H| = inf");
}

}  // namespace
}  // namespace grasp
