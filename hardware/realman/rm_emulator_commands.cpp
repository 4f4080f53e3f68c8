// The commands the RM controller emulator executes (its server side is rm_emulator.cpp): the
// arm and gripper are moved and queried here, one command at a time (under dispatch_mutex_).

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "hardware/realman/rm_controller_replies.hpp"
#include "hardware/realman/rm_emulator.hpp"

namespace gv2r::hw::realman {
namespace {

constexpr int kDeviceJoints = 0;
constexpr int kDeviceGripper = 1;
constexpr double kControllerStepLimitRad = std::numbers::pi / 18.0;
constexpr double kDefaultJointRangeRad = 2.0 * std::numbers::pi;
constexpr double kAbsurdJointRad = 100.0;  // beyond any joint: a malformed number
constexpr double kRpmToRadS = 2.0 * std::numbers::pi / 60.0;

}  // namespace

core::Pose RmEmulator::tcp_pose(const Eigen::VectorXd& joint_rad) const {
  return options_.fk_base_tcp ? options_.fk_base_tcp(joint_rad) : core::Pose::Identity();
}

Eigen::VectorXd RmEmulator::target_joints(const Json& message, const std::string& what) const {
  Eigen::VectorXd q = decode_joint_array(message, what);
  if (q.size() != arm_.dof())
    throw ProtocolError("field 'joint' has " + std::to_string(q.size()) + " values, the arm " +
                        std::to_string(arm_.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]) || std::abs(q[i]) > kAbsurdJointRad)
      throw ProtocolError("field 'joint' value " + std::to_string(i + 1) +
                          " is no joint angle (beyond +-" + std::to_string(kAbsurdJointRad) +
                          " rad)");
  return q;
}

std::string RmEmulator::limit_problem(const Eigen::VectorXd& target_rad) const {
  const JointLimits& limits = options_.joint_limits;
  const bool configured = limits.dof() == target_rad.size();
  for (Eigen::Index i = 0; i < target_rad.size(); ++i) {
    const double lo = configured ? limits.lower_rad[i] : -kDefaultJointRangeRad;
    const double hi = configured ? limits.upper_rad[i] : kDefaultJointRangeRad;
    const double q = target_rad[i];
    if (std::isfinite(q) && q >= lo - 1e-9 && q <= hi + 1e-9) continue;
    char text[160];
    std::snprintf(text, sizeof(text),
                  "joint %d target %.6g deg outside its limits [%.3f, %.3f] deg",
                  static_cast<int>(i) + 1, q * 180.0 / std::numbers::pi,
                  lo * 180.0 / std::numbers::pi, hi * 180.0 / std::numbers::pi);
    return text;
  }
  return "";
}

double RmEmulator::movej_speed_fraction(int v_percent) const {
  double fraction = std::max(v_percent, 1) / 100.0;
  const JointLimits& limits = options_.joint_limits;
  if (joint_max_speed_rad_s_.size() == arm_.dof() && limits.dof() == arm_.dof()) {
    // set_joint_max_speed lowers the speed of a movej in proportion (joint-space interpolation).
    double scale = 1.0;
    for (int i = 0; i < arm_.dof(); ++i)
      scale = std::min(scale, joint_max_speed_rad_s_[i] / limits.velocity_rad_s[i]);
    fraction *= scale;
  }
  return std::clamp(fraction, 1e-3, 1.0);
}

bool RmEmulator::dispatch_query(Client& client, const Json& message, const std::string& name) {
  const Eigen::VectorXd q = arm_.joint_state().position_rad;
  if (name == "get_current_arm_state") {
    const WirePose pose = options_.fk_base_tcp ? wire_pose_from(tcp_pose(q)) : WirePose{};
    emit(client, current_arm_state_message(q, pose, latched_arm_err_, 0));
  } else if (name == "get_joint_degree") {
    emit(client, joint_degree_message(q));
  } else if (name == "get_arm_software_info") {
    emit(client, arm_software_info_message(options_.product_version));
  } else if (name == "get_arm_current_trajectory") {
    emit(client, arm_current_trajectory_message("none", q));  // a movej never overlaps a query
  } else if (name == "get_realtime_push") {
    emit(client, realtime_push_config_message(push_->config()));
  } else if (name == "set_realtime_push") {
    push_->configure(decode_realtime_push_command(message, push_->config()));
    emit(client, command_ack_message("set_realtime_push", "state", true));
  } else if (name == "get_gripper_state") {
    GripperState state;
    state.enabled = true;
    state.status = 1;
    state.mode = gripper_mode();
    state.actpos = actpos();
    state.current_force_g =
        state.mode == 6 ? static_cast<int>(std::lround(last_force_n_ / 9.80665 * 1000.0)) : 0;
    state.temperature_c = 30;
    emit(client, gripper_state_message(state));
  } else {
    return false;
  }
  return true;
}

