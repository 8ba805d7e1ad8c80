#include "summary/decomposition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grasp/common/error.h"
#include "grasp_sim/scene/failure_anatomy.h"
#include "records/method_row.h"
#include "summary/summary.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

// The category of a failure of "without" whose line carries no anatomy although a grasp was
// planned (a line written before the anatomy existed).
constexpr const char* kNoAnatomyCategory = "unknown";

// The failure categories in the rule's order (failure_anatomy.h), then no grasp planned: every
// block lists them all, zeros included.
std::vector<std::string> DecompositionCategories() {
  std::vector<std::string> names;
  for (sim::FailureCategory c : sim::AllFailureCategories()) {
    if (c == sim::FailureCategory::kHeld || c == sim::FailureCategory::kSimFault) continue;
    names.push_back(sim::ToString(c));
  }
  names.push_back(kNoGraspPlannedCategory);
  return names;
}

// What the decomposition reads of one counted trial.
struct DecompositionFacts {
  bool without_stable = false;
  bool flagged = false;               // predicted unstable: initial.p <= the stable threshold
  std::string category;               // a failure's (empty when "without" held)
  std::optional<double> lever_arm_m;  // from the failure's anatomy
  std::optional<int> rescued_at;      // the ceiling's shortest rescuing length
  // Per method row (the block's `rows`): whether it lifted stable; nullopt when it has no
  // outcome (or a sim fault).
  std::vector<std::optional<bool>> row_stable;
};

DecompositionFacts FactsOf(const PairedTrialRecord& t, double stable_threshold,
                           const std::vector<std::string>& rows) {
  DecompositionFacts f;
  f.without_stable = t.without == BranchOutcome::kStable;
  f.flagged = !(t.initial.p > stable_threshold);
  if (!f.without_stable) {
    if (t.without_anatomy) {
      f.category = sim::ToString(t.without_anatomy->category);
      f.lever_arm_m = t.without_anatomy->lever_arm_m;
    } else {
      f.category = t.plan ? kNoAnatomyCategory : kNoGraspPlannedCategory;
    }
  }
  if (t.ceiling) f.rescued_at = t.ceiling->rescued_at;
  for (const std::string& row : rows) {
    const std::optional<BranchOutcome> o = MethodRowOutcome(t, row);
    f.row_stable.push_back(o && *o != BranchOutcome::kSimFault
                               ? std::optional<bool>(*o == BranchOutcome::kStable)
                               : std::nullopt);
  }
  return f;
}

// One row's counts in a block.
struct RowTally {
  int rescued = 0;           // failures of "without" the row lifted stable
  int broken = 0;            // stable grasps of "without" the row did not
  int missing_stable = 0;    // trials without a row outcome, stable without
  int missing_failures = 0;  // ... and failing without
  RateTally rate;            // over the trials it has an outcome for
};

// The failures of one category in a block.
struct CategoryTally {
  int failures = 0;
  int flagged = 0;
  std::vector<int> rescuable;        // [d - 1]: ceiling lifted stable at length <= d
  std::vector<int> rescued;          // per row
  std::vector<double> lever_arms_m;  // of the failures with an anatomy
};

// Everything a block counts.
struct BlockTally {
  const std::vector<std::string>* row_names = nullptr;  // the method rows, "with" first
  int depth = 0;  // the ceiling's: rescuable has this many entries
  int trials = 0;
  int without_stable = 0;
  int flagged = 0;
  int false_alarms = 0;
  std::vector<int> rescuable;
  RateTally without, ceiling;
  std::vector<RowTally> rows;
  std::map<std::string, CategoryTally> by_category;

  BlockTally(const std::vector<std::string>& names, int ceiling_depth)
      : row_names(&names),
        depth(ceiling_depth),
        rescuable(static_cast<std::size_t>(ceiling_depth), 0),
        rows(names.size()) {
    for (const std::string& name : DecompositionCategories()) Category(name);
  }

  CategoryTally& Category(const std::string& name) {
    auto [it, added] = by_category.try_emplace(name);
    if (added) {
      it->second.rescuable.assign(static_cast<std::size_t>(depth), 0);
      it->second.rescued.assign(rows.size(), 0);
    }
    return it->second;
  }

