#include "grasp/stability/klr_classifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/parallel_for.h"
#include "grasp/common/random.h"
#include "json_fields.h"
#include "klr_solver.h"

namespace grasp {
namespace {

// A feature whose training standard deviation is at most this (relative to max(1, |mean|)) is
// constant in the data and ignored.
constexpr double kConstantFeatureStd = 1e-12;

std::string Str(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

void ValidateData(const Eigen::MatrixXd& X, const std::vector<bool>& stable, const char* fn) {
  const std::string f(fn);
  if (X.rows() == 0) throw std::invalid_argument(f + ": no training examples (X has 0 rows)");
  if (X.cols() == 0) throw std::invalid_argument(f + ": X has 0 feature columns");
  if (static_cast<std::size_t>(X.rows()) != stable.size()) {
    throw std::invalid_argument(f + ": X has " + std::to_string(X.rows()) +
                                " rows but stable has " + std::to_string(stable.size()) +
                                " labels");
  }
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    if (!X.row(i).allFinite()) {
      throw std::invalid_argument(f + ": X row " + std::to_string(i) + " has a non-finite entry");
    }
  }
}

void ValidateOptions(const KlrFitOptions& o, const char* fn) {
  auto fail = [fn](const std::string& field, double v) {
    throw std::invalid_argument(std::string(fn) + ": " + field + " = " + Str(v) +
                                " is out of range");
  };
  if (!(o.hyper.kernel_width > 0.0) || !std::isfinite(o.hyper.kernel_width))
    fail("hyper.kernel_width", o.hyper.kernel_width);
  if (!(o.hyper.regularization > 0.0) || !std::isfinite(o.hyper.regularization))
    fail("hyper.regularization", o.hyper.regularization);
  if (o.max_import_points < 2) fail("max_import_points", o.max_import_points);
  if (o.max_iterations < 1) fail("max_iterations", o.max_iterations);
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance)) fail("tolerance", o.tolerance);
}

int CountStable(const std::vector<bool>& stable) {
  return static_cast<int>(std::count(stable.begin(), stable.end(), true));
}

Eigen::VectorXd Labels(const std::vector<bool>& stable) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(stable.size()));
  for (std::size_t i = 0; i < stable.size(); ++i) y[static_cast<Eigen::Index>(i)] = stable[i];
  return y;
}

// Fisher-Yates shuffle with the project's generator.
void Shuffle(std::vector<int>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    std::swap(v[i - 1], v[rng.UniformInt(i)]);
  }
}

// Indices of each class, shuffled with `rng`: [0] unstable, [1] stable.
std::array<std::vector<int>, 2> ShuffledClasses(const std::vector<bool>& stable, Rng& rng) {
  std::array<std::vector<int>, 2> classes;
  for (std::size_t i = 0; i < stable.size(); ++i)
    classes[stable[i] ? 1 : 0].push_back(static_cast<int>(i));
  Shuffle(classes[0], rng);
  Shuffle(classes[1], rng);
  return classes;
}

