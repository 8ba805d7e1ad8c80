#include "grasp/tactile/tactile_reading.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp {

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
  for (int i = 0; i < 3; ++i) v[i] = j["p"][i].get<double>();
  for (int i = 0; i < 4; ++i) v[3 + i] = j["q"][i].get<double>();
  for (double e : v) {
    if (!std::isfinite(e)) throw InputError("pose has a non-finite value: " + j.dump());
  }
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (q.norm() < 1e-9) throw InputError("pose has a zero quaternion: " + j.dump());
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
  j.at("num_pads").get_to(l.num_pads);
  j.at("rows").get_to(l.rows);
  j.at("cols").get_to(l.cols);
  j.at("pitch_m").get_to(l.pitch_m);
  j.at("num_proprioception").get_to(l.num_proprioception);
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

void from_json(const nlohmann::json& j, TactileReading& r) {
  if (!j.is_object() || !j.contains("pads") || !j.contains("proprioception")) {
    throw InputError("tactile reading needs \"pads\" and \"proprioception\"");
  }
  r.pads.clear();
  for (const auto& pad : j.at("pads")) {
    const auto rows = static_cast<Eigen::Index>(pad.size());
    const auto cols = rows > 0 ? static_cast<Eigen::Index>(pad[0].size()) : 0;
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      if (static_cast<Eigen::Index>(pad[i].size()) != cols) {
        throw InputError("tactile reading: pad rows have different lengths");
      }
      for (Eigen::Index c = 0; c < cols; ++c) m(i, c) = pad[i][c].get<double>();
    }
    if (!r.pads.empty() && (m.rows() != r.pads[0].rows() || m.cols() != r.pads[0].cols())) {
      throw InputError("tactile reading: pads have different shapes");
    }
    r.pads.push_back(std::move(m));
  }
  r.X_HP.clear();
  if (j.contains("X_HP")) {
    for (const auto& X : j.at("X_HP")) r.X_HP.push_back(PoseFromJson(X));
  }
  if (r.X_HP.empty()) r.X_HP.assign(r.pads.size(), Eigen::Isometry3d::Identity());
  if (r.X_HP.size() != r.pads.size()) {
    throw InputError("tactile reading: " + std::to_string(r.X_HP.size()) + " pad poses for " +
                     std::to_string(r.pads.size()) + " pads");
  }
  const auto prop = j.at("proprioception").get<std::vector<double>>();
  r.proprioception = Eigen::Map<const Eigen::VectorXd>(prop.data(), prop.size());
}

}  // namespace grasp
