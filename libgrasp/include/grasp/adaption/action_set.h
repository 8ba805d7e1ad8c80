#pragma once
/// @file
/// The discrete set A of corrective actions of the paper's section III-C: whole-hand translations
/// in the hand frame H (tactile_reading.h: z_H approach axis, x_H closing axis, y_H perpendicular
/// to both the approach axis and the pad normals).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace grasp {

/// One corrective action alpha: translate the whole hand by `p_H` (metres, hand frame at the
/// current grasp). Executing it means: open to the preshape, translate, close again.
struct Action {
  std::string name;                               ///< unique label, e.g. "approach+11mm"
  Eigen::Vector3d p_H = Eigen::Vector3d::Zero();  ///< translation of the hand [m], frame H
};

/// Settings of the action set. By default the paper's four actions: +/-11 mm along z_H and
/// +/-8 mm along y_H. A step of 0 leaves that axis out. `custom_actions`, when not empty,
/// replaces the generated actions altogether (a user's own action set).
struct ActionSetSettings {
  double approach_step_m = 0.011;      ///< |translation| along the approach axis z_H [m]; 0 = none
  double lateral_step_m = 0.008;       ///< |translation| along y_H [m]; 0 = none
  std::vector<Action> custom_actions;  ///< if non-empty, the action set is exactly these

  /// Largest accepted translation [m]: a correction longer than a pad (14 x 3.4 mm) would
  /// lose the contact it is meant to improve.
  static constexpr double kMaxStepM = 0.05;

  /// Throws std::invalid_argument naming the field and value when a step is negative, not
  /// finite or above kMaxStepM, when no action would result, or when a custom action has an
  /// empty or duplicate name, a zero or too long translation.
  void Validate() const;
};

/// JSON: {"approach_step_m": 0.011, "lateral_step_m": 0.008,
///        "custom_actions": [{"name": "...", "p_H": [x, y, z]}]}.
void to_json(nlohmann::json& j, const ActionSetSettings& settings);
void to_json(nlohmann::json& j, const Action& action);
void from_json(const nlohmann::json& j, Action& action);

/// The immutable action set A.
class ActionSet {
 public:
  /// Builds the set; throws std::invalid_argument if `settings.Validate()` fails.
  explicit ActionSet(const ActionSetSettings& settings = {});

  /// Generated order: approach+, approach-, lateral+, lateral- (axes with step 0 left out).
  const std::vector<Action>& actions() const { return actions_; }
  int size() const { return static_cast<int>(actions_.size()); }
  const Action& operator[](int i) const { return actions_.at(static_cast<std::size_t>(i)); }
  /// Index of the action called `name`, or -1.
  int IndexOf(const std::string& name) const;
  /// Index of the action called `name`; throws InputError "<what>: unknown action 'x' (the action
  /// set: approach+11mm, ...)" when there is none.
  int Find(const std::string& name, const std::string& what) const;
  /// The actions' names in order, comma separated ("approach+11mm, approach-11mm, ...").
  std::string Names() const;

 private:
  std::vector<Action> actions_;
};

/// "approach+11mm" style label of a signed step [m] along an axis called `axis`.
std::string ActionName(const std::string& axis, double step_m);

}  // namespace grasp
