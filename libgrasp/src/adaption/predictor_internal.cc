#include "predictor_internal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

#include "grasp/common/error.h"

namespace grasp::internal {

Eigen::Vector3d DisplacementInPad(const Eigen::Isometry3d& X_HP, const Eigen::Vector3d& p_H) {
  Eigen::Vector3d d_P = X_HP.linear().transpose() * p_H;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d_P[i]) < kRoundOffM) d_P[i] = 0.0;
  }
  return d_P;
}

namespace {

double Snap(double s) {
  const double rounded = std::round(s);
  return std::abs(s - rounded) < kSnapTaxels ? rounded : s;
}

// Bilinear interpolation at an in-grid point (0 <= r <= rows-1, 0 <= c <= cols-1). At integer
// coordinates the neighbours get weight exactly 0, so the value is copied exactly.
double Bilinear(const Eigen::MatrixXd& pad, double r, double c) {
  const int rows = static_cast<int>(pad.rows());
  const int cols = static_cast<int>(pad.cols());
  const int r0 = std::min(static_cast<int>(std::floor(r)), rows - 1);
  const int c0 = std::min(static_cast<int>(std::floor(c)), cols - 1);
  const int r1 = std::min(r0 + 1, rows - 1);
  const int c1 = std::min(c0 + 1, cols - 1);
  const double fr = r - r0;
  const double fc = c - c0;
  return (1.0 - fr) * ((1.0 - fc) * pad(r0, c0) + fc * pad(r0, c1)) +
         fr * ((1.0 - fc) * pad(r1, c0) + fc * pad(r1, c1));
}

}  // namespace

void ShiftPad(const Eigen::MatrixXd& pad, const Eigen::Vector3d& d_P, double pitch_m,
              std::vector<CellShift>& cells) {
  const int rows = static_cast<int>(pad.rows());
  const int cols = static_cast<int>(pad.cols());
  const double shift_r = Snap(d_P.y() / pitch_m);
  const double shift_c = Snap(d_P.x() / pitch_m);
  cells.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  std::size_t i = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c, ++i) {
      const double source_r = r + shift_r;
      const double source_c = c + shift_c;
      const double in_r = std::clamp(source_r, 0.0, rows - 1.0);
      const double in_c = std::clamp(source_c, 0.0, cols - 1.0);
      cells[i].known = Bilinear(pad, in_r, in_c);
      cells[i].outside =
          std::min(1.0, std::max(std::abs(source_r - in_r), std::abs(source_c - in_c)));
    }
  }
}

VarianceByLevel::VarianceByLevel(int num_bins, double prior_samples, double min_variance)
    : sums_(Eigen::VectorXd::Zero(num_bins)),
      counts_(Eigen::VectorXd::Zero(num_bins)),
      variances_(Eigen::VectorXd::Zero(num_bins)),
      prior_samples_(prior_samples),
      min_variance_(min_variance) {
  GRASP_DEMAND(num_bins >= 1, "VarianceByLevel needs a bin");
}

int VarianceByLevel::Bin(double level) const {
  const int n = static_cast<int>(variances_.size());
  const int bin = static_cast<int>(std::floor(std::clamp(level, 0.0, 1.0) * n));
  return std::clamp(bin, 0, n - 1);
}

void VarianceByLevel::Add(double level, double squared_residual) {
  const int bin = Bin(level);
  sums_[bin] += squared_residual;
  counts_[bin] += 1.0;
}

void VarianceByLevel::Finish(const std::string& what) {
  const double total = counts_.sum();
  if (total <= 0.0) throw InputError(what + ": no training cells to learn a variance from");
  const double pooled = sums_.sum() / total;
  for (Eigen::Index b = 0; b < variances_.size(); ++b) {
    const double v = (sums_[b] + prior_samples_ * pooled) / (counts_[b] + prior_samples_);
    variances_[b] = std::max(v, min_variance_);
  }
}

double VarianceByLevel::operator()(double level) const { return variances_[Bin(level)]; }

VarianceByLevel VarianceByLevel::FromVariances(const Eigen::VectorXd& variances) {
  VarianceByLevel table(static_cast<int>(variances.size()), 0.0, 0.0);
  table.variances_ = variances;
  return table;
}

ProprioceptionModel ProprioceptionModel::Fit(const std::vector<Transition>& data, int size,
                                             bool use_action, double min_variance) {
  ProprioceptionModel model;
  model.coefficients = Eigen::MatrixXd::Zero(size, 4);
  model.variance = Eigen::VectorXd::Constant(size, min_variance);
  if (size == 0) return model;
  const auto n = static_cast<Eigen::Index>(data.size());
  Eigen::MatrixXd A(n, 4);
  Eigen::MatrixXd delta(n, size);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Transition& t = data[static_cast<std::size_t>(i)];
    A.row(i) << 1.0, t.action.p_H.transpose();
    delta.row(i) = (t.after.proprioception - t.before.proprioception).transpose();
  }
  if (use_action) model.coefficients = A.colPivHouseholderQr().solve(delta).transpose();
  const Eigen::MatrixXd residual = delta - A * model.coefficients.transpose();
  model.variance = (residual.colwise().squaredNorm().transpose() / static_cast<double>(n))
                       .cwiseMax(min_variance);
  return model;
}

Eigen::VectorXd ProprioceptionModel::Mean(const Eigen::VectorXd& current,
                                          const Eigen::Vector3d& p_H) const {
  Eigen::Vector4d features;
  features << 1.0, p_H;
  return current + coefficients * features;
}

void CheckTransitions(const std::vector<Transition>& data, const TactileLayout& layout) {
  layout.Validate();
  if (data.empty()) throw std::invalid_argument("training data: no transitions");
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::string where = "transition " + std::to_string(i);
    CheckReadingLayout(data[i].before, layout, where + ": before");
    CheckReadingLayout(data[i].after, layout, where + ": after");
    if (!data[i].action.p_H.allFinite()) {
      throw std::invalid_argument(where + ": action '" + data[i].action.name +
                                  "' has a non-finite p_H");
    }
  }
}

nlohmann::json VectorToJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

Eigen::VectorXd VectorFromJson(const nlohmann::json& j, int size, const std::string& what) {
  if (!j.is_array()) throw InputError(what + ": expected an array of numbers");
  if (size >= 0 && static_cast<int>(j.size()) != size) {
    throw InputError(what + ": has " + std::to_string(j.size()) + " entries, expected " +
                     std::to_string(size));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw InputError(what + "[" + std::to_string(i) + "]: not a number");
    v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
    if (!std::isfinite(v[static_cast<Eigen::Index>(i)])) {
      throw InputError(what + "[" + std::to_string(i) + "]: not finite");
    }
  }
  return v;
}

void CheckVariances(const Eigen::VectorXd& v, const std::string& what) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0) || !std::isfinite(v[i])) {
      throw InputError(what + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) +
                       ": a variance must be finite and > 0");
    }
  }
}

void CheckFormat(const nlohmann::json& j, const std::string& format, int version,
                 const std::string& source) {
  if (!j.is_object() || !j.contains("format") || j["format"] != format) {
    throw InputError(source + ": not a " + format + " file (\"format\" missing or different)");
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"] != version) {
    throw InputError(source + ": unsupported " + format + " version " +
                     (j.contains("version") ? j["version"].dump() : std::string("(none)")) +
                     ", this build reads version " + std::to_string(version));
  }
}

}  // namespace grasp::internal
