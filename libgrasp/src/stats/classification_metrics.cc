#include "grasp/stats/classification_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "../stability/json_fields.h"

namespace grasp::stats {
namespace {

void Check(const std::vector<double>& p, const std::vector<bool>& stable, const char* where) {
  const std::string fn(where);
  if (p.empty()) throw std::invalid_argument(fn + ": no predictions (p is empty)");
  if (p.size() != stable.size()) {
    throw std::invalid_argument(fn + ": p has " + std::to_string(p.size()) +
                                " entries but stable has " + std::to_string(stable.size()));
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p[i] >= 0.0 && p[i] <= 1.0)) {
      throw std::invalid_argument(fn + ": p[" + std::to_string(i) + "] = " + std::to_string(p[i]) +
                                  " is not a probability in [0, 1]");
    }
  }
}

void CheckBins(int num_bins, const char* where) {
  if (num_bins < 1) {
    throw std::invalid_argument(std::string(where) + ": num_bins = " + std::to_string(num_bins) +
                                " must be >= 1");
  }
}

std::vector<ReliabilityBin> Table(const std::vector<double>& p, const std::vector<bool>& stable,
                                  int num_bins) {
  std::vector<ReliabilityBin> bins(static_cast<std::size_t>(num_bins));
  std::vector<double> sum_p(bins.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Bin b holds b / B <= p < (b + 1) / B with the edges as doubles: p * B may round across an
    // edge, so the bin is checked against the edges themselves.
    int b = std::min(num_bins - 1, static_cast<int>(std::floor(p[i] * num_bins)));
    if (b > 0 && p[i] < static_cast<double>(b) / num_bins) --b;
    if (b + 1 < num_bins && p[i] >= static_cast<double>(b + 1) / num_bins) ++b;
    const auto k = static_cast<std::size_t>(b);
    ++bins[k].count;
    sum_p[k] += p[i];
    bins[k].num_stable += stable[i] ? 1 : 0;
  }
  for (std::size_t k = 0; k < bins.size(); ++k) {
    bins[k].lower = static_cast<double>(k) / num_bins;
    bins[k].upper = static_cast<double>(k + 1) / num_bins;
    if (bins[k].count > 0) {
      bins[k].mean_predicted = sum_p[k] / bins[k].count;
      bins[k].observed_rate = static_cast<double>(bins[k].num_stable) / bins[k].count;
    }
  }
  return bins;
}

double Ece(const std::vector<ReliabilityBin>& bins, std::size_t n) {
  double ece = 0.0;
  for (const auto& b : bins) {
    ece += static_cast<double>(b.count) / static_cast<double>(n) *
           std::abs(b.mean_predicted - b.observed_rate);
  }
  return ece;
}

}  // namespace

double Accuracy(const std::vector<double>& p, const std::vector<bool>& stable, double threshold) {
  Check(p, stable, "Accuracy");
  std::size_t correct = 0;
  for (std::size_t i = 0; i < p.size(); ++i) correct += ((p[i] >= threshold) == stable[i]) ? 1 : 0;
  return static_cast<double>(correct) / static_cast<double>(p.size());
}

std::optional<double> RocAuc(const std::vector<double>& p, const std::vector<bool>& stable) {
  Check(p, stable, "RocAuc");
  const std::size_t n = p.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  // Average 1-based ranks over runs of equal p, then the Mann-Whitney U of the stable class.
  double rank_sum_stable = 0.0;
  std::size_t num_stable = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && p[order[j]] == p[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t k = i; k < j; ++k) {
      if (stable[order[k]]) {
        rank_sum_stable += mean_rank;
        ++num_stable;
      }
    }
    i = j;
  }
  const std::size_t num_unstable = n - num_stable;
  if (num_stable == 0 || num_unstable == 0) return std::nullopt;
  const double ns = static_cast<double>(num_stable);
  const double u = rank_sum_stable - ns * (ns + 1.0) / 2.0;
  return u / (ns * static_cast<double>(num_unstable));
}

