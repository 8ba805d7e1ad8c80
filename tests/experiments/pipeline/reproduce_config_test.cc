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

TEST(LoadReproduceConfig, ReadsTheMethodRows) {
  // The shipped config: every row on the full run, the re-planning and vision rows on the quick
  // one.
  const auto shipped = grasp::testing::SourceDir() / "assets/configs/reproduce.yaml";
  EXPECT_EQ(
      NamesOf(LoadReproduceConfig(shipped, false).methods),
      (std::vector<std::string>{"random", "naive", "oracle", "replan", "paper+replan", "vision",
                                "vision+replan", "vision_random", "vision_random+replan",
                                "test_lift", "test_lift_halfway", "test_lift_random"}));
  EXPECT_EQ(NamesOf(LoadReproduceConfig(shipped, true).methods),
            (std::vector<std::string>{"replan", "paper+replan", "vision", "vision_random",
                                      "test_lift", "test_lift_random"}));
  EXPECT_EQ(LoadReproduceConfig(shipped, false).replan_attempts, 2);
  const ScopedTempDir dir;
  WriteTextFile(dir.path() / "none.yaml", "test:\n  methods: []\n  replan_attempts: 0\n");
  const ReproduceConfig none = LoadReproduceConfig(dir.path() / "none.yaml", false);
  EXPECT_TRUE(none.methods.empty());
  EXPECT_EQ(none.replan_attempts, 0);
  // The rows' descriptions come with their names (records/method_row.h).
  WriteTextFile(dir.path() / "two.yaml", "test:\n  methods: [paper+replan, naive]\n");
  const std::vector<MethodRow> two = LoadReproduceConfig(dir.path() / "two.yaml", false).methods;
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].policy, RowPolicy::kEq5);
  EXPECT_TRUE(two[0].replan_on_lost_contact);
  EXPECT_EQ(two[1].predictor, RowPredictor::kNaive);
  EXPECT_FALSE(two[1].replan_on_lost_contact);
  struct Case {
    std::string text, message;
  };
  for (const Case& c : std::vector<Case>{
           {"test:\n  methods: [random, visoin]\n",
            "field 'test.methods'[1] = 'visoin': unknown method row (known: random, naive, "
            "oracle, replan, paper+replan, vision, vision+replan, vision_random, "
            "vision_random+replan, test_lift, test_lift_halfway, test_lift_random)"},
           {"test:\n  methods: [naive, naive]\n",
            "field 'test.methods'[1] = 'naive': listed twice"},
           {"test:\n  methods: [with]\n",
            "field 'test.methods'[0] = 'with': the paper's row always runs"},
           {"test:\n  methods: random\n", "field 'test.methods' must be a list of method row"},
           {"test:\n  methods: [[random]]\n",
            "field 'test.methods' [0] = [random]: expected a row"},
           {"quick:\n  test:\n    methods: [oracel]\n",
            "field 'quick.test.methods'[0] = 'oracel': unknown method row"},
           {"test:\n  replan_attempts: -1\n", "test.replan_attempts = -1: must be >= 0"},
           {"test:\n  replan_attempts: 6\n", "test.replan_attempts = 6: must be <= 5"},
           {"test:\n  baselines: true\n", "unknown key 'test.baselines'"},
           {"test_lift:\n  height_m: 0.2\n", "test_lift.height_m = 0.200000: must be <= 0.05 m"},
           {"test_lift:\n  pause_s: 0\n",
            "test_lift.pause_s = 0.000000: must be a finite value > 0"},
           {"test_lift:\n  force_noise_n: -1\n",
            "test_lift.force_noise_n = -1.000000: must be a finite value >= 0"},
           {"test_lift:\n  max_regrasps: 9\n", "test_lift.max_regrasps = 9: must be <= 5"},
           {"test_lift:\n  lift_m: 0.01\n", "unknown key 'test_lift.lift_m'"}}) {
    SCOPED_TRACE(c.text);
    WriteTextFile(dir.path() / "bad.yaml", c.text);
    GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "bad.yaml", false), InputError,
                               c.message);
  }
}

