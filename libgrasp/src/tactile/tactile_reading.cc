#include "grasp/tactile/tactile_reading.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp {
namespace {

// Largest accepted layout dimension and feature count (the default pads have 168 taxels).
constexpr long long kMaxFeatures = 1000000;

}  // namespace

void TactileLayout::Validate() const {
  auto fail = [](const std::string& field, double value) {
    throw std::invalid_argument("TactileLayout." + field + " = " + std::to_string(value) +
                                " is out of range");
  };
  if (num_pads < 1) fail("num_pads", num_pads);
  if (rows < 1) fail("rows", rows);
  if (cols < 1) fail("cols", cols);
  if (!(pitch_m > 0.0) || !std::isfinite(pitch_m)) fail("pitch_m", pitch_m);
  if (num_proprioception < 0) fail("num_proprioception", num_proprioception);
  // Bound the size so that feature_dim() cannot overflow an int (a corrupt file, not a sensor).
  const long long features = static_cast<long long>(num_pads) * rows * cols + num_proprioception;
  if (num_pads > kMaxFeatures || rows > kMaxFeatures || cols > kMaxFeatures ||
      features > kMaxFeatures) {
    throw std::invalid_argument("TactileLayout: " + std::to_string(num_pads) + " pads x " +
                                std::to_string(rows) + " x " + std::to_string(cols) + " taxels + " +
                                std::to_string(num_proprioception) + " = " +
                                std::to_string(features) + " features is out of range (at most " +
                                std::to_string(kMaxFeatures) + ")");
  }
}

TactileReading TactileReading::Zero(const TactileLayout& layout) {
  layout.Validate();
  TactileReading r;
  r.pads.assign(layout.num_pads, Eigen::MatrixXd::Zero(layout.rows, layout.cols));
  r.X_HP.assign(layout.num_pads, Eigen::Isometry3d::Identity());
  r.proprioception = Eigen::VectorXd::Zero(layout.num_proprioception);
  return r;
}

TactileLayout TactileReading::layout(double pitch_m) const {
  TactileLayout l;
  l.num_pads = static_cast<int>(pads.size());
  l.rows = pads.empty() ? 0 : static_cast<int>(pads[0].rows());
  l.cols = pads.empty() ? 0 : static_cast<int>(pads[0].cols());
  l.pitch_m = pitch_m;
  l.num_proprioception = static_cast<int>(proprioception.size());
  return l;
}

Eigen::VectorXd TactileReading::ToFeatureVector() const {
  Eigen::Index n = proprioception.size();
  for (const auto& p : pads) n += p.size();
  Eigen::VectorXd x(n);
  Eigen::Index i = 0;
  for (const auto& p : pads) {
    for (Eigen::Index r = 0; r < p.rows(); ++r) {
      for (Eigen::Index c = 0; c < p.cols(); ++c) x[i++] = p(r, c);
    }
  }
  x.tail(proprioception.size()) = proprioception;
  return x;
}

TactileReading TactileReading::FromFeatureVector(const Eigen::VectorXd& x,
                                                 const TactileLayout& layout) {
  layout.Validate();
  if (x.size() != layout.feature_dim()) {
    throw std::invalid_argument("feature vector has " + std::to_string(x.size()) +
                                " entries, the layout needs " +
                                std::to_string(layout.feature_dim()));
  }
  TactileReading reading = Zero(layout);
  Eigen::Index i = 0;
  for (auto& p : reading.pads) {
    for (int r = 0; r < layout.rows; ++r) {
      for (int c = 0; c < layout.cols; ++c) p(r, c) = x[i++];
    }
  }
  reading.proprioception = x.tail(layout.num_proprioception);
  return reading;
}

double TactileReading::PadSum(int k) const {
  GRASP_DEMAND(k >= 0 && k < static_cast<int>(pads.size()), "pad index out of range");
  return pads[k].sum();
}

bool TactileReading::AnyPadInContact(double threshold) const {
  for (const auto& p : pads) {
    if (p.size() > 0 && p.maxCoeff() > threshold) return true;
  }
  return false;
}

bool TouchesWithPads(const std::vector<double>& pad_sums) {
  return std::any_of(pad_sums.begin(), pad_sums.end(), [](double sum) { return sum > 0.0; });
}

bool TouchesWithPads(const TactileReading& reading) {
  std::vector<double> sums;
  for (std::size_t k = 0; k < reading.pads.size(); ++k) {
    sums.push_back(reading.PadSum(static_cast<int>(k)));
  }
  return TouchesWithPads(sums);
}

bool TactileReading::AllPadsInContact(double threshold) const {
  for (const auto& p : pads) {
    if (!(p.maxCoeff() > threshold)) return false;
  }
  return !pads.empty();
}

