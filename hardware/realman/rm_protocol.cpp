#include "hardware/realman/rm_protocol.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace gv2r::hw::realman {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::int64_t to_integer(double value, const char* what) {
  if (!std::isfinite(value) || std::abs(value) > 1e15)
    throw ProtocolError(std::string(what) + ": value not finite or out of range");
  return std::llround(value);
}

OrderedJson joint_array(const Eigen::VectorXd& joint_rad) {
  OrderedJson joints = OrderedJson::array();
  for (Eigen::Index i = 0; i < joint_rad.size(); ++i)
    joints.push_back(joint_rad_to_wire(joint_rad[i]));
  return joints;
}

double decode_number(const Json& object, const std::string& key, const std::string& what) {
  if (!object.is_object() || !object.contains(key))
    throw ProtocolError(what + ": missing field '" + key + "'");
  if (!object[key].is_number()) throw ProtocolError(what + ": field '" + key + "' not a number");
  return object[key].get<double>();
}

const Json& gripper_fields(const Json& message) {
  if (message.contains("gripper_state") && message["gripper_state"].is_object())
    return message["gripper_state"];
  return message;
}

int optional_int(const Json& object, const std::string& key, int fallback,
                 const std::string& what) {
  if (!object.contains(key)) return fallback;
  return decode_int(object, key, what);
}

}  // namespace

std::int64_t joint_rad_to_wire(double joint_rad) {
  return to_integer(joint_rad * kRadToDeg * 1000.0, "joint");
}
double joint_wire_to_rad(double joint_mdeg) { return joint_mdeg / 1000.0 / kRadToDeg; }
std::int64_t position_m_to_wire(double position_m) {
  return to_integer(position_m * 1e6, "position");
}
double position_wire_to_m(double position_um) { return position_um * 1e-6; }
std::int64_t euler_rad_to_wire(double angle_rad) {
  return to_integer(angle_rad * 1000.0, "euler angle");
}
double euler_wire_to_rad(double angle_mrad) { return angle_mrad / 1000.0; }

WirePose wire_pose_from(const core::Pose& T_base_tcp) {
  WirePose pose;
  pose.position_m = T_base_tcp.translation();
  const Eigen::Vector3d zyx = T_base_tcp.rotation().eulerAngles(2, 1, 0);
  pose.euler_rad = Eigen::Vector3d(zyx[2], zyx[1], zyx[0]);
  return pose;
}

