// The test lift's turn detector and the regrasp rules (regrasp/test_lift.h).
#include "grasp/regrasp/test_lift.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "../stability/json_fields.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"

namespace grasp {
namespace {

constexpr int kPerPad = 7;  // rest sum, rest area; change of sum, area, u, v, angle
constexpr int kLoad = 10;   // f, tau, |f|, lever r

double WrapHalfTurn(double a) {  // into (-pi/2, pi/2]
  while (a > M_PI / 2) a -= M_PI;
  while (a <= -M_PI / 2) a += M_PI;
  return a;
}

}  // namespace

std::string ToString(TurnClass c) {
  switch (c) {
    case TurnClass::kNoSlip: return "no_slip";
    case TurnClass::kRotation: return "rotation";
    case TurnClass::kTranslation: return "translation";
  }
  return "unknown";
}

std::string ToString(TurnInputs inputs) {
  return inputs == TurnInputs::kSigned ? "signed" : "with_magnitudes";
}

Eigen::VectorXd TurnInputsOf(const Eigen::VectorXd& z, TurnInputs inputs) {
  if (inputs == TurnInputs::kSigned) return z;
  if (z.size() < kLoad || (z.size() - kLoad) % kPerPad != 0) {
    throw std::invalid_argument("TurnInputsOf: z has " + std::to_string(z.size()) +
                                " entries, not TurnFeatures' (7 per pad + 10)");
  }
  const Eigen::Index pads = (z.size() - kLoad) / kPerPad;
  std::vector<double> extra;
  for (Eigen::Index k = 0; k < pads; ++k) {
    for (int i = 2; i < kPerPad; ++i) extra.push_back(std::abs(z[k * kPerPad + i]));  // changes
  }
  const Eigen::Index load = pads * kPerPad;
  for (int i : {0, 1, 3, 4, 5, 7, 8, 9}) extra.push_back(std::abs(z[load + i]));  // not f_z, |f|
  Eigen::VectorXd out(z.size() + static_cast<Eigen::Index>(extra.size()));
  out << z,
      Eigen::Map<const Eigen::VectorXd>(extra.data(), static_cast<Eigen::Index>(extra.size()));
  return out;
}

ContactPatch PatchOf(const Eigen::MatrixXd& pad, double pitch_m, double threshold) {
  ContactPatch patch;
  const double cr = (static_cast<double>(pad.rows()) - 1.0) / 2.0;
  const double cc = (static_cast<double>(pad.cols()) - 1.0) / 2.0;
  double su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  for (Eigen::Index r = 0; r < pad.rows(); ++r) {
    for (Eigen::Index c = 0; c < pad.cols(); ++c) {
      const double w = pad(r, c);
      if (!(w > threshold)) continue;
      const double u = (static_cast<double>(c) - cc) * pitch_m;  // along x_P
      const double v = (static_cast<double>(r) - cr) * pitch_m;  // along y_P
      patch.sum += w;
      patch.area += 1.0;
      su += w * u;
      sv += w * v;
      suu += w * u * u;
      svv += w * v * v;
      suv += w * u * v;
    }
  }
  if (patch.sum <= 0.0) return patch;
  patch.u_m = su / patch.sum;
  patch.v_m = sv / patch.sum;
  const double cuu = suu / patch.sum - patch.u_m * patch.u_m;
  const double cvv = svv / patch.sum - patch.v_m * patch.v_m;
  const double cuv = suv / patch.sum - patch.u_m * patch.v_m;
  patch.angle = WrapHalfTurn(0.5 * std::atan2(2.0 * cuv, cuu - cvv));
  return patch;
}

std::optional<Eigen::Vector3d> CentreOfMassOffset(const WristLoad& load, double min_force_n) {
  const Eigen::Vector3d f = load.head<3>(), tau = load.tail<3>();
  if (!(f.norm() >= min_force_n)) return std::nullopt;
  return Eigen::Vector3d(f.cross(tau) / f.squaredNorm());
}

Eigen::VectorXd TurnFeatures(const TestLiftReading& reading, double pitch_m,
                             double contact_threshold, double min_force_n) {
  const std::size_t pads = reading.rest.pads.size();
  if (reading.top.pads.size() != pads) {
    throw std::invalid_argument("TurnFeatures: the rest and top readings have different pads");
  }
  Eigen::VectorXd z(static_cast<Eigen::Index>(pads) * kPerPad + kLoad);
  for (std::size_t k = 0; k < pads; ++k) {
    const ContactPatch a = PatchOf(reading.rest.pads[k], pitch_m, contact_threshold);
    const ContactPatch b = PatchOf(reading.top.pads[k], pitch_m, contact_threshold);
    const bool both = a.area > 0 && b.area > 0;  // a centroid or angle change needs both
    z.segment<kPerPad>(static_cast<Eigen::Index>(k) * kPerPad) << a.sum, a.area, b.sum - a.sum,
        b.area - a.area, both ? b.u_m - a.u_m : 0.0, both ? b.v_m - a.v_m : 0.0,
        both ? WrapHalfTurn(b.angle - a.angle) : 0.0;
  }
  const WristLoad& w = reading.load_top;
  const Eigen::Vector3d r = CentreOfMassOffset(w, min_force_n).value_or(Eigen::Vector3d::Zero());
  z.tail<kLoad>() << w, w.head<3>().norm(), r;
  return z;
}

std::vector<std::string> TurnFeatureNames(int num_pads) {
  std::vector<std::string> names;
  for (int k = 0; k < num_pads; ++k) {
    const std::string p = "pad" + std::to_string(k) + "_";
    for (const char* n : {"sum", "area", "d_sum", "d_area", "d_u_m", "d_v_m", "d_angle"})
      names.push_back(p + n);
  }
  for (const char* n :
       {"f_x", "f_y", "f_z", "tau_x", "tau_y", "tau_z", "f_norm", "com_x_m", "com_y_m", "com_z_m"})
    names.push_back(n);
  return names;
}

TurnDetector::TurnDetector(TurnDetectorSettings settings, KlrClassifier rotation,
                           KlrClassifier translation, KlrClassifier sense)
    : settings_(std::move(settings)),
      rotation_(std::move(rotation)),
      translation_(std::move(translation)),
      sense_(std::move(sense)) {}

namespace {

// The rows `rows` of X with their labels and groups, for one of the detector's classifiers; all
// of them when `rows` is empty or covers every example (then the classifier learns from all).
KlrClassifier TrainOn(const Eigen::MatrixXd& X, std::vector<Eigen::Index> rows,
                      const std::function<bool(Eigen::Index)>& label,
                      const std::vector<int>& groups, const KlrTrainingSettings& settings) {
  if (rows.empty()) {
    for (Eigen::Index i = 0; i < X.rows(); ++i) rows.push_back(i);
  }
  Eigen::MatrixXd Xs(static_cast<Eigen::Index>(rows.size()), X.cols());
  std::vector<bool> y;
  std::vector<int> g;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Xs.row(static_cast<Eigen::Index>(i)) = X.row(rows[i]);
    y.push_back(label(rows[i]));
    g.push_back(groups[static_cast<std::size_t>(rows[i])]);
  }
  return KlrClassifier::Train(Xs, y, settings, g);
}

}  // namespace

