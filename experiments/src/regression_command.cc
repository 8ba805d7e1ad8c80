// `grasp check-regression`: compares a run's summary with a committed baseline and fails when a
// rate drops below what the baseline's binomial confidence interval allows (docs/regression.md).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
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
      {"classifier held-out accuracy", P("/regression/classifier_correct"),
       P("/regression/classifier_n")},
      // Of the actions the adapter executed (each predicted to raise p(stable): b1 > a), how many
      // did raise it (b2 > a): the paper's a/b1/b2 check as a count, so that it has a binomial
      // interval like the rates above.
      {"executed actions that raised p (b2 > a)", P("/adaption/steps/raised"),
       P("/adaption/steps/n")},
  };
  return metrics;
}

// The counts the metrics read, derived from a summary.
nlohmann::json Counts(const nlohmann::json& summary) {
  nlohmann::json s = summary;
  const auto& c = summary.value("training", nlohmann::json::object()).value("classifier",
                                                                             nlohmann::json());
  const int n = c.is_object() ? c.value("num_examples", 0) : 0;
  s["regression"]["classifier_n"] = n;
  s["regression"]["classifier_correct"] =
      n > 0 ? static_cast<int>(std::lround(c.value("accuracy", 0.0) * n)) : 0;
  return s;
}

int Check(const nlohmann::json& now, const nlohmann::json& base, double confidence) {
  std::printf("%-38s %16s %16s %16s  %s\n", "metric", "baseline", "now", "allowed >=", "");
  int failures = 0;
  for (const Metric& m : Metrics()) {
    const int kb = base.value(m.successes, 0), nb = base.value(m.trials, 0);
    const int kn = now.value(m.successes, 0), nn = now.value(m.trials, 0);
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
  auto* cmd = app.add_subcommand(
      "check-regression", "Compare a run's summary.json with a baseline; exit 1 when a rate "
                          "drops below the baseline's binomial confidence interval");
  cmd->add_option("--summary", o->summary, "summary.json of the run")->required();
  cmd->add_option("--baseline", o->baseline, "baseline file (tests/regression/*.json)")->required();
  cmd->add_flag("--update", o->update, "write the run's counts as the new baseline");
  cmd->add_option("--confidence", o->confidence, "level of the Wilson interval")
      ->capture_default_str();
  cmd->callback([o] {
    const nlohmann::json now = Counts(nlohmann::json::parse(ReadWholeFile(o->summary)));
    if (o->update) {
      nlohmann::json base;
      for (const Metric& m : Metrics()) {
        base[m.successes] = now.value(m.successes, 0);
        base[m.trials] = now.value(m.trials, 0);
      }
      WriteFileAtomically(o->baseline, base.dump(2) + "\n");
      std::printf("wrote %s\n", o->baseline.c_str());
      return;
    }
    const nlohmann::json base = nlohmann::json::parse(ReadWholeFile(o->baseline));
    if (Check(now, base, o->confidence) > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace grasp::cli
