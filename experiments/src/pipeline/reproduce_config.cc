#include "pipeline/reproduce_config.h"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/common/yaml_map.h"

namespace grasp::cli {
namespace {

using sim::YamlMap;

void RequireAtLeast(int value, int lo, const std::string& where) {
  if (value < lo) {
    throw InputError(where + " = " + std::to_string(value) + ": must be >= " + std::to_string(lo));
  }
}

// "<name>[<i>]" (built by appending: GCC 12's -Wrestrict misfires on "[" + std::string&&).
std::string Indexed(const std::string& name, std::size_t i) {
  std::string text = name;
  text += '[';
  text += std::to_string(i);
  text += ']';
  return text;
}

// A list of numbers at `key` of the sweep block.
std::vector<double> NumberList(YamlMap& sweep, const std::string& key) {
  const YAML::Node list = sweep.Node(key);
  if (!list.IsSequence()) sweep.Fail(key, "must be a list");
  std::vector<double> values;
  for (std::size_t i = 0; i < list.size(); ++i) {
    try {
      values.push_back(list[i].as<double>());
    } catch (const YAML::Exception&) {
      YAML::Emitter text;
      text << YAML::Flow << list[i];
      sweep.Fail(key,
                 Indexed("", i) + " has a bad value '" + text.c_str() + "' (expected a number)");
    }
  }
  return values;
}

// sweep.calibration_levels: a list of [translation_stddev_m, rotation_stddev_deg].
std::vector<CalibrationLevel> CalibrationLevels(YamlMap& sweep) {
  const std::string key = "calibration_levels";
  const YAML::Node list = sweep.Node(key);
  if (!list.IsSequence())
    sweep.Fail(key, "must be a list of [translation_stddev_m, rotation_stddev_deg]");
  std::vector<CalibrationLevel> levels;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    YAML::Emitter text;
    text << YAML::Flow << item;
    const std::string where = Indexed("", i) + " = " + text.c_str();
    if (!item.IsSequence() || item.size() != 2) {
      sweep.Fail(key, where + ": expected [translation_stddev_m, rotation_stddev_deg]");
    }
    try {
      levels.push_back({item[0].as<double>(), item[1].as<double>()});
    } catch (const YAML::Exception&) {
      sweep.Fail(key, where + ": expected two numbers");
    }
  }
  return levels;
}

void ApplySweep(YamlMap& sweep, SweepConfig& c) {
  if (sweep.Has("calibration_levels")) c.calibration_levels = CalibrationLevels(sweep);
  if (sweep.Has("depth_noise_scales"))
    c.depth_noise_scales = NumberList(sweep, "depth_noise_scales");
  sweep.Read("objects", c.objects);
  if (sweep.Has("seeds")) c.seeds = sweep.Get<int>("seeds");
  if (sweep.Has("ceiling_depth")) c.ceiling_depth = sweep.Get<int>("ceiling_depth");
  sweep.RejectUnknownKeys();
}

// test.methods: a list of row names.
std::vector<std::string> MethodNames(YamlMap& test) {
  const YAML::Node list = test.Node("methods");
  if (!list.IsSequence()) test.Fail("methods", "must be a list of method row names, e.g. [random]");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar()) {
      YAML::Emitter text;
      text << YAML::Flow << list[i];
      test.Fail("methods", Indexed("", i) + " = " + text.c_str() + ": expected a row name");
    }
    names.push_back(list[i].Scalar());
  }
  return names;
}