void RmEmulator::dispatch(Client& client, const Json& message, const std::string& name) {
  if (dispatch_query(client, message, name)) return;
  if (name == "movej") {
    movej(client, message);
  } else if (name == "movej_p") {
    movej_p(client, message);
  } else if (name == "movej_canfd") {
    movej_canfd(client, message);
  } else if (name.starts_with("set_gripper_") && is_motion_command(name)) {
    gripper_motion(client, message, name);
  } else if (name == "set_joint_max_speed") {
    set_joint_max_speed(client, message);
  } else if (name == "set_arm_stop") {
    arm_.stop();
    emit(client, command_ack_message("set_arm_stop", "arm_stop", true));
  } else if (name == "clear_system_err") {
    latched_arm_err_ = 0;
    emit(client, command_ack_message("clear_system_err", "clear_state", true));
  } else {
    throw ProtocolError("unknown command '" + name + "'");
  }
}

void RmEmulator::movej(Client& client, const Json& message) {
  const Eigen::VectorXd target = target_joints(message, "movej");
  const int v = decode_int(message, "v", "movej");
  const int r = decode_int(message, "r", "movej");
  const int connect = decode_int(message, "trajectory_connect", "movej");
  if (v < 0 || v > 100) throw ProtocolError("field 'v' must be in 0..100");
  if (r < 0 || r > 100) throw ProtocolError("field 'r' must be in 0..100");
  if (connect != 0 && connect != 1)
    throw ProtocolError("field 'trajectory_connect' must be 0 or 1");
  if (const std::string problem = limit_problem(target); !problem.empty())
    throw ProtocolError("movej refused: " + problem);
  emit(client, command_ack_message("movej", "receive_state", latched_arm_err_ == 0));
  flush_point(client);
  if (latched_arm_err_ != 0) return;
  bool ok = true;
  try {
    arm_.move_to_joints(target, movej_speed_fraction(v));
  } catch (const std::exception&) {
    ok = false;
  }
  emit(client, trajectory_state_message(ok, kDeviceJoints, connect));
}

void RmEmulator::movej_p(Client& client, const Json& message) {
  const WirePose pose = decode_wire_pose(message, "movej_p");
  const int v = decode_int(message, "v", "movej_p");
  decode_int(message, "r", "movej_p");
  const int connect = message.contains("trajectory_connect")
                          ? decode_int(message, "trajectory_connect", "movej_p")
                          : 0;
  if (v < 1 || v > 100) throw ProtocolError("field 'v' must be in 1..100");
  if (!options_.ik_base_tcp) throw ProtocolError("movej_p: no inverse kinematics configured");
  const Eigen::VectorXd current = arm_.joint_state().position_rad;
  const WirePose current_pose = wire_pose_from(tcp_pose(current));
  const auto solution = options_.ik_base_tcp(pose_from(pose), current);
  int arm_err = latched_arm_err_;
  if (arm_err == 0 &&
      (!solution || solution->size() != arm_.dof() || !limit_problem(*solution).empty())) {
    violation("movej_p: pose unreachable");
    arm_err = kUnreachableError;
  }
  emit(client, pose_state_message(current_pose, current, arm_err));
  flush_point(client);
  if (arm_err != 0) return;
  bool ok = true;
  try {
    arm_.move_to_joints(*solution, movej_speed_fraction(v));
  } catch (const std::exception&) {
    ok = false;
  }
  emit(client, trajectory_state_message(ok, kDeviceJoints, connect));
}

