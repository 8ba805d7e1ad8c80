// Bad input to the stability model file (PrototypeStabilityModel::Load, KlrClassifier JSON):
// missing, empty, truncated, wrong-type and out-of-range files. Each must be rejected with an
// InputError naming the file and the field, never a crash or a silent default.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "grasp/stability/prototype_stability_model.h"
#include "test_utilities/bad_input.h"
#include "test_utilities/klr_synthetic.h"

namespace grasp {
namespace {

using nlohmann::json;
using testing::ScratchFile;

// A small valid model (prototype 1 with its own classifier, prototype 2 pooled), trained once.
const json& ValidModel() {
  static const json model = [] {
    std::vector<StabilitySample> samples;
    const auto add = [&](int id, const testing::LabelledData& d) {
      for (Eigen::Index i = 0; i < d.X.rows(); ++i) {
        samples.push_back({id, testing::Row(d.X, i), d.stable[static_cast<std::size_t>(i)], ""});
      }
    };
    add(1, testing::CircleData(24, 1));
    add(2, testing::CircleData(6, 2));
    PrototypeStabilitySettings s;
    s.klr.kernel_widths = {0.5};
    s.klr.regularizations = {1e-2};
    s.klr.folds = 2;
    s.min_examples = 20;
    s.min_per_class = 3;
    return PrototypeStabilityModel::Train(samples, s).ToJson();
  }();
  return model;
}

// Loads `j` from a scratch file and expects an InputError naming the file and `field`.
void ExpectRejected(const json& j, const std::string& field) {
  const ScratchFile file("model.json", j.dump());
  GRASP_EXPECT_THROW_NAMING(PrototypeStabilityModel::Load(file.path()), InputError,
                            file.path().string(), field);
}

TEST(PrototypeStabilityModelBadInput, ValidModelLoads) {
  const ScratchFile file("model.json", ValidModel().dump());
  EXPECT_EQ(PrototypeStabilityModel::Load(file.path()).ToJson(), ValidModel());
}

TEST(PrototypeStabilityModelBadInput, MissingFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "no_such_model.json").string();
  GRASP_EXPECT_THROW_NAMING(PrototypeStabilityModel::Load(path), InputError, path, "no_such");
}

TEST(PrototypeStabilityModelBadInput, EmptyTruncatedAndBinaryFiles) {
  const std::string text = ValidModel().dump();
  for (const std::string& contents :
       {std::string(), text.substr(0, text.size() / 2), text.substr(0, text.size() - 1),
        std::string("\x89PNG\r\n\x1a\n\0\0", 10)}) {
    const ScratchFile file("model.json", contents);
    GRASP_EXPECT_THROW_NAMING(PrototypeStabilityModel::Load(file.path()), InputError,
                              file.path().string(), "not valid JSON");
  }
}

TEST(PrototypeStabilityModelBadInput, NotAnObject) {
  ExpectRejected(json::array({1, 2}), "expected a JSON object");
  ExpectRejected(json(3.5), "expected a JSON object");
}

TEST(PrototypeStabilityModelBadInput, WrongFormatOrVersion) {
  json j = ValidModel();
  j["format"] = "grasp.tactile_predictor";
  ExpectRejected(j, "'format'");
  j = ValidModel();
  j["version"] = 3;
  ExpectRejected(j, "unsupported version 3");
  j = ValidModel();
  j.erase("version");
  ExpectRejected(j, "'version': missing");
}

TEST(PrototypeStabilityModelBadInput, WrongTypes) {
  json j = ValidModel();
  j["feature_dim"] = "2";
  ExpectRejected(j, "'feature_dim': expected an integer");
  j = ValidModel();
  j["pooled"]["alpha"][0] = "x";
  ExpectRejected(j, "alpha[0]");
  j = ValidModel();
  j["prototypes"] = json::object();
  ExpectRejected(j, "'prototypes': expected an array");
  j = ValidModel();
  j["prototypes"][0]["uses_pooled"] = 1;
  ExpectRejected(j, "prototypes[0]: field 'uses_pooled': expected true or false");
  j = ValidModel();
  j["pooled"]["import_points"][0] = 0.5;
  ExpectRejected(j, "import_points[0]");
}

TEST(PrototypeStabilityModelBadInput, WrongSizes) {
  json j = ValidModel();
  j["pooled"]["feature_mean"].push_back(0.0);
  ExpectRejected(j, "'feature_mean': expected 2 numbers, got 3");
  j = ValidModel();
  j["pooled"]["alpha"].push_back(1.0);  // one more coefficient than import points
  ExpectRejected(j, "'import_points'");
  j = ValidModel();
  j["feature_dim"] = 3;
  ExpectRejected(j, "pooled.feature_dim");
}

// Found by fuzzing: 20000 empty import-point rows and feature_dim 20000 (a 180 kB file) made
// the loader allocate 20000 x 20000 doubles (3.2 GB) before it looked at the rows. The
// reproducer is fuzz/regressions/stability_model/; here the message shows the rows are checked
// before the matrix is built.
TEST(PrototypeStabilityModelBadInput, ShortImportPointRowsAreRejectedBeforeAllocating) {
  constexpr int kDim = 20000;
  json j = ValidModel();
  j["prototypes"] = json::array();
  j["feature_dim"] = kDim;
  json& pooled = j["pooled"];
  pooled["feature_dim"] = kDim;
  pooled["constant"] = false;
  pooled["feature_mean"] = std::vector<double>(kDim, 0.0);
  pooled["feature_inverse_scale"] = std::vector<double>(kDim, 0.0);
  pooled["alpha"] = std::vector<double>(kDim, 0.0);
  pooled["import_points"] = std::vector<json>(kDim, json::array());
  ExpectRejected(j, "field 'import_points[0]': expected an array of 20000 numbers");
}

TEST(PrototypeStabilityModelBadInput, OutOfRangeValues) {
  json j = ValidModel();
  j["pooled"]["constant_probability"] = 1.5;
  ExpectRejected(j, "constant_probability");
  j = ValidModel();
  j["pooled"]["kernel_sigma"] = -1.0;
  ExpectRejected(j, "kernel_sigma");
  j = ValidModel();
  j["pooled"]["feature_inverse_scale"][0] = -0.1;
  ExpectRejected(j, "feature_inverse_scale");
  j = ValidModel();
  j["pooled"]["feature_dim"] = 0;
  ExpectRejected(j, "pooled: field 'feature_dim': out of range");
}

TEST(PrototypeStabilityModelBadInput, NumberOverflowNamesTheFile) {
  // 1e400 overflows a double: nlohmann throws out_of_range (not parse_error) for it.
  json j = ValidModel();
  j["pooled"]["bias"] = 12345.5;
  std::string text = j.dump();
  text.replace(text.find("12345.5"), 7, "1e400");
  const ScratchFile file("model.json", text);
  GRASP_EXPECT_THROW_NAMING(PrototypeStabilityModel::Load(file.path()), InputError,
                            file.path().string(), "not valid JSON");
}

TEST(PrototypeStabilityModelBadInput, InconsistentPrototypes) {
  json j = ValidModel();
  j["prototypes"].push_back(j["prototypes"][0]);
  ExpectRejected(j, "duplicate prototype id");
  j = ValidModel();
  j["prototypes"][0]["uses_pooled"] = !j["prototypes"][0]["uses_pooled"].get<bool>();
  ExpectRejected(j, "prototypes[0]: field 'classifier'");
}

}  // namespace
}  // namespace grasp
