#include "summary/summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "batch/trial_log.h"
#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/mcnemar.h"
#include "grasp/stats/mean_interval.h"
#include "records/paired_trial_record.h"
#include "summary/calibration_summary.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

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

bool IsStable(BranchOutcome outcome) { return outcome == BranchOutcome::kStable; }

// Table 1: one branch's counts, total and split by the initial prediction.
json Table1Column(const std::vector<PairedTrialRecord>& trials, bool with, double confidence) {
  int n[2] = {0, 0};
  int stable[2] = {0, 0};
  json failures = json::object();
  for (const PairedTrialRecord& trial : trials) {
    const BranchOutcome outcome = with ? trial.with.outcome : trial.without;
    const int split = trial.predicted_stable() ? 1 : 0;
    ++n[split];
    if (IsStable(outcome)) {
      ++stable[split];
    } else {
      const std::string name = ToString(outcome);
      failures[name] = failures.value(name, 0) + 1;
    }
  }
  return {{"total", RateJson(stable[0] + stable[1], n[0] + n[1], confidence)},
          {"predicted_stable", RateJson(stable[1], n[1], confidence)},
          {"predicted_unstable", RateJson(stable[0], n[0], confidence)},
          {"failures", failures}};
}

json McNemarWithWithout(const std::vector<PairedTrialRecord>& trials, bool only_unstable) {
  std::vector<bool> with, without;
  for (const PairedTrialRecord& trial : trials) {
    if (only_unstable && trial.predicted_stable()) continue;
    with.push_back(IsStable(trial.with.outcome));
    without.push_back(IsStable(trial.without));
  }
  return McNemarJson(with, without, "with", "without");
}

// The name of a branch's stop reason ("no_grasp_planned" when nothing ran).
std::string StopName(const AdaptedBranchRecord& branch) {
  return branch.stop ? ToString(*branch.stop) : ToString(BranchOutcome::kNoGraspPlanned);
}