void RmEmulator::movej_canfd(Client& client, const Json& message) {
  const Eigen::VectorXd target = target_joints(message, "movej_canfd");
  decode_bool(message, "follow", "movej_canfd");
  const Eigen::VectorXd current = arm_.joint_state().position_rad;
  if (latched_arm_err_ == 0) {
    if (const std::string problem = limit_problem(target); !problem.empty()) {
      violation("movej_canfd: " + problem + " refused");
      latched_arm_err_ = kJointLimitError;
    } else if ((target - current).cwiseAbs().maxCoeff() > kControllerStepLimitRad + 1e-6) {
      violation("movej_canfd: step above 10 degrees refused");
      latched_arm_err_ = kStepLimitError;
    } else {
      arm_.stream_joint_target(target);
    }
  }
  if (options_.reply_to_canfd)
    emit(client, joint_state_message(arm_.joint_state().position_rad, latched_arm_err_));
}

void RmEmulator::gripper_motion(Client& client, const Json& message, const std::string& name) {
  const bool block = decode_bool(message, "block", name);
  int position = 0;
  if (name == "set_gripper_position") {
    position = decode_int(message, "position", name);
    if (position < 1 || position > 1000) throw ProtocolError("field 'position' must be in 1..1000");
  } else {
    const int speed = decode_int(message, "speed", name);
    if (speed < 1 || speed > 1000) throw ProtocolError("field 'speed' must be in 1..1000");
  }
  int force = 500;
  if (name == "set_gripper_pick" || name == "set_gripper_pick_on") {
    force = decode_int(message, "force", name);
    if (force < 50 || force > 1000) throw ProtocolError("field 'force' must be in 50..1000");
  }
  emit(client, command_ack_message("set_gripper", "state", true));
  flush_point(client);
  const double force_n = force / 1000.0 * options_.gripper_force_full_scale_n;
  if (name == "set_gripper_release" || (name == "set_gripper_position" && position >= 900)) {
    gripper_.open();
  } else {
    gripper_.close(force_n);
    last_force_n_ = force_n;
  }
  if (block) emit(client, trajectory_state_message(true, kDeviceGripper, 0));
}

void RmEmulator::set_joint_max_speed(Client& client, const Json& message) {
  const std::string what = "set_joint_max_speed";
  if (!message.contains("joint_max_speed") || !message["joint_max_speed"].is_array() ||
      message["joint_max_speed"].size() != 2)
    throw ProtocolError(what + ": field 'joint_max_speed' must be [joint, speed 0.001 RPM]");
  const Json& field = message["joint_max_speed"];
  for (const auto& v : field)
    if (!v.is_number_integer())
      throw ProtocolError(what + ": field 'joint_max_speed' must hold two integers");
  const long long joint = field[0].get<long long>();
  const long long speed_mrpm = field[1].get<long long>();
  if (joint < 1 || joint > arm_.dof())
    throw ProtocolError(what + ": joint must be in 1.." + std::to_string(arm_.dof()));
  if (speed_mrpm < 1 || speed_mrpm > 1000000)
    throw ProtocolError(what + ": speed must be in 1..1000000 (0.001 RPM)");
  if (joint_max_speed_rad_s_.size() != arm_.dof())
    joint_max_speed_rad_s_ = options_.joint_limits.dof() == arm_.dof()
                                 ? Eigen::VectorXd(options_.joint_limits.velocity_rad_s)
                                 : Eigen::VectorXd::Constant(arm_.dof(), std::numbers::pi);
  joint_max_speed_rad_s_[joint - 1] = speed_mrpm / 1000.0 * kRpmToRadS;
  emit(client, command_ack_message(what, "joint_max_speed", true));
}

int RmEmulator::actpos() {
  const double width = gripper_.width_m();
  return std::clamp(static_cast<int>(std::lround(1000.0 * width / options_.gripper_stroke_m)), 0,
                    1000);
}

int RmEmulator::gripper_mode() {
  if (gripper_.holding_object()) return 6;
  const int position = actpos();
  if (position >= 990) return 1;
  if (position <= 10) return 2;
  return 3;
}

}  // namespace gv2r::hw::realman