TurnDetector TurnDetector::Train(const std::vector<TurnExample>& examples,
                                 const TurnDetectorSettings& settings) {
  if (examples.empty()) throw std::invalid_argument("TurnDetector::Train: no examples");
  const Eigen::Index d = examples.front().z.size();
  Eigen::MatrixXd X(static_cast<Eigen::Index>(examples.size()),
                    TurnInputsOf(examples.front().z, settings.inputs).size());
  std::vector<int> groups;
  std::vector<Eigen::Index> every, still, turned;
  for (std::size_t i = 0; i < examples.size(); ++i) {
    if (examples[i].z.size() != d) {
      throw std::invalid_argument("TurnDetector::Train: example " + std::to_string(i) +
                                  " has another input size");
    }
    const auto row = static_cast<Eigen::Index>(i);
    X.row(row) = TurnInputsOf(examples[i].z, settings.inputs).transpose();
    groups.push_back(examples[i].group);
    every.push_back(row);
    (examples[i].truth == TurnClass::kRotation ? turned : still).push_back(row);
  }
  const auto truth = [&](Eigen::Index i) { return examples[static_cast<std::size_t>(i)]; };
  return TurnDetector(
      settings,
      TrainOn(
          X, every, [&](Eigen::Index i) { return truth(i).truth == TurnClass::kRotation; }, groups,
          settings.klr),
      TrainOn(
          X, still, [&](Eigen::Index i) { return truth(i).truth == TurnClass::kTranslation; },
          groups, settings.klr),
      TrainOn(
          X, turned, [&](Eigen::Index i) { return truth(i).com_side > 0; }, groups, settings.klr));
}

TurnEstimate TurnDetector::Classify(const Eigen::VectorXd& z_raw) const {
  const Eigen::VectorXd z = TurnInputsOf(z_raw, settings_.inputs);
  TurnEstimate e;
  e.p_rotation = rotation_.ProbabilityStable(z);
  e.p_translation = translation_.ProbabilityStable(z);
  e.turn = e.p_rotation > 0.5      ? TurnClass::kRotation
           : e.p_translation > 0.5 ? TurnClass::kTranslation
                                   : TurnClass::kNoSlip;
  e.p_plus = sense_.ProbabilityStable(z);
  e.sense = e.p_plus > 0.5 ? 1 : -1;
  return e;
}

