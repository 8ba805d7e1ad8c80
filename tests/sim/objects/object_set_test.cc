#include "grasp_sim/objects/object_set.h"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/ycb_manifest.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::WriteTextFile;

fs::path SetFile(const char* name) {
  return grasp::testing::SourceDir() / "assets" / "objects" / name;
}

std::vector<std::string> BriefTestIds() {
  // BRIEF.md, "Test set (42, fixed)", as YCB number prefixes.
  std::istringstream in(
      "002 003 004 005 006 007 008 009 010 011 013 014 015 016 017 018 019 021 022 024 025 033 "
      "035 036 037 038 040 042 043 044 048 050 051 052 053 054 055 056 057 058 061 077");
  std::vector<std::string> out;
  for (std::string n; in >> n;) out.push_back(n);
  return out;
}

TEST(ObjectSet, TestSetIsTheBriefsFortyTwo) {
  const ObjectSet set = LoadObjectSet(SetFile("test_set.yaml"));
  const std::vector<std::string> ids = set.ids();
  const std::vector<std::string> numbers = BriefTestIds();
  ASSERT_EQ(ids.size(), 42u);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(ids[i].substr(0, 4), numbers[i] + "_");
    EXPECT_FALSE(set.entries[i].why.empty());
  }
}

TEST(ObjectSet, TrainingSetIsDisjointAndHasProceduralShapes) {
  const ObjectSet test = LoadObjectSet(SetFile("test_set.yaml"));
  const ObjectSet training = LoadObjectSet(SetFile("training_set.yaml"));
  EXPECT_NO_THROW(CheckDisjoint(training, test));
  const std::size_t listed = static_cast<std::size_t>(
      std::count_if(training.entries.begin(), training.entries.end(),
                    [](const ObjectSetEntry& e) { return !e.procedural; }));
  EXPECT_EQ(listed, 33u);  // the mirror's 75 objects minus the 42 test objects
  EXPECT_EQ(LoadObjectSet(SetFile("training_set.yaml"), 5, 0).entries.size(), listed + 5);
  const ObjectSet none = LoadObjectSet(SetFile("training_set.yaml"), 0, 0);
  EXPECT_EQ(none.entries.size(), listed);
  EXPECT_EQ(training.entries[listed].id, "proc_box_0000");
  EXPECT_EQ(training.entries[listed + 1].id, "proc_cylinder_0001");
  EXPECT_THROW(CheckDisjoint(test, test), InputError);
}

TEST(ObjectSet, TrainingSetListsEveryOtherMirrorObject) {
  const auto dir = grasp::testing::YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  const YcbManifest manifest = YcbManifest::Load(*dir);
  const ObjectSet test = LoadObjectSet(SetFile("test_set.yaml"));
  const ObjectSet training = LoadObjectSet(SetFile("training_set.yaml"), 0, 0);
  std::vector<std::string> listed;
  for (const ObjectSetEntry& e : test.entries) listed.push_back(e.id);
  for (const ObjectSetEntry& e : training.entries) listed.push_back(e.id);
  std::vector<std::string> mirror = manifest.ids();
  std::sort(listed.begin(), listed.end());
  std::sort(mirror.begin(), mirror.end());
  EXPECT_EQ(listed, mirror);
}

TEST(ObjectSet, EveryObjectHasAClass) {
  const std::vector<ObjectSet> sets = {LoadObjectSet(SetFile("test_set.yaml")),
                                       LoadObjectSet(SetFile("training_set.yaml"), 8, 0)};
  EXPECT_EQ(FindObjectClass(sets, "003_cracker_box"), ObjectClass::kBox);
  EXPECT_EQ(FindObjectClass(sets, "021_bleach_cleanser"), ObjectClass::kCylinder);  // a bottle
  EXPECT_EQ(FindObjectClass(sets, "013_apple"), ObjectClass::kSphereFruit);
  EXPECT_EQ(FindObjectClass(sets, "056_tennis_ball"), ObjectClass::kSphereFruit);
  EXPECT_EQ(FindObjectClass(sets, "048_hammer"), ObjectClass::kFlatTool);
  EXPECT_EQ(FindObjectClass(sets, "025_mug"), ObjectClass::kOpenContainer);
  EXPECT_EQ(FindObjectClass(sets, "029_plate"), ObjectClass::kOpenContainer);  // use: false
  EXPECT_EQ(FindObjectClass(sets, "031_spoon"), ObjectClass::kFlatTool);
  EXPECT_EQ(FindObjectClass(sets, "no_such_object"), std::nullopt);
  // Procedural ids by their kind, also beyond the set's count.
  EXPECT_EQ(FindObjectClass(sets, "proc_box_0000"), ObjectClass::kBox);
  EXPECT_EQ(FindObjectClass(sets, "proc_cylinder_0001"), ObjectClass::kCylinder);
  EXPECT_EQ(FindObjectClass(sets, "proc_sphere_0002"), ObjectClass::kSphereFruit);
  EXPECT_EQ(FindObjectClass(sets, "proc_ellipsoid_0035"), ObjectClass::kSphereFruit);
  EXPECT_EQ(sets[1].entries.back().id, "proc_ellipsoid_0007");
  EXPECT_EQ(sets[1].entries.back().object_class, ObjectClass::kSphereFruit);
  GRASP_EXPECT_THROW_MESSAGE(FindObjectClass(sets, "proc_torus_0004"), InputError,
                             "object 'proc_torus_0004': unknown procedural shape kind 'torus'");
  for (ObjectClass c : kObjectClasses) EXPECT_EQ(ParseObjectClass(ToString(c)), c);
  GRASP_EXPECT_THROW_MESSAGE(ParseObjectClass("ball"), InputError, "unknown object class 'ball'");
}

