#include "records/calibration_block.h"

#include <algorithm>
#include <stdexcept>

#include "grasp/common/error.h"
#include "grasp/stats/binomial.h"
#include "grasp/stats/classification_metrics.h"

namespace grasp::cli {
namespace {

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

}  // namespace

void CheckCalibrationBlock(const json& block, const std::string& where) {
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

}  // namespace grasp::cli