// m import points: all examples when n <= m, else a seeded class-stratified subset (each class
// gets round(m n_c / n) points, at least one), sorted by index.
std::vector<int> ChooseImportPoints(const std::vector<bool>& stable, int max_points,
                                    std::uint64_t seed) {
  const int n = static_cast<int>(stable.size());
  std::vector<int> chosen;
  if (n <= max_points) {
    chosen.resize(static_cast<std::size_t>(n));
    std::iota(chosen.begin(), chosen.end(), 0);
    return chosen;
  }
  Rng rng(DeriveSeed(seed, "klr-import-points", 0));
  const auto classes = ShuffledClasses(stable, rng);
  const int n1 = static_cast<int>(classes[1].size());
  int q1 = static_cast<int>(std::lround(static_cast<double>(max_points) * n1 / n));
  // Both classes are present (a single class gives the constant model) and n > m >= 2, so the
  // bounds are ordered: each class keeps at least one point and neither exceeds its size.
  q1 = std::clamp(q1, std::max(1, max_points - (n - n1)), std::min(n1, max_points - 1));
  const int q0 = max_points - q1;
  chosen.assign(classes[0].begin(), classes[0].begin() + q0);
  chosen.insert(chosen.end(), classes[1].begin(), classes[1].begin() + q1);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

// Stratified fold of each example: within each shuffled class, position modulo k.
std::vector<int> AssignFolds(const std::vector<bool>& stable, int k, std::uint64_t seed) {
  Rng rng(DeriveSeed(seed, "klr-folds", 0));
  const auto classes = ShuffledClasses(stable, rng);
  std::vector<int> fold(stable.size());
  for (const auto& members : classes) {
    for (std::size_t r = 0; r < members.size(); ++r) {
      fold[static_cast<std::size_t>(members[r])] =
          static_cast<int>(r % static_cast<std::size_t>(k));
    }
  }
  return fold;
}

// Group folds: the distinct groups, shuffled, dealt round-robin to k folds.
std::vector<int> AssignGroupFolds(const std::vector<int>& groups, int k, std::uint64_t seed) {
  std::vector<int> distinct(groups);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  Rng rng(DeriveSeed(seed, "klr-group-folds", 0));
  Shuffle(distinct, rng);
  std::map<int, int> fold_of;
  for (std::size_t g = 0; g < distinct.size(); ++g)
    fold_of[distinct[g]] = static_cast<int>(g % static_cast<std::size_t>(k));
  std::vector<int> fold(groups.size());
  for (std::size_t i = 0; i < groups.size(); ++i) fold[i] = fold_of.at(groups[i]);
  return fold;
}

int CountDistinct(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return static_cast<int>(std::unique(v.begin(), v.end()) - v.begin());
}

std::vector<int> Where(const std::vector<int>& values, const std::vector<int>& of, int fold,
                       bool equal) {
  std::vector<int> out;
  for (int i : values) {
    if ((of[static_cast<std::size_t>(i)] == fold) == equal) out.push_back(i);
  }
  return out;
}

std::vector<int> Positions(const std::vector<int>& idx, const std::vector<int>& fold, int f) {
  std::vector<int> out;  // positions c in idx whose example is outside fold f
  for (std::size_t c = 0; c < idx.size(); ++c) {
    if (fold[static_cast<std::size_t>(idx[c])] != f) out.push_back(static_cast<int>(c));
  }
  return out;
}

Eigen::MatrixXd Kernel(const Eigen::MatrixXd& D, double sigma) {
  const double gamma = 1.0 / (2.0 * sigma * sigma);
  return (-gamma * D.array()).exp().matrix();
}

}  // namespace

/// Builds classifiers (a friend of KlrClassifier): standardisation, import points, CV, the fit.
class KlrTrainer {
 public:
  KlrTrainer(const Eigen::MatrixXd& X, const std::vector<bool>& stable, const KlrFitOptions& o)
      : stable_(stable), y_(Labels(stable)), options_(o) {
    Standardize(X);
    import_ = ChooseImportPoints(stable, o.max_import_points, o.seed);
    D_ = internal::SquaredDistances(Xs_, Xs_(import_, Eigen::all));
    scale_ = std::sqrt(static_cast<double>(std::max(1, d_active_)));
    if (o.width_rule == KernelWidthRule::kMedianDistance) {
      const double median = MedianDistance();
      if (median > 0.0) scale_ = median;  // else every example is the same point
    }
  }

  static KlrClassifier Constant(const Eigen::MatrixXd& X, const std::vector<bool>& stable,
                                const KlrHyperParameters& hyper) {
    KlrClassifier c;
    c.constant_ = true;
    c.hyper_ = hyper;
    const int n = static_cast<int>(stable.size()), n1 = CountStable(stable);
    c.constant_probability_ = (n1 + 1.0) / (n + 2.0);
    c.bias_ = std::log(c.constant_probability_ / (1.0 - c.constant_probability_));
    c.mean_ = X.colwise().mean().transpose();
    c.inv_scale_ = Eigen::VectorXd::Zero(X.cols());
    c.import_points_.resize(0, X.cols());
    c.report_.num_examples = n;
    c.report_.num_stable = n1;
    c.FinishLoading();
    return c;
  }

