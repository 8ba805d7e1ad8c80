#include "summary/summary.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/classification_metrics.h"
#include "grasp/stats/mcnemar.h"
#include "grasp/stats/mean_interval.h"
#include "records/calibration_block.h"
#include "records/method_row.h"
#include "summary/calibration_summary.h"
#include "summary/decomposition.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

json Interval(const stats::ConfidenceInterval& ci) { return json::array({ci.lower, ci.upper}); }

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

// The counted trials and the run's stable threshold.
struct Counted {
  std::vector<PairedTrialRecord> trials;  ///< sorted by key
  double threshold = 0.5;
  bool predicted_stable(const PairedTrialRecord& t) const { return t.initial.p > threshold; }
};

// A row of the summary: the outcome it gives a trial, or nullopt where it has none.
using RowOutcome = std::function<std::optional<BranchOutcome>(const PairedTrialRecord&)>;

// Table 1's column of one row: the trials it has an outcome for, total and split by the initial
// prediction, and the failures by outcome.
struct Table1Tally {
  RateTally predicted_stable, predicted_unstable;
  std::map<std::string, int> failures;

  json ToJson(double confidence) const {
    RateTally total{predicted_stable.stable + predicted_unstable.stable,
                    predicted_stable.n + predicted_unstable.n};
    return {{"total", RateJson(total, confidence)},
            {"predicted_stable", RateJson(predicted_stable, confidence)},
            {"predicted_unstable", RateJson(predicted_unstable, confidence)},
            {"failures", failures}};
  }
};

Table1Tally Table1Column(const Counted& c, const RowOutcome& outcome_of) {
  Table1Tally tally;
  for (const PairedTrialRecord& trial : c.trials) {
    const std::optional<BranchOutcome> outcome = outcome_of(trial);
    if (!outcome) continue;
    (c.predicted_stable(trial) ? tally.predicted_stable : tally.predicted_unstable)
        .Add(IsStable(*outcome));
    if (!IsStable(*outcome)) ++tally.failures[ToString(*outcome)];
  }
  return tally;
}

std::optional<BranchOutcome> WithOutcome(const PairedTrialRecord& t) { return t.with.outcome; }
std::optional<BranchOutcome> WithoutOutcome(const PairedTrialRecord& t) { return t.without; }

json McNemarWithWithout(const Counted& c, bool only_unstable) {
  std::vector<bool> with, without;
  for (const PairedTrialRecord& trial : c.trials) {
    if (only_unstable && c.predicted_stable(trial)) continue;
    with.push_back(IsStable(trial.with.outcome));
    without.push_back(IsStable(trial.without));
  }
  return McNemarJson(with, without, "with", "without");
}

// The name of a branch's stop reason ("no_grasp_planned" when nothing ran).
std::string StopName(const AdaptedBranchRecord& branch) {
  return branch.stop ? ToString(*branch.stop) : ToString(BranchOutcome::kNoGraspPlanned);
}

