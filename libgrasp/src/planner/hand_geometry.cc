#include "grasp/planner/hand_geometry.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp {
namespace {

void RequirePositive(double value, const char* field) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << "HandGeometry: " << field << " must be a positive length, got " << value;
    throw std::invalid_argument(msg.str());
  }
}

bool InBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

}  // namespace

void HandGeometry::Validate() const {
  RequirePositive(max_opening_m, "max_opening_m");
  RequirePositive(finger_width_m, "finger_width_m");
  RequirePositive(finger_thickness_m, "finger_thickness_m");
  RequirePositive(finger_reach_m, "finger_reach_m");
  RequirePositive(pad_center_z_m, "pad_center_z_m");
  RequirePositive(palm_clearance_m, "palm_clearance_m");
  RequirePositive(preshape_margin_m, "preshape_margin_m");
  RequirePositive(palm_half_length_m, "palm_half_length_m");
  RequirePositive(palm_width_m, "palm_width_m");
  RequirePositive(palm_depth_m, "palm_depth_m");
  if (pad_center_z_m > finger_reach_m || palm_clearance_m >= finger_reach_m) {
    std::ostringstream msg;
    msg << "HandGeometry: pad_center_z_m (" << pad_center_z_m << ") and palm_clearance_m ("
        << palm_clearance_m << ") must lie within finger_reach_m (" << finger_reach_m << ")";
    throw std::invalid_argument(msg.str());
  }
}

bool HandGeometry::InClosingRegion(const Eigen::Vector3d& p_A, double opening_m) const {
  return std::abs(p_A.x()) < opening_m / 2 && std::abs(p_A.y()) <= finger_width_m / 2 &&
         p_A.z() >= 0 && p_A.z() <= finger_reach_m;
}

bool HandGeometry::InFingers(const Eigen::Vector3d& p_A, double opening_m) const {
  const double ax = std::abs(p_A.x());
  return ax >= opening_m / 2 && ax <= opening_m / 2 + finger_thickness_m &&
         std::abs(p_A.y()) <= finger_width_m / 2 && p_A.z() >= 0 && p_A.z() <= finger_reach_m;
}

bool HandGeometry::InPalm(const Eigen::Vector3d& p_A) const {
  const Eigen::Vector3d hi(palm_half_length_m, palm_width_m / 2, 0.0);
  const Eigen::Vector3d lo(-palm_half_length_m, -palm_width_m / 2, -palm_depth_m);
  return InBox(p_A, lo, hi);
}

Eigen::Matrix3Xd HandGeometry::OutlineCorners(double opening_m) const {
  Eigen::Matrix3Xd corners(3, 24);
  int k = 0;
  for (const double side : {1.0, -1.0}) {
    for (const double x : {opening_m / 2, opening_m / 2 + finger_thickness_m}) {
      for (const double y : {-finger_width_m / 2, finger_width_m / 2}) {
        for (const double z : {0.0, finger_reach_m}) corners.col(k++) << side * x, y, z;
      }
    }
  }
  for (const double x : {-palm_half_length_m, palm_half_length_m}) {
    for (const double y : {-palm_width_m / 2, palm_width_m / 2}) {
      for (const double z : {-palm_depth_m, 0.0}) corners.col(k++) << x, y, z;
    }
  }
  return corners;
}

void to_json(nlohmann::json& j, const HandGeometry& h) {
  j = nlohmann::json{{"max_opening_m", h.max_opening_m},
                     {"finger_width_m", h.finger_width_m},
                     {"finger_thickness_m", h.finger_thickness_m},
                     {"finger_reach_m", h.finger_reach_m},
                     {"pad_center_z_m", h.pad_center_z_m},
                     {"palm_clearance_m", h.palm_clearance_m},
                     {"preshape_margin_m", h.preshape_margin_m},
                     {"palm_half_length_m", h.palm_half_length_m},
                     {"palm_width_m", h.palm_width_m},
                     {"palm_depth_m", h.palm_depth_m}};
}

void from_json(const nlohmann::json& j, HandGeometry& h) {
  if (!j.is_object()) throw InputError("hand geometry: expected a JSON object");
  auto read = [&j](const char* field, double& out) {
    if (!j.contains(field) || !j.at(field).is_number()) {
      throw InputError(std::string("hand geometry: field '") + field + "' missing or not a number");
    }
    out = j.at(field).get<double>();
  };
  read("max_opening_m", h.max_opening_m);
  read("finger_width_m", h.finger_width_m);
  read("finger_thickness_m", h.finger_thickness_m);
  read("finger_reach_m", h.finger_reach_m);
  read("pad_center_z_m", h.pad_center_z_m);
  read("palm_clearance_m", h.palm_clearance_m);
  read("preshape_margin_m", h.preshape_margin_m);
  read("palm_half_length_m", h.palm_half_length_m);
  read("palm_width_m", h.palm_width_m);
  read("palm_depth_m", h.palm_depth_m);
  try {
    h.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("hand geometry: ") + e.what());
  }
}

Eigen::Matrix3d HandRotation(const Eigen::Vector3d& approach_W, const Eigen::Vector3d& closing_W) {
  const double za = approach_W.norm();
  if (!(za > 1e-12)) throw std::invalid_argument("HandRotation: zero approach axis");
  const Eigen::Vector3d z = approach_W / za;
  Eigen::Vector3d x = closing_W - closing_W.dot(z) * z;
  const double xn = x.norm();
  if (!(xn > 1e-9 * std::max(1.0, closing_W.norm()))) {
    throw std::invalid_argument("HandRotation: closing axis parallel to the approach axis");
  }
  x /= xn;
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace grasp