  void Add(const DecompositionFacts& f) {
    ++trials;
    without.Add(f.without_stable);
    if (f.without_stable) {
      ++without_stable;
      false_alarms += f.flagged ? 1 : 0;
    } else {
      CategoryTally& c = Category(f.category);
      ++c.failures;
      flagged += f.flagged ? 1 : 0;
      c.flagged += f.flagged ? 1 : 0;
      for (int d = 1; d <= depth; ++d) {
        const int rescued = f.rescued_at && *f.rescued_at <= d ? 1 : 0;
        rescuable[static_cast<std::size_t>(d - 1)] += rescued;
        c.rescuable[static_cast<std::size_t>(d - 1)] += rescued;
      }
      if (f.lever_arm_m) c.lever_arms_m.push_back(*f.lever_arm_m);
    }
    ceiling.Add(f.without_stable || (f.rescued_at && *f.rescued_at <= depth));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      RowTally& row = rows[i];
      const std::optional<bool>& stable = f.row_stable[i];
      if (!stable) {
        ++(f.without_stable ? row.missing_stable : row.missing_failures);
        continue;
      }
      row.rate.Add(*stable);
      if (f.without_stable && !*stable) ++row.broken;
      if (!f.without_stable && *stable) {
        ++row.rescued;
        ++by_category.at(f.category).rescued[i];
      }
    }
  }
};

json Share(int k, int n) { return n > 0 ? json(static_cast<double>(k) / n) : json(nullptr); }

// {"1": r1, ..., "<depth>": r_depth}, or null when no ceiling ran.
json RescuableJson(const std::vector<int>& rescuable) {
  if (rescuable.empty()) return nullptr;
  json out = json::object();
  for (std::size_t d = 0; d < rescuable.size(); ++d) out[std::to_string(d + 1)] = rescuable[d];
  return out;
}

// {<row>: value(i)} over the block's method rows ("with" and the rows that ran).
template <typename Value>
json PerRowJson(const std::vector<std::string>& rows, Value value) {
  json out = json::object();
  for (std::size_t i = 0; i < rows.size(); ++i) out[rows[i]] = value(i);
  return out;
}

// The lever arms' median and largest magnitude [m] (both of |lever_arm_m|), null without any.
json LeverArmJson(std::vector<double> lever_arms_m) {
  for (double& l : lever_arms_m) l = std::abs(l);
  json out = {{"n", lever_arms_m.size()}, {"median", nullptr}, {"max_abs", nullptr}};
  if (lever_arms_m.empty()) return out;
  std::sort(lever_arms_m.begin(), lever_arms_m.end());
  const std::size_t n = lever_arms_m.size();
  out["median"] =
      n % 2 == 1 ? lever_arms_m[n / 2] : 0.5 * (lever_arms_m[n / 2 - 1] + lever_arms_m[n / 2]);
  out["max_abs"] = lever_arms_m.back();
  return out;
}

json BlockJson(const BlockTally& b, double confidence) {
  const std::vector<std::string>& names = *b.row_names;
  const int failures = b.trials - b.without_stable;
  json categories = json::object();
  json by_category = json::object();
  for (const auto& [name, c] : b.by_category) {
    categories[name] = c.failures;
    by_category[name] = {
        {"failures", c.failures},
        {"flagged", c.flagged},
        {"rescuable", RescuableJson(c.rescuable)},
        {"rescued", PerRowJson(names, [&c = c](std::size_t i) { return c.rescued[i]; })},
        {"lever_arm_m", LeverArmJson(c.lever_arms_m)}};
  }
  // A row that did not run (no ceiling, a method row no trial has) is absent, not null: every
  // rate present is a rate object.
  json rates =
      PerRowJson(names, [&](std::size_t i) { return RateJson(b.rows[i].rate, confidence); });
  rates["without"] = RateJson(b.without, confidence);
  if (b.depth > 0) rates["ceiling"] = RateJson(b.ceiling, confidence);
  json missing = json::object();
  for (std::size_t i = 1; i < names.size(); ++i) {  // "with" has an outcome on every trial
    const RowTally& row = b.rows[i];
    missing[names[i]] = {{"without_stable", row.missing_stable},
                         {"failures", row.missing_failures}};
  }
  return {{"trials", b.trials},
          {"without_stable", b.without_stable},
          {"failures", failures},
          {"categories", std::move(categories)},
          {"flagged", b.flagged},
          {"false_alarms", b.false_alarms},
          {"gate",
           {{"recall", Share(b.flagged, failures)},
            {"precision", Share(b.flagged, b.flagged + b.false_alarms)}}},
          {"rescuable", RescuableJson(b.rescuable)},
          {"rescued", PerRowJson(names, [&b](std::size_t i) { return b.rows[i].rescued; })},
          {"broken", PerRowJson(names, [&b](std::size_t i) { return b.rows[i].broken; })},
          {"missing", std::move(missing)},
          {"rates", std::move(rates)},
          {"by_category", std::move(by_category)}};
}