// Applies one block (the top level or `quick:`) to `c`; every key is optional (the defaults are
// ReproduceConfig's) and every unknown one an error.
void Apply(YamlMap& m, ReproduceConfig& c) {
  m.Read("base_seed", c.base_seed);
  if (std::optional<YamlMap> test = m.OptionalMap("test")) {
    test->Read("seeds", c.test_seeds);
    if (test->Has("methods")) {
      const std::vector<std::string> names = MethodNames(*test);
      c.methods =
          MethodRowsOf(names, test->source() + ": field '" + test->FieldName("methods") + "'");
    }
    test->Read("replan_attempts", c.replan_attempts);
    test->Read("ceiling_depth", c.ceiling_depth);
    test->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> tr = m.OptionalMap("training")) {
    tr->Read("ycb_objects", c.training_ycb_objects);
    tr->Read("procedural_objects", c.procedural_objects);
    tr->Read("off_centre_objects", c.off_centre_objects);
    tr->Read("exploration_placements", c.exploration_placements);
    tr->Read("exploration_grasps", c.exploration_grasps);
    tr->Read("experience_placements", c.experience_placements);
    tr->Read("holdout_every", c.holdout_every);
    tr->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> proto = m.OptionalMap("prototypes")) {
    proto->Read("count", c.num_prototypes);
    proto->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> ad = m.OptionalMap("adaption")) {
    ad->Read("stable_threshold", c.adaption.stable_threshold);
    ad->Read("samples", c.adaption.num_samples);
    ad->Read("max_iterations", c.adaption.max_iterations);
    ad->Read("contact_threshold", c.adaption.contact_threshold);
    ad->Read("predictor", c.method_predictor);
    ad->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> ac = m.OptionalMap("actions")) {
    ac->Read("approach_step_m", c.actions.approach_step_m);
    ac->Read("lateral_step_m", c.actions.lateral_step_m);
    ac->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> t = m.OptionalMap("test_lift")) {
    t->Read("height_m", c.test_lift.lift.height_m);
    t->Read("pause_s", c.test_lift.lift.pause_s);
    t->Read("rest_window_s", c.test_lift.lift.rest_window_s);
    t->Read("force_noise_n", c.test_lift.lift.force_noise_n);
    t->Read("torque_noise_n_m", c.test_lift.lift.torque_noise_n_m);
    t->Read("force_bias_n", c.test_lift.lift.force_bias_n);
    t->Read("torque_bias_n_m", c.test_lift.lift.torque_bias_n_m);
    t->Read("max_regrasps", c.test_lift.max_regrasps);
    t->Read("rotation_label_deg", c.test_lift.rotation_label_deg);
    t->Read("translation_label_m", c.test_lift.translation_label_m);
    t->Read("min_force_n", c.test_lift.min_force_n);
    t->Read("regrasp_margin_m", c.test_lift.regrasp_margin_m);
    t->RejectUnknownKeys();
  }
  if (std::optional<YamlMap> sweep = m.OptionalMap("sweep")) ApplySweep(*sweep, c.sweep);
}

// A finite value >= 0 of the sweep, named "sweep.<field>".
void RequireNonNegative(double value, const std::string& where, const std::string& field) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream text;
    text << where << ": sweep." << field << " = " << value << ": must be a finite value >= 0";
    throw InputError(text.str());
  }
}

void ValidateSweep(const SweepConfig& s, const std::string& where) {
  if (s.calibration_levels.empty()) {
    throw InputError(where + ": sweep.calibration_levels is empty: list at least one level");
  }
  if (s.depth_noise_scales.empty()) {
    throw InputError(where +
                     ": sweep.depth_noise_scales is empty: list at least one scale (1.0: "
                     "camera.yaml's noise)");
  }
  for (std::size_t i = 0; i < s.calibration_levels.size(); ++i) {
    const std::string at = Indexed("calibration_levels", i);
    RequireNonNegative(s.calibration_levels[i].translation_stddev_m, where,
                       at + ".translation_stddev_m");
    RequireNonNegative(s.calibration_levels[i].rotation_stddev_deg, where,
                       at + ".rotation_stddev_deg");
  }
  for (std::size_t i = 0; i < s.depth_noise_scales.size(); ++i) {
    RequireNonNegative(s.depth_noise_scales[i], where, Indexed("depth_noise_scales", i));
  }
  if (s.seeds) RequireAtLeast(*s.seeds, 1, where + ": sweep.seeds");
  if (s.ceiling_depth) {
    RequireAtLeast(*s.ceiling_depth, 0, where + ": sweep.ceiling_depth");
    if (*s.ceiling_depth > 3)
      throw InputError(where + ": sweep.ceiling_depth = " + std::to_string(*s.ceiling_depth) +
                       ": must be <= 3");
  }
  std::map<std::string, int> seen;
  for (const std::string& id : s.objects) {
    if (seen[id]++ == 1) throw InputError(where + ": sweep.objects lists '" + id + "' twice");
  }
  std::map<std::string, int> names;
  for (const SweepLevel& level : s.Levels()) {
    if (names[level.name]++ == 1) {
      throw InputError(where + ": sweep: two levels are named '" + level.name +
                       "' (the same settings to 6 significant digits): list each level once");
    }
  }
}

