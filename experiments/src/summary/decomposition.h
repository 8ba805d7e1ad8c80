#pragma once
/// @file
/// The effect of corrections, decomposed (summary.json "decomposition"; docs/experiment.md,
/// "Decomposition"): of the counted trials (those Table 1 counts, IsCountedTrial), how many the
/// branch without corrections fails, and why (the failure anatomy's category, or no grasp
/// planned); how many of those failures the estimate flags (predicted unstable: initial.p at or
/// below the run's stable threshold), and how many stable grasps it flags too (false alarms);
/// how many failures the action set could rescue at all (the ceiling: some sequence of at most d
/// actions lifted stable, d = 1 .. ceiling depth); how many each method row rescued and how many
/// stable grasps each broke: the paper's "with" and every row of the lines (`rows`, in the
/// summary's order: MethodRowNames). In total, per object class and per object; each split by
/// failure category too.
///
/// Every row's outcome is its own (MethodRowOutcome; a row that lifted at once has the outcome
/// without corrections); a row has no outcome on a line without it or with a row sim fault,
/// which `missing` counts. The counts then obey, in every block (row X of `rows`; M_X the row's
/// missing trials):
///
///   trials = without_stable + failures,  failures = sum of categories,
///   rates.X.n = trials - M_X.without_stable - M_X.failures,
///   rates.X.stable = without_stable - M_X.without_stable - broken.X + rescued.X,
///   rates.ceiling.stable = without_stable + rescuable[depth],
///   rescued.X <= flagged for a row that gates on the estimate (every row but replan),
///   rescuable[1] <= ... <= rescuable[depth] <= failures,
///
/// and the per-class and the per-object blocks sum to the total. rates.with and rates.without
/// are Table 1's totals, rates.X the method rows' (methods.X.total).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/paired_trial_record.h"
#include "summary/class_summary.h"

namespace grasp::cli {

/// The name of the category of a failure without anatomy because no grasp was planned.
inline constexpr const char* kNoGraspPlannedCategory = "no_grasp_planned";

/// The "decomposition" block of the counted trials of `records` (any order): {ceiling_depth,
/// rows, total, per_class, per_object}, each block as docs/batch.md describes it. `class_of` names
/// each object's class (empty: "unknown"); every class of sim::ObjectClass has a per_class block.
/// A trial is predicted stable when initial.p > `stable_threshold`; rates carry intervals at
/// `confidence`.
/// @throws InputError naming the trial when the lines disagree on the ceiling's depth, or a
///         planned failure has no ceiling while others have one (lines of two configs).
nlohmann::json DecompositionJson(const std::vector<PairedTrialRecord>& records,
                                 double stable_threshold, const ObjectClassOf& class_of,
                                 double confidence = 0.95);

/// The decomposition as `grasp summarize` prints it: a line per class and the total (trials,
/// failures, flagged, rescuable at each depth, rescued and broken by each of `rows`), then the
/// total's failure categories. Empty when the summary has no decomposition.
std::string FormatDecomposition(const nlohmann::json& summary);

}  // namespace grasp::cli
