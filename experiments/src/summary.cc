#include "summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/mcnemar.h"
#include "grasp/stats/mean_interval.h"
#include "trial_log.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

// One adaption step: the estimate before the action (a), its prediction (b1), the estimate
// after it (b2).
struct Step {
  double a{0.0};
  double b1{0.0};
  double b2{0.0};
};

// The parts of a counted trial line that the summary uses.
struct PairedTrial {
  std::string key;
  std::string object;
  double initial_p{0.0};
  bool predicted_stable{false};
  std::string with;     // Outcome with corrections.
  std::string without;  // Outcome without corrections.
  std::vector<Step> steps;
  std::optional<double> final_p;
  std::string stop;
  std::map<std::string, std::string> baselines;  // Baseline name -> outcome.
};

std::string TrialName(const json& line) {
  return "trial '" + line.at(kKeyField).get<std::string>() + "'";
}

const json& Member(const json& object, const std::string& name, const std::string& where) {
  if (!object.is_object() || !object.contains(name)) {
    throw InputError(where + ": missing field '" + name + "'");
  }
  return object.at(name);
}

double Probability(const json& value, const std::string& where) {
  if (!value.is_number() || !(value.get<double>() >= 0.0 && value.get<double>() <= 1.0)) {
    throw InputError(where + ": must be a probability in [0, 1], got " + value.dump());
  }
  return value.get<double>();
}

// An optional text field: empty when absent or null, an InputError when it holds anything else.
std::string OptionalString(const json& object, const std::string& name, const std::string& where) {
  if (!object.contains(name) || object.at(name).is_null()) return {};
  const json& value = object.at(name);
  if (!value.is_string()) {
    throw InputError(where + "." + name + ": must be a string, got " + value.dump());
  }
  return value.get<std::string>();
}

std::string OutcomeOf(const json& branch, const std::string& where) {
  const json& outcome = Member(branch, "outcome", where);
  if (!outcome.is_string() || outcome.get_ref<const std::string&>().empty()) {
    throw InputError(where + ".outcome: must be a non-empty string, got " + outcome.dump());
  }
  return outcome.get<std::string>();
}

std::vector<Step> StepsOf(const json& with, const std::string& where) {
  std::vector<Step> steps;
  if (!with.contains("iterations")) return steps;
  const json& iterations = with.at("iterations");
  if (!iterations.is_array()) throw InputError(where + ".iterations: must be an array");
  for (std::size_t i = 0; i < iterations.size(); ++i) {
    const std::string at = where + ".iterations[" + std::to_string(i) + "]";
    steps.push_back({Probability(Member(iterations[i], "a", at), at + ".a"),
                     Probability(Member(iterations[i], "b1", at), at + ".b1"),
                     Probability(Member(iterations[i], "b2", at), at + ".b2")});
  }
  return steps;
}

PairedTrial ParsePaired(const json& line) {
  const std::string where = TrialName(line);
  PairedTrial trial;
  trial.key = line.at(kKeyField).get<std::string>();
  trial.object = OptionalString(line, "object", where);
  trial.initial_p = Probability(Member(Member(line, "initial", where), "p", where + ".initial"),
                                where + ".initial.p");
  trial.predicted_stable = trial.initial_p > kPredictedStableThreshold;
  trial.without = OutcomeOf(Member(line, "without", where), where + ".without");
  const json& with = Member(line, "with", where);
  trial.with = OutcomeOf(with, where + ".with");
  trial.steps = StepsOf(with, where + ".with");
  if (with.contains("final_p") && !with.at("final_p").is_null()) {
    trial.final_p = Probability(with.at("final_p"), where + ".with.final_p");
  }
  trial.stop = OptionalString(with, "stop", where + ".with");
  if (line.contains("baselines")) {
    const json& baselines = line.at("baselines");
    if (!baselines.is_object()) throw InputError(where + ".baselines: must be an object");
    for (const auto& [name, branch] : baselines.items()) {
      trial.baselines[name] = OutcomeOf(branch, where + ".baselines." + name);
    }
  }
  return trial;
}

json Interval(const stats::ConfidenceInterval& ci) { return json::array({ci.lower, ci.upper}); }