json AdaptionJson(const std::vector<PairedTrialRecord>& trials, double confidence) {
  std::vector<double> initial, final, a, b1, b2, gain;
  std::vector<int> histogram;
  int raised = 0;  // executed actions after which the estimate was higher than before (b2 > a)
  json per_trial = json::array();
  json stops = json::object();
  for (const PairedTrialRecord& trial : trials) {
    if (trial.predicted_stable()) continue;
    const std::size_t iterations = trial.with.iterations.size();
    if (histogram.size() <= iterations) histogram.resize(iterations + 1, 0);
    ++histogram[iterations];
    initial.push_back(trial.initial.p);
    final.push_back(trial.with.final_p);
    for (const StepRecord& step : trial.with.iterations) {
      a.push_back(step.a);
      b1.push_back(step.b1);
      b2.push_back(step.b2);
      gain.push_back(step.b2 - step.a);
      raised += step.b2 > step.a ? 1 : 0;
    }
    const std::string stop = StopName(trial.with);
    stops[stop] = stops.value(stop, 0) + 1;
    per_trial.push_back({{"key", trial.key},
                         {"object", trial.object},
                         {"iterations", iterations},
                         {"initial_p", trial.initial.p},
                         {"final_p", trial.with.final_p},
                         {"stop", stop},
                         {"with", ToString(trial.with.outcome)},
                         {"without", ToString(trial.without)}});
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
json CalibrationJson(const std::vector<PairedTrialRecord>& trials, double confidence) {
  // Predicted stable: above the trials' threshold (all agree: StableThreshold checks).
  const double threshold =
      trials.empty() ? GraspAdapterSettings{}.stable_threshold : trials.front().stable_threshold;
  std::vector<std::pair<double, bool>> predicted_stable, all_initial;
  for (const PairedTrialRecord& trial : trials) {
    all_initial.emplace_back(trial.initial.p, IsStable(trial.without));
    if (trial.predicted_stable()) {
      predicted_stable.emplace_back(trial.initial.p, IsStable(trial.without));
    } else if (trial.with.final_p > trial.stable_threshold) {
      predicted_stable.emplace_back(trial.with.final_p, IsStable(trial.with.outcome));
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
          {"bins_predicted_stable", CalibrationBins(predicted_stable, threshold, 1.0, 5)},
          {"bins_all_initial", CalibrationBins(all_initial, 0.0, 1.0, 10)}};
}

// The outcome of baseline `name` in a trial, or nullopt when the trial has no baselines.
std::optional<BranchOutcome> BaselineOutcome(const PairedTrialRecord& trial,
                                             const std::string& name) {
  if (!trial.baselines) return std::nullopt;
  if (name == "random") return trial.baselines->random.outcome;
  if (name == "naive") return trial.baselines->naive.outcome;
  return trial.baselines->oracle.outcome;
}

// One baseline's row: its outcome where given; for predicted-stable initial grasps, where no
// method adapts, a missing baseline outcome is the "without" outcome.
json BaselineJson(const std::vector<PairedTrialRecord>& trials, const std::string& name,
                  double confidence) {
  std::vector<PairedTrialRecord> rows;
  std::vector<bool> baseline, with, without;
  int missing = 0, faults = 0;
  for (const PairedTrialRecord& trial : trials) {
    const std::optional<BranchOutcome> outcome = BaselineOutcome(trial, name);
    if (!outcome && !trial.predicted_stable()) {
      ++missing;
      continue;
    }
    PairedTrialRecord row = trial;
    row.with.outcome = outcome.value_or(trial.without);
    if (row.with.outcome == BranchOutcome::kSimFault) {
      ++faults;
      continue;
    }
    baseline.push_back(IsStable(row.with.outcome));
    with.push_back(IsStable(trial.with.outcome));
    without.push_back(IsStable(trial.without));
    rows.push_back(std::move(row));
  }
  json column = Table1Column(rows, /*with=*/true, confidence);
  column["missing"] = missing;
  column["excluded_sim_fault"] = faults;
  column["mcnemar_vs_without"] = McNemarJson(baseline, without, name, "without");
  column["mcnemar_vs_with"] = McNemarJson(baseline, with, name, "with");
  return column;
}

// Splits the records into counted pairs and exclusions (by reason).
std::vector<PairedTrialRecord> CountedTrials(const std::vector<PairedTrialRecord>& records,
                                             json& excluded) {
  std::vector<PairedTrialRecord> trials;
  json by_reason = json::object();
  int count = 0;
  for (const PairedTrialRecord& record : records) {
    if (IsCountedTrial(record)) {
      trials.push_back(record);
      continue;
    }
    const std::string reason = record.status != "ok" ? "status:" + record.status : "sim_fault";
    ++count;
    by_reason[reason] = by_reason.value(reason, 0) + 1;
  }
  std::sort(trials.begin(), trials.end(),
            [](const PairedTrialRecord& a, const PairedTrialRecord& b) { return a.key < b.key; });
  excluded = {{"count", count}, {"by_reason", by_reason}};
  return trials;
}

// The stable threshold of the counted trials (null when none is counted).
json StableThreshold(const std::vector<PairedTrialRecord>& trials) {
  if (trials.empty()) return nullptr;
  for (const PairedTrialRecord& trial : trials) {
    if (trial.stable_threshold != trials.front().stable_threshold) {
      throw InputError("summary: trial '" + trial.key + "' ran with stable threshold " +
                       std::to_string(trial.stable_threshold) + ", trial '" + trials.front().key +
                       "' with " + std::to_string(trials.front().stable_threshold));
    }
  }
  return trials.front().stable_threshold;
}

// Where the initial grasps touch the object (issue 16's pad coverage): planned grasps, those
// touching with some pad, with hand links but no pad, and with nothing.
json ContactsJson(const std::vector<PairedTrialRecord>& trials) {
  int planned = 0, with_pad = 0, no_pad = 0, nothing = 0;
  for (const PairedTrialRecord& trial : trials) {
    if (!trial.initial.pad_sums) continue;
    ++planned;
    if (trial.initial.touches_with_pads()) {
      ++with_pad;
    } else if (!trial.initial.touching_links.empty()) {
      ++no_pad;
    } else {
      ++nothing;
    }
  }
  return {
      {"planned", planned},
      {"touching_with_pad", with_pad},
      {"touching_no_pad", no_pad},
      {"touching_no_pad_fraction", planned > 0 ? json(double(no_pad) / planned) : json(nullptr)},
      {"no_contact", nothing}};
}

}  // namespace

bool IsCountedTrial(const PairedTrialRecord& trial) {
  return trial.status == "ok" && trial.with.outcome != BranchOutcome::kSimFault &&
         trial.without != BranchOutcome::kSimFault;
}

nlohmann::json ComputeSummary(const std::vector<PairedTrialRecord>& records, double confidence) {
  json excluded;
  const std::vector<PairedTrialRecord> trials = CountedTrials(records, excluded);
  std::map<std::string, int> objects;
  bool any_baselines = false;
  for (const PairedTrialRecord& trial : trials) {
    ++objects[trial.object];
    any_baselines = any_baselines || trial.baselines.has_value();
  }
  json summary = {{"schema", kSummarySchema},
                  {"confidence", confidence},
                  {"predicted_stable_threshold", StableThreshold(trials)},
                  {"num_lines", records.size()},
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
  summary["calibration"].update(InitialCalibrationJson(records, confidence));
  summary["contacts"] = ContactsJson(trials);
  json baselines = json::object();
  if (any_baselines) {
    for (const char* name : {"naive", "oracle", "random"}) {
      baselines[name] = BaselineJson(trials, name, confidence);
    }
  }
  summary["baselines"] = baselines;
  return summary;
}

}  // namespace grasp::cli