core::Pose pose_from(const WirePose& pose) {
  core::Pose T = core::Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(pose.euler_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pose.euler_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(pose.euler_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = pose.position_m;
  return T;
}

std::string frame(const OrderedJson& command) { return command.dump() + "\r\n"; }

OrderedJson movej_command(const Eigen::VectorXd& joint_rad, int v_percent, int r_percent,
                          int trajectory_connect) {
  OrderedJson command;
  command["command"] = "movej";
  command["joint"] = joint_array(joint_rad);
  command["v"] = v_percent;
  command["r"] = r_percent;
  command["trajectory_connect"] = trajectory_connect;
  return command;
}

OrderedJson movej_canfd_command(const Eigen::VectorXd& joint_rad, bool follow) {
  OrderedJson command;
  command["command"] = "movej_canfd";
  command["joint"] = joint_array(joint_rad);
  command["follow"] = follow;
  return command;
}

OrderedJson get_current_arm_state_command() {
  return OrderedJson{{"command", "get_current_arm_state"}};
}
OrderedJson set_arm_stop_command() { return OrderedJson{{"command", "set_arm_stop"}}; }
OrderedJson get_gripper_state_command() { return OrderedJson{{"command", "get_gripper_state"}}; }

OrderedJson set_gripper_position_command(int position, bool block) {
  OrderedJson command;
  command["command"] = "set_gripper_position";
  command["position"] = position;
  command["block"] = block;
  return command;
}

OrderedJson set_gripper_pick_command(int speed, int force, bool block, bool continuous) {
  OrderedJson command;
  command["command"] = continuous ? "set_gripper_pick_on" : "set_gripper_pick";
  command["speed"] = speed;
  command["force"] = force;
  command["block"] = block;
  return command;
}

OrderedJson set_gripper_release_command(int speed, bool block) {
  OrderedJson command;
  command["command"] = "set_gripper_release";
  command["speed"] = speed;
  command["block"] = block;
  return command;
}

bool is_motion_command(std::string_view name) {
  static constexpr std::array<std::string_view, 11> kMotion = {"movej",
                                                               "movel",
                                                               "moves",
                                                               "movec",
                                                               "movej_p",
                                                               "movej_canfd",
                                                               "movep_canfd",
                                                               "set_gripper_position",
                                                               "set_gripper_pick",
                                                               "set_gripper_pick_on",
                                                               "set_gripper_release"};
  for (const auto& motion : kMotion)
    if (name == motion) return true;
  return false;
}

std::string command_of(const Json& message) {
  if (message.is_object() && message.contains("command") && message["command"].is_string())
    return message["command"].get<std::string>();
  return "";
}

std::string state_name_of(const Json& message) {
  if (message.is_object() && message.contains("state") && message["state"].is_string())
    return message["state"].get<std::string>();
  return "";
}

bool is_bare_ack(const Json& message) {
  return message.is_object() && !message.contains("command") && !message.contains("state") &&
         message.contains("receive_state") && message["receive_state"].is_boolean();
}

bool is_ack_for(const Json& message, std::string_view sent_command) {
  const std::string command = command_of(message);
  if (command.empty()) return is_bare_ack(message);
  if (command == sent_command) return true;
  return command == "set_gripper" && sent_command.starts_with("set_gripper_");
}

CommandAck decode_command_ack(const Json& message) {
  CommandAck ack;
  ack.command = command_of(message);
  if (ack.command.empty() && !is_bare_ack(message))
    throw ProtocolError("reply: missing string field 'command'");
  for (const auto& [key, value] : message.items())
    if (value.is_boolean() && !value.get<bool>()) ack.accepted = false;
  return ack;
}

bool is_trajectory_state(const Json& message) {
  if (state_name_of(message) == "current_trajectory_state") return true;
  // The older form: a bare {"trajectory_state":true} without "state" or "command".
  return message.is_object() && !message.contains("state") && !message.contains("command") &&
         message.contains("trajectory_state") && message["trajectory_state"].is_boolean();
}

bool is_trajectory_state_for(const Json& message, int device) {
  if (!is_trajectory_state(message)) return false;
  if (!message.contains("device")) return device == 0;
  const Json& value = message["device"];
  return value.is_number_integer() && value.get<int>() == device;
}

TrajectoryState decode_trajectory_state(const Json& message) {
  const std::string what = "current_trajectory_state";
  TrajectoryState state;
  state.succeeded = decode_bool(message, "trajectory_state", what);
  state.device = optional_int(message, "device", 0, what);
  state.trajectory_connect = optional_int(message, "trajectory_connect", 0, what);
  return state;
}

bool is_current_arm_state(const Json& message) {
  return state_name_of(message) == "current_arm_state";
}

ArmState decode_current_arm_state(const Json& message) {
  const std::string what = "current_arm_state";
  if (!message.contains("arm_state") || !message["arm_state"].is_object())
    throw ProtocolError(what + ": missing object field 'arm_state'");
  const Json& arm = message["arm_state"];
  ArmState state;
  state.joint_rad = decode_joint_array(arm, what + ".arm_state");
  if (arm.contains("pose")) {
    const Json& pose = arm["pose"];
    if (!pose.is_array() || pose.size() != 6)
      throw ProtocolError(what + ".arm_state: field 'pose' must be an array of 6 numbers");
    for (int i = 0; i < 6; ++i) {
      if (!pose[i].is_number())
        throw ProtocolError(what + ".arm_state: field 'pose' must be an array of 6 numbers");
      const double v = pose[i].get<double>();
      if (i < 3)
        state.pose.position_m[i] = position_wire_to_m(v);
      else
        state.pose.euler_rad[i - 3] = euler_wire_to_rad(v);
    }
  }
  state.arm_err = optional_int(arm, "arm_err", 0, what + ".arm_state");
  state.sys_err = optional_int(arm, "sys_err", 0, what + ".arm_state");
  return state;
}

bool is_joint_state(const Json& message) { return state_name_of(message) == "joint_state"; }

JointStateReply decode_joint_state(const Json& message) {
  JointStateReply reply;
  reply.joint_rad = decode_joint_array(message, "joint_state");
  reply.arm_err = optional_int(message, "arm_err", 0, "joint_state");
  return reply;
}

bool is_gripper_state(const Json& message) {
  return state_name_of(message) == "gripper_state" || command_of(message) == "get_gripper_state";
}

GripperState decode_gripper_state(const Json& message) {
  const std::string what = "gripper_state";
  const Json& fields = gripper_fields(message);
  GripperState state;
  if (fields.contains("enable")) {
    const Json& enable = fields["enable"];
    if (!enable.is_boolean() && !enable.is_number())
      throw ProtocolError(what + ": field 'enable' not a boolean");
    state.enabled = enable.is_boolean() ? enable.get<bool>() : enable.get<double>() != 0.0;
  }
  state.status = optional_int(fields, "status", 0, what);
  state.error = optional_int(fields, "error", 0, what);
  state.mode = optional_int(fields, "mode", 0, what);
  state.current_force_g = optional_int(fields, "current_force", 0, what);
  state.temperature_c = optional_int(fields, "temperature", 0, what);
  state.actpos = decode_int(fields, "actpos", what);
  return state;
}

std::optional<std::string> reported_error(const Json& message) {
  if (!message.is_object()) return std::nullopt;
  auto nonzero = [](const Json& object, const char* key) -> std::optional<std::string> {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number())
      return std::nullopt;
    const double code = object[key].get<double>();
    if (code == 0.0) return std::nullopt;
    return std::string(key) + "=" + std::to_string(static_cast<long long>(code));
  };
  if (auto e = nonzero(message, "arm_err")) return e;
  if (auto e = nonzero(message, "sys_err")) return e;
  if (message.contains("arm_state")) {
    if (auto e = nonzero(message["arm_state"], "arm_err")) return e;
    if (auto e = nonzero(message["arm_state"], "sys_err")) return e;
  }
  return std::nullopt;
}

OrderedJson command_ack_message(const std::string& command, const std::string& field, bool value) {
  return OrderedJson{{"command", command}, {field, value}};
}

OrderedJson command_error_message(const std::string& command, const std::string& reason) {
  return OrderedJson{{"command", command}, {"receive_state", false}, {"error", reason}};
}

OrderedJson trajectory_state_message(bool succeeded, int device, int trajectory_connect) {
  return OrderedJson{{"state", "current_trajectory_state"},
                     {"trajectory_state", succeeded},
                     {"device", device},
                     {"trajectory_connect", trajectory_connect}};
}

OrderedJson current_arm_state_message(const Eigen::VectorXd& joint_rad, const WirePose& pose,
                                      int arm_err, int sys_err) {
  OrderedJson pose_array = OrderedJson::array();
  for (int i = 0; i < 3; ++i) pose_array.push_back(position_m_to_wire(pose.position_m[i]));
  for (int i = 0; i < 3; ++i) pose_array.push_back(euler_rad_to_wire(pose.euler_rad[i]));
  return OrderedJson{{"state", "current_arm_state"},
                     {"arm_state",
                      {{"joint", joint_array(joint_rad)},
                       {"pose", pose_array},
                       {"arm_err", arm_err},
                       {"sys_err", sys_err}}}};
}

OrderedJson joint_state_message(const Eigen::VectorXd& joint_rad, int arm_err) {
  return OrderedJson{
      {"state", "joint_state"}, {"joint", joint_array(joint_rad)}, {"arm_err", arm_err}};
}

OrderedJson gripper_state_message(const GripperState& state) {
  return OrderedJson{{"state", "gripper_state"},
                     {"enable", state.enabled},
                     {"status", state.status},
                     {"error", state.error},
                     {"mode", state.mode},
                     {"current_force", state.current_force_g},
                     {"temperature", state.temperature_c},
                     {"actpos", state.actpos}};
}

Eigen::VectorXd decode_joint_array(const Json& object, const std::string& what) {
  if (!object.is_object() || !object.contains("joint"))
    throw ProtocolError(what + ": missing field 'joint'");
  const Json& joints = object["joint"];
  if (!joints.is_array() || joints.empty())
    throw ProtocolError(what + ": field 'joint' must be a non-empty array of numbers");
  Eigen::VectorXd joint_rad(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (!joints[i].is_number())
      throw ProtocolError(what + ": field 'joint' must be a non-empty array of numbers");
    joint_rad[static_cast<Eigen::Index>(i)] = joint_wire_to_rad(joints[i].get<double>());
  }
  return joint_rad;
}

int decode_int(const Json& object, const std::string& key, const std::string& what) {
  const double value = decode_number(object, key, what);
  if (value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max())
    throw ProtocolError(what + ": field '" + key + "' must be an integer");
  return static_cast<int>(value);
}

bool decode_bool(const Json& object, const std::string& key, const std::string& what) {
  if (!object.is_object() || !object.contains(key))
    throw ProtocolError(what + ": missing field '" + key + "'");
  const Json& value = object[key];
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_integer() && (value.get<int>() == 0 || value.get<int>() == 1))
    return value.get<int>() == 1;
  throw ProtocolError(what + ": field '" + key + "' must be a boolean");
}

}  // namespace gv2r::hw::realman