void Validate(const ReproduceConfig& c, const std::string& where) {
  RequireAtLeast(c.test_seeds, 1, where + ": test.seeds");
  RequireAtLeast(c.replan_attempts, 0, where + ": test.replan_attempts");
  if (c.replan_attempts > 5) {  // each re-plan is a retract, a view and a grasp per row
    throw InputError(where + ": test.replan_attempts = " + std::to_string(c.replan_attempts) +
                     ": must be <= 5");
  }
  RequireAtLeast(c.ceiling_depth, 0, where + ": test.ceiling_depth");
  if (c.ceiling_depth > 3) {  // |A|^depth tries per failure: 4^3 = 64 is already a long run
    throw InputError(where + ": test.ceiling_depth = " + std::to_string(c.ceiling_depth) +
                     ": must be <= 3");
  }
  const TestLiftSettings& t = c.test_lift;
  for (const auto& [value, field] :
       std::vector<std::pair<double, std::string>>{{t.lift.height_m, "height_m"},
                                                   {t.lift.pause_s, "pause_s"},
                                                   {t.lift.rest_window_s, "rest_window_s"},
                                                   {t.rotation_label_deg, "rotation_label_deg"},
                                                   {t.translation_label_m, "translation_label_m"},
                                                   {t.min_force_n, "min_force_n"}}) {
    if (!std::isfinite(value) || !(value > 0.0)) {
      throw InputError(where + ": test_lift." + field + " = " + std::to_string(value) +
                       ": must be a finite value > 0");
    }
  }
  for (const auto& [value, field] :
       std::vector<std::pair<double, std::string>>{{t.lift.force_noise_n, "force_noise_n"},
                                                   {t.lift.torque_noise_n_m, "torque_noise_n_m"},
                                                   {t.lift.force_bias_n, "force_bias_n"},
                                                   {t.lift.torque_bias_n_m, "torque_bias_n_m"},
                                                   {t.regrasp_margin_m, "regrasp_margin_m"}}) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InputError(where + ": test_lift." + field + " = " + std::to_string(value) +
                       ": must be a finite value >= 0");
    }
  }
  if (t.lift.height_m > 0.05) {  // a test lift, not the lift test
    throw InputError(where + ": test_lift.height_m = " + std::to_string(t.lift.height_m) +
                     ": must be <= 0.05 m");
  }
  RequireAtLeast(t.max_regrasps, 0, where + ": test_lift.max_regrasps");
  if (t.max_regrasps > 5) {
    throw InputError(where + ": test_lift.max_regrasps = " + std::to_string(t.max_regrasps) +
                     ": must be <= 5");
  }
  RequireAtLeast(c.training_ycb_objects, -1, where + ": training.ycb_objects");
  RequireAtLeast(c.procedural_objects, 0, where + ": training.procedural_objects");
  RequireAtLeast(c.off_centre_objects, 0, where + ": training.off_centre_objects");
  RequireAtLeast(c.exploration_placements, 1, where + ": training.exploration_placements");
  RequireAtLeast(c.exploration_grasps, 1, where + ": training.exploration_grasps");
  RequireAtLeast(c.experience_placements, 1, where + ": training.experience_placements");
  RequireAtLeast(c.holdout_every, 2, where + ": training.holdout_every");
  RequireAtLeast(c.num_prototypes, 1, where + ": prototypes.count");
  if (c.method_predictor != "residual" && c.method_predictor != "shift") {
    throw InputError(where + ": adaption.predictor = '" + c.method_predictor +
                     "': must be residual or shift");
  }
  ValidateSweep(c.sweep, where);
  try {
    c.adaption.Validate();
    c.actions.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
}

