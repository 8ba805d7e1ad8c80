#include "grasp/planner/prototype.h"

#include <string>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {
namespace {

const nlohmann::json& PrototypeField(const nlohmann::json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) {
    throw InputError(std::string("prototype: missing field '") + name + "'");
  }
  return j.at(name);
}

int PrototypeIntField(const nlohmann::json& j, const char* name) {
  const auto& v = PrototypeField(j, name);
  if (!v.is_number_integer()) {
    throw InputError(std::string("prototype: field '") + name + "' must be an integer");
  }
  return v.get<int>();
}

}  // namespace

void to_json(nlohmann::json& j, const Prototype& p) {
  nlohmann::json shape = nlohmann::json::array();
  for (const auto& q : p.shape_P) shape.push_back({q.x(), q.y(), q.z()});
  j = nlohmann::json{{"id", p.id},
                     {"num_members", p.num_members},
                     {"grasp_type", ToString(p.grasp_type)},
                     {"preshape_opening_m", p.preshape_opening_m},
                     {"X_PH", PoseToJson(p.X_PA)},
                     {"shape_P", std::move(shape)}};
}

void from_json(const nlohmann::json& j, Prototype& p) {
  p.id = PrototypeIntField(j, "id");
  p.num_members = PrototypeIntField(j, "num_members");
  const auto& opening = PrototypeField(j, "preshape_opening_m");
  if (!opening.is_number()) throw InputError("prototype: 'preshape_opening_m' must be a number");
  p.preshape_opening_m = opening.get<double>();
  const auto& type = PrototypeField(j, "grasp_type");
  if (!type.is_string()) throw InputError("prototype: 'grasp_type' must be a string");
  try {
    p.grasp_type = GraspTypeFromString(type.get<std::string>());
  } catch (const InputError& e) {
    throw InputError(std::string("prototype: field 'grasp_type': ") + e.what());
  }
  try {
    p.X_PA = PoseFromJson(PrototypeField(j, "X_PH"));
  } catch (const InputError& e) {
    throw InputError(std::string("prototype: field 'X_PH': ") + e.what());
  }
  const auto& shape = PrototypeField(j, "shape_P");
  if (!shape.is_array()) throw InputError("prototype: 'shape_P' must be an array of [x, y, z]");
  p.shape_P.clear();
  p.shape_P.reserve(shape.size());
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const auto& q = shape[i];
    if (!q.is_array() || q.size() != 3 || !q[0].is_number() || !q[1].is_number() ||
        !q[2].is_number()) {
      throw InputError("prototype: 'shape_P[" + std::to_string(i) + "]' is not [x, y, z]");
    }
    p.shape_P.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  }
}

}  // namespace grasp