  double Sigma(double kernel_width) const { return kernel_width * scale_; }

  // Held-out mean log loss of every grid point (widths outer, lambdas inner) over the k folds
  // `fold` (each example's fold in [0, k)). The (width, fold) fits are independent: they run on
  // s.num_threads threads, each keeping its held-out logits, and the losses are then summed in
  // the serial loop's order (widths, folds, examples), so the table does not depend on threads.
  std::vector<KlrCrossValidationEntry> CrossValidate(const KlrTrainingSettings& s,
                                                     const std::vector<int>& fold, int k) const {
    std::vector<int> all(stable_.size());
    std::iota(all.begin(), all.end(), 0);
    struct Fold {
      std::vector<int> train, test, cols, import_rows;
    };
    std::vector<Fold> folds(static_cast<std::size_t>(k));
    for (int f = 0; f < k; ++f) {
      Fold& d = folds[static_cast<std::size_t>(f)];
      d.train = Where(all, fold, f, false);
      d.test = Where(all, fold, f, true);
      d.cols = Positions(import_, fold, f);
      for (int c : d.cols) d.import_rows.push_back(import_[static_cast<std::size_t>(c)]);
    }
    const std::size_t num_widths = s.kernel_widths.size(), num_lambdas = s.regularizations.size();
    std::vector<Eigen::MatrixXd> kernels(num_widths);
    for (std::size_t w = 0; w < num_widths; ++w) kernels[w] = Kernel(D_, Sigma(s.kernel_widths[w]));
    // logits[(w k + f) L + l]: the held-out logits of fold f at width w and lambda l.
    std::vector<Eigen::VectorXd> logits(num_widths * static_cast<std::size_t>(k) * num_lambdas);
    ParallelFor(static_cast<int>(num_widths) * k, s.num_threads, [&](int task) {
      const auto w = static_cast<std::size_t>(task / k);
      const Fold& d = folds[static_cast<std::size_t>(task % k)];
      const Eigen::MatrixXd& K = kernels[w];
      const Eigen::MatrixXd K_tm = K(d.train, d.cols), K_mm = K(d.import_rows, d.cols);
      const Eigen::MatrixXd K_vm = K(d.test, d.cols);
      const Eigen::VectorXd y_t = y_(d.train);
      for (std::size_t l = 0; l < num_lambdas; ++l) {
        const auto r = internal::SolveKlrIrls(K_tm, K_mm, y_t, s.regularizations[l],
                                              options_.max_iterations, options_.tolerance);
        logits[static_cast<std::size_t>(task) * num_lambdas + l] =
            (K_vm * r.alpha).array() + r.bias;
      }
    });
    std::vector<KlrCrossValidationEntry> table;
    for (std::size_t w = 0; w < num_widths; ++w) {
      std::vector<double> loss(num_lambdas, 0.0);
      for (int f = 0; f < k; ++f) {
        const Eigen::VectorXd y_v = y_(folds[static_cast<std::size_t>(f)].test);
        const std::size_t task = w * static_cast<std::size_t>(k) + static_cast<std::size_t>(f);
        for (std::size_t l = 0; l < num_lambdas; ++l) {
          const Eigen::VectorXd& logit = logits[task * num_lambdas + l];
          for (Eigen::Index i = 0; i < logit.size(); ++i)
            loss[l] += internal::Softplus(logit[i]) - y_v[i] * logit[i];
        }
      }
      for (std::size_t l = 0; l < loss.size(); ++l) {
        table.push_back(
            {{s.kernel_widths[w], s.regularizations[l]}, loss[l] / static_cast<double>(y_.size())});
      }
    }
    return table;
  }

