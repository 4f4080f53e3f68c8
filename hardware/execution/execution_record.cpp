#include "hardware/execution/execution_record.hpp"

#include <cmath>

#include "core/geometry/pose.hpp"

namespace gv2r::hw {
namespace {

double rounded(double value) { return std::round(value * 1e6) / 1e6; }

nlohmann::json rounded_array(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

nlohmann::json control_json(const ControlSample& c) {
  const std::vector<double> q(c.q.data(), c.q.data() + c.q.size());
  const auto pose = core::pose_to_row_major(c.T_base_tcp);
  return {{"t", rounded(c.t_s)},
          {"phase", c.phase},
          {"q", rounded_array(q)},
          {"T_base_tcp", rounded_array(std::vector<double>(pose.begin(), pose.end()))}};
}

nlohmann::json measurement_json(const ExecutionSample& s) {
  return {{"t", rounded(s.t_s)},
          {"measured", s.measured},
          {"depth_error_mm", s.measured ? nlohmann::json(rounded(1000.0 * s.depth_error_m))
                                        : nlohmann::json(nullptr)},
          {"correction_mm", rounded(1000.0 * s.correction_m)},
          {"anchors_used", s.anchors_used}};
}

}  // namespace

nlohmann::json execution_to_json(const ExecutionResult& e,
                                 const std::vector<std::string>& joint_names) {
  nlohmann::json control = nlohmann::json::array();
  for (const ControlSample& c : e.control) control.push_back(control_json(c));
  nlohmann::json measured = nlohmann::json::array();
  for (const ControlSample& c : e.measured) measured.push_back(control_json(c));
  nlohmann::json measurements = nlohmann::json::array();
  for (const ExecutionSample& s : e.samples) measurements.push_back(measurement_json(s));
  return {{"completed", e.completed},
          {"follow_duration_s", e.follow_duration_s},
          {"samples", e.samples.size()},
          {"control_period_s", e.control_period_s},
          {"follow_start_s", rounded(e.follow_start_s)},
          {"joint_names", joint_names},
          {"control", control},
          {"joint_states", measured},
          {"measurements", measurements}};
}

}  // namespace gv2r::hw
