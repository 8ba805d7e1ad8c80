#pragma once
/// @file
/// The settings of `grasp reproduce` (assets/configs/reproduce.yaml documents every value).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/grasp_adapter.h"
#include "records/method_row.h"
#include "records/sweep_level.h"
#include "trials/test_lift_steps.h"

namespace grasp::cli {

/// One hand calibration level of the sweep (scene.yaml's calibration_error).
struct CalibrationLevel {
  double translation_stddev_m = 0.0;  ///< per-axis std of the position error [m]
  double rotation_stddev_deg = 0.0;   ///< per-axis std of the orientation error [deg]
};

/// `grasp sweep`'s settings (the config's `sweep:` block). They shape only the sweep levels'
/// trials, whose config hashes carry them (pipeline/sweep_stage.h), so they are left out of the
/// run's text_hash: editing the sweep never retrains the models.
struct SweepConfig {
  /// The literature's levels (docs/experiment.md, "Sweep"): none; a good industrial
  /// calibration; what hand-eye tools promise; a typical RealSense lab setup; a bad calibration.
  std::vector<CalibrationLevel> calibration_levels = {
      {0.0, 0.0}, {0.002, 0.5}, {0.005, 1.0}, {0.010, 2.0}, {0.020, 5.0}};
  /// Factors on the depth camera's noise sigmas; every calibration level runs at every scale.
  std::vector<double> depth_noise_scales = {1.0};
  /// The test objects swept (empty: every test object).
  std::vector<std::string> objects;
  /// Seeds per object (nullopt: test.seeds): the test stage's seed indices 0..seeds-1.
  std::optional<int> seeds;
  /// The ceiling depth of the sweep's trials (nullopt: test.ceiling_depth).
  std::optional<int> ceiling_depth;

  /// The levels in the order they run: for each depth-noise scale, each calibration level.
  std::vector<SweepLevel> Levels() const;
};

struct ReproduceConfig {
  std::uint64_t base_seed = 2016;
  // test
  int test_seeds = 5;
  /// The method rows beside the paper's (test.methods; records/method_row.h), in order.
  std::vector<MethodRow> methods = MethodRowsOf({"random", "naive", "oracle"}, "ReproduceConfig");
  int replan_attempts = 2;  ///< re-plans per re-planning row and trial (test.replan_attempts)
  int ceiling_depth = 2;    ///< the action set's ceiling: sequences up to this long (0: none)
  // training
  int training_ycb_objects = -1;  ///< -1: all
  int procedural_objects = 40;
  /// Long shapes with their mass off centre (training_set.yaml's `off_centre:` block).
  int off_centre_objects = 24;
  int exploration_placements = 2;
  int exploration_grasps = 6;
  int experience_placements = 4;
  int holdout_every = 5;
  // method
  int num_prototypes = 8;
  GraspAdapterSettings adaption;
  /// The method's predictor g (docs/prediction.md): "residual" or "shift".
  std::string method_predictor = "residual";
  ActionSetSettings actions;
  /// The test lift of the experience and the test-lift rows (`test_lift:`; docs/test_lift.md);
  /// its contact_threshold is adaption.contact_threshold.
  TestLiftSettings test_lift;
  SweepConfig sweep;

  std::string source;  ///< the file it came from (and "+quick")
  /// Hash of the file's content (ContentForHash) without its `sweep:` blocks, and the quick flag.
  std::string text_hash;
};

/// The content of a config or asset file as far as it shapes results, for the config hash: YAML
/// re-emitted from its parsed tree and XML without its comments, so editing a comment or the
/// layout does not stop a run from resuming; any other file as it is. Throws InputError naming
/// the file if it cannot be read or parsed.
std::string ContentForHash(const std::filesystem::path& file);

/// Reads `file`; with `quick`, applies its `quick:` block on top. Throws InputError naming the
/// file and key for a missing file, bad YAML, an unknown key or a value out of range (for
/// test.methods: a name no row has, a name listed twice, "with"; for the sweep: an empty list, a
/// level that is not two numbers, a negative or non-finite value, two levels of one name).
ReproduceConfig LoadReproduceConfig(const std::filesystem::path& file, bool quick);

}  // namespace grasp::cli
