// `grasp evaluate`: the held-out evaluation of the stability classifiers that `grasp train`
// wrote into <out>/training_report.json, printed for a reader: overall and per prototype
// (n, accuracy, ROC AUC, Brier, ECE), then the reliability table.
//
// The figures are those of the held-out split (a model trained without the held-out objects,
// tested on them); the final stability_model.json is trained on every object, so evaluating it
// on the folder's own experience would not be held out. Hence the report is read, not recomputed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/stats/classification_metrics.h"
#include "records/training_report.h"

namespace grasp::cli {
namespace fs = std::filesystem;
namespace {

struct EvaluateOptions {
  std::string out = "results/reproduce";
  bool per_prototype_tables = false;
};

TrainingReport ReadReport(const fs::path& out_dir) {
  if (!fs::is_directory(out_dir)) {
    throw InputError(out_dir.string() + ": no such output folder");
  }
  if (!fs::exists(TrainingReportPath(out_dir))) {
    throw InputError(TrainingReportPath(out_dir).string() + ": missing (run grasp train --out " +
                     out_dir.string() + " first)");
  }
  return ReadTrainingReport(out_dir);
}

std::string Row(const std::string& name, const stats::ClassificationSummary& s) {
  char auc[16] = "n/a";
  if (s.roc_auc) std::snprintf(auc, sizeof auc, "%.4f", *s.roc_auc);
  char line[160];
  std::snprintf(line, sizeof line, "%-13s %5d %7d %9.4f %8s %8.4f %8.4f\n", name.c_str(),
                s.num_examples, s.num_stable, s.accuracy, auc, s.brier_score,
                s.expected_calibration_error);
  return line;
}

// The per-prototype summaries in numeric id order.
std::vector<std::pair<int, stats::ClassificationSummary>> PerPrototype(const nlohmann::json& report,
                                                                       const std::string& where) {
  std::vector<std::pair<int, stats::ClassificationSummary>> rows;
  if (!report.contains("per_prototype")) return rows;
  const nlohmann::json& per = report.at("per_prototype");
  if (!per.is_object()) throw InputError(where + ": field 'per_prototype': expected an object");
  for (const auto& [key, value] : per.items()) {
    std::size_t used = 0;
    int id = 0;
    try {
      id = std::stoi(key, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != key.size() || key.empty()) {
      throw InputError(where + ": field 'per_prototype': key '" + key + "' is not a prototype id");
    }
    rows.emplace_back(id, stats::SummaryFromJson(value, where + ": per_prototype." + key));
  }
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return rows;
}

// The held-out predictor block (b1: eq. 4's estimate, b2: the classifier on the true next
// reading), one row per predictor; empty when the report has none.
std::string PredictorTable(const nlohmann::json& report, const std::string& where) {
  if (!report.contains("predictor")) return "";
  const nlohmann::json& block = report.at("predictor");
  if (!block.is_object()) throw InputError(where + ": field 'predictor': expected an object");
  std::string out = "\nheld-out transitions: predicted (b1) against true (b2) estimate\n";
  char line[200];
  std::snprintf(line, sizeof line, "%-10s %5s %8s %8s %10s %10s %12s\n", "predictor", "n",
                "mean b1", "mean b2", "b1 - b2", "|b1 - b2|", "corr(b1,b2)");
  out += line;
  for (const auto& entry : block.items()) {
    const std::string& name = entry.key();
    const nlohmann::json& s = entry.value();
    const auto number = [&](const char* key) {
      if (!s.is_object() || !s.contains(key) || !s[key].is_number()) {
        throw InputError(where + ": predictor." + name + "." + key + ": missing or not a number");
      }
      return s[key].get<double>();
    };
    std::snprintf(line, sizeof line, "%-10s %5.0f %8.3f %8.3f %+10.3f %10.3f %12.3f\n",
                  name.c_str(), number("count"), number("mean_p_predicted"), number("mean_p_truth"),
                  number("mean_p_error"), number("mean_abs_p_error"),
                  number("corr_p_predicted_truth"));
    out += line;
  }
  return out;
}

void Evaluate(const EvaluateOptions& o) {
  const fs::path out_dir(o.out);
  const TrainingReport training = ReadReport(out_dir);
  const nlohmann::json& report = training.json;
  const std::string where = TrainingReportPath(out_dir).string();
  const auto count = [&](const char* key) {
    const auto it = report.find(key);
    if (it == report.end() || !it->is_number_unsigned()) {
      throw InputError(where + ": field '" + key + "': missing or not a count");
    }
    return it->get<std::size_t>();
  };
  const std::size_t train = count("train_samples");
  const std::size_t test = count("test_samples");
  std::string held;
  for (const std::string& id : training.held_out_objects) held += (held.empty() ? "" : ", ") + id;
  // Read everything before printing: bad input prints nothing but the error line.
  const std::optional<stats::ClassificationSummary>& overall = training.classifier;
  const auto per = PerPrototype(report, where);
  const std::string predictors = PredictorTable(report, where);
  std::printf("held-out evaluation of the stability classifiers (%s)\n", where.c_str());
  std::printf("trained on %zu samples; tested on %zu samples of the held-out objects: %s\n", train,
              test, held.empty() ? "(none)" : held.c_str());
  if (!overall) {
    std::printf("no held-out figures: the training or the held-out set is empty\n");
    return;
  }
  std::printf("\n%-13s %5s %7s %9s %8s %8s %8s\n", "", "n", "stable", "accuracy", "ROC AUC",
              "Brier", "ECE");
  std::printf("%s", Row("overall", *overall).c_str());
  for (const auto& [id, s] : per)
    std::printf("%s", Row("prototype " + std::to_string(id), s).c_str());
  std::printf("(accuracy at p >= 0.5; ECE over %zu equal-width bins)\n\n",
              overall->reliability.size());
  std::printf("%s", overall->ToString("reliability, overall").c_str());
  if (o.per_prototype_tables) {
    for (const auto& [id, s] : per) {
      std::printf("\n%s", s.ToString("reliability, prototype " + std::to_string(id)).c_str());
    }
  }
  std::printf("%s", predictors.c_str());
}

}  // namespace

void RegisterEvaluateCommand(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Print the held-out evaluation of the stability classifiers that grasp train "
      "wrote into --out (accuracy, ROC AUC, Brier, ECE overall and per prototype; "
      "the reliability table)");
  cmd->add_option("--out", options->out, "the reproduce/train output folder")
      ->capture_default_str();
  cmd->add_flag("--per-prototype-tables", options->per_prototype_tables,
                "also print each prototype's reliability table");
  cmd->callback([options] { Evaluate(*options); });
}

}  // namespace grasp::cli