TurnEstimate TurnDetector::Classify(const TestLiftReading& reading, double pitch_m) const {
  return Classify(
      TurnFeatures(reading, pitch_m, settings_.contact_threshold, settings_.min_force_n));
}

nlohmann::json TurnDetector::ToJson() const {
  return {{"format", "grasp.turn_detector"},
          {"contact_threshold", settings_.contact_threshold},
          {"min_force_n", settings_.min_force_n},
          {"inputs", ToString(settings_.inputs)},
          {"rotation", rotation_.ToJson()},
          {"translation", translation_.ToJson()},
          {"sense", sense_.ToJson()}};
}

TurnDetector TurnDetector::FromJson(const nlohmann::json& j, const std::string& where) {
  using internal::Field;
  using internal::Number;
  if (!Field(j, "format", where).is_string() || j["format"] != "grasp.turn_detector") {
    throw InputError(where + ": field 'format': expected \"grasp.turn_detector\"");
  }
  TurnDetectorSettings settings;
  settings.contact_threshold = Number(j, "contact_threshold", where);
  settings.min_force_n = Number(j, "min_force_n", where);
  const nlohmann::json& inputs = Field(j, "inputs", where);
  if (inputs == "signed") {
    settings.inputs = TurnInputs::kSigned;
  } else if (inputs == "with_magnitudes") {
    settings.inputs = TurnInputs::kWithMagnitudes;
  } else {
    throw InputError(where + ": field 'inputs': expected \"signed\" or \"with_magnitudes\", got " +
                     inputs.dump());
  }
  return TurnDetector(
      settings, KlrClassifier::FromJson(Field(j, "rotation", where), where + ": rotation"),
      KlrClassifier::FromJson(Field(j, "translation", where), where + ": translation"),
      KlrClassifier::FromJson(Field(j, "sense", where), where + ": sense"));
}

void TurnDetector::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump() + "\n");
}

TurnDetector TurnDetector::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

int TurnConfusion::total() const {
  int n = 0;
  for (const auto& row : counts) n += row[0] + row[1] + row[2];
  return n;
}

namespace {

constexpr std::size_t kRotation = static_cast<std::size_t>(TurnClass::kRotation);

std::optional<double> Ratio(int a, int b) {
  if (b <= 0) return std::nullopt;
  return static_cast<double>(a) / b;
}

}  // namespace

std::optional<double> TurnConfusion::accuracy() const {
  return Ratio(counts[0][0] + counts[1][1] + counts[2][2], total());
}

std::optional<double> TurnConfusion::rotation_precision() const {
  return Ratio(counts[kRotation][kRotation],
               counts[0][kRotation] + counts[1][kRotation] + counts[2][kRotation]);
}

std::optional<double> TurnConfusion::rotation_recall() const {
  const auto& row = counts[kRotation];
  return Ratio(row[kRotation], row[0] + row[1] + row[2]);
}

std::optional<double> TurnConfusion::rotation_f1() const {
  const auto& row = counts[kRotation];
  const int verdicts = counts[0][kRotation] + counts[1][kRotation] + counts[2][kRotation];
  return Ratio(2 * row[kRotation], verdicts + row[0] + row[1] + row[2]);
}

nlohmann::json TurnConfusion::ToJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : counts) rows.push_back(nlohmann::json::array({row[0], row[1], row[2]}));
  nlohmann::json j = nlohmann::json::object();
  j["rows"] = "truth";
  j["columns"] = "detector";
  j["order"] = std::vector<std::string>{"no_slip", "rotation", "translation"};
  j["counts"] = std::move(rows);
  return j;
}

double RegraspMove(RegraspRule rule, const TurnEstimate& turn, const WristLoad& load,
                   double min_force_n, std::pair<double, double> ends, double centroid_offset_m,
                   double margin_m, double uniform01) {
  const double lo = std::min(ends.first + margin_m, 0.0);
  const double hi = std::max(ends.second - margin_m, 0.0);
  const double halfway = 0.5 * (turn.sense > 0 ? ends.second : ends.first);
  const auto on_sensed_side = [&](double y) { return y * turn.sense > 0.0; };
  double move = 0.0;
  switch (rule) {
    case RegraspRule::kWrench: {
      const std::optional<Eigen::Vector3d> r = CentreOfMassOffset(load, min_force_n);
      move = r && on_sensed_side(r->y())         ? r->y()
             : on_sensed_side(centroid_offset_m) ? centroid_offset_m
                                                 : halfway;
      break;
    }
    case RegraspRule::kHalfway: move = halfway; break;
    case RegraspRule::kRandom: move = lo + uniform01 * (hi - lo); break;
  }
  return std::clamp(move, lo, hi);
}

}  // namespace grasp
