// libFuzzer harness: TactileReading and TactileLayout from JSON (from_json), the form readings
// take in trial records and transition files.
//
// An accepted reading must round-trip (to_json -> from_json -> to_json is the identity) and its
// feature vector must have one entry per taxel plus one per proprioception value.

#include <cstddef>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "grasp/tactile/tactile_reading.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { j = nlohmann::json::parse(grasp::fuzz::AsText(data, size)); })) {
    return 0;
  }
  std::optional<grasp::TactileReading> reading;
  if (grasp::fuzz::AcceptsOrRejectsCleanly([&] { reading = j.get<grasp::TactileReading>(); })) {
    const nlohmann::json out = *reading;
    grasp::fuzz::Check(nlohmann::json(out.get<grasp::TactileReading>()) == out,
                       "TactileReading: to_json -> from_json -> to_json changed the reading");
    Eigen::Index taxels = reading->proprioception.size();
    for (const auto& pad : reading->pads) taxels += pad.size();
    grasp::fuzz::Check(reading->ToFeatureVector().size() == taxels,
                       "TactileReading: feature vector size differs from the data");
  }
  grasp::TactileLayout layout;
  if (grasp::fuzz::AcceptsOrRejectsCleanly([&] { layout = j.get<grasp::TactileLayout>(); })) {
    grasp::fuzz::Check(nlohmann::json(layout).get<grasp::TactileLayout>() == layout,
                       "TactileLayout: round trip changed the layout");
    grasp::fuzz::Check(layout.feature_dim() > 0, "TactileLayout: accepted with no features");
  }
  return 0;
}