// The ceiling's depth over the counted trials: 0 when none has a ceiling; the lines of one run
// agree on it, and every planned failure has one.
int CeilingDepth(const std::vector<const PairedTrialRecord*>& counted) {
  const PairedTrialRecord* first = nullptr;
  for (const PairedTrialRecord* t : counted) {
    if (!t->ceiling) continue;
    if (first == nullptr) first = t;
    if (t->ceiling->depth != first->ceiling->depth) {
      throw InputError("trial '" + t->key + "'.ceiling.depth: " +
                       std::to_string(t->ceiling->depth) + ", but trial '" + first->key + "' has " +
                       std::to_string(first->ceiling->depth) + " (lines of two configs?)");
    }
  }
  if (first == nullptr) return 0;
  for (const PairedTrialRecord* t : counted) {
    if (t->without != BranchOutcome::kStable && t->plan && !t->ceiling) {
      throw InputError("trial '" + t->key + "': its branch without failed but it has no ceiling, " +
                       "while trial '" + first->key + "' has one (lines of two configs?)");
    }
  }
  return first->ceiling->depth;
}

}  // namespace

json DecompositionJson(const std::vector<PairedTrialRecord>& records, double stable_threshold,
                       const ObjectClassOf& class_of, double confidence) {
  std::vector<const PairedTrialRecord*> counted;
  for (const PairedTrialRecord& t : records) {
    if (IsCountedTrial(t)) counted.push_back(&t);
  }
  const std::vector<std::string> rows = MethodRowNames(counted);
  const int depth = CeilingDepth(counted);
  const auto class_name = [&class_of](const std::string& id) {
    return class_of ? class_of(id) : std::string(kUnknownClass);
  };
  BlockTally total(rows, depth);
  std::map<std::string, BlockTally> per_class, per_object;
  for (const std::string& name : ClassNames()) {
    if (name != kUnknownClass) per_class.emplace(name, BlockTally(rows, depth));
  }
  for (const PairedTrialRecord& t : records) {  // every object of the lines has a block
    if (t.status == "ok") per_object.emplace(t.object, BlockTally(rows, depth));
  }
  for (const PairedTrialRecord* t : counted) {
    const DecompositionFacts facts = FactsOf(*t, stable_threshold, rows);
    total.Add(facts);
    per_class.try_emplace(class_name(t->object), rows, depth).first->second.Add(facts);
    per_object.at(t->object).Add(facts);
  }
  json classes = json::object(), objects = json::object();
  for (const auto& [name, block] : per_class) classes[name] = BlockJson(block, confidence);
  for (const auto& [id, block] : per_object) objects[id] = BlockJson(block, confidence);
  return {{"ceiling_depth", depth},
          {"rows", rows},
          {"total", BlockJson(total, confidence)},
          {"per_class", std::move(classes)},
          {"per_object", std::move(objects)}};
}

