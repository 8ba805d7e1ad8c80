// Writes the seed corpora of the fuzzers: small valid files produced by the project's own code
// (trained on the synthetic data of the unit tests, seeded, so the bytes are reproducible) plus
// a few malformed variants of each (empty, truncated, wrong type, out of range).
//
// Usage: grasp_write_seed_corpus <source dir> <corpus dir>   (PNG seeds only in a sim build)
//   e.g. build-fuzz/fuzz/grasp_write_seed_corpus . fuzz/corpus

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/common/atomic_file.h"
#include "grasp/stability/prototype_stability_model.h"
#include "grasp/tactile/tactile_reading.h"
#if GRASP_CORPUS_WITH_SIM
#include "grasp_sim/render/png_io.h"
#endif
#include "grasp/adaption/synthetic_world.h"  // tests/: the unit tests' synthetic data
#include "test_utilities/klr_synthetic.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void Put(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  grasp::WriteFileAtomically(dir / name, text);
}

// The malformed variants every JSON corpus gets: empty, truncated at half, not an object.
void PutBrokenJson(const fs::path& dir, const std::string& valid) {
  Put(dir, "bad_empty.json", "");
  Put(dir, "bad_truncated.json", valid.substr(0, valid.size() / 2));
  Put(dir, "bad_array.json", "[1, 2, 3]\n");
}

void StabilityModel(const fs::path& dir) {
  std::vector<grasp::StabilitySample> samples;
  const auto add = [&](int id, const grasp::testing::LabelledData& d) {
    for (Eigen::Index i = 0; i < d.X.rows(); ++i) {
      samples.push_back(
          {id, grasp::testing::Row(d.X, i), d.stable[static_cast<std::size_t>(i)], ""});
    }
  };
  add(1, grasp::testing::CircleData(24, 1));
  add(2, grasp::testing::CircleData(6, 2));
  grasp::PrototypeStabilitySettings s;
  s.klr.kernel_widths = {0.5};
  s.klr.regularizations = {1e-2};
  s.klr.folds = 2;
  s.min_examples = 20;
  s.min_per_class = 3;
  const json model = grasp::PrototypeStabilityModel::Train(samples, s).ToJson();
  Put(dir, "valid_two_prototypes.json", model.dump() + "\n");
  PutBrokenJson(dir, model.dump());
  json bad = model;
  bad["version"] = 2;
  Put(dir, "bad_version.json", bad.dump() + "\n");
  bad = model;
  bad["pooled"]["feature_dim"] = "2";
  Put(dir, "bad_feature_dim_type.json", bad.dump() + "\n");
  bad = model;
  bad["pooled"]["constant_probability"] = 1.5;
  Put(dir, "bad_constant_probability.json", bad.dump() + "\n");
}

void Predictors(const fs::path& dir) {
  const auto data = grasp::testing::BlobTransitions(grasp::ActionSet(), 150, 7);
  const auto layout = grasp::testing::WorldLayout();
  const json shift = grasp::TactilePredictor::Train(layout, data).ToJson();
  const json naive = grasp::NaivePredictor::Train(layout, data).ToJson();
  Put(dir, "valid_shift.json", shift.dump() + "\n");
  Put(dir, "valid_naive.json", naive.dump() + "\n");
  PutBrokenJson(dir, shift.dump());
  json bad = shift;
  bad["entering"]["variance"] = -1.0;
  Put(dir, "bad_negative_variance.json", bad.dump() + "\n");
  bad = shift;
  bad["layout"]["rows"] = 0;
  Put(dir, "bad_layout_rows.json", bad.dump() + "\n");
}

void Readings(const fs::path& dir) {
  grasp::testing::BlobWorld world(0.004, -0.002, 3);
  const json reading = world.Read();
  Put(dir, "valid_reading.json", reading.dump() + "\n");
  Put(dir, "valid_layout.json", json(grasp::testing::WorldLayout()).dump() + "\n");
  PutBrokenJson(dir, reading.dump());
  json bad = reading;
  bad["pads"][1][2] = json::array({0.5});
  Put(dir, "bad_ragged_pad.json", bad.dump() + "\n");
  bad = reading;
  bad["X_HP"][0]["q"] = json::array({0, 0, 0, 0});
  Put(dir, "bad_zero_quaternion.json", bad.dump() + "\n");
}

void CameraConfigs(const fs::path& source, const fs::path& dir) {
  const std::string yaml = grasp::ReadWholeFile(source / "assets/configs/camera.yaml");
  Put(dir, "valid_camera.yaml", yaml);
  Put(dir, "bad_empty.yaml", "");
  Put(dir, "bad_truncated.yaml", yaml.substr(0, yaml.size() / 2));
  Put(dir, "bad_scalar.yaml", "depth_camera: 3\n");
}

#if GRASP_CORPUS_WITH_SIM
void Pngs(const fs::path& dir) {
  fs::create_directories(dir);
  grasp::sim::RgbImage image(3, 2, {0.2, 0.5, 0.9});
  image.Set(1, 1, {1.0, 0.0, 0.0});
  grasp::sim::WritePng(dir / "valid_3x2.png", image);
  const std::string png = grasp::ReadWholeFile(dir / "valid_3x2.png");
  Put(dir, "bad_truncated.png", png.substr(0, png.size() / 2));
  Put(dir, "bad_empty.png", "");
  std::string corrupt = png;
  corrupt[20] = static_cast<char>(0x7f);  // inside the IHDR width: the CRC no longer matches
  Put(dir, "bad_crc.png", corrupt);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <source dir> <corpus dir>\n", argv[0]);
    return 2;
  }
  try {
    const fs::path source = argv[1];
    const fs::path corpus = argv[2];
    StabilityModel(corpus / "stability_model");
    Predictors(corpus / "tactile_predictor");
    Readings(corpus / "tactile_reading");
    CameraConfigs(source, corpus / "camera_config");
#if GRASP_CORPUS_WITH_SIM
    Pngs(corpus / "png");
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grasp_write_seed_corpus: %s\n", e.what());
    return 2;
  }
  return 0;
}