TEST(ReproduceConfig, HashCoversTheMethodRows) {
  const ScopedTempDir dir;
  WriteTextFile(dir.path() / "a.yaml", "test:\n  methods: [random]\n");
  WriteTextFile(dir.path() / "b.yaml", "test:\n  methods: [random, replan]\n");
  WriteTextFile(dir.path() / "c.yaml", "test:\n  methods: [random]\n  replan_attempts: 3\n");
  const std::string a = LoadReproduceConfig(dir.path() / "a.yaml", false).text_hash;
  EXPECT_NE(LoadReproduceConfig(dir.path() / "b.yaml", false).text_hash, a);
  EXPECT_NE(LoadReproduceConfig(dir.path() / "c.yaml", false).text_hash, a);
}

// The names of `levels`, in order.
std::vector<std::string> Names(const std::vector<SweepLevel>& levels) {
  std::vector<std::string> names;
  for (const SweepLevel& level : levels) names.push_back(level.name);
  return names;
}

TEST(LoadReproduceConfig, ReadsTheSweepsLevels) {
  const auto file = grasp::testing::SourceDir() / "assets/configs/reproduce.yaml";
  const ReproduceConfig full = LoadReproduceConfig(file, false);
  EXPECT_EQ(Names(full.sweep.Levels()),
            (std::vector<std::string>{"cal_0mm_0deg", "cal_2mm_0p5deg", "cal_5mm_1deg",
                                      "cal_10mm_2deg", "cal_20mm_5deg"}));
  EXPECT_EQ(Names(LoadReproduceConfig(file, true).sweep.Levels()),
            (std::vector<std::string>{"cal_0mm_0deg", "cal_10mm_2deg"}));
  // A config without a sweep block has the literature's levels, as the default config does.
  const ScopedTempDir dir;
  WriteTextFile(dir.path() / "none.yaml", "base_seed: 1\n");
  EXPECT_EQ(Names(LoadReproduceConfig(dir.path() / "none.yaml", false).sweep.Levels()),
            Names(full.sweep.Levels()));
  // Every calibration level at every depth-noise scale, scale by scale.
  WriteTextFile(dir.path() / "two.yaml",
                "test: {seeds: 3}\n"
                "sweep:\n  calibration_levels: [[0, 0], [0.01, 2]]\n"
                "  depth_noise_scales: [1, 2.5]\n  objects: [024_bowl]\n  seeds: 2\n");
  const ReproduceConfig two = LoadReproduceConfig(dir.path() / "two.yaml", false);
  EXPECT_EQ(Names(two.sweep.Levels()),
            (std::vector<std::string>{"cal_0mm_0deg", "cal_10mm_2deg", "cal_0mm_0deg_depth_x2p5",
                                      "cal_10mm_2deg_depth_x2p5"}));
  EXPECT_EQ(two.sweep.Levels()[3].translation_stddev_m, 0.01);
  EXPECT_EQ(two.sweep.Levels()[3].rotation_stddev_deg, 2.0);
  EXPECT_EQ(two.sweep.Levels()[3].depth_noise_scale, 2.5);
  EXPECT_EQ(two.sweep.objects, std::vector<std::string>{"024_bowl"});
  EXPECT_EQ(two.sweep.seeds, 2);
  EXPECT_FALSE(full.sweep.seeds.has_value());  // test.seeds
}

