#include "core/kinematics/tool_frame.hpp"

#include <Eigen/Geometry>
#include <vector>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

Eigen::Vector3d vector3(const Config& config, const std::string& key) {
  const auto values = config.get<std::vector<double>>(key);
  require_input(values.size() == 3,
                "config: " + key + " must have 3 values, got " + std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

}  // namespace

ToolFrame ToolFrame::from_config(const Config& config) {
  ToolFrame tool;
  tool.flange_link = config.get<std::string>("robot.flange_link");
  const Eigen::Vector3d rpy = vector3(config, "robot.tcp_rpy_rad");
  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
  tool.T_flange_tcp.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  tool.T_flange_tcp.translation() = vector3(config, "robot.tcp_offset_m");
  return tool;
}

const ToolFrame& ToolFrame::defaults() {
  static const ToolFrame tool = from_config(Config());
  return tool;
}

}  // namespace gv2r::core
