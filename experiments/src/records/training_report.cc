#include "records/training_report.h"

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "records/calibration_block.h"
#include "records/json_field.h"

namespace grasp::cli {

std::filesystem::path TrainingReportPath(const std::filesystem::path& dir) {
  return dir / "training_report.json";
}

TrainingReport ReadTrainingReport(const std::filesystem::path& dir) {
  const std::filesystem::path path = TrainingReportPath(dir);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": missing (the train stage writes it)");
  }
  TrainingReport report;
  report.json = ReadJsonFile(path);
  const JsonField file(report.json, path.string());
  for (const JsonField& id : file.At("held_out_objects").Items()) {
    report.held_out_objects.push_back(id.String());
  }
  if (file.Has("classifier")) {
    report.classifier =
        stats::SummaryFromJson(report.json.at("classifier"), path.string() + ": classifier");
  }
  if (file.Has("calibration")) {
    const nlohmann::json& calibration = report.json.at("calibration");
    for (const char* set : {"all", "touching"}) {
      file.At("calibration").At(set);  // present
      CheckCalibrationBlock(calibration.at(set), path.string() + ": field 'calibration." + set);
    }
    report.calibration = calibration;
  }
  return report;
}

std::optional<TrainingReport> ReadTrainingReportIfAny(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(TrainingReportPath(dir))) return std::nullopt;
  return ReadTrainingReport(dir);
}

}  // namespace grasp::cli
