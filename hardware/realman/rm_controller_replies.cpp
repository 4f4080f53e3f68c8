#include "hardware/realman/rm_controller_replies.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace gv2r::hw::realman {
namespace {

OrderedJson wire_joints(const Eigen::VectorXd& joint_rad) {
  OrderedJson joints = OrderedJson::array();
  for (Eigen::Index i = 0; i < joint_rad.size(); ++i)
    joints.push_back(joint_rad_to_wire(joint_rad[i]));
  return joints;
}

OrderedJson build_info(const char* version) {
  return OrderedJson{{"build_time", "2024/06/20 20:07:01"}, {"version", version}};
}

int int_field(const Json& command, const char* key, int lo, int hi) {
  const int value = decode_int(command, key, "set_realtime_push");
  if (value < lo || value > hi)
    throw ProtocolError("set_realtime_push: field '" + std::string(key) + "' must be in " +
                        std::to_string(lo) + ".." + std::to_string(hi));
  return value;
}

}  // namespace

OrderedJson arm_software_info_message(const std::string& product_version) {
  OrderedJson message;
  message["command"] = "arm_software_info";
  message["Product_version"] = product_version;
  message["algorithm_info"] = OrderedJson{{"version", "1.3.4"}};
  message["ctrl_info"] = build_info("V1.5.6");
  message["dynamic_info"] = OrderedJson{{"model_version", "2"}};
  message["plan_info"] = build_info("V1.5.6");
  return message;
}

OrderedJson arm_current_trajectory_message(const std::string& type,
                                           const Eigen::VectorXd& joint_rad) {
  return OrderedJson{
      {"state", "arm_current_trajectory"}, {"type", type}, {"data", wire_joints(joint_rad)}};
}

OrderedJson realtime_push_config_message(const RealtimePushConfig& config) {
  OrderedJson message;
  message["command"] = "get_realtime_push";
  message["cycle"] = config.cycle;
  message["enable"] = config.enable;
  message["port"] = config.port;
  message["ip"] = config.ip;
  message["force_coordinate"] = config.force_coordinate;
  message["custom"] = config.custom;
  return message;
}

RealtimePushConfig decode_realtime_push_command(const Json& command,
                                                const RealtimePushConfig& current) {
  RealtimePushConfig config = current;
  if (command.contains("cycle")) config.cycle = int_field(command, "cycle", 1, 100);
  if (command.contains("port")) config.port = int_field(command, "port", 1, 65535);
  if (command.contains("force_coordinate"))
    config.force_coordinate = int_field(command, "force_coordinate", -1, 2);
  if (command.contains("enable"))
    config.enable = decode_bool(command, "enable", "set_realtime_push");
  if (command.contains("ip")) {
    if (!command["ip"].is_string())
      throw ProtocolError("set_realtime_push: field 'ip' must be a string");
    const std::string ip = command["ip"].get<std::string>();
    if (ip != "127.0.0.1" && ip != "localhost")
      throw ProtocolError("set_realtime_push: ip '" + ip +
                          "' refused, the emulator pushes to 127.0.0.1 only");
    config.ip = "127.0.0.1";
  }
  if (command.contains("custom")) {
    if (!command["custom"].is_object())
      throw ProtocolError("set_realtime_push: field 'custom' must be an object");
    for (const auto& [key, value] : command["custom"].items()) {
      if (!value.is_boolean() && !value.is_number_integer())
        throw ProtocolError("set_realtime_push: custom." + key + " must be a boolean");
      config.custom[key] = value.is_boolean() ? value.get<bool>() : value.get<long long>() != 0;
    }
  }
  return config;
}

OrderedJson realtime_arm_joint_state_message(const Eigen::VectorXd& joint_rad,
                                             const core::Pose& T_base_tcp, int arm_err,
                                             const std::string& arm_current_status) {
  const int dof = static_cast<int>(joint_rad.size());
  OrderedJson ones = OrderedJson::array(), zeros = OrderedJson::array();
  for (int i = 0; i < dof; ++i) {
    ones.push_back(1);
    zeros.push_back(0);
  }
  const WirePose pose = wire_pose_from(T_base_tcp);
  const Eigen::Quaterniond q(T_base_tcp.rotation());
  OrderedJson position = OrderedJson::array(), euler = OrderedJson::array();
  for (int i = 0; i < 3; ++i) {
    position.push_back(position_m_to_wire(pose.position_m[i]));  // 1e-6 m
    euler.push_back(euler_rad_to_wire(pose.euler_rad[i]));
  }
  OrderedJson quat = OrderedJson::array();
  for (const double c : {q.w(), q.x(), q.y(), q.z()}) quat.push_back(std::llround(c * 1e6));
  OrderedJson message;
  message["state"] = "realtime_arm_joint_state";
  message["arm_current_status"] = arm_current_status;
  message["arm_err"] = arm_err;
  message["sys_err"] = 0;
  message["joint_status"] = OrderedJson{{"joint_position", wire_joints(joint_rad)},
                                        {"joint_en_flag", ones},
                                        {"joint_err_code", zeros}};
  message["waypoint"] = OrderedJson{{"position", position}, {"euler", euler}, {"quat", quat}};
  return message;
}

OrderedJson joint_degree_message(const Eigen::VectorXd& joint_rad) {
  return OrderedJson{{"state", "joint_degree"}, {"joint", wire_joints(joint_rad)}};
}

OrderedJson pose_state_message(const WirePose& pose, const Eigen::VectorXd& joint_rad,
                               int arm_err) {
  OrderedJson wire = OrderedJson::array();
  for (int i = 0; i < 3; ++i) wire.push_back(position_m_to_wire(pose.position_m[i]));
  for (int i = 0; i < 3; ++i) wire.push_back(euler_rad_to_wire(pose.euler_rad[i]));
  return OrderedJson{{"state", "pose_state"},
                     {"pose", wire},
                     {"joint", wire_joints(joint_rad)},
                     {"arm_err", arm_err}};
}

WirePose decode_wire_pose(const Json& command, const std::string& what) {
  if (!command.contains("pose") || !command["pose"].is_array() || command["pose"].size() != 6)
    throw ProtocolError(what + ": field 'pose' must be an array of 6 numbers");
  WirePose pose;
  for (int i = 0; i < 6; ++i) {
    const Json& v = command["pose"][static_cast<std::size_t>(i)];
    if (!v.is_number()) throw ProtocolError(what + ": field 'pose' must be an array of 6 numbers");
    const double value = v.get<double>();
    if (!std::isfinite(value) || std::abs(value) > 1e9)
      throw ProtocolError(what + ": field 'pose' value out of range");
    if (i < 3)
      pose.position_m[i] = position_wire_to_m(value);
    else
      pose.euler_rad[i - 3] = euler_wire_to_rad(value);
  }
  return pose;
}

}  // namespace gv2r::hw::realman
