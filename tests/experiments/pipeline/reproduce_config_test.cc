#include "pipeline/reproduce_config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

TEST(LoadReproduceConfig, AnUnknownKeyIsAnErrorNamingFileAndKey) {
  const ScopedTempDir dir;
  const std::string text =
      ReadWholeFile(grasp::testing::SourceDir() / "assets/configs/reproduce.yaml");
  struct Case {
    std::string anchor, inserted, key;
  };
  // The quick block is checked on a run without --quick too.
  for (const Case& c :
       std::vector<Case>{{"base_seed:", "base_sed: 1\n", "base_sed"},
                         {"  seeds:", "  seed: 1\n", "test.seed"},
                         {"  stable_threshold:", "  treshold: 0.6\n", "adaption.treshold"},
                         {"    seeds: 1", "    sedes: 1\n", "quick.test.sedes"},
                         {"\nquick:", "\nreport: true", "report"}}) {
    SCOPED_TRACE(c.key);
    std::string variant = text;
    const std::size_t at = variant.find(c.anchor);
    ASSERT_NE(at, std::string::npos) << c.anchor;
    variant.insert(at, c.inserted);
    const auto file = dir.path() / "reproduce.yaml";
    WriteTextFile(file, variant);
    for (const bool quick : {false, true}) {
      GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(file, quick), InputError,
                                 file.string() + ": unknown key '" + c.key + "'");
    }
  }
  WriteTextFile(dir.path() / "no_quick.yaml", "base_seed: 1\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "no_quick.yaml", true), InputError,
                             "no_quick.yaml: --quick needs a 'quick:' block");
  WriteTextFile(dir.path() / "bad_value.yaml", "adaption:\n  samples: many\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "bad_value.yaml", false), InputError,
                             "bad_value.yaml: field 'adaption.samples' has a bad value 'many'");
}

TEST(LoadReproduceConfig, ChoosesTheMethodPredictor) {
  const ScopedTempDir dir;
  WriteTextFile(dir.path() / "none.yaml", "base_seed: 1\n");
  EXPECT_EQ(LoadReproduceConfig(dir.path() / "none.yaml", false).method_predictor, "residual");
  WriteTextFile(dir.path() / "shift.yaml", "adaption:\n  predictor: shift\n");
  EXPECT_EQ(LoadReproduceConfig(dir.path() / "shift.yaml", false).method_predictor, "shift");
  WriteTextFile(dir.path() / "bad.yaml", "adaption:\n  predictor: gaussian\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "bad.yaml", false), InputError,
                             "adaption.predictor = 'gaussian': must be residual or shift");
}

}  // namespace
}  // namespace grasp::cli