json AdaptionJson(const Counted& c, double confidence) {
  std::vector<double> initial, final, a, b1, b2, gain;
  std::vector<int> histogram;
  int raised = 0;  // executed actions after which the estimate was higher than before (b2 > a)
  json per_trial = json::array();
  std::map<std::string, int> stops;
  for (const PairedTrialRecord& trial : c.trials) {
    if (c.predicted_stable(trial)) continue;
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
    ++stops[stop];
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

// The paper's check: every grasp that was predicted stable (the initial ones, and the final
// ones after adaption) against what happened when it was lifted; its reliability in the one
// calibration-block schema (records/calibration_block.h).
json CalibrationJson(const Counted& c, double confidence) {
  std::vector<double> p;
  std::vector<bool> stable;
  for (const PairedTrialRecord& trial : c.trials) {
    if (c.predicted_stable(trial)) {
      p.push_back(trial.initial.p);
      stable.push_back(IsStable(trial.without));
    } else if (trial.with.final_p > c.threshold) {
      p.push_back(trial.with.final_p);
      stable.push_back(IsStable(trial.with.outcome));
    }
  }
  RateTally tally;
  double expected_failures = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    tally.Add(stable[i]);
    expected_failures += 1.0 - p[i];
  }
  json summary = RateJson(tally, confidence);
  summary["mean_p"] = p.empty() ? json(nullptr) : json(stats::Mean(p));
  summary["expected_failures"] = expected_failures;
  summary["failures"] = tally.n - tally.stable;
  return {{"predicted_stable", summary},
          {"predicted_stable_block", CalibrationBlockJson(p, stable, confidence)}};
}

// A row's outcome on a trial where it has one that is not a sim fault, else nullopt.
std::optional<BranchOutcome> CountedOutcome(const PairedTrialRecord& t, const std::string& row) {
  const std::optional<BranchOutcome> o = MethodRowOutcome(t, row);
  return o && *o != BranchOutcome::kSimFault ? o : std::nullopt;
}

// The McNemar test of row `a` against row `b` ("without" included) over those of `trials` where
// both have an outcome (CountedOutcome).
json McNemarOfRows(const std::vector<const PairedTrialRecord*>& trials, const std::string& a,
                   const std::string& b) {
  std::vector<bool> stable_a, stable_b;
  for (const PairedTrialRecord* t : trials) {
    const std::optional<BranchOutcome> oa = CountedOutcome(*t, a);
    const std::optional<BranchOutcome> ob =
        b == "without" ? std::optional<BranchOutcome>(t->without) : CountedOutcome(*t, b);
    if (!oa || !ob) continue;
    stable_a.push_back(IsStable(*oa));
    stable_b.push_back(IsStable(*ob));
  }
  return McNemarJson(stable_a, stable_b, a, b);
}

std::vector<const PairedTrialRecord*> Pointers(const std::vector<PairedTrialRecord>& trials) {
  std::vector<const PairedTrialRecord*> out;
  for (const PairedTrialRecord& t : trials) out.push_back(&t);
  return out;
}

// One row's Table 1 column over the trials where it has an outcome that is not a sim fault,
// with the trials it has none for (`missing`), its sim faults and its McNemar tests against
// "without" and "with": the baselines block's column (docs/batch.md).
json RowColumnJson(const Counted& c, const std::string& name, double confidence) {
  int missing = 0, faults = 0;
  for (const PairedTrialRecord& trial : c.trials) {
    const std::optional<BranchOutcome> outcome = MethodRowOutcome(trial, name);
    missing += outcome ? 0 : 1;
    faults += outcome == BranchOutcome::kSimFault ? 1 : 0;
  }
  const RowOutcome counted = [&name](const PairedTrialRecord& t) {
    return CountedOutcome(t, name);
  };
  const std::vector<const PairedTrialRecord*> all = Pointers(c.trials);
  json column = Table1Column(c, counted).ToJson(confidence);
  column["missing"] = missing;
  column["excluded_sim_fault"] = faults;
  column["mcnemar_vs_without"] = McNemarOfRows(all, name, "without");
  if (name != "with") column["mcnemar_vs_with"] = McNemarOfRows(all, name, "with");
  return column;
}

// The row's own estimate of the initial grasps that touch with a pad (the paper's: initial.p)
// against the outcome without corrections, as trial_stats.py (the figures' definition) computes it
// for the paper's estimate: n, ROC AUC, ECE (10 bins) and how many estimates share their value to 3
// decimals with at least two others (a cluster at the classifier's bias); null figures when the
// row reads no estimate.
json RowEstimateJson(const std::vector<const PairedTrialRecord*>& trials, const std::string& row) {
  std::vector<double> p;
  std::vector<bool> stable;
  for (const PairedTrialRecord* t : trials) {
    if (!t->plan || !t->initial.touches_with_pads()) continue;
    std::optional<double> estimate;
    if (row == PaperRow().name) {
      estimate = t->initial.p;
    } else if (const auto it = t->methods.find(row); it != t->methods.end()) {
      estimate = it->second.initial_p;
    }
    if (!estimate) continue;
    p.push_back(*estimate);
    stable.push_back(IsStable(t->without));
  }
  json e = {{"touching", p.size()}, {"roc_auc", nullptr}, {"ece", nullptr}, {"clustered", nullptr}};
  if (p.empty()) return e;
  const std::optional<double> auc = stats::RocAuc(p, stable);
  if (auc) e["roc_auc"] = *auc;
  e["ece"] = stats::ExpectedCalibrationError(p, stable, 10);
  e["clustered"] = stats::CountClustered(p, 3, 3);
  return e;
}

// A test-lift row's test lifts (docs/test_lift.md) over the trials where it made one: how many
// it made, regrasped after and dropped the object in, and the detector's verdicts against the
// simulator's truth on every test lift (the confusion rows: truth, columns: detector, in the order
// no_slip, rotation, translation) with the F-score of "rotation"; null for other rows.
json RowTestLiftJson(const std::vector<const PairedTrialRecord*>& trials, const std::string& row) {
  int num_trials = 0, lifts = 0, regrasps = 0, dropped = 0;
  TurnConfusion confusion;
  for (const PairedTrialRecord* t : trials) {
    const auto it = t->methods.find(row);
    if (it == t->methods.end() || !it->second.test_lifts || it->second.test_lifts->empty())
      continue;
    ++num_trials;
    for (const TestLiftRecord& l : *it->second.test_lifts) {
      ++lifts;
      regrasps += l.move_m ? 1 : 0;
      dropped += l.truth.held ? 0 : 1;
      confusion.Add(l.truth.label, l.estimate.turn);
    }
  }
  if (num_trials == 0) return nullptr;
  json out = json::object();
  out["trials"] = num_trials;
  out["test_lifts"] = lifts;
  out["regrasps"] = regrasps;
  out["dropped_in_test_lift"] = dropped;
  out["confusion"] = confusion.ToJson().at("counts");
  const std::optional<double> f1 = confusion.rotation_f1();
  out["rotation_f1"] = f1 ? json(*f1) : json();
  return out;
}

// The methods block (docs/batch.md): every row alike, its column (RowColumnJson), its McNemar
// test against the random row when that ran, and per object class its successes and both tests.
json MethodsJson(const Counted& c, const ObjectClassOf& class_of, double confidence) {
  const std::vector<const PairedTrialRecord*> all = Pointers(c.trials);
  const std::vector<std::string> rows = MethodRowNames(all);
  const auto ran = [&rows](const std::string& row) {
    return !row.empty() && std::find(rows.begin(), rows.end(), row) != rows.end();
  };
  std::map<std::string, std::vector<const PairedTrialRecord*>> by_class;
  for (const std::string& name : ClassNames()) {
    if (name != kUnknownClass) by_class[name];
  }
  for (const PairedTrialRecord* t : all) {
    by_class[class_of ? class_of(t->object) : std::string(kUnknownClass)].push_back(t);
  }
  json methods = json::object();
  for (const std::string& row : rows) {
    json column = RowColumnJson(c, row, confidence);
    const std::string random = RandomRowOf(row);
    const bool against_random = ran(random);
    if (against_random) {
      column["random_row"] = random;
      column["mcnemar_vs_random"] = McNemarOfRows(all, row, random);
    }
    column["estimate"] = RowEstimateJson(all, row);
    if (json lifts = RowTestLiftJson(all, row); !lifts.is_null()) column["test_lift"] = lifts;
    json per_class = json::object();
    for (const auto& [name, trials] : by_class) {
      RateTally tally;
      for (const PairedTrialRecord* t : trials) {
        const std::optional<BranchOutcome> o = CountedOutcome(*t, row);
        if (o) tally.Add(IsStable(*o));
      }
      json cell = RateJson(tally, confidence);
      cell["mcnemar_vs_without"] = McNemarOfRows(trials, row, "without");
      if (against_random) cell["mcnemar_vs_random"] = McNemarOfRows(trials, row, random);
      per_class[name] = std::move(cell);
    }
    column["per_class"] = std::move(per_class);
    methods[row] = std::move(column);
  }
  return methods;
}

// Splits the records into counted pairs (sorted by key) and exclusions (by reason).
std::vector<PairedTrialRecord> CountedTrials(const std::vector<PairedTrialRecord>& records,
                                             json& excluded) {
  std::vector<PairedTrialRecord> trials;
  std::map<std::string, int> by_reason;
  int count = 0;
  for (const PairedTrialRecord& record : records) {
    if (IsCountedTrial(record)) {
      trials.push_back(record);
      continue;
    }
    ++count;
    ++by_reason[record.status != "ok" ? "status:" + record.status : "sim_fault"];
  }
  std::sort(trials.begin(), trials.end(),
            [](const PairedTrialRecord& a, const PairedTrialRecord& b) { return a.key < b.key; });
  excluded = {{"count", count}, {"by_reason", by_reason}};
  return trials;
}

// Where the initial grasps touch the object (issue 16's pad coverage): planned grasps, those
// touching with some pad, with hand links but no pad, and with nothing.
json ContactsJson(const Counted& c) {
  int planned = 0, with_pad = 0, no_pad = 0, nothing = 0;
  for (const PairedTrialRecord& trial : c.trials) {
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

// The report's trials table: every line, counted or not, in key order.
json TrialsTableJson(std::vector<const PairedTrialRecord*> records) {
  std::sort(records.begin(), records.end(),
            [](const PairedTrialRecord* a, const PairedTrialRecord* b) { return a->key < b->key; });
  json rows = json::array();
  for (const PairedTrialRecord* t : records) {
    json row = {{"key", t->key}, {"status", t->status}};
    if (t->status == "ok") {
      row["prototype"] = t->prototype;
      row["initial_p"] = t->initial.p;
      row["without"] = ToString(t->without);
      row["with"] = ToString(t->with.outcome);
      row["iterations"] = t->with.iterations.size();
      row["stop"] = StopName(t->with);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

json RateJson(const RateTally& t, double confidence) {
  json rate = {{"stable", t.stable}, {"unstable", t.n - t.stable}, {"n", t.n}};
  if (t.n == 0) {
    rate["rate"] = nullptr;
    rate["wilson"] = nullptr;
    rate["clopper_pearson"] = nullptr;
    return rate;
  }
  rate["rate"] = static_cast<double>(t.stable) / t.n;
  rate["wilson"] = Interval(stats::WilsonInterval(t.stable, t.n, confidence));
  rate["clopper_pearson"] = Interval(stats::ClopperPearsonInterval(t.stable, t.n, confidence));
  return rate;
}

std::optional<BranchOutcome> MethodRowOutcome(const PairedTrialRecord& t, const std::string& name) {
  if (name == PaperRow().name) return t.with.outcome;
  const auto it = t.methods.find(name);
  if (it == t.methods.end()) return std::nullopt;
  return it->second.outcome;
}

std::vector<std::string> MethodRowNames(const std::vector<const PairedTrialRecord*>& trials) {
  std::vector<std::string> names = {PaperRow().name};
  for (const MethodRow& row : MethodRows()) {
    const bool ran = std::any_of(trials.begin(), trials.end(), [&row](const PairedTrialRecord* t) {
      return t->methods.count(row.name) > 0;
    });
    if (ran) names.push_back(row.name);
  }
  return names;
}

bool IsCountedTrial(const PairedTrialRecord& trial) {
  return trial.status == "ok" && trial.with.outcome != BranchOutcome::kSimFault &&
         trial.without != BranchOutcome::kSimFault;
}

nlohmann::json ComputeSummary(const std::vector<PairedTrialRecord>& records,
                              double stable_threshold, double confidence,
                              const ObjectClassOf& class_of) {
  json excluded;
  const Counted c{CountedTrials(records, excluded), stable_threshold};
  std::map<std::string, int> objects;
  for (const PairedTrialRecord& trial : c.trials) ++objects[trial.object];
  json summary = {{"schema", kSummarySchema},
                  {"confidence", confidence},
                  {"predicted_stable_threshold", stable_threshold},
                  {"num_lines", records.size()},
                  {"num_counted", c.trials.size()},
                  {"num_objects", objects.size()},
                  {"excluded", excluded}};
  summary["table1"] = {{"with", Table1Column(c, WithOutcome).ToJson(confidence)},
                       {"without", Table1Column(c, WithoutOutcome).ToJson(confidence)}};
  const json& with_rate = summary["table1"]["with"]["total"]["rate"];
  const json& without_rate = summary["table1"]["without"]["total"]["rate"];
  summary["difference"] = with_rate.is_null()
                              ? json(nullptr)
                              : json(with_rate.get<double>() - without_rate.get<double>());
  summary["mcnemar"] = McNemarWithWithout(c, false);
  summary["mcnemar_predicted_unstable"] = McNemarWithWithout(c, true);
  summary["adaption"] = AdaptionJson(c, confidence);
  summary["contacts"] = ContactsJson(c);
  summary["calibration"] = CalibrationJson(c, confidence);
  summary["calibration"].update(InitialCalibrationJson(records, confidence));
  summary["methods"] = MethodsJson(c, class_of, confidence);
  // The baselines block as before the method rows: the random, naive and oracle rows' columns.
  json baselines = json::object();
  for (const std::string& row : MethodRowNames(Pointers(c.trials))) {
    if (row == "random" || row == "naive" || row == "oracle") {
      baselines[row] = RowColumnJson(c, row, confidence);
    }
  }
  summary["baselines"] = baselines;
  summary["decomposition"] = DecompositionJson(records, stable_threshold, class_of, confidence);
  std::vector<const PairedTrialRecord*> all;
  for (const PairedTrialRecord& record : records) all.push_back(&record);
  summary["trials"] = TrialsTableJson(std::move(all));
  return summary;
}

}  // namespace grasp::cli
