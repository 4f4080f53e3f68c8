#pragma once
// A protocol-faithful RealMan controller emulator: a TCP server on 127.0.0.1 only that
// answers the JSON messages of RealMan's protocol from the state of any
// hw::Arm + hw::Gripper it is given (a kinematic fake in tests, the MuJoCo twin for
// `genvid2robot sim serve-rm`), and moves them as the commands say. It logs every command it
// receives and can inject faults (stop answering, close the connection, malformed JSON,
// arm_err) and stress the client's reader (replies split across writes, several per write,
// unsolicited state messages interleaved).
//
// It answers the commands RealMan's SDK (RM_API2 v1.1.x) sends for connection, state,
// motion, gripper and stop, with the reply shapes of RealMan's JSON protocol documentation for
// Gen 3 controllers (rm_protocol.hpp, rm_controller_replies.hpp; docs/real-robot.md lists
// them and where generations differ). Where the documentation is silent, choices are
// documented here:
//   - get_gripper_state is answered {"state":"gripper_state", enable, status, error, mode,
//     current_force, temperature, actpos} (fields at the top level);
//   - hw::Gripper has no position command: set_gripper_position >= 900 opens, below closes;
//   - the arm_err codes: kStepLimitError for a streamed step above 10 degrees,
//     kJointLimitError for a target outside the joint limits (0x1002, "target angle out of
//     limit" in RealMan's error table), kUnreachableError for a movej_p pose without an
//     inverse-kinematics solution (0x1003), or the injected code; a refused streamed frame
//     latches its arm_err (reported in current_arm_state and the UDP push) until
//     clear_system_err;
//   - an out-of-limit movej target gets {"command":"movej","receive_state":false,...} and no
//     motion; without configured limits the emulator refuses joints beyond +-2 pi;
//   - a command it cannot serve (malformed JSON, no "command", an unknown command, a missing
//     or out-of-range field, a move the arm refuses) is logged as a violation and answered
//     {"command":<name or "">,"receive_state":false,"error":<reason>};
//   - a message longer than max_message_bytes gets that error reply, then the connection is
//     closed.
// Clients are served concurrently, each connection by its own thread (an idle connection
// blocks no one); commands are executed one at a time across connections: a blocking movej
// holds the others (and the UDP push) until the arm's move_to_joints returns.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hardware/arm.hpp"
#include "hardware/gripper.hpp"
#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/loopback_listener.hpp"
#include "hardware/realman/realtime_push.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "hardware/realman/safety_guard.hpp"
#include "hardware/realman/urdf_joint_limits.hpp"

namespace gv2r::hw::realman {

/// T_base_tcp -> joints, seeded with the current joints; nullopt when there is no solution.
using InverseKinematics =
    std::function<std::optional<Eigen::VectorXd>(const core::Pose&, const Eigen::VectorXd&)>;

enum class EmulatorFault {
  none,
  stop_answering,    ///< from the faulted command on, read and log but never answer or act
  close_connection,  ///< close the connection instead of answering the faulted command
  malformed_json,    ///< answer the faulted command with a brace-balanced but invalid object
  arm_error,         ///< answer the faulted command with arm_err (latched until clear_system_err)
  raw_reply,         ///< answer the faulted command with EmulatorFaultPlan::raw_reply verbatim
};

struct EmulatorFaultPlan {
  EmulatorFault fault = EmulatorFault::none;
  /// Motion commands served normally, counted from set_fault(), before the fault strikes.
  int after_motion_commands = 0;
  int arm_error_code = 0x1001;   ///< arm_err reported by EmulatorFault::arm_error
  bool accept_reconnect = true;  ///< close_connection: false also stops listening
  /// raw_reply: the bytes sent (then "\r\n"), e.g. a joint_state with a joint of 1e999.
  std::string raw_reply{};
};

enum class EmulatorDelivery {
  whole,      ///< each reply in its own write
  split,      ///< every write cut into split_chunk_bytes pieces sent separately
  coalesced,  ///< all replies to one command (and interleaved messages) in one write
};

struct EmulatorDeliveryPlan {
  EmulatorDelivery mode = EmulatorDelivery::whole;
  std::size_t split_chunk_bytes = 7;
  /// Before each reply, also send unsolicited state messages: a trajectory state of device 3
  /// (lift) and, before a movej ack, a stale trajectory state of device 0.
  bool interleave_unsolicited = false;
};

struct RmEmulatorOptions {
  std::string bind_address = "127.0.0.1";    ///< anything but loopback is refused
  int port = 0;                              ///< 0: a free port (see RmEmulator::port())
  double gripper_stroke_m = 0.08;            ///< actpos 1000
  double gripper_force_full_scale_n = 19.6;  ///< force 1000
  bool reply_to_canfd = true;                ///< Gen 2 behaviour; false: Gen 3 (no reply)
  ForwardKinematics fk_base_tcp;             ///< pose of current_arm_state; empty: zeros
  /// Joint limits a target must respect (movej, movej_canfd, movej_p); empty: +-2 pi.
  JointLimits joint_limits;
  /// movej_p's pose -> joints (seeded with the current joints); empty: movej_p is refused.
  InverseKinematics ik_base_tcp;
  std::string product_version = "RM75-B";  ///< get_arm_software_info's Product_version
  std::size_t max_message_bytes = 16384;   ///< a longer message: error reply, then close
  int max_clients = 8;                     ///< more connections at once are refused
};

/// One command as the emulator received it.
struct ReceivedCommand {
  std::string text;  ///< the JSON object's bytes
  nlohmann::json message;
  std::string name;    ///< its "command" field
  int connection = 0;  ///< 1 for the first accepted connection, 2 for the next...
};

class RmEmulator {
 public:
  /// arm_err reported for a movej_canfd step above 10 degrees on a joint.
  static constexpr int kStepLimitError = 0x5001;  // 20481
  /// arm_err for a target outside the joint limits.
  static constexpr int kJointLimitError = 0x1002;
  /// arm_err for a movej_p pose without an inverse-kinematics solution.
  static constexpr int kUnreachableError = 0x1003;

