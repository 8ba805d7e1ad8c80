#pragma once
/// @file
/// A hand-made set of trial lines (docs/batch.md schema) whose summary is worked out by hand in
/// summary_test.cc, also used to drive the report script.

#include <nlohmann/json.hpp>
#include <vector>

namespace grasp::testing {

/// Eight lines: six counted (two predicted stable, four adapted), one with status "error", one
/// with a simulation fault; baselines "random" (on the adapted ones) and "oracle" (on one).
inline std::vector<nlohmann::json> HandMadeTrialLines() {
  using nlohmann::json;
  auto step = [](double a, double b1, double b2) {
    return json{{"a", a}, {"b1", b1}, {"b2", b2}, {"action", "approach+"}};
  };
  auto line = [](const char* key, const char* object, double p, const char* without, json with) {
    return json{{"key", key},
                {"object", object},
                {"seed", 0},
                {"status", "ok"},
                {"prototype", 3},
                {"initial", {{"p", p}}},
                {"without", {{"outcome", without}}},
                {"with", with}};
  };
  std::vector<json> lines;
  lines.push_back(
      line("A#000", "A", 0.8, "stable", {{"outcome", "stable"}, {"iterations", json::array()}}));
  lines.push_back(line("A#001", "A", 0.9, "unstable", {{"outcome", "unstable"}}));
  lines.push_back(line("B#000", "B", 0.3, "unstable",
                       {{"outcome", "stable"},
                        {"iterations", {step(0.3, 0.6, 0.55)}},
                        {"final_p", 0.55},
                        {"stop", "predicted_stable"}}));
  lines.push_back(line("B#001", "B", 0.2, "unstable",
                       {{"outcome", "stable"},
                        {"iterations", {step(0.2, 0.4, 0.35), step(0.35, 0.7, 0.6)}},
                        {"final_p", 0.6},
                        {"stop", "predicted_stable"}}));
  lines.push_back(line("C#000", "C", 0.4, "stable",
                       {{"outcome", "unstable"},
                        {"iterations", {step(0.4, 0.5, 0.45)}},
                        {"final_p", 0.45},
                        {"stop", "no_improvement"}}));
  lines.push_back(
      line("C#001", "C", 0.1, "no_contact",
           {{"outcome", "no_contact"}, {"iterations", json::array()}, {"stop", "no_contact"}}));
  lines.push_back({{"key", "D#000"}, {"object", "D"}, {"status", "error"}});
  lines.push_back(line("D#001", "D", 0.3, "sim_fault", {{"outcome", "stable"}}));
  lines[2]["baselines"] = {{"random", {{"outcome", "unstable"}}},
                           {"oracle", {{"outcome", "stable"}}}};
  lines[3]["baselines"] = {{"random", {{"outcome", "stable"}}}};
  lines[4]["baselines"] = {{"random", {{"outcome", "unstable"}}}};
  lines[5]["baselines"] = {{"random", {{"outcome", "no_contact"}}}};
  return lines;
}

}  // namespace grasp::testing
