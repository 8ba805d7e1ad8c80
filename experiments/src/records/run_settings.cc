#include "records/run_settings.h"

#include <algorithm>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"

namespace grasp::cli {
namespace {

constexpr const char* kFormat = "grasp.run";
constexpr int kVersion = 2;
constexpr int kOldestVersion = 1;  // without "facts"

}  // namespace

void to_json(nlohmann::json& j, const RunSettings& s) {
  j = {{"format", kFormat},
       {"version", kVersion},
       {"assets_dir", s.assets_dir.string()},
       {"config_file", s.config_file.string()},
       {"quick", s.quick},
       {"ycb_dir", s.ycb_dir ? nlohmann::json(s.ycb_dir->string()) : nlohmann::json(nullptr)},
       {"config_hash", s.config_hash},
       {"stable_threshold", s.stable_threshold}};
  if (s.facts) {
    j["facts"] = {{"objects_source", s.facts->objects_source},
                  {"stand_ins", s.facts->stand_ins},
                  {"config_source", s.facts->config_source},
                  {"test_seeds", s.facts->test_seeds},
                  {"prototypes", s.facts->num_prototypes},
                  {"training_objects", s.facts->num_training_objects}};
  }
}

void from_json(const nlohmann::json& j, RunSettings& s) {
  try {
    const int version = j.at("version").is_number_integer() ? j.at("version").get<int>() : 0;
    if (j.at("format") != kFormat || version < kOldestVersion || version > kVersion) {
      throw InputError("run settings: not a " + std::string(kFormat) + " version " +
                       std::to_string(kOldestVersion) + " to " + std::to_string(kVersion) +
                       " file");
    }
    for (const auto& [key, value] : j.items()) {
      if (key != "format" && key != "version" && key != "assets_dir" && key != "config_file" &&
          key != "quick" && key != "ycb_dir" && key != "config_hash" && key != "stable_threshold" &&
          (key != "facts" || version < 2)) {
        throw InputError("run settings: unknown key '" + key + "'");
      }
    }
    s.assets_dir = j.at("assets_dir").get<std::string>();
    s.config_file = j.at("config_file").get<std::string>();
    s.quick = j.at("quick").get<bool>();
    s.ycb_dir.reset();
    if (!j.at("ycb_dir").is_null()) s.ycb_dir = j.at("ycb_dir").get<std::string>();
    s.config_hash = j.at("config_hash").get<std::string>();
    s.stable_threshold = j.at("stable_threshold").get<double>();
    s.facts.reset();
    if (version >= 2 && j.contains("facts")) {
      const nlohmann::json& f = j.at("facts");
      for (const auto& [key, value] : f.items()) {
        if (key != "objects_source" && key != "stand_ins" && key != "config_source" &&
            key != "test_seeds" && key != "prototypes" && key != "training_objects") {
          throw InputError("run settings: unknown key 'facts." + key + "'");
        }
      }
      s.facts = RunFacts{f.at("objects_source").get<std::string>(),
                         f.at("stand_ins").get<bool>(),
                         f.at("config_source").get<std::string>(),
                         f.at("test_seeds").get<int>(),
                         f.at("prototypes").get<int>(),
                         f.at("training_objects").get<int>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("run settings: ") + e.what());
  }
}

std::filesystem::path RunSettingsPath(const std::filesystem::path& out_dir) {
  return out_dir / "run.json";
}

void WriteRunSettings(const std::filesystem::path& out_dir, const RunSettings& settings) {
  const std::filesystem::path path = RunSettingsPath(out_dir);
  if (std::filesystem::exists(path)) {
    const RunSettings before = ReadRunSettings(out_dir);
    if (before.config_hash != settings.config_hash) {
      throw InputError(path.string() + ": this folder holds a run of config hash " +
                       before.config_hash + ", this run has " + settings.config_hash +
                       " (use another --out)");
    }
  }
  WriteFileAtomically(path, nlohmann::json(settings).dump(2) + "\n");
}

std::filesystem::path SnapshotDir(const std::filesystem::path& out_dir, const std::string& key) {
  std::string name = key;
  std::replace(name.begin(), name.end(), '#', '_');
  return out_dir / "snapshots" / name;
}

RunSettings ReadRunSettings(const std::filesystem::path& out_dir) {
  const std::filesystem::path path = RunSettingsPath(out_dir);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": missing (written by grasp reproduce into its --out)");
  }
  try {
    return ReadJsonFile(path).get<RunSettings>();
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

}  // namespace grasp::cli
