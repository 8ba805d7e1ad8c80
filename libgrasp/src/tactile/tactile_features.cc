#include "grasp/tactile/tactile_features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp {
namespace {

constexpr const char* kPadFeatureNames[TactileFeatureMap::kPerPad] = {
    "total", "area",     "peak",     "cx",   "cy",     "major",
    "minor", "axis_cos", "axis_sin", "edge", "contact"};

// The 11 summary features of one pad whose taxels start at x[offset] (row-major).
void SummarizePad(const Eigen::VectorXd& x, Eigen::Index offset, const TactileLayout& layout,
                  double threshold, double* out) {
  double total = 0.0, peak = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  double border = 0.0;
  int touched = 0;
  for (int r = 0; r < layout.rows; ++r) {
    const double y = (r - (layout.rows - 1) / 2.0) * layout.pitch_m;
    for (int c = 0; c < layout.cols; ++c) {
      const double v = x[offset + r * layout.cols + c];
      const double px = (c - (layout.cols - 1) / 2.0) * layout.pitch_m;
      total += v;
      peak = std::max(peak, v);
      touched += v > threshold ? 1 : 0;
      sx += v * px;
      sy += v * y;
      sxx += v * px * px;
      syy += v * y * y;
      sxy += v * px * y;
      const bool on_border = r == 0 || c == 0 || r == layout.rows - 1 || c == layout.cols - 1;
      border += on_border ? v : 0.0;
    }
  }
  std::fill(out, out + TactileFeatureMap::kPerPad, 0.0);
  out[0] = total;
  out[1] = static_cast<double>(touched) / layout.taxels_per_pad();
  out[2] = peak;
  out[10] = touched > 0 ? 1.0 : 0.0;
  if (!(total > 0.0)) return;
  const double cx = sx / total, cy = sy / total;
  // Central second moments; the eigenvalues of [[a, b], [b, d]] in closed form.
  const double a = std::max(0.0, sxx / total - cx * cx), d = std::max(0.0, syy / total - cy * cy);
  const double b = sxy / total - cx * cy;
  const double mid = (a + d) / 2.0, half = std::hypot((a - d) / 2.0, b);
  const double major = std::sqrt(std::max(0.0, mid + half));
  const double minor = std::sqrt(std::max(0.0, mid - half));
  out[3] = cx;
  out[4] = cy;
  out[5] = major;
  out[6] = minor;
  if (major + minor > 0.0 && half > 0.0) {
    // 2 theta is the angle of (a - d, 2 b); its cosine and sine, scaled by the elongation.
    const double elongation = (major - minor) / (major + minor);
    out[7] = elongation * ((a - d) / 2.0) / half;
    out[8] = elongation * b / half;
  }
  out[9] = border / total;
}

}  // namespace

std::string ToString(TactileFeatureSet set) {
  return set == TactileFeatureSet::kRawTaxels ? "raw_taxels" : "pad_summary";
}

TactileFeatureSet TactileFeatureSetFromString(const std::string& name) {
  if (name == "raw_taxels") return TactileFeatureSet::kRawTaxels;
  if (name == "pad_summary") return TactileFeatureSet::kPadSummary;
  throw InputError("unknown tactile feature set \"" + name +
                   "\" (expected \"raw_taxels\" or \"pad_summary\")");
}

TactileFeatureMap::TactileFeatureMap(TactileFeatureSet set, const TactileLayout& layout,
                                     double contact_threshold, std::vector<std::string> context)
    : set_(set),
      has_layout_(true),
      layout_(layout),
      contact_threshold_(contact_threshold),
      context_(std::move(context)) {
  layout.Validate();
  for (const std::string& name : context_) {
    if (name.empty()) throw std::invalid_argument("TactileFeatureMap: a context name is empty");
  }
  if (!(contact_threshold >= 0.0 && contact_threshold < 1.0)) {
    throw std::invalid_argument("TactileFeatureMap: contact_threshold = " +
                                std::to_string(contact_threshold) + " is not in [0, 1)");
  }
}

