#pragma once
// RealMan JSON/TCP protocol messages (RealMan's JSON protocol documentation): the commands the
// client sends and the replies it reads, plus the replies the emulator writes. Every message
// is a JSON object; every command on the wire ends with "\r\n" (frame()). Commands are built
// with nlohmann::ordered_json so the field order is the one the reference shows.
//
// Units on the wire: joints are integers in 0.001 degree, positions integers in 0.001 mm,
// Euler angles integers in 0.001 rad. Inside the project: radians and metres.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/geometry/pose.hpp"

namespace gv2r::hw::realman {

/// A message that is valid JSON but not what the protocol says (missing or mistyped field).
class ProtocolError : public std::runtime_error {
 public:
  explicit ProtocolError(const std::string& message) : std::runtime_error(message) {}
};

// ---- Units -------------------------------------------------------------------------------

/// Radians -> integer 0.001 degree (rounded to nearest). Throws ProtocolError when not finite.
std::int64_t joint_rad_to_wire(double joint_rad);
double joint_wire_to_rad(double joint_mdeg);
/// Metres -> integer 0.001 mm (x = 0.1 m -> 100000).
std::int64_t position_m_to_wire(double position_m);
double position_wire_to_m(double position_um);
/// Radians -> integer 0.001 rad.
std::int64_t euler_rad_to_wire(double angle_rad);
double euler_wire_to_rad(double angle_mrad);

/// A Cartesian pose as the controller reports it: position (metres) and Euler angles rx, ry,
/// rz (radians). The reference page does not state the Euler convention; we take RealMan's
/// roll-pitch-yaw about the fixed base axes, R = Rz(rz) * Ry(ry) * Rx(rx). The client only
/// logs this pose (the workspace check uses the project's own forward kinematics).
struct WirePose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();
};
/// T_base_tcp <-> WirePose with R = Rz(rz) * Ry(ry) * Rx(rx).
WirePose wire_pose_from(const core::Pose& T_base_tcp);
core::Pose pose_from(const WirePose& pose);

// ---- Commands (client -> controller) -----------------------------------------------------

using OrderedJson = nlohmann::ordered_json;

/// The bytes of one command on the wire: compact JSON followed by "\r\n".
std::string frame(const OrderedJson& command);

/// {"command":"movej","joint":[...],"v":v,"r":r,"trajectory_connect":c}; v and r in 0..100.
OrderedJson movej_command(const Eigen::VectorXd& joint_rad, int v_percent, int r_percent,
                          int trajectory_connect);
/// {"command":"movej_canfd","joint":[...],"follow":follow}.
OrderedJson movej_canfd_command(const Eigen::VectorXd& joint_rad, bool follow);
/// {"command":"get_current_arm_state"}.
OrderedJson get_current_arm_state_command();
/// {"command":"set_arm_stop"}.
OrderedJson set_arm_stop_command();
/// {"command":"set_gripper_position","position":1..1000,"block":block}.
OrderedJson set_gripper_position_command(int position, bool block);
/// {"command":"set_gripper_pick"|"set_gripper_pick_on","speed":1..1000,"force":50..1000,
/// "block":block}; `continuous` selects set_gripper_pick_on (keeps the force while held).
OrderedJson set_gripper_pick_command(int speed, int force, bool block, bool continuous);
/// {"command":"set_gripper_release","speed":1..1000,"block":block}.
OrderedJson set_gripper_release_command(int speed, bool block);
/// {"command":"get_gripper_state"}.
OrderedJson get_gripper_state_command();

/// Whether a command name makes the arm or the gripper move (movej, movel, moves, movec,
/// movej_p, movej_canfd, movep_canfd, set_gripper_position/pick/pick_on/release).
bool is_motion_command(std::string_view command_name);

// ---- Replies (controller -> client) ------------------------------------------------------

using Json = nlohmann::json;

/// "command" field of a message, or "" when absent / not a string.
std::string command_of(const Json& message);
/// "state" field of a message when it is a string (e.g. "current_arm_state"), else "".
std::string state_name_of(const Json& message);