json RateJson(int stable, int n, double confidence) {
  json rate = {{"stable", stable}, {"unstable", n - stable}, {"n", n}};
  if (n == 0) {
    rate["rate"] = nullptr;
    rate["wilson"] = nullptr;
    rate["clopper_pearson"] = nullptr;
    return rate;
  }
  rate["rate"] = static_cast<double>(stable) / n;
  rate["wilson"] = Interval(stats::WilsonInterval(stable, n, confidence));
  rate["clopper_pearson"] = Interval(stats::ClopperPearsonInterval(stable, n, confidence));
  return rate;
}

json MeanJson(const std::vector<double>& values, double confidence) {
  json mean = {{"n", values.size()}, {"mean", nullptr}, {"t_interval", nullptr}};
  if (!values.empty()) mean["mean"] = stats::Mean(values);
  if (values.size() >= 2) mean["t_interval"] = Interval(stats::MeanTInterval(values, confidence));
  return mean;
}

json McNemarJson(const std::vector<bool>& a, const std::vector<bool>& b, const std::string& name_a,
                 const std::string& name_b) {
  const stats::McNemarResult result = stats::ExactMcNemarTest(a, b);
  return {{"a", name_a},
          {"b", name_b},
          {"n", result.num_pairs()},
          {"both_stable", result.both_success},
          {"only_a", result.only_a},
          {"only_b", result.only_b},
          {"both_unstable", result.both_failure},
          {"p_value", result.p_value}};
}

bool IsStable(const std::string& outcome) { return outcome == "stable"; }

// Table 1: one branch's counts, total and split by the initial prediction.
json Table1Column(const std::vector<PairedTrial>& trials, bool with, double confidence) {
  int n[2] = {0, 0};
  int stable[2] = {0, 0};
  json failures = json::object();
  for (const PairedTrial& trial : trials) {
    const std::string& outcome = with ? trial.with : trial.without;
    const int split = trial.predicted_stable ? 1 : 0;
    ++n[split];
    if (IsStable(outcome))
      ++stable[split];
    else
      failures[outcome] = failures.value(outcome, 0) + 1;
  }
  return {{"total", RateJson(stable[0] + stable[1], n[0] + n[1], confidence)},
          {"predicted_stable", RateJson(stable[1], n[1], confidence)},
          {"predicted_unstable", RateJson(stable[0], n[0], confidence)},
          {"failures", failures}};
}

json McNemarWithWithout(const std::vector<PairedTrial>& trials, bool only_unstable) {
  std::vector<bool> with, without;
  for (const PairedTrial& trial : trials) {
    if (only_unstable && trial.predicted_stable) continue;
    with.push_back(IsStable(trial.with));
    without.push_back(IsStable(trial.without));
  }
  return McNemarJson(with, without, "with", "without");
}

// The estimate after adaption: "final_p" if given, else the last step's b2, else the initial.
double FinalP(const PairedTrial& trial) {
  if (trial.final_p) return *trial.final_p;
  return trial.steps.empty() ? trial.initial_p : trial.steps.back().b2;
}

json AdaptionJson(const std::vector<PairedTrial>& trials, double confidence) {
  std::vector<double> initial, final, a, b1, b2, gain;
  std::vector<int> histogram;
  int raised = 0;  // executed actions after which the estimate was higher than before (b2 > a)
  json per_trial = json::array();
  json stops = json::object();
  for (const PairedTrial& trial : trials) {
    if (trial.predicted_stable) continue;
    const std::size_t iterations = trial.steps.size();
    if (histogram.size() <= iterations) histogram.resize(iterations + 1, 0);
    ++histogram[iterations];
    initial.push_back(trial.initial_p);
    final.push_back(FinalP(trial));
    for (const Step& step : trial.steps) {
      a.push_back(step.a);
      b1.push_back(step.b1);
      b2.push_back(step.b2);
      gain.push_back(step.b2 - step.a);
      raised += step.b2 > step.a ? 1 : 0;
    }
    const std::string stop = trial.stop.empty() ? "unknown" : trial.stop;
    stops[stop] = stops.value(stop, 0) + 1;
    per_trial.push_back({{"key", trial.key},
                         {"object", trial.object},
                         {"iterations", iterations},
                         {"initial_p", trial.initial_p},
                         {"final_p", FinalP(trial)},
                         {"stop", stop},
                         {"with", trial.with},
                         {"without", trial.without}});
  }
  return {{"num_adapted", initial.size()},
          {"iterations_histogram", histogram},
          {"initial_p", MeanJson(initial, confidence)},
          {"final_p", MeanJson(final, confidence)},
          {"steps",
           {{"n", a.size()},
            {"raised", raised},
            {"a", MeanJson(a, confidence)},
            {"b1", MeanJson(b1, confidence)},
            {"b2", MeanJson(b2, confidence)},
            {"gain_b2_minus_a", MeanJson(gain, confidence)}}},
          {"stop_reasons", stops},
          {"per_trial", per_trial}};
}

