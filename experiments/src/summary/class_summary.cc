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
#include "records/training_report.h"
#include "summary/summary.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Rate(int stable, int n) { return n > 0 ? json(static_cast<double>(stable) / n) : json(); }

// The records of a canonical stage file (experience.jsonl, exploration.jsonl), in key order.
template <typename Record, typename Read>
std::vector<Record> StageRecords(const fs::path& path, Read read) {
  std::vector<Record> records;
  for (const auto& [key, line] : ReadTrialLog(path).trials) {
    records.push_back(read(line, path.string()));
  }
  return records;
}

}  // namespace

std::vector<std::string> ClassNames() {
  std::vector<std::string> names;
  for (sim::ObjectClass c : sim::kObjectClasses) names.push_back(sim::ToString(c));
  names.push_back(kUnknownClass);
  return names;
}

ObjectClassOf LoadObjectClasses(const fs::path& objects_dir) {
  auto sets = std::make_shared<std::vector<sim::ObjectSet>>();
  sets->push_back(sim::LoadObjectSet(objects_dir / "test_set.yaml"));
  sets->push_back(sim::LoadObjectSet(objects_dir / "training_set.yaml"));
  return [sets](const std::string& id) {
    const std::optional<sim::ObjectClass> c = sim::FindObjectClass(*sets, id);
    return c ? sim::ToString(*c) : std::string(kUnknownClass);
  };
}

std::map<std::string, ObjectTally> PerObjectTallies(const std::vector<PairedTrialRecord>& records,
                                                    const ObjectClassOf& class_of) {
  std::map<std::string, ObjectTally> per_object;
  for (const PairedTrialRecord& trial : records) {
    auto [it, added] = per_object.try_emplace(trial.object);
    if (added) it->second.object_class = class_of(trial.object);
    if (!IsCountedTrial(trial)) continue;
    ObjectTally& t = it->second;
    ++t.n;
    t.stable_without += trial.without == BranchOutcome::kStable ? 1 : 0;
    t.stable_with += trial.with.outcome == BranchOutcome::kStable ? 1 : 0;
  }
  return per_object;
}

json PerObjectJson(const std::map<std::string, ObjectTally>& per_object) {
  json out = json::object();
  for (const auto& [id, t] : per_object) {
    out[id] = {{"class", t.object_class},
               {"n", t.n},
               {"stable_without", t.stable_without},
               {"stable_with", t.stable_with}};
  }
  return out;
}

