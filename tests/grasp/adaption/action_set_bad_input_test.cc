// Bad input to the action set settings JSON (ActionSetSettings from_json, the "actions" block of
// a config): empty, wrong-type and out-of-range values, unknown keys. Each is an InputError whose
// message names the field.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/adaption/action_set.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using nlohmann::json;

ActionSetSettings Parse(const std::string& text) {
  return json::parse(text).get<ActionSetSettings>();
}

TEST(ActionSetSettingsBadInput, EmptyObjectGivesThePaperDefaults) {
  const ActionSet actions(Parse("{}"));
  EXPECT_EQ(actions.size(), 4);
}

TEST(ActionSetSettingsBadInput, NotAnObject) {
  for (const char* text : {"[]", "null", "0.011", "\"approach\""}) {
    GRASP_EXPECT_THROW_MESSAGE(Parse(text), InputError, "must be a JSON object");
  }
}

TEST(ActionSetSettingsBadInput, TruncatedTextIsAJsonError) {
  const std::string text = json(ActionSetSettings{}).dump();
  EXPECT_THROW(Parse(text.substr(0, text.size() / 2)), json::parse_error);
}

TEST(ActionSetSettingsBadInput, WrongTypes) {
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"approach_step_m": "11mm"})"), InputError,
                             "approach_step_m must be a number");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"lateral_step_m": true})"), InputError,
                             "lateral_step_m must be a number");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": {"name": "a"}})"), InputError,
                             "custom_actions must be an array");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": 3, "p_H": [0, 0, 0.01]}]})"),
                             InputError, "action must be");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "a", "p_H": [0, 0]}]})"),
                             InputError, "p_H");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "a", "p_H": [0, "0", 1]}]})"),
                             InputError, "action 'a': p_H is not numeric");
}

TEST(ActionSetSettingsBadInput, UnknownKey) {
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"approach_step": 0.011})"), InputError,
                             "unknown key 'approach_step'");
}

TEST(ActionSetSettingsBadInput, OutOfRangeSteps) {
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"approach_step_m": -0.011})"), InputError,
                             "approach_step_m = -0.011");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"lateral_step_m": 0.5})"), InputError,
                             "lateral_step_m = 0.5");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"lateral_step_m": 1e308, "approach_step_m": 0})"),
                             InputError, "lateral_step_m");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"approach_step_m": 0, "lateral_step_m": 0})"), InputError,
                             "the action set would be empty");
}

TEST(ActionSetSettingsBadInput, OutOfRangeCustomActions) {
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "", "p_H": [0, 0, 0.01]}]})"),
                             InputError, "custom_actions[0]: empty name");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "a", "p_H": [0, 0, 0.01]},
                                   {"name": "a", "p_H": [0, 0.01, 0]}]})"),
                             InputError, "custom_actions[1]: duplicate name 'a'");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "still", "p_H": [0, 0, 0]}]})"),
                             InputError, "custom_actions[0] 'still': |p_H|");
  GRASP_EXPECT_THROW_MESSAGE(Parse(R"({"custom_actions": [{"name": "far", "p_H": [0, 0, 0.2]}]})"),
                             InputError, "custom_actions[0] 'far': |p_H|");
  GRASP_EXPECT_THROW_MESSAGE(
      Parse(R"({"custom_actions": [{"name": "huge", "p_H": [1e200, 1e200, 0]}]})"), InputError,
      "'huge': |p_H| = inf");
}

}  // namespace
}  // namespace grasp