// Reliability bins of width (hi - lo) / num_bins over (estimate, stable?) pairs.
json CalibrationBins(const std::vector<std::pair<double, bool>>& grasps, double lo, double hi,
                     int num_bins) {
  json bins = json::array();
  for (int b = 0; b < num_bins; ++b) {
    const double lower = lo + (hi - lo) * b / num_bins;
    const double upper = lo + (hi - lo) * (b + 1) / num_bins;
    std::vector<double> p;
    int stable = 0;
    for (const auto& [estimate, is_stable] : grasps) {
      const bool inside =
          estimate >= lower && (estimate < upper || (b == num_bins - 1 && estimate <= upper));
      if (!inside) continue;
      p.push_back(estimate);
      stable += is_stable ? 1 : 0;
    }
    const int n = static_cast<int>(p.size());
    bins.push_back(
        {{"lower", lower},
         {"upper", upper},
         {"n", n},
         {"mean_p", n > 0 ? json(stats::Mean(p)) : json(nullptr)},
         {"success_rate", n > 0 ? json(static_cast<double>(stable) / n) : json(nullptr)}});
  }
  return bins;
}

// The paper's check: every grasp that was predicted stable (the initial ones, and the final
// ones after adaption) against what happened when it was lifted.
json CalibrationJson(const std::vector<PairedTrial>& trials, double confidence) {
  std::vector<std::pair<double, bool>> predicted_stable, all_initial;
  for (const PairedTrial& trial : trials) {
    all_initial.emplace_back(trial.initial_p, IsStable(trial.without));
    if (trial.predicted_stable) {
      predicted_stable.emplace_back(trial.initial_p, IsStable(trial.without));
    } else if (FinalP(trial) > kPredictedStableThreshold) {
      predicted_stable.emplace_back(FinalP(trial), IsStable(trial.with));
    }
  }
  std::vector<double> p;
  int stable = 0;
  for (const auto& [estimate, is_stable] : predicted_stable) {
    p.push_back(estimate);
    stable += is_stable ? 1 : 0;
  }
  const int n = static_cast<int>(p.size());
  double expected_failures = 0.0;
  for (double estimate : p) expected_failures += 1.0 - estimate;
  json summary = RateJson(stable, n, confidence);
  summary["mean_p"] = n > 0 ? json(stats::Mean(p)) : json(nullptr);
  summary["expected_failures"] = expected_failures;
  summary["failures"] = n - stable;
  return {{"predicted_stable", summary},
          {"bins_predicted_stable", CalibrationBins(predicted_stable, 0.5, 1.0, 5)},
          {"bins_all_initial", CalibrationBins(all_initial, 0.0, 1.0, 10)}};
}

}  // namespace

