#pragma once
// Replies of a Gen 3 RealMan controller to the commands of RealMan's SDK (RM_API2) beyond the
// arm's motion and state (rm_protocol.hpp): the connection handshake (get_arm_software_info,
// get_arm_current_trajectory, get_realtime_push), the push configuration, get_joint_degree,
// movej_p's pose_state, set_joint_max_speed, and the UDP real-time state datagram. Written by
// the RM controller emulator; the shapes are those of RealMan's JSON protocol documentation
// for Gen 3 controllers (see docs/real-robot.md for where generations differ).

#include <Eigen/Core>
#include <string>

#include "core/geometry/pose.hpp"
#include "hardware/realman/realtime_push.hpp"
#include "hardware/realman/rm_protocol.hpp"

namespace gv2r::hw::realman {

/// {"command":"arm_software_info","Product_version":...,"algorithm_info":{"version"},
///  "ctrl_info":{"build_time","version"},"dynamic_info":{"model_version"},"plan_info":{...}}
OrderedJson arm_software_info_message(const std::string& product_version);
/// {"state":"arm_current_trajectory","type":type,"data":[joints, 0.001 deg]}; type "none" when
/// idle.
OrderedJson arm_current_trajectory_message(const std::string& type,
                                           const Eigen::VectorXd& joint_rad);
/// {"command":"get_realtime_push","cycle":..,"enable":..,"port":..,"ip":..,
///  "force_coordinate":..,"custom":{...}}
OrderedJson realtime_push_config_message(const RealtimePushConfig& config);
/// The configuration a set_realtime_push command asks for: its fields replace those of
/// `current` (absent fields are kept). Throws ProtocolError for a field of the wrong type or
/// out of range (cycle 1..100, port 1..65535, ip "127.0.0.1" only: the emulator is
/// loopback-only).
RealtimePushConfig decode_realtime_push_command(const Json& command,
                                                const RealtimePushConfig& current);
/// {"state":"realtime_arm_joint_state","arm_current_status":..,"arm_err":..,"sys_err":..,
///  "joint_status":{"joint_position":[0.001 deg],"joint_en_flag":[1..],"joint_err_code":[0..]},
///  "waypoint":{"position":[1e-6 m],"euler":[0.001 rad],"quat":[w,x,y,z 1e-6]}}
OrderedJson realtime_arm_joint_state_message(const Eigen::VectorXd& joint_rad,
                                             const core::Pose& T_base_tcp, int arm_err,
                                             const std::string& arm_current_status);
/// {"state":"joint_degree","joint":[0.001 deg]}
OrderedJson joint_degree_message(const Eigen::VectorXd& joint_rad);
/// movej_p's first reply: {"state":"pose_state","pose":[x,y,z 0.001 mm, rx,ry,rz 0.001 rad],
/// "joint":[0.001 deg],"arm_err":arm_err}
OrderedJson pose_state_message(const WirePose& pose, const Eigen::VectorXd& joint_rad, int arm_err);
/// The pose field of movej_p / movel: [x,y,z 0.001 mm, rx,ry,rz 0.001 rad]. Throws
/// ProtocolError naming `what`.
WirePose decode_wire_pose(const Json& command, const std::string& what);

}  // namespace gv2r::hw::realman
