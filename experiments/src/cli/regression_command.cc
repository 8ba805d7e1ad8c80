// `grasp check-regression`: compares a run's summary with a committed baseline and fails when a
// rate drops below what the baseline's binomial confidence interval allows (docs/regression.md):
// the fixed metrics and the success of every method row the baseline has.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"

namespace grasp::cli {
namespace {

// A guarded rate: successes out of trials at a JSON path of the summary.
struct Metric {
  std::string name;
  nlohmann::json::json_pointer successes;
  nlohmann::json::json_pointer trials;
};

const std::vector<Metric>& Metrics() {
  using P = nlohmann::json::json_pointer;
  static const std::vector<Metric> metrics = {
      {"success with corrections", P("/table1/with/total/stable"), P("/table1/with/total/n")},
      {"success without corrections", P("/table1/without/total/stable"),
       P("/table1/without/total/n")},
      {"rescued (predicted unstable, with)", P("/table1/with/predicted_unstable/stable"),
       P("/table1/with/predicted_unstable/n")},
      {"classifier held-out accuracy", P("/training/classifier/num_correct"),
       P("/training/classifier/num_examples")},
      // Of the actions the adapter executed (each predicted to raise p(stable): b1 > a), how many
      // did raise it (b2 > a): the paper's a/b1/b2 check as a count, so that it has a binomial
      // interval like the rates above.
      {"executed actions that raised p (b2 > a)", P("/adaption/steps/raised"),
       P("/adaption/steps/n")},
  };
  return metrics;
}

using nlohmann::json;

// The method rows a summary (or baseline) has beside the paper's: the keys of its "methods"
// block but "with", whose rate the fixed metrics guard (table1.with).
std::vector<std::string> MethodRowsIn(const json& j, const std::string& source) {
  std::vector<std::string> rows;
  if (!j.is_object() || !j.contains("methods")) return rows;
  const json& methods = j.at("methods");
  if (!methods.is_object()) {
    throw InputError(source + ": /methods: must be an object of method rows, got " +
                     methods.dump().substr(0, 80));
  }
  for (const auto& [name, row] : methods.items()) {
    if (name != "with") rows.push_back(name);
  }
  return rows;
}

// The fixed metrics, then the success of every method row of `rows`.
std::vector<Metric> MetricsWith(const std::vector<std::string>& rows) {
  using P = nlohmann::json::json_pointer;
  std::vector<Metric> metrics = Metrics();
  for (const std::string& row : rows) {
    const P total = P("/methods") / row / "total";
    metrics.push_back({"success of row " + row, total / "stable", total / "n"});
  }
  return metrics;
}

// The value at `pointer`, or null when the path is absent (or runs through a non-container).
json At(const json& j, const json::json_pointer& pointer) {
  try {
    return j.contains(pointer) ? j.at(pointer) : json();
  } catch (const json::exception&) {  // e.g. a non-numeric index into an array
    return json();
  }
}

// A metric's counts in a summary or baseline file.
struct Counts {
  int successes{0};
  int trials{0};
};

// Absent counts read as 0 (a run that did not measure the metric, or a baseline from before it
// existed); anything but an integer in [0, 1e9] is an InputError naming the file and the field.
int CountAt(const json& j, const json::json_pointer& pointer, const std::string& source) {
  const json v = At(j, pointer);
  if (v.is_null()) return 0;
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000000) {
    throw InputError(source + ": " + pointer.to_string() +
                     ": must be a count (an integer >= 0), "
                     "got " +
                     v.dump());
  }
  return v.get<int>();
}

// Both counts of `m`; successes > trials is an InputError too.
Counts CountsOf(const json& j, const Metric& m, const std::string& source) {
  const Counts c{CountAt(j, m.successes, source), CountAt(j, m.trials, source)};
  if (c.successes > c.trials) {
    throw InputError(source + ": " + m.successes.to_string() + " = " + std::to_string(c.successes) +
                     " is more than " + m.trials.to_string() + " = " + std::to_string(c.trials));
  }
  return c;
}

int Check(const json& now, const std::string& now_source, const json& base,
          const std::string& base_source, double confidence) {
  // Every row the baseline has is guarded; a row the run lacks counts 0 of 0 (a regression).
  const std::vector<Metric> metrics = MetricsWith(MethodRowsIn(base, base_source));
  (void)MethodRowsIn(now, now_source);  // validates the run's block too
  // Every count is read (and so validated) before the table starts.
  std::vector<std::pair<Counts, Counts>> counts;
  for (const Metric& m : metrics) {
    counts.emplace_back(CountsOf(base, m, base_source), CountsOf(now, m, now_source));
  }
  std::printf("%-38s %16s %16s %16s  %s\n", "metric", "baseline", "now", "allowed >=", "");
  int failures = 0;
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const Metric& m = metrics[i];
    const auto [kb, nb] = counts[i].first;
    const auto [kn, nn] = counts[i].second;
    if (nb == 0) {
      std::printf("%-38s %16s %9d/%-6d %16s  (no baseline)\n", m.name.c_str(), "-", kn, nn, "-");
      continue;
    }
    const double rate_b = static_cast<double>(kb) / nb;
    const double rate_n = nn > 0 ? static_cast<double>(kn) / nn : 0.0;
    // The baseline's rate is only known to within its binomial interval at the run's size: a
    // drop below the interval's lower end is a regression, anything above it may be noise.
    const double allowed = stats::WilsonInterval(kb, nb, confidence).lower;
    const bool ok = nn > 0 && rate_n >= allowed - 1e-12;
    failures += !ok;
    std::printf("%-38s %9d/%-4d %4.1f%% %9d/%-4d %4.1f%% %15.1f%%  %s\n", m.name.c_str(), kb, nb,
                100 * rate_b, kn, nn, 100 * rate_n, 100 * allowed, ok ? "ok" : "REGRESSION");
  }
  return failures;
}

}  // namespace

void RegisterRegressionCommand(CLI::App& app) {
  struct Options {
    std::string summary, baseline;
    bool update = false;
    double confidence = 0.95;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("check-regression",
                                 "Compare a run's summary.json with a baseline; exit 1 when a rate "
                                 "drops below the baseline's binomial confidence interval");
  cmd->add_option("--summary", o->summary, "summary.json of the run")->required();
  cmd->add_option("--baseline", o->baseline, "baseline file (tests/regression/*.json)")->required();
  cmd->add_flag("--update", o->update, "write the run's counts as the new baseline");
  cmd->add_option("--confidence", o->confidence, "level of the Wilson interval, in (0, 1)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& text) {
            char* end = nullptr;
            const double c = std::strtod(text.c_str(), &end);
            const bool ok = !text.empty() && *end == '\0' && c > 0.0 && c < 1.0;
            return ok ? std::string() : "must be a number in (0, 1), got " + text;
          },
          "(0, 1)"));
  cmd->callback([o] {
    const json now = ReadJsonFile(o->summary);
    if (o->update) {
      json base;
      for (const Metric& m : MetricsWith(MethodRowsIn(now, o->summary))) {
        const Counts c = CountsOf(now, m, o->summary);
        base[m.successes] = c.successes;
        base[m.trials] = c.trials;
      }
      WriteFileAtomically(o->baseline, base.dump(2) + "\n");
      std::printf("wrote %s\n", o->baseline.c_str());
      return;
    }
    const json base = ReadJsonFile(o->baseline);
    if (Check(now, o->summary, base, o->baseline, o->confidence) > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace grasp::cli
