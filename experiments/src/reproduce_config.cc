#include "reproduce_config.h"

#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"

namespace grasp::cli {
namespace {

// Reads scalar `key` of `node` into `value` if present; `where` names file and block.
template <typename T>
void Read(const YAML::Node& node, const char* key, const std::string& where, T& value) {
  if (!node) return;  // the block is absent: keep the defaults
  const YAML::Node v = node[key];
  if (!v) return;
  try {
    value = v.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(where + "." + key + ": expected a " +
                     (std::is_same_v<T, bool> ? "boolean" : "number") + ", got '" + YAML::Dump(v) +
                     "'");
  }
}

void RejectUnknown(const YAML::Node& node, const std::set<std::string>& known,
                   const std::string& where) {
  if (!node) return;
  if (!node.IsMap()) throw InputError(where + ": expected a mapping");
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (!known.count(key)) throw InputError(where + ": unknown key '" + key + "'");
  }
}

void RequireAtLeast(int value, int lo, const std::string& where) {
  if (value < lo) {
    throw InputError(where + " = " + std::to_string(value) + ": must be >= " + std::to_string(lo));
  }
}

// Applies one block (the top level or `quick:`) to `c`.
void Apply(const YAML::Node& root, const std::string& where, ReproduceConfig& c) {
  RejectUnknown(
      root, {"base_seed", "test", "training", "prototypes", "adaption", "actions", "quick"}, where);
  Read(root, "base_seed", where, c.base_seed);
  const auto test = root["test"];
  RejectUnknown(test, {"seeds", "baselines"}, where + ".test");
  Read(test, "seeds", where + ".test", c.test_seeds);
  Read(test, "baselines", where + ".test", c.baselines);
  const auto tr = root["training"];
  const std::string wt = where + ".training";
  RejectUnknown(tr,
                {"ycb_objects", "procedural_objects", "exploration_placements",
                 "exploration_grasps", "experience_placements", "holdout_every"},
                wt);
  Read(tr, "ycb_objects", wt, c.training_ycb_objects);
  Read(tr, "procedural_objects", wt, c.procedural_objects);
  Read(tr, "exploration_placements", wt, c.exploration_placements);
  Read(tr, "exploration_grasps", wt, c.exploration_grasps);
  Read(tr, "experience_placements", wt, c.experience_placements);
  Read(tr, "holdout_every", wt, c.holdout_every);
  const auto proto = root["prototypes"];
  RejectUnknown(proto, {"count"}, where + ".prototypes");
  Read(proto, "count", where + ".prototypes", c.num_prototypes);
  const auto ad = root["adaption"];
  const std::string wa = where + ".adaption";
  RejectUnknown(ad, {"stable_threshold", "samples", "max_iterations", "contact_threshold"}, wa);
  Read(ad, "stable_threshold", wa, c.adaption.stable_threshold);
  Read(ad, "samples", wa, c.adaption.num_samples);
  Read(ad, "max_iterations", wa, c.adaption.max_iterations);
  Read(ad, "contact_threshold", wa, c.adaption.contact_threshold);
  const auto ac = root["actions"];
  RejectUnknown(ac, {"approach_step_m", "lateral_step_m"}, where + ".actions");
  Read(ac, "approach_step_m", where + ".actions", c.actions.approach_step_m);
  Read(ac, "lateral_step_m", where + ".actions", c.actions.lateral_step_m);
}

void Validate(const ReproduceConfig& c, const std::string& where) {
  RequireAtLeast(c.test_seeds, 1, where + ": test.seeds");
  RequireAtLeast(c.training_ycb_objects, -1, where + ": training.ycb_objects");
  RequireAtLeast(c.procedural_objects, 0, where + ": training.procedural_objects");
  RequireAtLeast(c.exploration_placements, 1, where + ": training.exploration_placements");
  RequireAtLeast(c.exploration_grasps, 1, where + ": training.exploration_grasps");
  RequireAtLeast(c.experience_placements, 1, where + ": training.experience_placements");
  RequireAtLeast(c.holdout_every, 2, where + ": training.holdout_every");
  RequireAtLeast(c.num_prototypes, 1, where + ": prototypes.count");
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

}  // namespace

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
  YAML::Node root;
  try {
    root = YAML::Load(ReadWholeFile(file));
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": bad YAML: " + e.what());
  }
  ReproduceConfig c;
  const std::string where = file.filename().string();
  Apply(root, where, c);
  if (quick) {
    if (!root["quick"]) throw InputError(where + ": --quick needs a 'quick:' block");
    Apply(root["quick"], where + ".quick", c);
  }
  Validate(c, where);
  c.source = file.string() + (quick ? " (quick)" : "");
  std::ostringstream hash;
  hash << std::hex << HashString(CanonicalYaml(root) + (quick ? "#quick" : "#full"));
  c.text_hash = hash.str();
  return c;
}

}  // namespace grasp::cli
