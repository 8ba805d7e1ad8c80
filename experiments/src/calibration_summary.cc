#include "calibration_summary.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/classification_metrics.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json BinJson(const stats::ReliabilityBin& bin, double confidence) {
  json out = {{"lower", bin.lower}, {"upper", bin.upper},
              {"count", bin.count}, {"num_stable", bin.num_stable},
              {"mean_p", nullptr},  {"rate", nullptr},
              {"wilson", nullptr}};
  if (bin.count == 0) return out;
  const stats::ConfidenceInterval ci = stats::WilsonInterval(bin.num_stable, bin.count, confidence);
  out["mean_p"] = bin.mean_predicted;
  out["rate"] = bin.observed_rate;
  out["wilson"] = json::array({ci.lower, ci.upper});
  return out;
}

// A block as CalibrationBlockJson writes it (training_report.json is read back). `where` is
// "<file>: field '<name>"; the messages close the quote.
void CheckBlock(const json& block, const std::string& where) {
  if (!block.is_object()) throw InputError(where + "': expected a calibration block (an object)");
  for (const char* key : {"n", "num_stable", "num_clustered"}) {
    if (!block.contains(key) || !block.at(key).is_number_integer()) {
      throw InputError(where + "." + key + "': expected an integer");
    }
  }
  for (const char* key :
       {"roc_auc", "expected_calibration_error", "brier_score", "clustered_share"}) {
    if (!block.contains(key) || !(block.at(key).is_number() || block.at(key).is_null())) {
      throw InputError(where + "." + key + "': expected a number or null");
    }
  }
  if (!block.contains("reliability") || !block.at("reliability").is_array()) {
    throw InputError(where + ".reliability': expected an array of bins");
  }
}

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

json CalibrationBlockJson(const std::vector<double>& p, const std::vector<bool>& stable,
                          double confidence) {
  if (p.size() != stable.size()) {
    throw std::invalid_argument("CalibrationBlockJson: p has " + std::to_string(p.size()) +
                                " entries but stable has " + std::to_string(stable.size()));
  }
  json block = {{"n", p.size()},
                {"num_stable", std::count(stable.begin(), stable.end(), true)},
                {"roc_auc", nullptr},
                {"expected_calibration_error", nullptr},
                {"brier_score", nullptr},
                {"num_clustered", 0},
                {"clustered_share", nullptr},
                {"reliability", json::array()}};
  if (p.empty()) return block;
  const stats::ClassificationSummary s = stats::Summarize(p, stable);
  const int clustered = s.num_clustered.value_or(stats::CountClustered(p));
  block["roc_auc"] = s.roc_auc ? json(*s.roc_auc) : json(nullptr);
  block["expected_calibration_error"] = s.expected_calibration_error;
  block["brier_score"] = s.brier_score;
  block["num_clustered"] = clustered;
  block["clustered_share"] = static_cast<double>(clustered) / static_cast<double>(p.size());
  for (const stats::ReliabilityBin& bin : s.reliability) {
    block["reliability"].push_back(BinJson(bin, confidence));
  }
  return block;
}

json CalibrationSetsJson(const std::vector<double>& p, const std::vector<bool>& stable,
                         const std::vector<bool>& touching, double confidence) {
  if (touching.size() != p.size()) {
    throw std::invalid_argument("CalibrationSetsJson: p has " + std::to_string(p.size()) +
                                " entries but touching has " + std::to_string(touching.size()));
  }
  std::vector<double> p_touching;
  std::vector<bool> stable_touching;
  for (std::size_t i = 0; i < p.size() && i < stable.size(); ++i) {
    if (!touching[i]) continue;
    p_touching.push_back(p[i]);
    stable_touching.push_back(stable[i]);
  }
  return {{"all", CalibrationBlockJson(p, stable, confidence)},
          {"touching", CalibrationBlockJson(p_touching, stable_touching, confidence)}};
}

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
    const auto& sums = trial.initial.pad_sums;
    touching.push_back(
        sums && std::any_of(sums->begin(), sums->end(), [](double sum) { return sum > 0.0; }));
  }
  json sets = CalibrationSetsJson(p, stable, touching, confidence);
  return {{"initial_all", sets["all"]}, {"initial_touching", sets["touching"]}};
}

void AddHeldOutCalibration(const fs::path& run_dir, json& summary) {
  const fs::path path = run_dir / "training_report.json";
  json& out = summary["calibration"]["held_out_training"];
  if (!fs::exists(path)) {
    out = {{"absent", "no training_report.json in the run folder"}};
    return;
  }
  const json report = ReadJsonFile(path);
  if (!report.is_object() || !report.contains("calibration")) {
    out = {{"absent",
            "training_report.json has no 'calibration' block (no held-out samples, or written "
            "before it existed)"}};
    return;
  }
  const json& calibration = report.at("calibration");
  for (const char* set : {"all", "touching"}) {
    if (!calibration.is_object() || !calibration.contains(set)) {
      throw InputError(path.string() + ": field 'calibration." + set + "': missing");
    }
    CheckBlock(calibration.at(set), path.string() + ": field 'calibration." + set);
  }
  out = calibration;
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
