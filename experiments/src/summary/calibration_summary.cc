#include "summary/calibration_summary.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/classification_metrics.h"
#include "records/training_report.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// "n 30, AUC 0.540, ECE 0.123, clustered 40.0%" of a block.
std::string BlockText(const json& block) {
  const auto number = [&](const char* key, const char* format, double scale) {
    const json& v = block.at(key);
    if (!v.is_number()) return std::string("n/a");
    char text[32];
    std::snprintf(text, sizeof text, format, scale * v.get<double>());
    return std::string(text);
  };
  return "n " + std::to_string(block.at("n").get<int>()) + ", AUC " +
         number("roc_auc", "%.3f", 1.0) + ", ECE " +
         number("expected_calibration_error", "%.3f", 1.0) + ", clustered " +
         number("clustered_share", "%.1f%%", 100.0);
}

}  // namespace

json InitialCalibrationJson(const std::vector<PairedTrialRecord>& records, double confidence) {
  // In key order, so that the sums (and their last bits) do not depend on the lines' order.
  std::vector<const PairedTrialRecord*> ok;
  for (const PairedTrialRecord& trial : records) {
    if (trial.status == "ok") ok.push_back(&trial);
  }
  std::sort(ok.begin(), ok.end(), [](const auto* a, const auto* b) { return a->key < b->key; });
  std::vector<double> p;
  std::vector<bool> stable, touching;
  for (const PairedTrialRecord* record : ok) {
    const PairedTrialRecord& trial = *record;
    p.push_back(trial.initial.p);
    stable.push_back(trial.without == BranchOutcome::kStable);
    touching.push_back(trial.initial.touches_with_pads());
  }
  json sets = CalibrationSetsJson(p, stable, touching, confidence);
  return {{"initial_all", sets["all"]}, {"initial_touching", sets["touching"]}};
}

void AddHeldOutCalibration(const std::optional<TrainingReport>& training, json& summary) {
  json& out = summary["calibration"]["held_out_training"];
  if (!training) {
    out = {{"absent", "no training_report.json in the run folder"}};
    return;
  }
  if (!training->calibration) {
    out = {{"absent",
            "training_report.json has no 'calibration' block (no held-out samples, or written "
            "before it existed)"}};
    return;
  }
  out = *training->calibration;
}

std::string FormatCalibrationLine(const json& summary) {
  const json& calibration = summary.at("calibration");
  std::string line =
      "calibration, touching initial grasps: " + BlockText(calibration.at("initial_touching")) +
      "; held-out training: ";
  const json& held = calibration.value("held_out_training", json{{"absent", "not computed"}});
  if (held.contains("absent")) {
    line += "absent (" + held.at("absent").get<std::string>() + ")";
  } else {
    line += BlockText(held.at("touching"));
  }
  return line + "\n";
}

}  // namespace grasp::cli