TEST(ObjectSet, TrainingSetHasTheOffCentreShapesAfterTheProcedural) {
  const ObjectSet training = LoadObjectSet(SetFile("training_set.yaml"));
  // 33 listed, 40 centred procedural shapes, then the off-centre block's 24, kinds cycled.
  ASSERT_EQ(training.entries.size(), 33u + 40u + 24u);
  const ObjectSetEntry& first = training.entries[73];
  EXPECT_EQ(first.id, "proc_hammer_0000");
  EXPECT_TRUE(first.procedural);
  EXPECT_TRUE(first.use);
  EXPECT_EQ(first.object_class, ObjectClass::kFlatTool);
  EXPECT_EQ(training.entries[74].id, "proc_weighted_bottle_0001");
  EXPECT_EQ(training.entries[74].object_class, ObjectClass::kCylinder);
  EXPECT_EQ(training.entries[75].id, "proc_weighted_box_0002");
  EXPECT_EQ(training.entries[75].object_class, ObjectClass::kBox);
  EXPECT_EQ(training.entries.back().id, "proc_weighted_box_0023");
  // The centred block is unchanged by it; the count is overridden alone.
  EXPECT_EQ(training.entries[72].id, "proc_ellipsoid_0039");
  const ObjectSet four = LoadObjectSet(SetFile("training_set.yaml"), std::nullopt, 4);
  ASSERT_EQ(four.entries.size(), 33u + 40u + 4u);
  EXPECT_EQ(four.entries.back().id, "proc_hammer_0003");
  // Every id of both blocks loads.
  const ProceduralParams params;
  for (const ObjectSetEntry& e : four.entries) {
    if (e.procedural) {
      EXPECT_EQ(MakeProceduralObject(e.id, params).id, e.id);
    }
  }
}

TEST(ObjectSet, EachProceduralBlockTakesItsOwnKinds) {
  ScopedTempDir tmp;
  const fs::path file = tmp.path() / "set.yaml";
  WriteTextFile(file,
                "name: x\nprocedural: {count: 2, kinds: [box], why: w}\n"
                "off_centre: {count: 3, kinds: [hammer, weighted_bottle], why: v}\n");
  const ObjectSet set = LoadObjectSet(file);
  ASSERT_EQ(set.ids(),
            (std::vector<std::string>{"proc_box_0000", "proc_box_0001", "proc_hammer_0000",
                                      "proc_weighted_bottle_0001", "proc_hammer_0002"}));
  EXPECT_EQ(set.entries[2].why, "v");
  WriteTextFile(file, "name: x\noff_centre: {count: 2, kinds: [hammer, box], why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "field 'off_centre.kinds[1]': kind 'box' is not an off-centre kind");
  WriteTextFile(file, "name: x\nprocedural: {count: 2, kinds: [weighted_box], why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "field 'procedural.kinds[0]': kind 'weighted_box' has its mass off "
                             "centre; list it under 'off_centre'");
  WriteTextFile(file, "name: x\noff_centre: {count: 2, kinds: [anvil], why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "off_centre.kinds[0]': unknown procedural shape kind 'anvil'");
  WriteTextFile(file, "name: x\noff_centre: {count: -1, kinds: [hammer], why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "off_centre.count");
  WriteTextFile(file, "name: x\noff_centre: {count: 1, kinds: [hammer]}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "off_centre.why");
}

TEST(ObjectSet, BadFilesNameTheProblem) {
  ScopedTempDir tmp;
  const fs::path file = tmp.path() / "set.yaml";
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "not found");
  WriteTextFile(file, "name: x\nobjects:\n  - id: a\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "set.yaml: missing field 'objects[0].why'");
  WriteTextFile(file, "name: x\nobjects:\n  - {id: a, why: w, class: box, use: maybe}\n");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadObjectSet(file), InputError,
      "field 'objects[0].use' has a bad value 'maybe' (expected true or false)");
  WriteTextFile(file, "name: x\nobjects:\n  - {id: a, why: w, class: box, usage: true}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "set.yaml: unknown key 'objects[0].usage'");
  WriteTextFile(file, "name: x\nprocedural: {count: 2, kinds: [box], why: w, seed: 3}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "set.yaml: unknown key 'procedural.seed'");
  WriteTextFile(file, "name: x\nobject: []\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "set.yaml: unknown key 'object'");
  WriteTextFile(
      file,
      "name: x\nobjects:\n  - {id: a, why: w, class: box}\n  - {id: a, why: w, class: box}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "id 'a' listed twice");
  WriteTextFile(file, "name: x\nprocedural: {count: 2, kinds: [box, torus], why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "procedural.kinds[1]");
  WriteTextFile(file, "name: x\nobjects:\n  - {id: a, why: w}\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError,
                             "set.yaml: field 'objects[0].class' is missing for object 'a'");
  WriteTextFile(file, "name: x\nobjects:\n  - {id: a, why: w, class: bottle}\n");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadObjectSet(file), InputError,
      "set.yaml: field 'objects[0].class' of object 'a': unknown object class 'bottle'");
  WriteTextFile(file, "name: [unclosed\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadObjectSet(file), InputError, "set.yaml: malformed YAML");
}

}  // namespace
}  // namespace grasp::sim