double BrierScore(const std::vector<double>& p, const std::vector<bool>& stable) {
  Check(p, stable, "BrierScore");
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = p[i] - (stable[i] ? 1.0 : 0.0);
    sum += d * d;
  }
  return sum / static_cast<double>(p.size());
}

double LogLoss(const std::vector<double>& p, const std::vector<bool>& stable) {
  Check(p, stable, "LogLoss");
  constexpr double kClip = 1e-15;
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double q = std::clamp(p[i], kClip, 1.0 - kClip);
    sum -= stable[i] ? std::log(q) : std::log1p(-q);
  }
  return sum / static_cast<double>(p.size());
}

std::vector<ReliabilityBin> ReliabilityTable(const std::vector<double>& p,
                                             const std::vector<bool>& stable, int num_bins) {
  Check(p, stable, "ReliabilityTable");
  CheckBins(num_bins, "ReliabilityTable");
  return Table(p, stable, num_bins);
}

double ExpectedCalibrationError(const std::vector<double>& p, const std::vector<bool>& stable,
                                int num_bins) {
  Check(p, stable, "ExpectedCalibrationError");
  CheckBins(num_bins, "ExpectedCalibrationError");
  return Ece(Table(p, stable, num_bins), p.size());
}

int CountClustered(const std::vector<double>& p, int decimals, int min_shared) {
  if (decimals < 0 || decimals > 17) {
    throw std::invalid_argument("CountClustered: decimals = " + std::to_string(decimals) +
                                " is not in [0, 17]");
  }
  if (min_shared < 1) {
    throw std::invalid_argument("CountClustered: min_shared = " + std::to_string(min_shared) +
                                " must be >= 1");
  }
  // The printed form is correctly rounded (half to even on the exact binary value), as Python's
  // round(p, decimals) is; p * 10^decimals would round twice.
  std::map<std::string, int> shared;
  char text[64];
  for (double value : p) {
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    ++shared[text];
  }
  int clustered = 0;
  for (const auto& [value, count] : shared) clustered += count >= min_shared ? count : 0;
  return clustered;
}

ClassificationSummary Summarize(const std::vector<double>& p, const std::vector<bool>& stable,
                                int num_bins) {
  Check(p, stable, "Summarize");
  CheckBins(num_bins, "Summarize");
  ClassificationSummary s;
  s.num_examples = static_cast<int>(p.size());
  s.num_stable = static_cast<int>(std::count(stable.begin(), stable.end(), true));
  s.accuracy = Accuracy(p, stable);
  int correct = 0;
  for (std::size_t i = 0; i < p.size(); ++i) correct += ((p[i] >= 0.5) == stable[i]) ? 1 : 0;
  s.num_correct = correct;
  s.roc_auc = RocAuc(p, stable);
  s.brier_score = BrierScore(p, stable);
  s.log_loss = LogLoss(p, stable);
  s.reliability = Table(p, stable, num_bins);
  s.expected_calibration_error = Ece(s.reliability, p.size());
  s.num_clustered = CountClustered(p);
  return s;
}

std::string ClassificationSummary::ToString(const std::string& title) const {
  std::ostringstream out;
  char line[160];
  out << title << ": n = " << num_examples << " (" << num_stable << " stable)\n";
  char auc[32] = "n/a";
  if (roc_auc) std::snprintf(auc, sizeof auc, "%.4f", *roc_auc);
  std::snprintf(line, sizeof line,
                "  accuracy %.4f  ROC AUC %s  Brier %.4f  log loss %.4f  ECE %.4f\n", accuracy, auc,
                brier_score, log_loss, expected_calibration_error);
  out << line;
  out << "  bin            count  mean p  observed\n";
  for (const auto& b : reliability) {
    std::snprintf(line, sizeof line, "  [%.2f, %.2f%c  %6d  %6.3f  %8.3f\n", b.lower, b.upper,
                  b.upper >= 1.0 ? ']' : ')', b.count, b.mean_predicted, b.observed_rate);
    out << line;
  }
  return out.str();
}