TEST(ReproduceConfig, TheSweepBlockIsLeftOutOfTheHash) {
  // Editing the sweep (top level or quick) resumes the trained stages: the text hash is that of
  // the file without its sweep blocks, so the default config hashes as it did before it had one.
  const ScopedTempDir dir;
  const auto file = grasp::testing::SourceDir() / "assets/configs/reproduce.yaml";
  const std::string text = ReadWholeFile(file);
  const std::size_t sweep = text.find("\nsweep:");
  const std::size_t quick = text.find("\nquick:");
  const std::size_t quick_sweep = text.find("\n  sweep:", quick);
  ASSERT_NE(sweep, std::string::npos);
  ASSERT_NE(quick_sweep, std::string::npos);
  WriteTextFile(dir.path() / "without.yaml",
                text.substr(0, sweep) + text.substr(quick, quick_sweep - quick) + "\n");
  WriteTextFile(dir.path() / "edited.yaml",
                text.substr(0, sweep) + "\nsweep:\n  calibration_levels: [[0.03, 7]]" +
                    text.substr(quick, quick_sweep - quick) + "\n  sweep: {seeds: 3}\n");
  for (const bool quick_run : {false, true}) {
    const std::string hash = LoadReproduceConfig(file, quick_run).text_hash;
    EXPECT_EQ(LoadReproduceConfig(dir.path() / "without.yaml", quick_run).text_hash, hash);
    EXPECT_EQ(LoadReproduceConfig(dir.path() / "edited.yaml", quick_run).text_hash, hash);
  }
  EXPECT_EQ(Names(LoadReproduceConfig(dir.path() / "edited.yaml", false).sweep.Levels()),
            std::vector<std::string>{"cal_30mm_7deg"});
}

TEST(LoadReproduceConfig, ABadSweepIsAnErrorNamingFileAndField) {
  const ScopedTempDir dir;
  struct Case {
    std::string sweep, message;
  };
  for (const Case& c : std::vector<Case>{
           {"levels: [[0, 0]]", "unknown key 'sweep.levels'"},
           {"calibration_levels: []", "sweep.calibration_levels is empty"},
           {"depth_noise_scales: []", "sweep.depth_noise_scales is empty"},
           {"calibration_levels: [[-0.002, 0.5]]",
            "sweep.calibration_levels[0].translation_stddev_m = -0.002: must be a finite value "
            ">= 0"},
           {"calibration_levels: [[0, 0], [0.002, -1]]",
            "sweep.calibration_levels[1].rotation_stddev_deg = -1"},
           {"calibration_levels: [[0.002, .nan]]",
            "sweep.calibration_levels[0].rotation_stddev_deg = nan"},
           {"depth_noise_scales: [1, -2]", "sweep.depth_noise_scales[1] = -2"},
           {"calibration_levels: [[0.002]]",
            "field 'sweep.calibration_levels' [0] = [0.002]: expected [translation_stddev_m, "
            "rotation_stddev_deg]"},
           {"calibration_levels: [[0.002, much]]",
            "field 'sweep.calibration_levels' [0] = [0.002, much]: expected two numbers"},
           {"calibration_levels: 0.002", "field 'sweep.calibration_levels' must be a list"},
           {"depth_noise_scales: [1, x2]",
            "field 'sweep.depth_noise_scales' [1] has a bad value 'x2' (expected a number)"},
           {"calibration_levels: [[0.002, 0.5], [0.0020000001, 0.5]]",
            "sweep: two levels are named 'cal_2mm_0p5deg'"},
           {"seeds: 0", "sweep.seeds = 0: must be >= 1"},
           {"objects: [024_bowl, 024_bowl]", "sweep.objects lists '024_bowl' twice"}}) {
    SCOPED_TRACE(c.sweep);
    const auto file = dir.path() / "sweep.yaml";
    WriteTextFile(file, "sweep:\n  " + c.sweep + "\n");
    GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(file, false), InputError,
                               file.string() + ": " + c.message);
  }
  // In the quick block: an unknown key always, a bad value on a quick run.
  WriteTextFile(dir.path() / "quick.yaml", "quick:\n  sweep:\n    level: 1\n");
  GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "quick.yaml", false), InputError,
                             "unknown key 'quick.sweep.level'");
  WriteTextFile(dir.path() / "quick.yaml", "quick:\n  sweep:\n    calibration_levels: []\n");
  EXPECT_NO_THROW(LoadReproduceConfig(dir.path() / "quick.yaml", false));
  GRASP_EXPECT_THROW_MESSAGE(LoadReproduceConfig(dir.path() / "quick.yaml", true), InputError,
                             "(quick): sweep.calibration_levels is empty");
}

}  // namespace
}  // namespace grasp::cli