  /// Starts listening and serving at once. Throws core::InputError for a non-loopback
  /// address, ConnectionError when the port cannot be bound. `arm` and `gripper` must outlive
  /// the emulator.
  RmEmulator(Arm& arm, Gripper& gripper, RmEmulatorOptions options = {});
  ~RmEmulator();
  RmEmulator(const RmEmulator&) = delete;
  RmEmulator& operator=(const RmEmulator&) = delete;

  int port() const { return port_; }
  void set_fault(const EmulatorFaultPlan& plan);
  void set_delivery(const EmulatorDeliveryPlan& plan);

  std::vector<ReceivedCommand> received() const;
  std::vector<std::string> received_names() const;
  /// Every byte received, in order, across connections.
  std::string received_bytes() const;
  /// Protocol problems seen in what the client sent (unknown command, bad field, malformed
  /// JSON, a streamed step above 10 degrees); each was answered with an error reply (the step
  /// with an arm_err).
  std::vector<std::string> violations() const;
  int connections() const;
  /// The UDP push's configuration (set_realtime_push) and datagrams sent.
  RealtimePushConfig realtime_push_config() const { return push_->config(); }
  std::size_t realtime_push_sent() const { return push_->sent(); }
  /// Waits until a command named `name` has been received (true) or timeout_s passed.
  bool wait_for_command(const std::string& name, double timeout_s) const;
  /// Stops the server thread (also done by the destructor).
  void shutdown();

 private:
  /// One client connection and what is being written to it.
  struct Client {
    TcpConnection connection;
    int number = 0;
    std::vector<std::string> outbox;
    EmulatorDeliveryPlan delivery;
  };
  struct Worker {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  void run();
  void reap_workers(bool all);
  void serve(Client& client);
  /// Frames the received bytes and handles each complete command; false: close the client.
  bool handle_bytes(Client& client, JsonFramer& framer, const std::string& bytes);
  void handle(Client& client, const std::string& text);
  /// Answers the command `name` as `fault` says; false when the fault lets it be served.
  bool inject_fault(Client& client, const EmulatorFaultPlan& fault, const std::string& name);
  /// Sends the error reply {"command":name,"receive_state":false,"error":reason} now.
  void refuse(Client& client, const std::string& name, const std::string& reason);
  void emit(Client& client, const OrderedJson& message);
  void flush_point(Client& client);
  void write_outbox(Client& client);
  void violation(const std::string& problem);

  // Command handling (rm_emulator_commands.cpp), under dispatch_mutex_.
  void dispatch(Client& client, const Json& message, const std::string& name);
  bool dispatch_query(Client& client, const Json& message, const std::string& name);
  void movej(Client& client, const Json& message);
  void movej_p(Client& client, const Json& message);
  void movej_canfd(Client& client, const Json& message);
  void gripper_motion(Client& client, const Json& message, const std::string& name);
  void set_joint_max_speed(Client& client, const Json& message);
  Eigen::VectorXd target_joints(const Json& message, const std::string& what) const;
  /// The problem of a target outside the joint limits, "" when within them.
  std::string limit_problem(const Eigen::VectorXd& target_rad) const;
  double movej_speed_fraction(int v_percent) const;
  core::Pose tcp_pose(const Eigen::VectorXd& joint_rad) const;
  std::string push_datagram();
  int actpos();
  int gripper_mode();

  Arm& arm_;
  Gripper& gripper_;
  RmEmulatorOptions options_;
  LoopbackListener listener_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> close_listener_{false};  // set by a worker, done by the accept thread
  std::thread thread_;
  std::list<Worker> workers_;  // accept thread only
  std::atomic<int> active_clients_{0};

  mutable std::mutex mutex_;  // guards the plans and the logs below
  mutable std::condition_variable received_cv_;
  EmulatorFaultPlan fault_;
  int fault_base_motion_commands_ = 0;  // motion_commands_ when set_fault was called
  EmulatorDeliveryPlan delivery_;
  std::vector<ReceivedCommand> received_;
  std::string received_bytes_;
  std::vector<std::string> violations_;
  int connections_ = 0;
  int motion_commands_ = 0;

  // Controller state, guarded by dispatch_mutex_ (one command at a time).
  std::mutex dispatch_mutex_;
  bool silent_ = false;
  int latched_arm_err_ = 0;
  double last_force_n_ = 0.0;
  Eigen::VectorXd joint_max_speed_rad_s_;  // set_joint_max_speed; empty: not set
  std::unique_ptr<RealtimePush> push_;
};

}  // namespace gv2r::hw::realman