namespace {

// One baseline's row: its outcome where given; for predicted-stable initial grasps, where no
// method adapts, a missing baseline outcome is the "without" outcome.
json BaselineJson(const std::vector<PairedTrial>& trials, const std::string& name,
                  double confidence) {
  std::vector<PairedTrial> rows;
  std::vector<bool> baseline, with, without;
  int missing = 0, faults = 0;
  for (const PairedTrial& trial : trials) {
    const auto it = trial.baselines.find(name);
    if (it == trial.baselines.end() && !trial.predicted_stable) {
      ++missing;
      continue;
    }
    PairedTrial row = trial;
    row.with = it != trial.baselines.end() ? it->second : trial.without;
    if (row.with == "sim_fault") {
      ++faults;
      continue;
    }
    rows.push_back(row);
    baseline.push_back(IsStable(row.with));
    with.push_back(IsStable(trial.with));
    without.push_back(IsStable(trial.without));
  }
  json column = Table1Column(rows, /*with=*/true, confidence);
  column["missing"] = missing;
  column["excluded_sim_fault"] = faults;
  column["mcnemar_vs_without"] = McNemarJson(baseline, without, name, "without");
  column["mcnemar_vs_with"] = McNemarJson(baseline, with, name, "with");
  return column;
}

// Splits the lines into counted pairs and exclusions (by reason).
std::vector<PairedTrial> CountedTrials(const std::vector<json>& lines, json& excluded) {
  std::vector<PairedTrial> trials;
  json by_reason = json::object();
  int count = 0;
  for (const json& line : lines) {
    if (!line.is_object() || !line.contains(kKeyField) || !line.at(kKeyField).is_string()) {
      throw InputError("summary: a trial line has no string \"key\": " + line.dump().substr(0, 80));
    }
    const std::string where = TrialName(line);
    const json& status = Member(line, "status", where);
    std::string reason;
    if (!status.is_string())
      throw InputError(where + ".status: must be a string, got " + status.dump());
    if (status != "ok") reason = "status:" + status.get<std::string>();
    std::optional<PairedTrial> trial;
    if (reason.empty()) {
      trial = ParsePaired(line);
      if (trial->with == "sim_fault" || trial->without == "sim_fault") reason = "sim_fault";
    }
    if (reason.empty()) {
      trials.push_back(*trial);
    } else {
      ++count;
      by_reason[reason] = by_reason.value(reason, 0) + 1;
    }
  }
  std::sort(trials.begin(), trials.end(),
            [](const PairedTrial& a, const PairedTrial& b) { return a.key < b.key; });
  excluded = {{"count", count}, {"by_reason", by_reason}};
  return trials;
}

}  // namespace

nlohmann::json ComputeSummary(const std::vector<nlohmann::json>& lines, double confidence) {
  json excluded;
  const std::vector<PairedTrial> trials = CountedTrials(lines, excluded);
  std::map<std::string, int> objects;
  std::map<std::string, bool> baseline_names;
  for (const PairedTrial& trial : trials) {
    ++objects[trial.object];
    for (const auto& entry : trial.baselines) baseline_names[entry.first] = true;
  }
  json summary = {{"schema", kSummarySchema},
                  {"confidence", confidence},
                  {"predicted_stable_threshold", kPredictedStableThreshold},
                  {"num_lines", lines.size()},
                  {"num_counted", trials.size()},
                  {"num_objects", objects.size()},
                  {"excluded", excluded}};
  summary["table1"] = {{"with", Table1Column(trials, true, confidence)},
                       {"without", Table1Column(trials, false, confidence)}};
  const json& with_rate = summary["table1"]["with"]["total"]["rate"];
  const json& without_rate = summary["table1"]["without"]["total"]["rate"];
  summary["difference"] = with_rate.is_null()
                              ? json(nullptr)
                              : json(with_rate.get<double>() - without_rate.get<double>());
  summary["mcnemar"] = McNemarWithWithout(trials, false);
  summary["mcnemar_predicted_unstable"] = McNemarWithWithout(trials, true);
  summary["adaption"] = AdaptionJson(trials, confidence);
  summary["calibration"] = CalibrationJson(trials, confidence);
  json baselines = json::object();
  for (const auto& entry : baseline_names)
    baselines[entry.first] = BaselineJson(trials, entry.first, confidence);
  summary["baselines"] = baselines;
  return summary;
}

std::vector<nlohmann::json> ReadTrialLines(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": no such trials file");
  TrialLogContents contents = ReadTrialLog(path);
  if (contents.dropped_partial_line) {
    throw InputError(path.string() +
                     ": ends in a partial line (an interrupted run?); resume it first");
  }
  std::vector<nlohmann::json> lines;
  for (auto& entry : contents.trials) lines.push_back(std::move(entry.second));
  return lines;
}

}  // namespace grasp::cli