  KlrClassifier FitAll(const KlrHyperParameters& hyper) const {
    KlrClassifier c;
    c.hyper_ = hyper;
    c.sigma_ = Sigma(hyper.kernel_width);
    const Eigen::MatrixXd K = Kernel(D_, c.sigma_);
    const Eigen::MatrixXd K_mm = K(import_, Eigen::all);
    const auto r = internal::SolveKlrIrls(K, K_mm, y_, hyper.regularization,
                                          options_.max_iterations, options_.tolerance);
    c.bias_ = r.bias;
    c.alpha_ = r.alpha;
    c.mean_ = mean_;
    c.inv_scale_ = inv_scale_;
    c.import_points_ = Xs_(import_, Eigen::all);
    c.report_.num_examples = static_cast<int>(stable_.size());
    c.report_.num_stable = CountStable(stable_);
    c.report_.num_import_points = static_cast<int>(import_.size());
    c.report_.iterations = r.iterations;
    c.report_.converged = r.converged;
    c.report_.kernel_scale = scale_;
    c.FinishLoading();
    return c;
  }

 private:
  // The median of the distances between examples and import points, self-pairs left out.
  double MedianDistance() const {
    std::vector<double> d;
    d.reserve(static_cast<std::size_t>(D_.size()));
    for (Eigen::Index j = 0; j < D_.cols(); ++j) {
      for (Eigen::Index i = 0; i < D_.rows(); ++i) {
        if (i != import_[static_cast<std::size_t>(j)]) d.push_back(D_(i, j));
      }
    }
    if (d.empty()) return 0.0;
    const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
    std::nth_element(d.begin(), mid, d.end());
    return std::sqrt(std::max(0.0, *mid));
  }

  void Standardize(const Eigen::MatrixXd& X) {
    const double n = static_cast<double>(X.rows());
    mean_ = X.colwise().mean().transpose();
    inv_scale_.resize(X.cols());
    d_active_ = 0;
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      const double sd = std::sqrt((X.col(k).array() - mean_[k]).square().sum() / n);
      const bool constant = sd <= kConstantFeatureStd * std::max(1.0, std::abs(mean_[k]));
      inv_scale_[k] = constant ? 0.0 : 1.0 / sd;
      d_active_ += constant ? 0 : 1;
    }
    Xs_ = (X.rowwise() - mean_.transpose()) * inv_scale_.asDiagonal();
  }

  const std::vector<bool>& stable_;
  Eigen::VectorXd y_;
  KlrFitOptions options_;
  Eigen::VectorXd mean_, inv_scale_;
  int d_active_ = 0;
  double scale_ = 1.0;  // sigma / kernel_width
  Eigen::MatrixXd Xs_;
  std::vector<int> import_;
  Eigen::MatrixXd D_;  // squared distances, examples x import points
};

KlrClassifier KlrClassifier::Fit(const Eigen::MatrixXd& X, const std::vector<bool>& stable,
                                 const KlrFitOptions& options) {
  ValidateData(X, stable, "KlrClassifier::Fit");
  ValidateOptions(options, "KlrClassifier::Fit");
  const int n1 = CountStable(stable);
  if (n1 == 0 || n1 == static_cast<int>(stable.size()))
    return KlrTrainer::Constant(X, stable, options.hyper);
  return KlrTrainer(X, stable, options).FitAll(options.hyper);
}