json PerClassJson(const std::map<std::string, ObjectTally>& per_object) {
  struct Tally {
    int objects = 0, n = 0, without = 0, with = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const auto& [id, row] : per_object) {
    Tally& t = tallies[row.object_class];
    ++t.objects;
    t.n += row.n;
    t.without += row.stable_without;
    t.with += row.stable_with;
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
                         const std::vector<ExperienceRecord>& experience,
                         const ObjectClassOf& class_of) {
  struct Tally {
    std::string object_class;
    int n = 0, stable = 0, not_counted = 0;
  };
  std::map<std::string, Tally> per_object;
  for (const std::string& id : held_out) per_object[id].object_class = class_of(id);
  for (const ExperienceRecord& r : experience) {
    const auto it = per_object.find(r.header.object);
    if (it == per_object.end()) continue;  // a training object, not held out
    Tally& t = it->second;
    if (r.header.status != "ok" || !r.initial || r.initial->label == sim::GraspStatus::kSimFault) {
      ++t.not_counted;
      continue;
    }
    ++t.n;
    t.stable += r.initial->label == sim::GraspStatus::kStable ? 1 : 0;
  }
  struct ClassTally {
    int objects = 0, n = 0, stable = 0;
  };
  std::map<std::string, ClassTally> classes;
  int n = 0, stable = 0;
  json objects = json::object();
  for (const auto& [id, t] : per_object) {
    objects[id] = {{"class", t.object_class},
                   {"n", t.n},
                   {"stable", t.stable},
                   {"not_counted", t.not_counted}};
    ClassTally& c = classes[t.object_class];
    ++c.objects;
    c.n += t.n;
    c.stable += t.stable;
    n += t.n;
    stable += t.stable;
  }
  json per_class = json::object();
  for (const std::string& name : ClassNames()) {
    if (name == kUnknownClass && classes.count(name) == 0) continue;
    const ClassTally& c = classes[name];
    per_class[name] = {
        {"objects", c.objects}, {"n", c.n}, {"stable", c.stable}, {"rate", Rate(c.stable, c.n)}};
  }
  return {
      {"objects", held_out},
      {"per_object", objects},
      {"per_class", per_class},
      {"total",
       {{"objects", held_out.size()}, {"n", n}, {"stable", stable}, {"rate", Rate(stable, n)}}}};
}

json ExplorationByClassJson(const std::vector<ExplorationRecord>& exploration,
                            const ObjectClassOf& class_of) {
  struct Tally {
    std::set<std::string> objects;
    int grasps = 0, stable = 0, sim_fault = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const ExplorationRecord& r : exploration) {
    if (r.header.status != "ok") continue;
    Tally& t = tallies[class_of(r.header.object)];
    t.objects.insert(r.header.object);
    for (const ExplorationGraspRecord& grasp : r.grasps) {
      if (grasp.outcome == sim::GraspStatus::kSimFault) {
        ++t.sim_fault;
        continue;
      }
      ++t.grasps;
      t.stable += grasp.outcome == sim::GraspStatus::kStable ? 1 : 0;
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
                     const std::optional<TrainingReport>& training, const ObjectClassOf& class_of,
                     json& summary) {
  const std::map<std::string, ObjectTally> per_object = PerObjectTallies(records, class_of);
  summary["per_object"] = PerObjectJson(per_object);
  summary["per_class"] = PerClassJson(per_object);

  const fs::path experience = run_dir / "experience.jsonl";
  if (!training) {
    summary["held_out_training"] = {{"absent", "no training_report.json in the run folder"}};
  } else if (!fs::exists(experience)) {
    summary["held_out_training"] = {{"absent", "no experience.jsonl in the run folder"}};
  } else {
    summary["held_out_training"] = HeldOutTrainingJson(
        training->held_out_objects,
        StageRecords<ExperienceRecord>(experience, ReadExperienceRecord), class_of);
  }

  const fs::path exploration = run_dir / "exploration.jsonl";
  summary["exploration_by_class"] =
      fs::exists(exploration)
          ? ExplorationByClassJson(
                StageRecords<ExplorationRecord>(exploration, ReadExplorationRecord), class_of)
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

std::string FormatMethodsTable(const json& summary) {
  if (!summary.contains("methods") || !summary.contains("per_class")) return "";
  const json& methods = summary.at("methods");
  const json& per_class = summary.at("per_class");
  std::vector<std::string> rows;
  if (summary.contains("decomposition") && summary.at("decomposition").contains("rows")) {
    rows = summary.at("decomposition").at("rows").get<std::vector<std::string>>();
  } else {
    for (const auto& [name, row] : methods.items()) rows.push_back(name);
  }
  std::vector<std::string> classes;
  for (const std::string& name : ClassNames()) {
    if (per_class.contains(name)) classes.push_back(name);
  }
  const auto cell = [](int stable, int n) {
    return std::to_string(stable) + "/" + std::to_string(n);
  };
  const auto p_value = [](const json& row, const char* test) {
    if (!row.contains(test)) return std::string("-");
    char text[24];
    std::snprintf(text, sizeof(text), "%.3g", row.at(test).at("p_value").get<double>());
    return std::string(text);
  };
  std::string out =
      "method rows (stable/n per class and in total; exact McNemar p of the total against "
      "without and against the row's random row, random or vision_random):\n";
  char text[64];
  std::snprintf(text, sizeof(text), "%-21s", "row");
  out += text;
  for (const std::string& c : classes) {
    std::snprintf(text, sizeof(text), " %14s", c.c_str());
    out += text;
  }
  std::snprintf(text, sizeof(text), " %9s %12s %12s\n", "total", "p(without)", "p(random)");
  out += text;
  int n = 0, without = 0;
  std::snprintf(text, sizeof(text), "%-21s", "without");
  out += text;
  for (const std::string& c : classes) {
    const json& counts = per_class.at(c);
    n += counts.at("n").get<int>();
    without += counts.at("stable_without").get<int>();
    std::snprintf(text, sizeof(text), " %14s",
                  cell(counts.at("stable_without").get<int>(), counts.at("n").get<int>()).c_str());
    out += text;
  }
  std::snprintf(text, sizeof(text), " %9s %12s %12s\n", cell(without, n).c_str(), "-", "-");
  out += text;
  for (const std::string& name : rows) {
    if (!methods.contains(name)) continue;
    const json& row = methods.at(name);
    std::snprintf(text, sizeof(text), "%-21s", name.c_str());
    out += text;
    for (const std::string& c : classes) {
      const json counts = row.at("per_class").value(c, json());
      const std::string value =
          counts.is_null() ? "-" : cell(counts.at("stable").get<int>(), counts.at("n").get<int>());
      std::snprintf(text, sizeof(text), " %14s", value.c_str());
      out += text;
    }
    const json& total = row.at("total");
    std::snprintf(text, sizeof(text), " %9s %12s %12s\n",
                  cell(total.at("stable").get<int>(), total.at("n").get<int>()).c_str(),
                  p_value(row, "mcnemar_vs_without").c_str(),
                  p_value(row, "mcnemar_vs_random").c_str());
    out += text;
  }
  // Each row's own estimate of the initial grasps that touch with a pad (trial_stats.py's
  // touching_auc, touching_ece and touching_p_in_cluster for the paper's).
  out +=
      "row estimates (the initial grasps touching a pad, against the outcome without: ROC AUC, "
      "ECE, estimates in a cluster at a bias):\n";
  std::snprintf(text, sizeof(text), "%-21s %9s %7s %7s %10s\n", "row", "touching", "AUC", "ECE",
                "clustered");
  out += text;
  const auto figure = [](const json& v) {
    if (v.is_null()) return std::string("-");
    char number[24];
    std::snprintf(number, sizeof(number), "%.3f", v.get<double>());
    return std::string(number);
  };
  for (const std::string& name : rows) {
    if (!methods.contains(name) || !methods.at(name).contains("estimate")) continue;
    const json& e = methods.at(name).at("estimate");
    if (e.at("touching").get<int>() == 0) continue;
    std::snprintf(text, sizeof(text), "%-21s %9d %7s %7s %10d\n", name.c_str(),
                  e.at("touching").get<int>(), figure(e.at("roc_auc")).c_str(),
                  figure(e.at("ece")).c_str(), e.at("clustered").get<int>());
    out += text;
  }
  // The test-lift rows lift before they decide (docs/test_lift.md): their test lifts, the
  // regrasps after them, the objects they dropped, and the detector against the truth.
  bool header = false;
  for (const std::string& name : rows) {
    if (!methods.contains(name) || !methods.at(name).contains("test_lift")) continue;
    const json& l = methods.at(name).at("test_lift");
    char line[128];
    if (!header) {
      out +=
          "test-lift rows (they lift 1-2 cm before they decide, unlike the paper's method; a "
          "test lift that drops the object fails the row): trials, test lifts, regrasps, drops "
          "in a test lift, the detector's rotation F1 against the truth:\n";
      std::snprintf(line, sizeof(line), "%-21s %7s %7s %9s %7s %12s\n", "row", "trials", "lifts",
                    "regrasps", "drops", "rotation F1");
      out += line;
      header = true;
    }
    std::snprintf(line, sizeof(line), "%-21s %7d %7d %9d %7d %12s\n", name.c_str(),
                  l.at("trials").get<int>(), l.at("test_lifts").get<int>(),
                  l.at("regrasps").get<int>(), l.at("dropped_in_test_lift").get<int>(),
                  figure(l.at("rotation_f1")).c_str());
    out += line;
  }
  return out;
}

}  // namespace grasp::cli
