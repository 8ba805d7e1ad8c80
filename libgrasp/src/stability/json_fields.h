#pragma once
// Internal to libgrasp: checked reads of JSON fields for the model files. Every failure throws
// InputError "<where>: field '<key>': <problem>".

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp::internal {

[[noreturn]] inline void FieldError(const std::string& where, const std::string& key,
                                    const std::string& problem) {
  throw InputError(where + ": field '" + key + "': " + problem);
}

inline const nlohmann::json& Field(const nlohmann::json& j, const std::string& key,
                                   const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) FieldError(where, key, "missing");
  return *it;
}

inline double FiniteNumber(const nlohmann::json& v, const std::string& key,
                           const std::string& where) {
  if (!v.is_number()) FieldError(where, key, "expected a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) FieldError(where, key, "not finite");
  return x;
}

inline double Number(const nlohmann::json& j, const std::string& key, const std::string& where) {
  return FiniteNumber(Field(j, key, where), key, where);
}

inline long long Integer(const nlohmann::json& j, const std::string& key,
                         const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_number_integer()) FieldError(where, key, "expected an integer, got " + v.dump());
  return v.get<long long>();
}

inline bool Boolean(const nlohmann::json& j, const std::string& key, const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_boolean()) FieldError(where, key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

/// A numeric array of `expected_size` entries (any size when expected_size < 0).
inline Eigen::VectorXd Vector(const nlohmann::json& j, const std::string& key,
                              const std::string& where, Eigen::Index expected_size = -1) {
  const auto& v = Field(j, key, where);
  if (!v.is_array()) FieldError(where, key, "expected an array");
  if (expected_size >= 0 && static_cast<Eigen::Index>(v.size()) != expected_size) {
    FieldError(
        where, key,
        "expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(v.size()));
  }
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    x[static_cast<Eigen::Index>(i)] =
        FiniteNumber(v[i], key + "[" + std::to_string(i) + "]", where);
  }
  return x;
}

/// An array of `rows` arrays of `cols` numbers each.
inline Eigen::MatrixXd Matrix(const nlohmann::json& j, const std::string& key,
                              const std::string& where, Eigen::Index rows, Eigen::Index cols) {
  const auto& v = Field(j, key, where);
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != rows) {
    FieldError(where, key, "expected an array of " + std::to_string(rows) + " rows");
  }
  // Check every row's length before allocating: a small corrupt file (rows of [] and a large
  // feature_dim) must not make us allocate rows x cols doubles first (found by fuzzing).
  for (Eigen::Index r = 0; r < rows; ++r) {
    const auto& row = v[static_cast<std::size_t>(r)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols) {
      FieldError(where, key + "[" + std::to_string(r) + "]",
                 "expected an array of " + std::to_string(cols) + " numbers");
    }
  }
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const nlohmann::json row = {{"row", v[static_cast<std::size_t>(r)]}};
    M.row(r) = Vector(row, "row", where + ": field '" + key + "[" + std::to_string(r) + "]'", cols)
                   .transpose();
  }
  return M;
}

}  // namespace grasp::internal
