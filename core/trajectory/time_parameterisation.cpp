#include "core/trajectory/time_parameterisation.hpp"

#include <algorithm>

#include "core/common/error.hpp"

namespace gv2r::core {

std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::VectorXd& velocity_limits_rad_s,
                                      double frame_period_s, double velocity_scale) {
  require_input(frame_period_s > 0.0, "time parameterisation: frame period must be > 0");
  require_input(velocity_scale > 0.0 && velocity_scale <= 1.0,
                "time parameterisation: velocity scale must be in (0, 1]");
  require_input((velocity_limits_rad_s.array() > 0.0).all(),
                "time parameterisation: every joint velocity limit must be > 0");
  std::vector<double> times;
  times.reserve(waypoints.size());
  if (waypoints.empty()) return times;
  times.push_back(0.0);
  const Eigen::ArrayXd allowed = velocity_scale * velocity_limits_rad_s.array();
  for (size_t k = 1; k < waypoints.size(); ++k) {
    require_input(waypoints[k].size() == velocity_limits_rad_s.size() &&
                      waypoints[k - 1].size() == velocity_limits_rad_s.size(),
                  "time parameterisation: waypoint size differs from the number of joints");
    const double needed = ((waypoints[k] - waypoints[k - 1]).array().abs() / allowed).maxCoeff();
    times.push_back(times.back() + std::max(frame_period_s, needed));
  }
  return times;
}

}  // namespace gv2r::core
