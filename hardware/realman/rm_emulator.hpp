#pragma once
// A protocol-faithful RealMan controller emulator: a TCP server on 127.0.0.1 only that
// answers the JSON messages of shared/reference/realman-json.md from the state of any
// hw::Arm + hw::Gripper it is given (a kinematic fake in tests, the MuJoCo twin for
// `genvid2robot sim serve-rm`), and moves them as the commands say. It logs every command it
// receives and can inject faults (stop answering, close the connection, malformed JSON,
// arm_err) and stress the client's reader (replies split across writes, several per write,
// unsolicited state messages interleaved).
//
// Faithful where the reference is explicit (field names, units, ack then trajectory state,
// joint_state reply to movej_canfd on Gen 2, > 10 degrees per streamed frame refused with an
// arm_err). Where it is not, choices are documented here:
//   - set_arm_stop is answered {"command":"set_arm_stop","arm_stop":true};
//   - get_gripper_state is answered {"state":"gripper_state", enable, status, error, mode,
//     current_force, temperature, actpos} (fields at the top level);
//   - hw::Gripper has no position command: set_gripper_position >= 900 opens, below closes;
//   - commands are served one at a time: a movej blocks the connection until the arm's
//     move_to_joints returns (a set_arm_stop sent meanwhile is handled afterwards);
//   - the arm_err codes are the emulator's own (kStepLimitError, or the injected code);
//   - a command it cannot serve (malformed JSON, no "command", an unknown command, a missing
//     or out-of-range field, a move the arm refuses) is logged as a violation and answered
//     {"command":<name or "">,"receive_state":false,"error":<reason>}.
// One client connection at a time; after it closes the next one is accepted.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "hardware/arm.hpp"
#include "hardware/gripper.hpp"
#include "hardware/realman/loopback_listener.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "hardware/realman/safety_guard.hpp"

namespace gv2r::hw::realman {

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
  static constexpr int kStepLimitError = 0x5001;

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
  /// Waits until a command named `name` has been received (true) or timeout_s passed.
  bool wait_for_command(const std::string& name, double timeout_s) const;
  /// Stops the server thread (also done by the destructor).
  void shutdown();

 private:
  void run();
  void serve(TcpConnection& connection, int connection_number);
  void handle(TcpConnection& connection, const std::string& text, int connection_number);
  /// Answers the command `name` as `fault` says; false when the fault lets it be served.
  bool inject_fault(TcpConnection& connection, const EmulatorFaultPlan& fault,
                    const std::string& name);
  /// Sends the error reply {"command":name,"receive_state":false,"error":reason} now.
  void refuse(const std::string& name, const std::string& reason);
  void dispatch(const Json& message, const std::string& name);
  void emit(const OrderedJson& message);
  void flush_point();
  void write_outbox();
  void violation(const std::string& problem);
  int actpos();
  int gripper_mode();

  Arm& arm_;
  Gripper& gripper_;
  RmEmulatorOptions options_;
  LoopbackListener listener_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;

  mutable std::mutex mutex_;  // guards the plans and the logs below
  mutable std::condition_variable received_cv_;
  EmulatorFaultPlan fault_;
  int fault_base_motion_commands_ = 0;  // motion_commands_ when set_fault was called
  EmulatorDeliveryPlan delivery_;
  std::vector<ReceivedCommand> received_;
  std::string received_bytes_;
  std::vector<std::string> violations_;
  int connections_ = 0;

  // Server-thread state.
  TcpConnection* current_ = nullptr;
  std::vector<std::string> outbox_;
  EmulatorDeliveryPlan active_delivery_;
  int motion_commands_ = 0;  // guarded by mutex_ (read by set_fault)
  bool silent_ = false;
  int latched_arm_err_ = 0;
  double last_force_n_ = 0.0;
};

}  // namespace gv2r::hw::realman