void to_json(nlohmann::json& j, const ClassificationSummary& s) {
  j = nlohmann::json{{"num_examples", s.num_examples},
                     {"num_stable", s.num_stable},
                     {"accuracy", s.accuracy},
                     {"roc_auc", s.roc_auc ? nlohmann::json(*s.roc_auc) : nlohmann::json(nullptr)},
                     {"brier_score", s.brier_score},
                     {"log_loss", s.log_loss},
                     {"expected_calibration_error", s.expected_calibration_error}};
  if (s.num_clustered) j["num_clustered"] = *s.num_clustered;
  if (s.num_correct) j["num_correct"] = *s.num_correct;
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& b : s.reliability) {
    bins.push_back({{"lower", b.lower},
                    {"upper", b.upper},
                    {"count", b.count},
                    {"num_stable", b.num_stable},
                    {"mean_predicted", b.mean_predicted},
                    {"observed_rate", b.observed_rate}});
  }
  j["reliability"] = std::move(bins);
}

ClassificationSummary SummaryFromJson(const nlohmann::json& j, const std::string& where) {
  using internal::FieldError;
  using internal::Integer;
  using internal::Number;
  ClassificationSummary s;
  s.num_examples = static_cast<int>(Integer(j, "num_examples", where));
  s.num_stable = static_cast<int>(Integer(j, "num_stable", where));
  s.accuracy = Number(j, "accuracy", where);
  const nlohmann::json& auc = internal::Field(j, "roc_auc", where);
  if (!auc.is_null()) s.roc_auc = internal::FiniteNumber(auc, "roc_auc", where);
  s.brier_score = Number(j, "brier_score", where);
  s.log_loss = Number(j, "log_loss", where);
  s.expected_calibration_error = Number(j, "expected_calibration_error", where);
  if (j.contains("num_clustered")) {
    s.num_clustered = static_cast<int>(Integer(j, "num_clustered", where));
  }
  if (j.contains("num_correct")) {
    s.num_correct = static_cast<int>(Integer(j, "num_correct", where));
    if (*s.num_correct < 0 || *s.num_correct > s.num_examples) {
      FieldError(where, "num_correct",
                 std::to_string(*s.num_correct) +
                     " is not in [0, num_examples = " + std::to_string(s.num_examples) + "]");
    }
  }
  const nlohmann::json& bins = internal::Field(j, "reliability", where);
  if (!bins.is_array()) FieldError(where, "reliability", "expected an array of bins");
  int total = 0;
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const std::string w = where + ": reliability[" + std::to_string(k) + "]";
    ReliabilityBin b;
    b.lower = Number(bins[k], "lower", w);
    b.upper = Number(bins[k], "upper", w);
    b.count = static_cast<int>(Integer(bins[k], "count", w));
    b.mean_predicted = Number(bins[k], "mean_predicted", w);
    b.observed_rate = Number(bins[k], "observed_rate", w);
    b.num_stable = bins[k].contains("num_stable")
                       ? static_cast<int>(Integer(bins[k], "num_stable", w))
                       : static_cast<int>(std::lround(b.observed_rate * b.count));
    if (b.num_stable < 0 || b.num_stable > b.count) {
      FieldError(
          w, "num_stable",
          std::to_string(b.num_stable) + " is not in [0, count = " + std::to_string(b.count) + "]");
    }
    total += b.count;
    s.reliability.push_back(b);
  }
  if (total != s.num_examples) {
    FieldError(where, "reliability",
               "bin counts add up to " + std::to_string(total) +
                   ", not num_examples = " + std::to_string(s.num_examples));
  }
  return s;
}

}  // namespace grasp::stats