KlrClassifier KlrClassifier::Train(const Eigen::MatrixXd& X, const std::vector<bool>& stable,
                                   const KlrTrainingSettings& s, const std::vector<int>& groups) {
  ValidateData(X, stable, "KlrClassifier::Train");
  if (!groups.empty() && groups.size() != stable.size()) {
    throw std::invalid_argument("KlrClassifier::Train: groups has " +
                                std::to_string(groups.size()) + " entries for " +
                                std::to_string(stable.size()) + " examples");
  }
  ValidateOptions(s.fit, "KlrClassifier::Train");
  if (s.kernel_widths.empty() || s.regularizations.empty())
    throw std::invalid_argument("KlrClassifier::Train: the hyper-parameter grid is empty");
  for (double w : s.kernel_widths) {
    if (!(w > 0.0) || !std::isfinite(w))
      throw std::invalid_argument("KlrClassifier::Train: kernel_widths has " + Str(w));
  }
  for (double l : s.regularizations) {
    if (!(l > 0.0) || !std::isfinite(l))
      throw std::invalid_argument("KlrClassifier::Train: regularizations has " + Str(l));
  }
  if (s.folds < 2)
    throw std::invalid_argument("KlrClassifier::Train: folds = " + std::to_string(s.folds) +
                                " must be >= 2");
  if (s.num_threads < 0)
    throw std::invalid_argument("KlrClassifier::Train: num_threads = " +
                                std::to_string(s.num_threads) + " must be >= 0 (0: all cores)");
  const int n = static_cast<int>(stable.size()), n1 = CountStable(stable);
  if (n1 == 0 || n1 == n) return KlrTrainer::Constant(X, stable, s.fit.hyper);
  const KlrTrainer trainer(X, stable, s.fit);
  const int num_groups = groups.empty() ? 0 : CountDistinct(groups);
  const bool grouped = num_groups >= 2;
  const int k = grouped ? std::min(s.folds, num_groups) : std::min(s.folds, std::min(n1, n - n1));
  if (k < 2) return trainer.FitAll(s.fit.hyper);
  const std::vector<int> fold =
      grouped ? AssignGroupFolds(groups, k, s.fit.seed) : AssignFolds(stable, k, s.fit.seed);
  auto table = trainer.CrossValidate(s, fold, k);
  std::size_t best = 0;
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (table[i].mean_log_loss < table[best].mean_log_loss) best = i;
  }
  KlrClassifier c = trainer.FitAll(table[best].hyper);
  c.report_.folds_used = k;
  c.report_.grouped_folds = grouped;
  c.report_.cross_validation = std::move(table);
  return c;
}

void KlrClassifier::CheckInput(const Eigen::VectorXd& x, const char* where) const {
  if (x.size() != mean_.size()) {
    throw std::invalid_argument(std::string("KlrClassifier::") + where +
                                ": feature vector has size " + std::to_string(x.size()) +
                                ", expected " + std::to_string(mean_.size()));
  }
  if (!x.allFinite()) {
    throw std::invalid_argument(std::string("KlrClassifier::") + where +
                                ": feature vector has a non-finite entry");
  }
}

Eigen::VectorXd KlrClassifier::Standardize(const Eigen::VectorXd& x) const {
  return ((x - mean_).array() * inv_scale_.array()).matrix();
}

double KlrClassifier::Logit(const Eigen::VectorXd& x) const {
  CheckInput(x, "Logit");
  if (constant_) return bias_;
  const Eigen::VectorXd s = Standardize(x);
  const double gamma = 1.0 / (2.0 * sigma_ * sigma_);
  const Eigen::VectorXd d2 =
      ((import_sq_norms_.array() + s.squaredNorm()) - 2.0 * (import_points_ * s).array()).max(0.0);
  return bias_ + alpha_.dot((-gamma * d2.array()).exp().matrix());
}

double KlrClassifier::ProbabilityStable(const Eigen::VectorXd& x) const {
  if (constant_) {
    CheckInput(x, "ProbabilityStable");
    return constant_probability_;
  }
  return internal::Sigmoid(Logit(x));
}

void KlrClassifier::FinishLoading() { import_sq_norms_ = import_points_.rowwise().squaredNorm(); }

namespace {

nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  return nlohmann::json(std::vector<double>(v.data(), v.data() + v.size()));
}

nlohmann::json ReportJson(const KlrTrainingReport& r) {
  nlohmann::json cv = nlohmann::json::array();
  for (const auto& e : r.cross_validation) {
    cv.push_back({{"kernel_width", e.hyper.kernel_width},
                  {"regularization", e.hyper.regularization},
                  {"mean_log_loss", e.mean_log_loss}});
  }
  return {{"num_examples", r.num_examples},
          {"num_stable", r.num_stable},
          {"num_import_points", r.num_import_points},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"folds_used", r.folds_used},
          {"grouped_folds", r.grouped_folds},
          {"kernel_scale", r.kernel_scale},
          {"cross_validation", cv}};
}

