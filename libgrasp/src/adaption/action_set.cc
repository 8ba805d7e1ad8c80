#include "grasp/adaption/action_set.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp {
namespace {

void CheckStep(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0 || value > ActionSetSettings::kMaxStepM) {
    throw std::invalid_argument("ActionSetSettings." + field + " = " + std::to_string(value) +
                                " m: must be finite and in [0, " +
                                std::to_string(ActionSetSettings::kMaxStepM) + "]");
  }
}

void CheckCustomAction(const Action& a, std::size_t index, std::set<std::string>& names) {
  const std::string where = "ActionSetSettings.custom_actions[" + std::to_string(index) + "]";
  if (a.name.empty()) throw std::invalid_argument(where + ": empty name");
  if (!names.insert(a.name).second) {
    throw std::invalid_argument(where + ": duplicate name '" + a.name + "'");
  }
  const double norm = a.p_H.norm();
  if (!std::isfinite(norm) || norm <= 0.0 || norm > ActionSetSettings::kMaxStepM) {
    throw std::invalid_argument(where + " '" + a.name + "': |p_H| = " + std::to_string(norm) +
                                " m must be finite and in (0, " +
                                std::to_string(ActionSetSettings::kMaxStepM) + "]");
  }
}

}  // namespace

void ActionSetSettings::Validate() const {
  CheckStep("approach_step_m", approach_step_m);
  CheckStep("lateral_step_m", lateral_step_m);
  std::set<std::string> names;
  for (std::size_t i = 0; i < custom_actions.size(); ++i) {
    CheckCustomAction(custom_actions[i], i, names);
  }
  if (custom_actions.empty() && approach_step_m == 0.0 && lateral_step_m == 0.0) {
    throw std::invalid_argument(
        "ActionSetSettings: approach_step_m and lateral_step_m are both 0 and custom_actions is "
        "empty: the action set would be empty");
  }
}

std::string ActionName(const std::string& axis, double step_m) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s%+gmm", axis.c_str(), step_m * 1000.0);
  return buffer;
}

ActionSet::ActionSet(const ActionSetSettings& settings) {
  settings.Validate();
  if (!settings.custom_actions.empty()) {
    actions_ = settings.custom_actions;
    return;
  }
  const auto add = [this](const std::string& axis, const Eigen::Vector3d& unit, double step) {
    if (step == 0.0) return;
    actions_.push_back({ActionName(axis, step), unit * step});
    actions_.push_back({ActionName(axis, -step), -unit * step});
  };
  add("approach", Eigen::Vector3d::UnitZ(), settings.approach_step_m);
  add("lateral", Eigen::Vector3d::UnitY(), settings.lateral_step_m);
}

int ActionSet::IndexOf(const std::string& name) const {
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (actions_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int ActionSet::Find(const std::string& name, const std::string& what) const {
  const int i = IndexOf(name);
  if (i < 0) {
    throw InputError(what + ": unknown action '" + name + "' (the action set: " + Names() + ")");
  }
  return i;
}

std::string ActionSet::Names() const {
  std::string out;
  for (const Action& a : actions_) out += (out.empty() ? "" : ", ") + a.name;
  return out;
}

void to_json(nlohmann::json& j, const Action& a) {
  j = {{"name", a.name}, {"p_H", {a.p_H.x(), a.p_H.y(), a.p_H.z()}}};
}

void from_json(const nlohmann::json& j, Action& a) {
  if (!j.is_object() || !j.contains("name") || !j.contains("p_H") || !j["name"].is_string() ||
      !j["p_H"].is_array() || j["p_H"].size() != 3) {
    throw InputError("action must be {\"name\": \"...\", \"p_H\": [x, y, z]}, got " + j.dump());
  }
  a.name = j["name"].get<std::string>();
  for (int i = 0; i < 3; ++i) {
    if (!j["p_H"][i].is_number()) throw InputError("action '" + a.name + "': p_H is not numeric");
    a.p_H[i] = j["p_H"][i].get<double>();
  }
}

void to_json(nlohmann::json& j, const ActionSetSettings& s) {
  j = {{"approach_step_m", s.approach_step_m},
       {"lateral_step_m", s.lateral_step_m},
       {"custom_actions", s.custom_actions}};
}

}  // namespace grasp