namespace {

// "a/b/c" of a per-row count object over `rows`, "-" for a row it lacks. The tables give it 23
// characters: six rows of counts up to 99 (a default run's 210 trials, 50 failures).
std::string RowCounts(const json& per_row, const std::vector<std::string>& rows) {
  std::string text;
  for (const std::string& row : rows) {
    const json v = per_row.value(row, json());
    if (!text.empty()) text += "/";
    text += v.is_null() ? std::string("-") : v.dump();
  }
  return text;
}

// "k/n (p%)", or "k/0" when n = 0.
std::string CountOf(int k, int n) {
  char text[48];
  if (n == 0) {
    std::snprintf(text, sizeof(text), "%d/0", k);
  } else {
    std::snprintf(text, sizeof(text), "%d/%d (%.0f%%)", k, n, 100.0 * k / n);
  }
  return text;
}

// The rescuable columns of a block (or a category): one per depth, "-" without a ceiling.
std::string RescuableCells(const json& rescuable, int depth) {
  std::string cells;
  char cell[24];
  for (int d = 1; d <= std::max(depth, 1); ++d) {
    const std::string text =
        rescuable.is_null() ? std::string("-") : rescuable.at(std::to_string(d)).dump();
    std::snprintf(cell, sizeof(cell), " %11s", text.c_str());
    cells += cell;
  }
  return cells;
}

// The total's failure categories, one row each (the rule's order, then any other name):
// failures, flagged, rescuable per depth, rescued and the |lever arm|'s median and maximum [mm].
std::string CategoryRows(const json& total, int depth, const std::string& header_rescuable,
                         const std::vector<std::string>& rows) {
  char row[320];
  std::snprintf(row, sizeof(row), "%-20s %8s %7s%s %23s %20s\n", "failure category", "failures",
                "flagged", header_rescuable.c_str(), "rescued", "|lever arm| med/max");
  std::string out = row;
  std::vector<std::string> names = DecompositionCategories();
  for (const auto& [name, c] : total.at("by_category").items()) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  for (const std::string& name : names) {
    const json& c = total.at("by_category").at(name);
    const json& lever = c.at("lever_arm_m");
    char arm[40] = "-";
    if (!lever.at("median").is_null()) {
      std::snprintf(arm, sizeof(arm), "%.0f/%.0f mm", 1e3 * lever.at("median").get<double>(),
                    1e3 * lever.at("max_abs").get<double>());
    }
    std::snprintf(row, sizeof(row), "%-20s %8d %7d%s %23s %20s\n", name.c_str(),
                  c.at("failures").get<int>(), c.at("flagged").get<int>(),
                  RescuableCells(c.at("rescuable"), depth).c_str(),
                  RowCounts(c.at("rescued"), rows).c_str(), arm);
    out += row;
  }
  return out;
}

}  // namespace

std::string FormatDecomposition(const json& summary) {
  if (!summary.contains("decomposition")) return "";
  const json& decomposition = summary.at("decomposition");
  const int depth = decomposition.at("ceiling_depth").get<int>();
  std::string header_rescuable;
  char cell[24];
  for (int d = 1; d <= std::max(depth, 1); ++d) {
    const std::string name =
        depth > 0 ? std::string("rescuable@") + std::to_string(d) : std::string("rescuable");
    std::snprintf(cell, sizeof(cell), " %11s", name.c_str());
    header_rescuable += cell;
  }
  const std::vector<std::string> rows =
      decomposition.value("rows", std::vector<std::string>{PaperRow().name});
  std::string names;
  for (const std::string& r : rows) names += (names.empty() ? "" : "/") + r;
  std::string out = "decomposition of the failures without corrections (rescued/broken: " + names +
                    "; rescuable: the action set's ceiling, ";
  out += depth > 0 ? std::string("depth ") + std::to_string(depth) : std::string("not run");
  out += "):\n";
  char row[320];
  std::snprintf(row, sizeof(row), "%-16s %7s %8s %7s%s %23s %23s\n", "class", "trials", "failures",
                "flagged", header_rescuable.c_str(), "rescued", "broken");
  out += row;
  const auto add_row = [&](const std::string& name, const json& b) {
    std::snprintf(row, sizeof(row), "%-16s %7d %8d %7d%s %23s %23s\n", name.c_str(),
                  b.at("trials").get<int>(), b.at("failures").get<int>(),
                  b.at("flagged").get<int>(), RescuableCells(b.at("rescuable"), depth).c_str(),
                  RowCounts(b.at("rescued"), rows).c_str(),
                  RowCounts(b.at("broken"), rows).c_str());
    out += row;
  };
  const json& per_class = decomposition.at("per_class");
  for (const std::string& name : ClassNames()) {  // table order, not the JSON's sorted keys
    if (per_class.contains(name)) add_row(name, per_class.at(name));
  }
  const json& total = decomposition.at("total");
  add_row("total", total);
  const int flagged = total.at("flagged").get<int>();
  const int false_alarms = total.at("false_alarms").get<int>();
  out += "gate (predicted unstable): recall ";
  out += CountOf(flagged, total.at("failures").get<int>());
  out += ", false alarms ";
  out += std::to_string(false_alarms);
  out += ", precision ";
  out += CountOf(flagged, flagged + false_alarms);
  out += "\n";
  out += CategoryRows(total, depth, header_rescuable, rows);
  return out;
}

}  // namespace grasp::cli
