// Bad input to TactileReading / TactileLayout JSON (from_json): empty, wrong-type, wrongly
// shaped and out-of-range readings. Each is an InputError naming the field, never a crash, a
// silent conversion (true -> 1 taxel) or an accepted impossible value.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "grasp/tactile/tactile_reading.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using nlohmann::json;

json ValidReading() {
  TactileLayout layout;
  layout.rows = 2;
  layout.cols = 3;
  layout.num_proprioception = 1;
  TactileReading r = TactileReading::Zero(layout);
  r.pads[1](1, 2) = 0.75;
  r.proprioception[0] = 0.06;
  return r;
}

TactileReading Parse(const json& j) { return j.get<TactileReading>(); }

TEST(TactileReadingBadInput, ValidReadingParses) {
  const TactileReading r = Parse(ValidReading());
  EXPECT_EQ(r.pads.size(), 2u);
  EXPECT_EQ(r.pads[1](1, 2), 0.75);  // exact: JSON doubles round-trip
}

TEST(TactileReadingBadInput, EmptyOrNotAnObject) {
  GRASP_EXPECT_THROW_MESSAGE(Parse(json::object()), InputError, "needs \"pads\"");
  GRASP_EXPECT_THROW_MESSAGE(Parse(json::array()), InputError, "needs \"pads\"");
  json j = ValidReading();
  j["pads"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads is empty");
}

TEST(TactileReadingBadInput, TruncatedTextIsAJsonError) {
  const std::string text = ValidReading().dump();
  // Kept in a variable: GCC ignores a (void) cast on a [[nodiscard]] result, clang warns without.
  EXPECT_THROW(
      {
        const json parsed = json::parse(text.substr(0, text.size() / 2));
        (void)parsed;
      },
      json::parse_error);
}

TEST(TactileReadingBadInput, WrongTypes) {
  json j = ValidReading();
  j["pads"] = 3;
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads must be an array");
  j = ValidReading();
  j["pads"][0] = 0.5;
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[0]: expected an array of taxel rows");
  j = ValidReading();
  j["pads"][1][0][1] = "0.5";
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[1][0][1] = \"0.5\"");
  j = ValidReading();
  j["pads"][0][1][0] = true;  // must not become a taxel value of 1
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[0][1][0] = true");
  j = ValidReading();
  j["proprioception"] = {"open"};
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "proprioception has a non-number \"open\"");
  j = ValidReading();
  j["X_HP"][0]["p"][2] = "0";
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pose has a non-number \"0\"");
}

TEST(TactileReadingBadInput, WrongShapes) {
  json j = ValidReading();
  j["pads"][0][1].push_back(0.0);
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[0]: pad rows have different lengths");
  j = ValidReading();
  j["pads"][1].push_back(json::array({0, 0, 0}));
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads have different shapes");
  j = ValidReading();
  j["X_HP"].push_back(j["X_HP"][0]);
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "3 pad poses for 2 pads");
  j = ValidReading();
  j["X_HP"][0]["q"] = {1, 0, 0};
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pose must be");
}

// Found by fuzzing: one long row followed by empty rows (an 80 kB file) made from_json allocate
// rows x cols doubles (3.2 GB) before it compared the row lengths. The reproducer is
// fuzz/regressions/tactile_reading/; here the message shows the rows are checked first.
TEST(TactileReadingBadInput, ShortRowsAreRejectedBeforeAllocating) {
  constexpr int kTaxels = 20000;
  json j = ValidReading();
  json pad = json::array({std::vector<double>(kTaxels, 0.0)});
  for (int i = 1; i < kTaxels; ++i) pad.push_back(json::array());
  j["pads"] = json::array({pad});
  j["X_HP"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError,
                             "pads[0]: pad rows have different lengths (row 1 is not an array of "
                             "20000 taxels like row 0)");
}

TEST(TactileReadingBadInput, OutOfRangeValues) {
  json j = ValidReading();
  j["pads"][0][0][0] = 1.5;  // above saturation
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[0][0][0] = 1.5");
  j = ValidReading();
  j["pads"][1][1][1] = -0.25;
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "pads[1][1][1] = -0.25");
  j = ValidReading();
  j["X_HP"][1]["q"] = {0, 0, 0, 0};
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "zero or overflowing quaternion");
  j = ValidReading();
  j["X_HP"][1]["q"] = {1e300, 1e300, 0, 0};  // |q| overflows: would normalise to zeros
  GRASP_EXPECT_THROW_MESSAGE(Parse(j), InputError, "zero or overflowing quaternion");
}

TEST(TactileLayoutBadInput, WrongTypesAndRanges) {
  const json valid = TactileLayout{};
  EXPECT_EQ(valid.get<TactileLayout>(), TactileLayout{});
  json j = valid;
  j["rows"] = 6.5;
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), InputError,
                             "rows must be an integer, got 6.5");
  j = valid;
  j["cols"] = true;
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), InputError,
                             "cols must be an integer, got true");
  j = valid;
  j["num_pads"] = 4294967298LL;
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), InputError, "num_pads must be an integer");
  j = valid;
  j["pitch_m"] = "3.4mm";
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), InputError, "pitch_m must be a number");
  j = valid;
  j["pitch_m"] = 0.0;
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), std::invalid_argument, "pitch_m");
  j = valid;
  j["rows"] = 100000;
  j["cols"] = 100000;  // 2 x 10^10 taxels would overflow feature_dim()
  GRASP_EXPECT_THROW_MESSAGE(j.get<TactileLayout>(), std::invalid_argument, "out of range");
  j = valid;
  j.erase("cols");
  EXPECT_THROW(j.get<TactileLayout>(), json::out_of_range);
  GRASP_EXPECT_THROW_MESSAGE(json::array().get<TactileLayout>(), InputError,
                             "must be a JSON object");
}

}  // namespace
}  // namespace grasp