nlohmann::json PoseToJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return {{"p", {p.x(), p.y(), p.z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

Eigen::Isometry3d PoseFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("p") || !j.contains("q") || !j["p"].is_array() ||
      !j["q"].is_array() || j["p"].size() != 3 || j["q"].size() != 4) {
    throw InputError("pose must be {\"p\": [x, y, z], \"q\": [w, x, y, z]}, got " + j.dump());
  }
  double v[7];
  for (int i = 0; i < 7; ++i) {
    const auto& e = i < 3 ? j["p"][i] : j["q"][i - 3];
    if (!e.is_number()) throw InputError("pose has a non-number " + e.dump() + ": " + j.dump());
    v[i] = e.get<double>();
  }
  for (double e : v) {
    if (!std::isfinite(e)) throw InputError("pose has a non-finite value: " + j.dump());
  }
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  // A norm that overflows to infinity would normalise to a zero (not a rotation) matrix.
  if (!(q.norm() >= 1e-9) || !std::isfinite(q.norm())) {
    throw InputError("pose has a zero or overflowing quaternion: " + j.dump());
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

void to_json(nlohmann::json& j, const TactileLayout& l) {
  j = {{"num_pads", l.num_pads},
       {"rows", l.rows},
       {"cols", l.cols},
       {"pitch_m", l.pitch_m},
       {"num_proprioception", l.num_proprioception}};
}

void from_json(const nlohmann::json& j, TactileLayout& l) {
  if (!j.is_object()) throw InputError("tactile layout must be a JSON object, got " + j.dump());
  // Integers are checked, not converted: 6.5 or true must not silently become 6 or 1 rows.
  const auto integer = [&j](const char* key) {
    const auto& v = j.at(key);
    if (!v.is_number_integer() || v.get<long long>() < std::numeric_limits<int>::min() ||
        v.get<long long>() > std::numeric_limits<int>::max() ||
        (v.is_number_unsigned() && v.get<unsigned long long>() > std::numeric_limits<int>::max())) {
      throw InputError(std::string("tactile layout: ") + key + " must be an integer, got " +
                       v.dump());
    }
    return v.get<int>();
  };
  l.num_pads = integer("num_pads");
  l.rows = integer("rows");
  l.cols = integer("cols");
  if (!j.at("pitch_m").is_number()) {
    throw InputError("tactile layout: pitch_m must be a number, got " + j.at("pitch_m").dump());
  }
  l.pitch_m = j.at("pitch_m").get<double>();
  l.num_proprioception = integer("num_proprioception");
  l.Validate();
}

void to_json(nlohmann::json& j, const TactileReading& r) {
  nlohmann::json pads = nlohmann::json::array();
  for (const auto& p : r.pads) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index c = 0; c < p.cols(); ++c) row.push_back(p(i, c));
      rows.push_back(std::move(row));
    }
    pads.push_back(std::move(rows));
  }
  nlohmann::json poses = nlohmann::json::array();
  for (const auto& X : r.X_HP) poses.push_back(PoseToJson(X));
  j = {{"pads", std::move(pads)},
       {"X_HP", std::move(poses)},
       {"proprioception", std::vector<double>(r.proprioception.data(),
                                              r.proprioception.data() + r.proprioception.size())}};
}

namespace {

// Pad k of a reading's JSON: an array of equally long rows of numbers in [0, 1].
Eigen::MatrixXd PadFromJson(const nlohmann::json& pad, std::size_t k) {
  const std::string where = "tactile reading: pads[" + std::to_string(k) + "]";
  if (!pad.is_array() || pad.empty() || !pad[0].is_array()) {
    throw InputError(where + ": expected an array of taxel rows, got " + pad.dump());
  }
  const auto rows = static_cast<Eigen::Index>(pad.size());
  const auto cols = static_cast<Eigen::Index>(pad[0].size());
  // Row lengths first: rows of [] after one long row must not allocate rows x cols doubles.
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& row = pad[static_cast<std::size_t>(i)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols) {
      throw InputError(where + ": pad rows have different lengths (row " + std::to_string(i) +
                       " is not an array of " + std::to_string(cols) + " taxels like row 0)");
    }
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& row = pad[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < cols; ++c) {
      const auto& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0)) {
        throw InputError(where + "[" + std::to_string(i) + "][" + std::to_string(c) +
                         "] = " + v.dump() + ": a taxel must be a number in [0, 1]");
      }
      m(i, c) = v.get<double>();
    }
  }
  return m;
}

}  // namespace

void from_json(const nlohmann::json& j, TactileReading& r) {
  if (!j.is_object() || !j.contains("pads") || !j.contains("proprioception")) {
    throw InputError("tactile reading needs \"pads\" and \"proprioception\"");
  }
  if (!j.at("pads").is_array()) throw InputError("tactile reading: pads must be an array");
  r.pads.clear();
  for (const auto& pad : j.at("pads")) {
    Eigen::MatrixXd m = PadFromJson(pad, r.pads.size());
    if (!r.pads.empty() && (m.rows() != r.pads[0].rows() || m.cols() != r.pads[0].cols())) {
      throw InputError("tactile reading: pads have different shapes");
    }
    r.pads.push_back(std::move(m));
  }
  if (r.pads.empty()) throw InputError("tactile reading: pads is empty");
  r.X_HP.clear();
  if (j.contains("X_HP")) {
    if (!j.at("X_HP").is_array()) throw InputError("tactile reading: X_HP must be an array");
    for (const auto& X : j.at("X_HP")) r.X_HP.push_back(PoseFromJson(X));
  }
  if (r.X_HP.empty()) r.X_HP.assign(r.pads.size(), Eigen::Isometry3d::Identity());
  if (r.X_HP.size() != r.pads.size()) {
    throw InputError("tactile reading: " + std::to_string(r.X_HP.size()) + " pad poses for " +
                     std::to_string(r.pads.size()) + " pads");
  }
  const auto& proprioception = j.at("proprioception");
  if (!proprioception.is_array())
    throw InputError("tactile reading: proprioception must be an array");
  for (const auto& v : proprioception) {
    if (!v.is_number())
      throw InputError("tactile reading: proprioception has a non-number " + v.dump());
  }
  const auto prop = proprioception.get<std::vector<double>>();
  r.proprioception = Eigen::Map<const Eigen::VectorXd>(prop.data(), prop.size());
}

}  // namespace grasp
