#include "summary/build_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "batch/trial_log.h"
#include "grasp/common/error.h"
#include "records/paired_trial_record.h"
#include "records/run_settings.h"
#include "records/training_report.h"
#include "summary/calibration_summary.h"
#include "summary/class_summary.h"
#include "summary/summary.h"

namespace grasp::cli {
namespace fs = std::filesystem;

namespace {

// The run's accounting (docs/performance.md, "Accounting"): per trial stage and in all, the
// trials, the grasps they judged (every branch's outcome, simulated or reused from an identical
// branch) and simulated, the seconds they simulated and their CPU and wall seconds (their
// threads'), from the `timing` of each stage log's lines; a field some line lacks (a run of an
// older program) is null. The serial stages (prototype learning, training) are not in it.
nlohmann::json Accounting(const fs::path& run_dir) {
  const char* const fields[] = {"grasps", "grasps_simulated", "simulated_s", "cpu_s", "wall_s"};
  // A field's figure: null when unknown, a count for the grasps.
  const auto figure = [](const std::string& field, double sum, bool known) {
    if (!known) return nlohmann::json(nullptr);
    return field.starts_with("grasps") ? nlohmann::json(std::lround(sum)) : nlohmann::json(sum);
  };
  nlohmann::json stages = nlohmann::json::object();
  std::map<std::string, double> total;
  std::map<std::string, bool> complete;
  for (const char* field : fields) complete[field] = true;
  long trials = 0;
  for (const char* stage : {"exploration", "experience", "trials"}) {
    const fs::path log = run_dir / (std::string(stage) + ".log.jsonl");
    if (!fs::exists(log)) continue;
    const std::map<std::string, nlohmann::json> lines = ReadTrialLog(log).trials;
    nlohmann::json& out = stages[stage];
    out["trials"] = lines.size();
    trials += static_cast<long>(lines.size());
    for (const char* field : fields) {
      double sum = 0.0;
      bool all = true;
      for (const auto& [key, line] : lines) {
        const nlohmann::json* timing =
            line.contains(kTimingField) ? &line.at(kTimingField) : nullptr;
        if (timing == nullptr || !timing->contains(field) || !timing->at(field).is_number()) {
          all = false;
          break;
        }
        sum += timing->at(field).get<double>();
      }
      out[field] = figure(field, sum, all);
      total[field] += sum;
      complete[field] = complete[field] && all;
    }
  }
  nlohmann::json all = {{"trials", trials}};
  for (const char* field : fields) all[field] = figure(field, total[field], complete[field]);
  const bool rates = complete["grasps"] && complete["cpu_s"] && complete["simulated_s"] &&
                     total["grasps"] > 0 && total["cpu_s"] > 0;
  all["cpu_s_per_grasp"] = rates ? nlohmann::json(total["cpu_s"] / total["grasps"]) : nullptr;
  all["real_time_factor"] = rates ? nlohmann::json(total["simulated_s"] / total["cpu_s"]) : nullptr;
  return {{"stages", stages}, {"all", all}};
}

}  // namespace

nlohmann::json BuildSummary(const fs::path& run_dir, const SummaryOptions& options) {
  const fs::path trials =
      options.trials_file.empty() ? run_dir / "trials.jsonl" : options.trials_file;
  std::optional<RunSettings> run;
  if (fs::exists(RunSettingsPath(run_dir))) run = ReadRunSettings(run_dir);
  if (!run && !options.stable_threshold) {
    throw InputError(RunSettingsPath(run_dir).string() +
                     ": missing; give --stable-threshold (the run's adaption.stable_threshold)");
  }
  const double threshold = options.stable_threshold.value_or(run ? run->stable_threshold : 0.5);
  const std::vector<PairedTrialRecord> records = ParsePairedTrialRecords(ReadTrialLines(trials));
  const fs::path objects_dir = run ? run->assets_dir / "objects" : options.objects_dir;
  const ObjectClassOf class_of = LoadObjectClasses(objects_dir);
  nlohmann::json summary = ComputeSummary(records, threshold, options.confidence, class_of);
  const std::optional<TrainingReport> training = ReadTrainingReportIfAny(run_dir);
  AddClassSummary(records, run_dir, training, class_of, summary);
  AddHeldOutCalibration(training, summary);
  if (run && run->facts) {
    const RunFacts& f = *run->facts;
    summary["objects_source"] = f.objects_source;
    summary["stand_ins"] = f.stand_ins;
    summary["config"] = {{"source", f.config_source},
                         {"hash", run->config_hash},
                         {"test_seeds", f.test_seeds},
                         {"prototypes", f.num_prototypes},
                         {"training_objects", f.num_training_objects}};
  } else {
    summary["config"] = {{"absent", "no run.json (version 2) beside the trials"}};
  }
  if (training) summary["training"] = training->json;
  summary["accounting"] = Accounting(run_dir);
  // The snapshot sheets the run drew (`grasp reproduce --snapshots`), relative to the run folder.
  for (nlohmann::json& row : summary["trials"]) {
    const fs::path sheet = SnapshotDir(run_dir, row.at("key").get<std::string>()) / "sheet.png";
    row["sheet"] = fs::is_regular_file(sheet)
                       ? nlohmann::json(fs::relative(sheet, run_dir).string())
                       : nlohmann::json(nullptr);
  }
  return summary;
}

}  // namespace grasp::cli
