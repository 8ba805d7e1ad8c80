#include "grasp_sim/common/yaml_map.h"

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using grasp::testing::ScopedTempDir;
using grasp::testing::WriteTextFile;

TEST(YamlMap, ReadsRequiredAndOptionalFields) {
  YamlMap m = YamlMap::Parse("a: 1.5\nn: 3\nflag: true\nname: x\nv: [1, 2, 3]\n", "f.yaml");
  EXPECT_EQ(m.Get<double>("a"), 1.5);
  EXPECT_EQ(m.Get<int>("n"), 3);
  EXPECT_TRUE(m.Get<bool>("flag"));
  EXPECT_EQ(m.GetOr<std::string>("name", "y"), "x");
  EXPECT_EQ(m.GetOr<std::string>("absent", "y"), "y");
  EXPECT_EQ(m.GetVector3("v"), Eigen::Vector3d(1, 2, 3));
  int kept = 7;
  m.Read("also_absent", kept);
  EXPECT_EQ(kept, 7);
  m.RejectUnknownKeys();  // every key was read
}

TEST(YamlMap, ErrorsNameTheFileAndTheField) {
  YamlMap m =
      YamlMap::Parse("a: abc\nb: -1\nsub: {x: 1}\nlist: [{k: 1}, {k: 2, j: 3}]\n", "f.yaml");
  GRASP_EXPECT_THROW_MESSAGE(m.Get<double>("a"), InputError,
                             "f.yaml: field 'a' has a bad value 'abc' (expected a number)");
  GRASP_EXPECT_THROW_MESSAGE(m.GetPositive("b"), InputError,
                             "f.yaml: field 'b' = -1 must be positive");
  GRASP_EXPECT_THROW_MESSAGE(m.Get<int>("c"), InputError, "f.yaml: missing field 'c'");
  YamlMap sub = m.Map("sub");
  GRASP_EXPECT_THROW_MESSAGE(sub.Get<int>("y"), InputError, "f.yaml: missing field 'sub.y'");
  std::vector<YamlMap> list = m.MapList("list");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].Get<int>("k"), 2);
  GRASP_EXPECT_THROW_MESSAGE(list[1].RejectUnknownKeys(), InputError,
                             "f.yaml: unknown key 'list[1].j'");
  GRASP_EXPECT_THROW_MESSAGE(m.Map("a"), InputError, "f.yaml: 'a' must be a mapping");
}

TEST(YamlMap, RejectsEveryKeyThatWasNotRead) {
  YamlMap m = YamlMap::Parse("known: 1\nunknown: 2\n", "f.yaml");
  EXPECT_EQ(m.Get<int>("known"), 1);
  GRASP_EXPECT_THROW_MESSAGE(m.RejectUnknownKeys(), InputError, "f.yaml: unknown key 'unknown'");
  // An optional key that was asked for but is absent does not make another key known.
  YamlMap n = YamlMap::Parse("tresh: 0.5\n", "g.yaml");
  double threshold = 0.5;
  n.Read("thresh", threshold);
  GRASP_EXPECT_THROW_MESSAGE(n.RejectUnknownKeys(), InputError, "g.yaml: unknown key 'tresh'");
  // A complex key is never a known one (found by fuzz_camera_config for the old reader).
  YamlMap c = YamlMap::Parse("? [a, b]\n: 1\n", "h.yaml");
  EXPECT_THROW(c.RejectUnknownKeys(), InputError);
  EXPECT_THROW(c.Keys(), InputError);
}

TEST(YamlMap, KeysMarksNamedEntriesAsRead) {
  YamlMap m = YamlMap::Parse("materials: {wood: {f: 1}, metal: {f: 2}}\n", "f.yaml");
  YamlMap materials = m.Map("materials");
  EXPECT_EQ(materials.Keys(), (std::vector<std::string>{"wood", "metal"}));
  materials.RejectUnknownKeys();
  m.RejectUnknownKeys();
}

TEST(YamlMap, BadFilesAreInputErrors) {
  const ScopedTempDir dir;
  GRASP_EXPECT_THROW_MESSAGE(YamlMap::LoadFile(dir.path() / "none.yaml"), InputError,
                             "none.yaml: file not found");
  WriteTextFile(dir.path() / "bad.yaml", "a: [1,\n");
  GRASP_EXPECT_THROW_MESSAGE(YamlMap::LoadFile(dir.path() / "bad.yaml"), InputError,
                             "bad.yaml: malformed YAML");
  WriteTextFile(dir.path() / "list.yaml", "- 1\n- 2\n");
  GRASP_EXPECT_THROW_MESSAGE(YamlMap::LoadFile(dir.path() / "list.yaml"), InputError,
                             "list.yaml: 'top level' must be a mapping");
}

}  // namespace
}  // namespace grasp::sim
