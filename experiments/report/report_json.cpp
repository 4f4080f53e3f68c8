#include "experiments/report/report_json.hpp"

namespace gv2r::exp {

std::vector<double> numbers_or_empty(const nlohmann::json& j, const char* key) {
  std::vector<double> out;
  if (!j.is_object() || !j.contains(key) || !j[key].is_array()) return out;
  for (const auto& v : j[key]) {
    if (!v.is_number()) return {};
    out.push_back(v.get<double>());
  }
  return out;
}

std::optional<core::Pose> pose_or_none(const nlohmann::json& j, const char* key) {
  const std::vector<double> values = numbers_or_empty(j, key);
  if (values.size() != 16) return std::nullopt;
  try {
    return core::pose_from_row_major(values, key);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace gv2r::exp