int TactileFeatureMap::output_dim() const {
  if (!has_layout_) return -1;
  const int context = static_cast<int>(context_.size());
  if (set_ == TactileFeatureSet::kRawTaxels) return layout_.feature_dim() + context;
  return layout_.num_pads * kPerPad + layout_.num_proprioception + context;
}

Eigen::VectorXd TactileFeatureMap::operator()(const Eigen::VectorXd& x) const {
  if (!has_layout_) return x;
  if (x.size() != input_dim()) {
    throw std::invalid_argument("TactileFeatureMap: feature vector has size " +
                                std::to_string(x.size()) + ", expected " +
                                std::to_string(input_dim()));
  }
  if (set_ == TactileFeatureSet::kRawTaxels) return x;
  const Eigen::Index context = static_cast<Eigen::Index>(context_.size());
  Eigen::VectorXd phi(output_dim());
  for (int k = 0; k < layout_.num_pads; ++k) {
    SummarizePad(x, static_cast<Eigen::Index>(k) * layout_.taxels_per_pad(), layout_,
                 contact_threshold_, phi.data() + k * kPerPad);
  }
  phi.segment(layout_.num_pads * kPerPad, layout_.num_proprioception) =
      x.segment(layout_.feature_dim() - layout_.num_proprioception, layout_.num_proprioception);
  phi.tail(context) = x.tail(context);
  return phi;
}

Eigen::MatrixXd TactileFeatureMap::Rows(const Eigen::MatrixXd& X) const {
  if (!has_layout_ || set_ == TactileFeatureSet::kRawTaxels) {
    if (has_layout_) (void)(*this)(X.row(0).transpose());  // the size check
    return X;
  }
  Eigen::MatrixXd out(X.rows(), output_dim());
  for (Eigen::Index i = 0; i < X.rows(); ++i) out.row(i) = (*this)(X.row(i).transpose());
  return out;
}

std::vector<std::string> TactileFeatureMap::Names() const {
  std::vector<std::string> names;
  if (!has_layout_) return names;
  if (set_ == TactileFeatureSet::kRawTaxels) {
    for (int i = 0; i < layout_.feature_dim(); ++i)
      names.push_back(std::string("x").append(std::to_string(i)));
    names.insert(names.end(), context_.begin(), context_.end());
    return names;
  }
  for (int k = 0; k < layout_.num_pads; ++k) {
    const std::string pad = std::string("pad").append(std::to_string(k)).append(".");
    for (const char* n : kPadFeatureNames) names.push_back(pad + n);
  }
  for (int i = 0; i < layout_.num_proprioception; ++i)
    names.push_back(std::string("proprio").append(std::to_string(i)));
  names.insert(names.end(), context_.begin(), context_.end());
  return names;
}

nlohmann::json TactileFeatureMap::ToJson() const {
  nlohmann::json j = {{"set", ToString(set_)}, {"contact_threshold", contact_threshold_}};
  if (has_layout_) j["layout"] = layout_;
  if (!context_.empty()) j["context"] = context_;
  return j;
}

TactileFeatureMap TactileFeatureMap::FromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("set") || !j["set"].is_string() ||
      !j.contains("contact_threshold") || !j["contact_threshold"].is_number()) {
    throw InputError(where + ": expected {\"set\": <name>, \"contact_threshold\": <number>, ...}");
  }
  const TactileFeatureSet set = TactileFeatureSetFromString(j["set"].get<std::string>());
  if (!j.contains("layout")) {
    if (set != TactileFeatureSet::kRawTaxels)
      throw InputError(where + ": field 'layout': missing (needed by \"pad_summary\")");
    return {};
  }
  try {
    std::vector<std::string> context;
    if (j.contains("context")) context = j["context"].get<std::vector<std::string>>();
    return TactileFeatureMap(set, j["layout"].get<TactileLayout>(),
                             j["contact_threshold"].get<double>(), std::move(context));
  } catch (const std::exception& e) {  // a bad layout or threshold
    throw InputError(where + ": " + e.what());
  }
}

}  // namespace grasp
