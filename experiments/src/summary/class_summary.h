#pragma once
/// @file
/// Grasp success per object and per object class (sim::ObjectClass), the summary's blocks
/// `per_object`, `per_class`, `held_out_training` and `exploration_by_class` (docs/batch.md):
///   - per_object: each test object of the trials: its class, the counted trials n (those Table 1
///     counts: IsCountedTrial) and how many were stable without and with corrections;
///   - per_class: the same summed over the objects of each class, with the rates;
///   - held_out_training: the planned grasps (experience.jsonl, label0) on the training objects
///     that training_report.json lists as held out, per object, per class and in total;
///   - exploration_by_class: the exploration grasps (exploration.jsonl) per class, tried and
///     stable (lifted and held).
/// Sim faults are not counted (a grasp that faulted says nothing about the object), and neither
/// are lines whose status is not "ok" (a stage line without a plan, an errored trial). Every
/// count is a struct tally, written to JSON once.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/experience_record.h"
#include "records/exploration_record.h"
#include "records/paired_trial_record.h"
#include "records/training_report.h"

namespace grasp::cli {

/// The class of an object id: sim::ToString(ObjectClass) ("box", ...), or "unknown" for an id
/// that no object set lists (a run of objects since removed from the sets).
using ObjectClassOf = std::function<std::string(const std::string& id)>;

/// The class written for ids that no set lists.
inline constexpr const char* kUnknownClass = "unknown";

/// The class names in table order: the five of sim::ObjectClass, then "unknown".
std::vector<std::string> ClassNames();

/// The lookup over `objects_dir`'s test_set.yaml and training_set.yaml (procedural ids by kind).
/// @throws InputError for a set file that does not load (see sim::LoadObjectSet).
ObjectClassOf LoadObjectClasses(const std::filesystem::path& objects_dir);

/// One test object's counted trials.
struct ObjectTally {
  std::string object_class;
  int n = 0;               ///< counted trials
  int stable_without = 0;  ///< of them, stable without corrections
  int stable_with = 0;     ///< and with
};

/// The tallies of every object of `records` (an object whose trials all were excluded has n = 0).
std::map<std::string, ObjectTally> PerObjectTallies(const std::vector<PairedTrialRecord>& records,
                                                    const ObjectClassOf& class_of);

/// `per_object`: {id: {class, n, stable_without, stable_with}}.
nlohmann::json PerObjectJson(const std::map<std::string, ObjectTally>& per_object);

/// `per_class`: {class: {objects, n, stable_without, stable_with, rate_without, rate_with}}; every
/// sim::ObjectClass has a row (zeros without objects), "unknown" one only when an object has it.
/// Rates are null when n = 0.
nlohmann::json PerClassJson(const std::map<std::string, ObjectTally>& per_object);

/// `held_out_training` from the held-out ids and the experience records: {objects: [ids],
/// per_object: {id: {class, n, stable, not_counted}}, per_class: {class: {objects, n, stable,
/// rate}}, total: {objects, n, stable, rate}}. n counts the planned grasps (status "ok", label0
/// not "sim_fault"); stable those whose label0 is "stable".
nlohmann::json HeldOutTrainingJson(const std::vector<std::string>& held_out,
                                   const std::vector<ExperienceRecord>& experience,
                                   const ObjectClassOf& class_of);

/// `exploration_by_class` from the exploration records: {class: {objects, grasps, stable, rate,
/// sim_fault}} over the classes that were explored.
nlohmann::json ExplorationByClassJson(const std::vector<ExplorationRecord>& exploration,
                                      const ObjectClassOf& class_of);

/// Adds the four blocks to `summary`. `run_dir` holds the stage files, `training` its
/// training_report.json (ReadTrainingReportIfAny); when that or experience.jsonl is missing,
/// held_out_training is {"absent": "<reason>"}, and so is
/// exploration_by_class without exploration.jsonl (a folder of trials only).
/// @throws InputError for a stage file that is there but malformed.
void AddClassSummary(const std::vector<PairedTrialRecord>& records,
                     const std::filesystem::path& run_dir,
                     const std::optional<TrainingReport>& training, const ObjectClassOf& class_of,
                     nlohmann::json& summary);

/// The methods x classes table of a summary (as `grasp summarize` prints it): "without" (from
/// per_class), then every row of the `methods` block, in its order (decomposition.rows, else
/// the block's): stable/n per class and in total, and the exact McNemar p of the total against
/// "without" and against the random row ("-" where there is none). Empty without a methods block.
std::string FormatMethodsTable(const nlohmann::json& summary);

/// The per-class table of a summary (as `grasp summarize` prints it): one row per class with
/// objects, trials, stable without and with corrections and the held-out training objects'
/// planned grasps (stable/n), then a total row.
std::string FormatClassTable(const nlohmann::json& summary);

}  // namespace grasp::cli