// A YAML tree as text, independent of the file's comments, layout and flow/block style.
void CanonicalYaml(const YAML::Node& node, std::string& out) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      out += std::to_string(node.Scalar().size()) + ":" + node.Scalar();
      break;
    case YAML::NodeType::Sequence:
      out += "[";
      for (const YAML::Node& item : node) {
        CanonicalYaml(item, out);
        out += ",";
      }
      out += "]";
      break;
    case YAML::NodeType::Map:
      out += "{";
      for (const auto& entry : node) {
        CanonicalYaml(entry.first, out);
        out += "=";
        CanonicalYaml(entry.second, out);
        out += ",";
      }
      out += "}";
      break;
    default:  // Null or Undefined
      out += "~";
  }
}

std::string CanonicalYaml(const YAML::Node& node) {
  std::string out;
  CanonicalYaml(node, out);
  return out;
}

// The config's tree without its `sweep:` blocks (top level and quick), for the text hash.
YAML::Node WithoutSweep(YAML::Node tree) {
  if (!tree.IsMap()) return tree;
  tree.remove("sweep");
  const YAML::Node& read = tree;
  if (read["quick"] && read["quick"].IsMap()) {
    YAML::Node quick = tree["quick"];
    quick.remove("sweep");
  }
  return tree;
}

}  // namespace

std::vector<SweepLevel> SweepConfig::Levels() const {
  std::vector<SweepLevel> levels;
  for (const double scale : depth_noise_scales) {
    for (const CalibrationLevel& c : calibration_levels) {
      levels.push_back(MakeSweepLevel(c.translation_stddev_m, c.rotation_stddev_deg, scale));
    }
  }
  return levels;
}

std::string ContentForHash(const std::filesystem::path& file) {
  const std::string text = ReadWholeFile(file);
  const std::string ext = file.extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    try {
      return CanonicalYaml(YAML::Load(text));
    } catch (const YAML::Exception& e) {
      throw InputError(file.string() + ": bad YAML: " + e.what());
    }
  }
  if (ext != ".urdf" && ext != ".xml") return text;
  std::string content;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t open = text.find("<!--", at);
    content += text.substr(at, open == std::string::npos ? std::string::npos : open - at);
    if (open == std::string::npos) break;
    const std::size_t close = text.find("-->", open + 4);
    if (close == std::string::npos) throw InputError(file.string() + ": unterminated comment");
    at = close + 3;
  }
  return content;
}

ReproduceConfig LoadReproduceConfig(const std::filesystem::path& file, bool quick) {
  YamlMap root = YamlMap::LoadFile(file);
  ReproduceConfig c;
  Apply(root, c);
  // The quick block is read (and so checked) whether or not this run is a quick one.
  std::optional<YamlMap> quick_block = root.OptionalMap("quick");
  root.RejectUnknownKeys();
  ReproduceConfig quick_config = c;
  if (quick_block) {
    Apply(*quick_block, quick_config);
    quick_block->RejectUnknownKeys();
  }
  if (quick) {
    if (!quick_block) throw InputError(file.string() + ": --quick needs a 'quick:' block");
    c = quick_config;
  }
  const std::string where = file.string() + (quick ? " (quick)" : "");
  Validate(c, where);
  c.source = file.string() + (quick ? " (quick)" : "");
  // The sweep's settings are left out: each sweep level's hash carries its own
  // (pipeline/sweep_stage.h), so editing the sweep resumes the trained stages.
  std::ostringstream hash;
  hash << std::hex
       << HashString(CanonicalYaml(WithoutSweep(YAML::Load(ReadWholeFile(file)))) +
                     (quick ? "#quick" : "#full"));
  c.text_hash = hash.str();
  return c;
}

}  // namespace grasp::cli
