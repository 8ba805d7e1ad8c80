#include "grasp/planner/prototype_dictionary.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/planner_training.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

PrototypeDictionary TwoPrototypes() {
  std::vector<Prototype> prototypes(2);
  for (int i = 0; i < 2; ++i) {
    prototypes[i].id = i;
    prototypes[i].shape_P = {{0.01 * i, 0.0, 0.0}, {0.0, 0.02, -0.01}, {1.0 / 3.0, 0.0, 0.005}};
    prototypes[i].X_PA = Eigen::Translation3d(0.0, 0.0, -0.03 - 0.01 * i) *
                         Eigen::AngleAxisd(0.3 + i, Eigen::Vector3d(1, 2, 3).normalized());
    prototypes[i].preshape_opening_m = 0.07 + 0.01 * i;
    prototypes[i].num_members = 3 + i;
    prototypes[i].grasp_type = i == 0 ? GraspType::kPinch : GraspType::kEncompass;
  }
  return PrototypeDictionary(prototypes, testing::CompactTestHand());
}

fs::path TempFile(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("prototype_dictionary_test_" + name);
}

void WriteText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(PrototypeDictionary, SaveLoadRoundTrip) {
  const PrototypeDictionary original = TwoPrototypes();
  const fs::path path = TempFile("round_trip.json");
  original.Save(path);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const PrototypeDictionary loaded = PrototypeDictionary::Load(path);
  ASSERT_EQ(loaded.size(), 2);
  EXPECT_EQ(loaded.hand(), original.hand());
  // Poses go through a quaternion: rotation entries agree to a few ulps.
  constexpr double kQuaternionRoundTrip = 1e-14;
  for (int i = 0; i < 2; ++i) {
    const Prototype& a = original.prototype(i);
    const Prototype& b = loaded.prototype(i);
    EXPECT_EQ(a.shape_P, b.shape_P);  // doubles are written shortest-round-trip: exact
    EXPECT_EQ(a.preshape_opening_m, b.preshape_opening_m);
    EXPECT_EQ(a.num_members, b.num_members);
    EXPECT_EQ(a.grasp_type, b.grasp_type);
    GRASP_EXPECT_MATRIX_NEAR(a.X_PA.matrix(), b.X_PA.matrix(), kQuaternionRoundTrip);
  }
}

TEST(PrototypeDictionary, MissingOrUnparsableFileNamesTheFile) {
  const fs::path missing = TempFile("does_not_exist.json");
  GRASP_EXPECT_THROW_MESSAGE(PrototypeDictionary::Load(missing), InputError, missing.string());
  const fs::path garbage = TempFile("garbage.json");
  WriteText(garbage, "{\"format\": \"grasp.prototype_dictionary\", ");
  GRASP_EXPECT_THROW_MESSAGE(PrototypeDictionary::Load(garbage), InputError, "not valid JSON");
}

// Writes TwoPrototypes() with one edit applied to its JSON and expects Load to name `what`.
void ExpectCorruptionReported(const std::string& name,
                              const std::function<void(nlohmann::json&)>& edit,
                              const std::string& what) {
  nlohmann::json j = TwoPrototypes().ToJson();
  edit(j);
  const fs::path path = TempFile(name);
  WriteText(path, j.dump());
  GRASP_EXPECT_THROW_MESSAGE(PrototypeDictionary::Load(path), InputError, what);
  GRASP_EXPECT_THROW_MESSAGE(PrototypeDictionary::Load(path), InputError, path.string());
}

TEST(PrototypeDictionary, CorruptContentsAreClearErrors) {
  ExpectCorruptionReported(
      "format.json", [](auto& j) { j["format"] = "klr_model"; }, "not a prototype dictionary");
  ExpectCorruptionReported(
      "version.json", [](auto& j) { j["version"] = 99; }, "unsupported version 99");
  ExpectCorruptionReported(
      "opening.json", [](auto& j) { j["prototypes"][1]["preshape_opening_m"] = 0.5; },
      "prototype 1: 'preshape_opening_m' = 0.5");
  ExpectCorruptionReported(
      "point.json",
      [](auto& j) {
        j["prototypes"][0]["shape_P"][2] = {1, 2};
      },
      "'shape_P[2]' is not [x, y, z]");
  ExpectCorruptionReported(
      "ids.json", [](auto& j) { j["prototypes"][1]["id"] = 7; }, "entry 1 has id 7");
  ExpectCorruptionReported(
      "hand.json", [](auto& j) { j["hand"].erase("finger_reach_m"); }, "'finger_reach_m' missing");
  ExpectCorruptionReported(
      "type.json", [](auto& j) { j["prototypes"][0]["X_PH"]["p"][0] = "x"; }, "field 'X_PH'");
  ExpectCorruptionReported(
      "grasp_type.json", [](auto& j) { j["prototypes"][1]["grasp_type"] = "power"; },
      "field 'grasp_type': unknown grasp type 'power'");
  ExpectCorruptionReported(
      "no_grasp_type.json", [](auto& j) { j["prototypes"][0].erase("grasp_type"); },
      "missing field 'grasp_type'");
  ExpectCorruptionReported(
      "empty.json", [](auto& j) { j["prototypes"] = nlohmann::json::array(); }, "no prototypes");
}

}  // namespace
}  // namespace grasp
