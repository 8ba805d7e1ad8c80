#pragma once
/// @file
/// The experiment summary of a run's paired trials: Table 1 (stable/unstable with and without
/// corrections, split by the initial grasp's prediction), the exact McNemar test on the paired
/// outcomes, the adaption statistics of Figs. 4-6 (iterations, initial/final estimates, a/b1/b2
/// per step), the calibration of predicted-stable grasps, the method rows (every row alike, per
/// object class, with McNemar against "without" and the random row; the baselines block keeps the
/// random, naive and oracle rows' columns as before), the trials table and the effect decomposed
/// (summary/decomposition.h), each rate with Wilson and Clopper-Pearson intervals. docs/batch.md
/// defines the schema; summary/build_summary.h adds the blocks that come from the rest of the run
/// folder.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/paired_trial_record.h"
#include "summary/class_summary.h"

namespace grasp::cli {

/// Version tag written into every summary ("schema" field).
inline constexpr const char* kSummarySchema = "grasp-summary/3";

/// Computes the summary from trial records (any order; the result does not depend on it).
/// Records whose status is not "ok", and pairs where either branch ended in "sim_fault", are
/// excluded from every count and tallied under "excluded". A grasp is predicted stable when its
/// estimate exceeds `stable_threshold` (the run's adaption.stable_threshold, written as
/// "predicted_stable_threshold"; the paper: > 50%). `class_of` names each object's class for the
/// decomposition's per-class blocks (summary/decomposition.h); empty: every object "unknown".
nlohmann::json ComputeSummary(const std::vector<PairedTrialRecord>& trials, double stable_threshold,
                              double confidence = 0.95, const ObjectClassOf& class_of = {});

/// True when ComputeSummary counts `trial`: its status is "ok" and neither branch ended in
/// "sim_fault".
bool IsCountedTrial(const PairedTrialRecord& trial);

/// A success count: n tries, `stable` of them held.
struct RateTally {
  int stable = 0;
  int n = 0;
  void Add(bool is_stable) {
    ++n;
    stable += is_stable ? 1 : 0;
  }
};

/// The summary's *rate* object of `tally` (docs/batch.md): {stable, unstable, n, rate, wilson,
/// clopper_pearson} at `confidence`, rate and intervals null when n = 0.
nlohmann::json RateJson(const RateTally& tally, double confidence);

/// The outcome the method row `name` gives a trial: the line's "with" for the paper's row
/// ("with"), its methods.<name> otherwise; nullopt when the line has no such row (the row's
/// `missing`: a line of a config that did not list it).
std::optional<BranchOutcome> MethodRowOutcome(const PairedTrialRecord& trial,
                                              const std::string& name);

/// The method rows of `trials` in the summary's order: "with", then the rows of MethodRows()
/// (records/method_row.h) that some trial has.
std::vector<std::string> MethodRowNames(const std::vector<const PairedTrialRecord*>& trials);

}  // namespace grasp::cli
