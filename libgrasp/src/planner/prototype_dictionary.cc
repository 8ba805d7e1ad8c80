#include "grasp/planner/prototype_dictionary.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"

namespace grasp {
namespace {

std::string Describe(const Prototype& p) { return "prototype " + std::to_string(p.id); }

void ValidatePrototype(const Prototype& p, int expected_id, const HandGeometry& hand) {
  if (p.id != expected_id) {
    throw InputError("prototype ids must be 0..K-1 in order: entry " + std::to_string(expected_id) +
                     " has id " + std::to_string(p.id));
  }
  if (p.shape_P.empty()) throw InputError(Describe(p) + ": 'shape_P' is empty");
  for (const auto& q : p.shape_P) {
    if (!q.allFinite()) throw InputError(Describe(p) + ": 'shape_P' has a non-finite point");
  }
  if (!(p.preshape_opening_m > 0) || p.preshape_opening_m > hand.max_opening_m) {
    std::ostringstream msg;
    msg << Describe(p) << ": 'preshape_opening_m' = " << p.preshape_opening_m << " is outside (0, "
        << hand.max_opening_m << "]";
    throw InputError(msg.str());
  }
  const Eigen::Matrix3d R = p.X_PA.linear();
  if (!p.X_PA.matrix().allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0) {
    throw InputError(Describe(p) + ": 'X_PH' is not a rigid transform");
  }
  if (p.num_members < 1) {
    throw InputError(Describe(p) + ": 'num_members' = " + std::to_string(p.num_members) +
                     " must be >= 1");
  }
}

}  // namespace

PrototypeDictionary::PrototypeDictionary(std::vector<Prototype> prototypes, HandGeometry hand)
    : prototypes_(std::move(prototypes)), hand_(hand) {
  try {
    hand_.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (prototypes_.empty()) throw InputError("prototype dictionary: no prototypes");
  for (std::size_t i = 0; i < prototypes_.size(); ++i) {
    ValidatePrototype(prototypes_[i], static_cast<int>(i), hand_);
  }
}

const Prototype& PrototypeDictionary::prototype(int id) const {
  if (id < 0 || id >= size()) {
    throw std::invalid_argument("PrototypeDictionary: no prototype " + std::to_string(id) +
                                " (size " + std::to_string(size()) + ")");
  }
  return prototypes_[static_cast<std::size_t>(id)];
}

nlohmann::json PrototypeDictionary::ToJson() const {
  return nlohmann::json{{"format", kFormatName},
                        {"version", kFormatVersion},
                        {"hand", hand_},
                        {"prototypes", prototypes_}};
}

PrototypeDictionary PrototypeDictionary::FromJson(const nlohmann::json& j,
                                                  const std::string& source) {
  try {
    if (!j.is_object() || !j.contains("format") || j.at("format") != kFormatName) {
      throw InputError(std::string("not a prototype dictionary (expected \"format\": \"") +
                       kFormatName + "\")");
    }
    if (!j.contains("version") || !j.at("version").is_number_integer() ||
        j.at("version").get<int>() != kFormatVersion) {
      throw InputError("unsupported version " +
                       (j.contains("version") ? j.at("version").dump() : std::string("(none)")) +
                       " (this build reads version " + std::to_string(kFormatVersion) + ")");
    }
    if (!j.contains("hand")) throw InputError("missing field 'hand'");
    if (!j.contains("prototypes") || !j.at("prototypes").is_array()) {
      throw InputError("missing or non-array field 'prototypes'");
    }
    const HandGeometry hand = j.at("hand").get<HandGeometry>();
    std::vector<Prototype> prototypes;
    for (const auto& entry : j.at("prototypes")) prototypes.push_back(entry.get<Prototype>());
    return PrototypeDictionary(std::move(prototypes), hand);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": malformed prototype dictionary: " + e.what());
  }
}

void PrototypeDictionary::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump(1) + "\n");
}

PrototypeDictionary PrototypeDictionary::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

}  // namespace grasp
