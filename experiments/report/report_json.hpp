#pragma once
// Tolerant reads of the JSON files a trial folder holds, for the report: a missing or
// mistyped field gives NaN, an empty string or nothing, never an exception.

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"

namespace gv2r::exp {

/// j[key] when j is an object holding it, else null (never inserts, never throws).
inline const nlohmann::json& field(const nlohmann::json& j, const char* key) {
  static const nlohmann::json kNull;
  if (!j.is_object()) return kNull;
  const auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}

/// j[key] when a boolean, else `fallback`.
inline bool bool_or(const nlohmann::json& j, const char* key, bool fallback) {
  const nlohmann::json& v = field(j, key);
  return v.is_boolean() ? v.get<bool>() : fallback;
}

/// j[key] when j is an object and the field a number, else NaN.
inline double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                                                : std::nan("");
}

/// j[key] when a string, else `fallback`.
inline std::string string_or(const nlohmann::json& j, const char* key,
                             const std::string& fallback = "") {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                : fallback;
}

/// A pose from 16 numbers (row-major) at j[key]; nothing when absent or not a rigid pose.
std::optional<core::Pose> pose_or_none(const nlohmann::json& j, const char* key);

/// A list of numbers at j[key]; empty when absent or not numbers.
std::vector<double> numbers_or_empty(const nlohmann::json& j, const char* key);

}  // namespace gv2r::exp