/// Immediate reply to a command: {"command":"movej","receive_state":true},
/// {"command":"set_gripper","state":true}, {"command":"set_arm_stop","arm_stop":true}; older
/// controllers answer a motion command with a bare {"receive_state":true} (no "command").
struct CommandAck {
  std::string command;
  bool accepted = true;  ///< false when any boolean field of the reply is false
};
/// Whether `message` is the immediate reply to `sent_command`: its "command" equals the sent
/// name, or is "set_gripper" for the set_gripper_* commands (as the reference shows), or it is
/// a bare ack (is_bare_ack).
bool is_ack_for(const Json& message, std::string_view sent_command);
/// {"receive_state":bool} without "command" or "state" (older controllers' motion ack).
bool is_bare_ack(const Json& message);
CommandAck decode_command_ack(const Json& message);

/// The completion report of a motion. Gen 3 and later:
/// {"state":"current_trajectory_state","trajectory_state":true,"device":0,"trajectory_connect":1};
/// older controllers omit "device" and "trajectory_connect", or send a bare
/// {"trajectory_state":true} (both accepted; a missing device is the joints).
struct TrajectoryState {
  bool succeeded = false;
  int device = 0;  ///< 0 joints, 1 gripper, 2 hand, 3 lift, 4 expansion joint
  int trajectory_connect = 0;
};
bool is_trajectory_state(const Json& message);
/// A trajectory-state message of `device` (a missing "device" field means 0, joints).
bool is_trajectory_state_for(const Json& message, int device);
TrajectoryState decode_trajectory_state(const Json& message);

/// {"state":"current_arm_state","arm_state":{"joint":[...],"pose":[x,y,z,rx,ry,rz],
///  "arm_err":0,"sys_err":0}}
struct ArmState {
  Eigen::VectorXd joint_rad;
  WirePose pose;
  int arm_err = 0;
  int sys_err = 0;
};
bool is_current_arm_state(const Json& message);
ArmState decode_current_arm_state(const Json& message);

/// Reply to movej_canfd on Gen 2 controllers: {"state":"joint_state","joint":[...],"arm_err":0}.
struct JointStateReply {
  Eigen::VectorXd joint_rad;
  int arm_err = 0;
};
bool is_joint_state(const Json& message);
JointStateReply decode_joint_state(const Json& message);

/// Reply to get_gripper_state. The reference lists the fields (enable, status, error, mode,
/// current_force, temperature, actpos) but not the envelope: the decoder accepts them at the
/// top level or inside a "gripper_state" object, and the reply is recognised by
/// "state":"gripper_state" or "command":"get_gripper_state".
struct GripperState {
  bool enabled = true;
  int status = 0;
  int error = 0;
  int mode =
      0;  ///< 1 open idle, 2 closed idle, 3 stopped, 4 closing, 5 opening, 6 stopped on force
  int current_force_g = 0;
  int temperature_c = 0;
  int actpos = 0;  ///< opening 0..1000
};
bool is_gripper_state(const Json& message);
GripperState decode_gripper_state(const Json& message);

/// The controller error a message reports, wherever the reference puts it: top-level
/// "arm_err" (joint_state, pose_state) or "arm_state"."arm_err" / "sys_err"
/// (current_arm_state). Returns a description such as "arm_err=4097" when nonzero.
std::optional<std::string> reported_error(const Json& message);

// ---- Replies the emulator writes (same shapes as above) ---------------------------------

OrderedJson command_ack_message(const std::string& command, const std::string& field, bool value);
/// The emulator's refusal of a command it cannot serve:
/// {"command":command,"receive_state":false,"error":reason}.
OrderedJson command_error_message(const std::string& command, const std::string& reason);
OrderedJson trajectory_state_message(bool succeeded, int device, int trajectory_connect);
OrderedJson current_arm_state_message(const Eigen::VectorXd& joint_rad, const WirePose& pose,
                                      int arm_err, int sys_err);
OrderedJson joint_state_message(const Eigen::VectorXd& joint_rad, int arm_err);
OrderedJson gripper_state_message(const GripperState& state);

/// Reads the "joint" array of a command or reply (0.001 deg numbers) into radians. Throws
/// ProtocolError naming `what` when absent or not an array of numbers.
Eigen::VectorXd decode_joint_array(const Json& object, const std::string& what);
/// Reads an integer field; throws ProtocolError naming `what` and the key.
int decode_int(const Json& object, const std::string& key, const std::string& what);
/// Reads a boolean field (the reference writes block as true/false; 0/1 is accepted).
bool decode_bool(const Json& object, const std::string& key, const std::string& what);

}  // namespace gv2r::hw::realman
