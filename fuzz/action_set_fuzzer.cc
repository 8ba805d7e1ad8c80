// libFuzzer harness: ActionSetSettings from JSON (the "actions" block of an experiment config)
// and the PredictorSettings JSON that sits beside it.
//
// Accepted settings must build an ActionSet without throwing (from_json already validated them),
// with at least one action and unique names, and must round-trip through to_json.

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "grasp/adaption/action_set.h"
#include "grasp/adaption/tactile_predictor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { j = nlohmann::json::parse(grasp::fuzz::AsText(data, size)); })) {
    return 0;
  }
  grasp::ActionSetSettings settings;
  if (grasp::fuzz::AcceptsOrRejectsCleanly([&] { settings = j.get<grasp::ActionSetSettings>(); })) {
    try {
      const grasp::ActionSet actions(settings);
      grasp::fuzz::Check(actions.size() > 0, "ActionSet: accepted settings give no action");
      std::set<std::string> names;
      for (const auto& a : actions.actions()) {
        grasp::fuzz::Check(names.insert(a.name).second, "ActionSet: duplicate name " + a.name);
      }
    } catch (const std::exception& e) {
      grasp::fuzz::Finding(std::string("ActionSet rejects settings from_json accepted: ") +
                           e.what());
    }
    const nlohmann::json out = settings;
    grasp::fuzz::Check(nlohmann::json(out.get<grasp::ActionSetSettings>()) == out,
                       "ActionSetSettings: round trip changed the settings");
  }
  grasp::PredictorSettings predictor;
  if (grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { predictor = j.get<grasp::PredictorSettings>(); })) {
    grasp::fuzz::Check(nlohmann::json(nlohmann::json(predictor).get<grasp::PredictorSettings>()) ==
                           nlohmann::json(predictor),
                       "PredictorSettings: round trip changed the settings");
  }
  return 0;
}