KlrTrainingReport ReportFromJson(const nlohmann::json& j, const std::string& where) {
  using namespace internal;
  KlrTrainingReport r;
  r.num_examples = static_cast<int>(Integer(j, "num_examples", where));
  r.num_stable = static_cast<int>(Integer(j, "num_stable", where));
  r.num_import_points = static_cast<int>(Integer(j, "num_import_points", where));
  r.iterations = static_cast<int>(Integer(j, "iterations", where));
  r.converged = Boolean(j, "converged", where);
  r.folds_used = static_cast<int>(Integer(j, "folds_used", where));
  // Absent in files written before the grouped folds and the median rule.
  if (j.contains("grouped_folds")) r.grouped_folds = Boolean(j, "grouped_folds", where);
  if (j.contains("kernel_scale")) r.kernel_scale = Number(j, "kernel_scale", where);
  const auto& cv = Field(j, "cross_validation", where);
  if (!cv.is_array()) FieldError(where, "cross_validation", "expected an array");
  for (std::size_t i = 0; i < cv.size(); ++i) {
    const std::string w = where + ": cross_validation[" + std::to_string(i) + "]";
    r.cross_validation.push_back(
        {{Number(cv[i], "kernel_width", w), Number(cv[i], "regularization", w)},
         Number(cv[i], "mean_log_loss", w)});
  }
  return r;
}

}  // namespace

nlohmann::json KlrClassifier::ToJson() const {
  nlohmann::json points = nlohmann::json::array();
  for (Eigen::Index r = 0; r < import_points_.rows(); ++r) {
    points.push_back(VectorJson(import_points_.row(r).transpose()));
  }
  return {{"type", "kernel_logistic_regression"},
          {"feature_dim", feature_dim()},
          {"constant", constant_},
          {"constant_probability", constant_probability_},
          {"kernel_width", hyper_.kernel_width},
          {"regularization", hyper_.regularization},
          {"kernel_sigma", sigma_},
          {"bias", bias_},
          {"feature_mean", VectorJson(mean_)},
          {"feature_inverse_scale", VectorJson(inv_scale_)},
          {"alpha", VectorJson(alpha_)},
          {"import_points", points},
          {"training", ReportJson(report_)}};
}

KlrClassifier KlrClassifier::FromJson(const nlohmann::json& j, const std::string& where) {
  using namespace internal;
  const auto& type = Field(j, "type", where);
  if (type != "kernel_logistic_regression")
    FieldError(where, "type", "expected \"kernel_logistic_regression\", got " + type.dump());
  const long long d = Integer(j, "feature_dim", where);
  if (d < 1 || d > 1000000) FieldError(where, "feature_dim", "out of range: " + std::to_string(d));
  KlrClassifier c;
  c.constant_ = Boolean(j, "constant", where);
  c.constant_probability_ = Number(j, "constant_probability", where);
  if (!(c.constant_probability_ > 0.0 && c.constant_probability_ < 1.0))
    FieldError(where, "constant_probability", "must lie in (0, 1)");
  c.hyper_ = {Number(j, "kernel_width", where), Number(j, "regularization", where)};
  c.sigma_ = Number(j, "kernel_sigma", where);
  if (!(c.sigma_ > 0.0)) FieldError(where, "kernel_sigma", "must be > 0");
  c.bias_ = Number(j, "bias", where);
  c.mean_ = Vector(j, "feature_mean", where, d);
  c.inv_scale_ = Vector(j, "feature_inverse_scale", where, d);
  if ((c.inv_scale_.array() < 0.0).any())
    FieldError(where, "feature_inverse_scale", "has a negative entry");
  c.alpha_ = Vector(j, "alpha", where);
  if (c.constant_ && c.alpha_.size() != 0)
    FieldError(where, "alpha", "must be empty for a constant model");
  if (!c.constant_ && c.alpha_.size() == 0) FieldError(where, "alpha", "is empty");
  c.import_points_ = Matrix(j, "import_points", where, c.alpha_.size(), d);
  c.report_ = ReportFromJson(Field(j, "training", where), where + ": training");
  c.FinishLoading();
  return c;
}

}  // namespace grasp
