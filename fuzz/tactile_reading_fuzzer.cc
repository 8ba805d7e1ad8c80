// libFuzzer harness: TactileReading and TactileLayout from JSON (from_json), the form readings
// take in trial records and transition files.
//
// An accepted reading must round-trip (to_json -> from_json -> to_json is the identity) and its
// feature vector must have one entry per taxel plus one per proprioception value.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "grasp/tactile/tactile_reading.h"

namespace {

// A pose written and read back may differ by a few ulps in its rotation (entries of magnitude
// <= 1, so an absolute bound works); translations are copied exactly.
constexpr double kPoseRoundTripTolerance = 1e-9;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { j = nlohmann::json::parse(grasp::fuzz::AsText(data, size)); })) {
    return 0;
  }
  std::optional<grasp::TactileReading> reading;
  if (grasp::fuzz::AcceptsOrRejectsCleanly([&] { reading = j.get<grasp::TactileReading>(); })) {
    // Taxels and proprioception round-trip exactly. Poses only up to rounding: a non-unit
    // quaternion is normalised on reading, and quaternion -> matrix -> quaternion is not
    // bit-exact (found by this harness; not a parser bug).
    const nlohmann::json out = *reading;
    const auto back = out.get<grasp::TactileReading>();
    grasp::fuzz::Check(nlohmann::json(back)["pads"] == out["pads"] &&
                           nlohmann::json(back)["proprioception"] == out["proprioception"],
                       "TactileReading: to_json -> from_json changed the taxels");
    for (std::size_t k = 0; k < back.X_HP.size(); ++k) {
      const double error =
          (back.X_HP[k].matrix() - reading->X_HP[k].matrix()).cwiseAbs().maxCoeff();
      grasp::fuzz::Check(error <= kPoseRoundTripTolerance,
                         "TactileReading: pose " + std::to_string(k) + " moved by " +
                             std::to_string(error) + " in a JSON round trip");
    }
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
