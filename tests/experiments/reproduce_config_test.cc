#include "reproduce_config.h"

#include <gtest/gtest.h>

#include <string>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ScopedTempDir;
using grasp::testing::WriteTextFile;

// ContentForHash of `text` written as `name` in `dir`.
std::string ContentOf(const ScopedTempDir& dir, const std::string& name, const std::string& text) {
  WriteTextFile(dir.path() / name, text);
  return ContentForHash(dir.path() / name);
}

TEST(ContentForHash, IgnoresYamlCommentsAndLayoutButNotValues) {
  const ScopedTempDir dir;
  const std::string flow = ContentOf(dir, "a.yaml", "x: 1   # metres\ny: [1, 2]\n");
  EXPECT_EQ(ContentOf(dir, "b.yaml", "# a header comment\nx: 1\ny:\n  - 1\n  - 2\n"), flow);
  EXPECT_NE(ContentOf(dir, "c.yaml", "x: 2\ny: [1, 2]\n"), flow);
}

TEST(ContentForHash, IgnoresXmlCommentsOnly) {
  const ScopedTempDir dir;
  const std::string robot = ContentOf(dir, "a.urdf", "<!-- v1 --><robot name=\"r\"/>\n");
  EXPECT_EQ(robot, "<robot name=\"r\"/>\n");
  EXPECT_EQ(ContentOf(dir, "b.urdf", "<!-- v2, longer --><robot name=\"r\"/><!---->\n"), robot);
  EXPECT_NE(ContentOf(dir, "c.urdf", "<robot name=\"s\"/>\n"), robot);
}

TEST(ContentForHash, BadFilesAreInputErrorsNamingThem) {
  const ScopedTempDir dir;
  WriteTextFile(dir.path() / "open.urdf", "<robot/><!-- never closed");
  WriteTextFile(dir.path() / "bad.yaml", "x: [1, 2\n");
  GRASP_EXPECT_THROW_MESSAGE(ContentForHash(dir.path() / "open.urdf"), InputError,
                             "open.urdf: unterminated comment");
  GRASP_EXPECT_THROW_MESSAGE(ContentForHash(dir.path() / "bad.yaml"), InputError,
                             "bad.yaml: bad YAML");
  GRASP_EXPECT_THROW_MESSAGE(ContentForHash(dir.path() / "missing.yaml"), InputError,
                             "missing.yaml");
}

TEST(ReproduceConfig, HashFollowsValuesNotComments) {
  const ScopedTempDir dir;
  const std::string text =
      ReadWholeFile(grasp::testing::SourceDir() / "assets/configs/reproduce.yaml");
  WriteTextFile(dir.path() / "same.yaml", "# an edited comment\n" + text);
  const std::string samples = "samples: 100";
  const std::size_t at = text.find(samples);
  ASSERT_NE(at, std::string::npos);
  WriteTextFile(dir.path() / "other.yaml",
                std::string(text).replace(at, samples.size(), "samples: 99"));
  const ReproduceConfig base =
      LoadReproduceConfig(grasp::testing::SourceDir() / "assets/configs/reproduce.yaml", false);
  EXPECT_EQ(LoadReproduceConfig(dir.path() / "same.yaml", false).text_hash, base.text_hash);
  EXPECT_NE(LoadReproduceConfig(dir.path() / "other.yaml", false).text_hash, base.text_hash);
  EXPECT_NE(LoadReproduceConfig(dir.path() / "same.yaml", true).text_hash, base.text_hash);
}

}  // namespace
}  // namespace grasp::cli
