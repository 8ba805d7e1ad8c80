#pragma once
/// @file
/// Metrics of a probabilistic binary classifier (here: p(stable | x) against lift-test labels).
///
/// Every function takes the predicted probabilities `p` (each in [0, 1]) and the true labels
/// `stable` (true = the grasp held) of the same length n >= 1, and throws std::invalid_argument
/// naming the argument and the offending index/value when that does not hold.
///
/// - Accuracy: the fraction of grasps whose prediction (stable iff p >= threshold) equals the
/// label.
/// - ROC AUC: P(p_stable > p_unstable) + 0.5 P(p_stable == p_unstable) over all (stable, unstable)
///   pairs (the Mann-Whitney statistic with average ranks for ties). Undefined with one class.
/// - Brier score: mean of (p_i - y_i)^2.
/// - Log loss: mean of -[y log p + (1 - y) log(1 - p)], p clipped to [1e-15, 1 - 1e-15].
/// - Reliability table: B equal-width bins over [0, 1]; bin b holds [b/B, (b+1)/B) (the last bin
///   also holds p = 1); per bin the count, mean predicted probability and observed stable rate.
/// - Expected calibration error (ECE): sum over bins of (count / n) |mean predicted - observed|.
/// - Clustered estimates: how many of the p share their value, rounded to `decimals` decimals,
///   with at least `min_shared` - 1 others (default: 3 decimals, 3 or more equal values). Many
///   clustered estimates mean the classifier answers the same far from its data (its bias).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace grasp::stats {

/// Fraction of correct predictions, predicting stable iff p >= threshold (the adapter acts on
/// p < 0.5, so 0.5 is the default).
double Accuracy(const std::vector<double>& p, const std::vector<bool>& stable,
                double threshold = 0.5);

/// ROC AUC with ties counted one half; nullopt when all labels are the same class.
std::optional<double> RocAuc(const std::vector<double>& p, const std::vector<bool>& stable);

/// Mean squared difference between p and the 0/1 label.
double BrierScore(const std::vector<double>& p, const std::vector<bool>& stable);

/// Mean negative log-likelihood [nats], p clipped to [1e-15, 1 - 1e-15].
double LogLoss(const std::vector<double>& p, const std::vector<bool>& stable);

/// One bin of a reliability table.
struct ReliabilityBin {
  double lower = 0.0;           ///< inclusive lower edge of the bin
  double upper = 0.0;           ///< upper edge (exclusive, inclusive for the last bin)
  int count = 0;                ///< number of predictions in the bin
  int num_stable = 0;           ///< how many of them were stable
  double mean_predicted = 0.0;  ///< mean p of those predictions (0 when count == 0)
  double observed_rate = 0.0;   ///< fraction of them that were stable (0 when count == 0)
};

/// The reliability table with `num_bins` >= 1 equal-width bins.
std::vector<ReliabilityBin> ReliabilityTable(const std::vector<double>& p,
                                             const std::vector<bool>& stable, int num_bins = 10);

/// Expected calibration error over `num_bins` equal-width bins.
double ExpectedCalibrationError(const std::vector<double>& p, const std::vector<bool>& stable,
                                int num_bins = 10);

/// The number of estimates in `p` whose value rounded to `decimals` >= 0 decimals (correctly
/// rounded, as printf's "%.*f") is shared by at least `min_shared` >= 1 estimates; 0 for an
/// empty `p`. With the defaults, three equal values count 3 and two count 0.
/// Throws std::invalid_argument for a bad `decimals` (> 17) or `min_shared`.
int CountClustered(const std::vector<double>& p, int decimals = 3, int min_shared = 3);

/// All of the above for one set of predictions.
struct ClassificationSummary {
  int num_examples = 0;   ///< n
  int num_stable = 0;     ///< how many labels are stable
  double accuracy = 0.0;  ///< at threshold 0.5
  /// How many predictions at threshold 0.5 were right (accuracy = num_correct / n); nullopt when
  /// read from a report written before it existed.
  std::optional<int> num_correct;
  std::optional<double> roc_auc;  ///< nullopt with one class
  double brier_score = 0.0;
  double log_loss = 0.0;
  double expected_calibration_error = 0.0;
  std::vector<ReliabilityBin> reliability;
  /// CountClustered with its defaults; nullopt when read from a report written before it existed.
  std::optional<int> num_clustered;

  /// A human-readable multi-line block: headline figures, then the reliability table. `title`
  /// heads the block (e.g. "prototype 3").
  std::string ToString(const std::string& title = "classification") const;
};

/// Computes every metric (accuracy at 0.5, reliability with `num_bins` bins).
ClassificationSummary Summarize(const std::vector<double>& p, const std::vector<bool>& stable,
                                int num_bins = 10);

/// JSON form of a summary (roc_auc is null when undefined; num_clustered and each bin's num_stable
/// are written when known).
void to_json(nlohmann::json& j, const ClassificationSummary& summary);

/// The inverse of to_json: a summary read back from its JSON form (e.g. a block of
/// training_report.json). `where` names the source in messages ("report.json: classifier").
/// Throws InputError "<where>: field '<key>': <problem>" for a missing or mistyped field, a
/// non-finite number or a reliability table whose counts do not add up to num_examples. A report
/// written before num_clustered and the bins' num_stable existed reads with num_clustered
/// nullopt and num_stable = round(observed_rate * count).
ClassificationSummary SummaryFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace grasp::stats
