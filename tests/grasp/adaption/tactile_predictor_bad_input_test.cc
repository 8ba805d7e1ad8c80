// Bad input to the predictor files (TactilePredictor::Load, NaivePredictor::Load): missing, empty,
// truncated, wrong-type and out-of-range input, each an InputError naming the file and the field;
// and out-of-range predictor settings (PredictorSettings::Validate), naming the field.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/common/error.h"
#include "synthetic_world.h"
#include "test_utilities/bad_input.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using nlohmann::json;
using testing::ScratchFile;

const json& ValidShift() {
  static const json j =
      TactilePredictor::Train(testing::WorldLayout(), testing::BlobTransitions(ActionSet(), 150, 7))
          .ToJson();
  return j;
}

const json& ValidNaive() {
  static const json j =
      NaivePredictor::Train(testing::WorldLayout(), testing::BlobTransitions(ActionSet(), 20, 5))
          .ToJson();
  return j;
}

void ExpectShiftRejected(const std::string& contents, const std::string& field) {
  const ScratchFile file("shift.json", contents);
  GRASP_EXPECT_THROW_NAMING(TactilePredictor::Load(file.path()), InputError, file.path().string(),
                            field);
}

void ExpectNaiveRejected(const std::string& contents, const std::string& field) {
  const ScratchFile file("naive.json", contents);
  GRASP_EXPECT_THROW_NAMING(NaivePredictor::Load(file.path()), InputError, file.path().string(),
                            field);
}

TEST(TactilePredictorBadInput, ValidFilesLoad) {
  const ScratchFile shift("shift.json", ValidShift().dump());
  EXPECT_EQ(TactilePredictor::Load(shift.path()).ToJson(), ValidShift());
  const ScratchFile naive("naive.json", ValidNaive().dump());
  EXPECT_EQ(NaivePredictor::Load(naive.path()).ToJson(), ValidNaive());
}

TEST(TactilePredictorBadInput, MissingFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "no_such_predictor.json").string();
  GRASP_EXPECT_THROW_NAMING(TactilePredictor::Load(path), InputError, path, "cannot open");
  GRASP_EXPECT_THROW_NAMING(NaivePredictor::Load(path), InputError, path, "cannot open");
}

TEST(TactilePredictorBadInput, EmptyAndTruncatedFiles) {
  const std::string text = ValidShift().dump();
  for (const std::string& contents : {std::string(), text.substr(0, text.size() / 2),
                                      text.substr(0, text.size() - 1), std::string("{\"a\":")}) {
    ExpectShiftRejected(contents, "not valid JSON");
    ExpectNaiveRejected(contents, "not valid JSON");
  }
}

TEST(TactilePredictorBadInput, WrongFormatOrVersion) {
  ExpectShiftRejected(ValidNaive().dump(), "not a grasp.tactile_predictor file");
  ExpectNaiveRejected(ValidShift().dump(), "not a grasp.naive_predictor file");
  json j = ValidShift();
  j["version"] = 7;
  ExpectShiftRejected(j.dump(), "version 7");
  j["version"] = "1";
  ExpectShiftRejected(j.dump(), "version \"1\"");
  ExpectShiftRejected("[]", "\"format\" missing");
}

TEST(TactilePredictorBadInput, WrongTypes) {
  json j = ValidShift();
  j["normal_gain_per_m"] = "fast";
  ExpectShiftRejected(j.dump(), "\"normal_gain_per_m\"");
  j = ValidShift();
  j["entering"] = 0.5;
  ExpectShiftRejected(j.dump(), "\"entering\"");
  j = ValidShift();
  j["taxel_variance_by_level"][3] = nullptr;
  ExpectShiftRejected(j.dump(), "taxel_variance_by_level[3]: not a number");
  j = ValidShift();
  j["layout"]["rows"] = "6";
  ExpectShiftRejected(j.dump(), "\"layout\"");
  j = ValidShift();
  j["proprioception"]["coefficients"][0] = json::object();
  ExpectShiftRejected(j.dump(), "proprioception.coefficients[0]");
  j = ValidNaive();
  j["proprioception_variance"] = "small";
  ExpectNaiveRejected(j.dump(), "proprioception_variance");
}

TEST(TactilePredictorBadInput, NonIntegralLayoutFieldsAreNotTruncated) {
  // 6.5 rows or `true` columns must not be read as 6 and 1 rows.
  json j = ValidShift();
  j["layout"]["rows"] = 6.5;
  ExpectShiftRejected(j.dump(), "rows");
  j = ValidShift();
  j["layout"]["cols"] = true;
  ExpectShiftRejected(j.dump(), "cols");
  j = ValidShift();
  j["layout"]["num_pads"] = 4294967298LL;  // 2^32 + 2: would wrap to 2 in an int
  ExpectShiftRejected(j.dump(), "num_pads");
}

TEST(TactilePredictorBadInput, WrongSizes) {
  json j = ValidShift();
  j["proprioception"]["coefficients"][0].push_back(0.0);
  ExpectShiftRejected(j.dump(), "has 5 entries, expected 4");
  j = ValidShift();
  j["proprioception"]["variance"].push_back(1.0);
  ExpectShiftRejected(j.dump(), "proprioception.variance");
  j = ValidShift();
  j["taxel_variance_by_level"] = json::array();
  ExpectShiftRejected(j.dump(), "taxel_variance_by_level is empty");
  j = ValidShift();
  j["layout"]["num_proprioception"] = 3;
  ExpectShiftRejected(j.dump(), "proprioception.coefficients must have 3 rows");
}

TEST(TactilePredictorBadInput, OutOfRangeValues) {
  json j = ValidShift();
  j["entering"]["variance"] = 0.0;
  ExpectShiftRejected(j.dump(), "entering.variance");
  j = ValidShift();
  j["taxel_variance_by_level"][0] = -1e-3;
  ExpectShiftRejected(j.dump(), "taxel_variance_by_level[0]");
  j = ValidShift();
  j["layout"]["rows"] = 0;
  ExpectShiftRejected(j.dump(), "rows");
  j = ValidShift();
  j["layout"]["pitch_m"] = -0.0034;
  ExpectShiftRejected(j.dump(), "pitch_m");
  j = ValidShift();
  j["layout"]["rows"] = 1 << 20;  // a pad of 2^20 x 14 taxels: no tactile sensor, a corrupt file
  j["layout"]["cols"] = 1 << 20;
  ExpectShiftRejected(j.dump(), "TactileLayout");
  j = ValidNaive();
  j["layout"]["num_proprioception"] = -1;
  ExpectNaiveRejected(j.dump(), "num_proprioception");
}

TEST(PredictorSettingsBadInput, OutOfRange) {
  PredictorSettings s;
  s.min_variance = 0;
  GRASP_EXPECT_THROW_MESSAGE(s.Validate(), std::invalid_argument, "min_variance = 0");
  s = {};
  s.num_variance_bins = 0;
  GRASP_EXPECT_THROW_MESSAGE(s.Validate(), std::invalid_argument, "num_variance_bins = 0");
  s = {};
  s.min_entering_cells = 0;
  GRASP_EXPECT_THROW_MESSAGE(s.Validate(), std::invalid_argument, "min_entering_cells = 0");
}

}  // namespace
}  // namespace grasp
