#include "summary/class_summary.h"

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "batch/trial_log.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/objects/object_set.h"
#include "summary/summary.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Rate(int stable, int n) { return n > 0 ? json(static_cast<double>(stable) / n) : json(); }

// The class names in table order: the five of sim::ObjectClass, then "unknown".
std::vector<std::string> ClassNames() {
  std::vector<std::string> names;
  for (sim::ObjectClass c : sim::kObjectClasses) names.push_back(sim::ToString(c));
  names.push_back(kUnknownClass);
  return names;
}

// The lines of a canonical stage file (experience.jsonl, exploration.jsonl), in key order.
std::vector<json> StageLines(const fs::path& path) {
  std::vector<json> lines;
  for (auto& entry : ReadTrialLog(path).trials) lines.push_back(std::move(entry.second));
  return lines;
}

// The text field `key` of a stage line, or "" when it is absent or not a text.
std::string TextField(const json& line, const char* key) {
  const auto it = line.find(key);
  return it != line.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// A stage line's "object". @throws InputError when it has none.
std::string ObjectOf(const json& line, const std::string& file) {
  const std::string object = TextField(line, "object");
  if (object.empty()) {
    throw InputError(file + ": line '" + TextField(line, "key") + "' has no text field 'object'");
  }
  return object;
}

}  // namespace

ObjectClassOf LoadObjectClasses(const fs::path& objects_dir) {
  auto sets = std::make_shared<std::vector<sim::ObjectSet>>();
  sets->push_back(sim::LoadObjectSet(objects_dir / "test_set.yaml"));
  sets->push_back(sim::LoadObjectSet(objects_dir / "training_set.yaml"));
  return [sets](const std::string& id) {
    const std::optional<sim::ObjectClass> c = sim::FindObjectClass(*sets, id);
    return c ? sim::ToString(*c) : std::string(kUnknownClass);
  };
}

json PerObjectJson(const std::vector<PairedTrialRecord>& records, const ObjectClassOf& class_of) {
  json per_object = json::object();
  for (const PairedTrialRecord& trial : records) {
    json& row = per_object[trial.object];
    if (row.is_null()) {
      row = {
          {"class", class_of(trial.object)}, {"n", 0}, {"stable_without", 0}, {"stable_with", 0}};
    }
    if (!IsCountedTrial(trial)) continue;
    row["n"] = row["n"].get<int>() + 1;
    if (trial.without == BranchOutcome::kStable) {
      row["stable_without"] = row["stable_without"].get<int>() + 1;
    }
    if (trial.with.outcome == BranchOutcome::kStable) {
      row["stable_with"] = row["stable_with"].get<int>() + 1;
    }
  }
  return per_object;
}

json PerClassJson(const json& per_object) {
  struct Tally {
    int objects = 0, n = 0, without = 0, with = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const auto& [id, row] : per_object.items()) {
    Tally& t = tallies[row.at("class").get<std::string>()];
    ++t.objects;
    t.n += row.at("n").get<int>();
    t.without += row.at("stable_without").get<int>();
    t.with += row.at("stable_with").get<int>();
  }
  json per_class = json::object();
  for (const std::string& name : ClassNames()) {
    if (name == kUnknownClass && tallies.count(name) == 0) continue;
    const Tally& t = tallies[name];
    per_class[name] = {{"objects", t.objects},
                       {"n", t.n},
                       {"stable_without", t.without},
                       {"stable_with", t.with},
                       {"rate_without", Rate(t.without, t.n)},
                       {"rate_with", Rate(t.with, t.n)}};
  }
  return per_class;
}

json HeldOutTrainingJson(const std::vector<std::string>& held_out,
                         const std::vector<json>& experience_lines, const ObjectClassOf& class_of) {
  json per_object = json::object();
  for (const std::string& id : held_out) {
    per_object[id] = {{"class", class_of(id)}, {"n", 0}, {"stable", 0}, {"not_counted", 0}};
  }
  for (const json& line : experience_lines) {
    const std::string object = ObjectOf(line, "experience.jsonl");
    if (!per_object.contains(object)) continue;  // a training object, not held out
    json& row = per_object[object];
    const std::string label = TextField(line, "label0");
    if (TextField(line, "status") != "ok" || label.empty() || label == "sim_fault") {
      row["not_counted"] = row["not_counted"].get<int>() + 1;
      continue;
    }
    row["n"] = row["n"].get<int>() + 1;
    if (label == "stable") row["stable"] = row["stable"].get<int>() + 1;
  }
  std::map<std::string, std::pair<int, std::pair<int, int>>> tallies;  // objects, (n, stable)
  int n = 0, stable = 0;
  for (const auto& [id, row] : per_object.items()) {
    auto& t = tallies[row.at("class").get<std::string>()];
    ++t.first;
    t.second.first += row.at("n").get<int>();
    t.second.second += row.at("stable").get<int>();
    n += row.at("n").get<int>();
    stable += row.at("stable").get<int>();
  }
  json per_class = json::object();
  for (const std::string& name : ClassNames()) {
    if (name == kUnknownClass && tallies.count(name) == 0) continue;
    const auto& [objects, counts] = tallies[name];
    per_class[name] = {{"objects", objects},
                       {"n", counts.first},
                       {"stable", counts.second},
                       {"rate", Rate(counts.second, counts.first)}};
  }
  return {
      {"objects", held_out},
      {"per_object", per_object},
      {"per_class", per_class},
      {"total",
       {{"objects", held_out.size()}, {"n", n}, {"stable", stable}, {"rate", Rate(stable, n)}}}};
}

json ExplorationByClassJson(const std::vector<json>& exploration_lines,
                            const ObjectClassOf& class_of) {
  struct Tally {
    std::set<std::string> objects;
    int grasps = 0, stable = 0, sim_fault = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const json& line : exploration_lines) {
    const std::string object = ObjectOf(line, "exploration.jsonl");
    if (TextField(line, "status") != "ok") continue;
    Tally& t = tallies[class_of(object)];
    t.objects.insert(object);
    const auto grasps = line.find("grasps");
    if (grasps == line.end() || !grasps->is_array()) continue;
    for (const json& grasp : *grasps) {
      const std::string outcome = TextField(grasp, "outcome");
      if (outcome == "sim_fault") {
        ++t.sim_fault;
        continue;
      }
      ++t.grasps;
      if (outcome == "stable") ++t.stable;
    }
  }
  json by_class = json::object();
  for (const std::string& name : ClassNames()) {
    const auto it = tallies.find(name);
    if (it == tallies.end()) continue;
    const Tally& t = it->second;
    by_class[name] = {{"objects", t.objects.size()},
                      {"grasps", t.grasps},
                      {"stable", t.stable},
                      {"rate", Rate(t.stable, t.grasps)},
                      {"sim_fault", t.sim_fault}};
  }
  return by_class;
}

void AddClassSummary(const std::vector<PairedTrialRecord>& records, const fs::path& run_dir,
                     const ObjectClassOf& class_of, json& summary) {
  summary["per_object"] = PerObjectJson(records, class_of);
  summary["per_class"] = PerClassJson(summary["per_object"]);

  const fs::path report = run_dir / "training_report.json";
  const fs::path experience = run_dir / "experience.jsonl";
  if (!fs::exists(report)) {
    summary["held_out_training"] = {{"absent", "no training_report.json in the run folder"}};
  } else if (!fs::exists(experience)) {
    summary["held_out_training"] = {{"absent", "no experience.jsonl in the run folder"}};
  } else {
    const json held = ReadJsonFile(report).value("held_out_objects", json::array());
    if (!held.is_array()) {
      throw InputError(report.string() + ": field 'held_out_objects': not a list of ids");
    }
    std::vector<std::string> ids;
    for (const json& id : held) {
      if (!id.is_string()) {
        throw InputError(report.string() + ": field 'held_out_objects': not a list of ids");
      }
      ids.push_back(id.get<std::string>());
    }
    summary["held_out_training"] = HeldOutTrainingJson(ids, StageLines(experience), class_of);
  }

  const fs::path exploration = run_dir / "exploration.jsonl";
  summary["exploration_by_class"] =
      fs::exists(exploration) ? ExplorationByClassJson(StageLines(exploration), class_of)
                              : json{{"absent", "no exploration.jsonl in the run folder"}};
}

std::string FormatClassTable(const json& summary) {
  const json& per_class = summary.at("per_class");
  const json& held = summary.at("held_out_training");
  const bool with_held = !held.contains("absent");
  std::string out;
  char row[200];
  std::snprintf(row, sizeof(row), "%-16s %7s %7s %15s %15s %17s\n", "class", "objects", "trials",
                "stable without", "stable with", "held-out planned");
  out += row;
  const auto percent = [](int stable, int n) {
    char text[40];
    if (n == 0) return std::string("-");
    std::snprintf(text, sizeof(text), "%d (%.0f%%)", stable, 100.0 * stable / n);
    return std::string(text);
  };
  const auto held_cell = [&](const json& counts) {
    if (!with_held || counts.is_null() || counts.at("n").get<int>() == 0) return std::string("-");
    return std::to_string(counts.at("stable").get<int>()) + "/" +
           std::to_string(counts.at("n").get<int>());
  };
  int objects = 0, n = 0, without = 0, with = 0;
  for (const std::string& name : ClassNames()) {  // table order, not the JSON's sorted keys
    if (!per_class.contains(name)) continue;
    const json& c = per_class.at(name);
    const int rn = c.at("n").get<int>();
    std::snprintf(row, sizeof(row), "%-16s %7d %7d %15s %15s %17s\n", name.c_str(),
                  c.at("objects").get<int>(), rn,
                  percent(c.at("stable_without").get<int>(), rn).c_str(),
                  percent(c.at("stable_with").get<int>(), rn).c_str(),
                  held_cell(with_held ? held.at("per_class").value(name, json()) : json()).c_str());
    out += row;
    objects += c.at("objects").get<int>();
    n += rn;
    without += c.at("stable_without").get<int>();
    with += c.at("stable_with").get<int>();
  }
  std::snprintf(row, sizeof(row), "%-16s %7d %7d %15s %15s %17s\n", "total", objects, n,
                percent(without, n).c_str(), percent(with, n).c_str(),
                held_cell(with_held ? held.at("total") : json()).c_str());
  out += row;
  return out;
}

}  // namespace grasp::cli
