#pragma once
// One command channel to a RealMan controller (arm and gripper share it): connects, sends
// framed commands, matches replies to commands while tolerating unsolicited state messages,
// and owns the fault latch. Every RealMan device client goes through it, so the rules hold
// for all of them:
//   - dry run (execute == false): motion commands are logged (in order, with the time since
//     the first one, i.e. when they would have been sent) and NOT sent; state queries and
//     set_arm_stop are sent; dry_run_report() counts them and the violations found;
//   - any reply timeout, lost connection, malformed message (invalid JSON, a number beyond
//     double), controller error (arm_err / sys_err != 0), refused command or failed trajectory
//     stops the arm (set_arm_stop on the open connection, or on a fresh one when the link is
//     lost), latches the fault and throws RealmanFault naming the command and whether the
//     stop was acknowledged (when it was not: "STOP THE ARM WITH THE EMERGENCY STOP");
//   - after a fault no motion command is ever sent again by this session.
// Used from one thread at a time (calls are serialised by a mutex).

#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hardware/arm.hpp"
#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "hardware/realman/tcp_connection.hpp"

namespace gv2r::hw::realman {

struct SessionOptions {
  std::string host = "192.168.1.18";
  int port = 8080;
  double connect_timeout_s = 3.0;
  double reply_timeout_s = 2.0;    ///< a reply later than this is a fault
  double stop_timeout_s = 1.0;     ///< set_arm_stop: time for (re)connecting and for its reply
  bool execute = false;            ///< false: dry run, motion commands are logged, never sent
  bool log_sent_commands = false;  ///< also log every command actually sent
  /// Receives one line per logged event (dry-run commands, unsolicited messages, faults).
  /// Empty: lines go to std::cerr.
  std::function<void(const std::string&)> log;
};

/// Predicate recognising the reply a command waits for.
using ReplyMatcher = std::function<bool(const Json&)>;

/// What a dry run went through: motion commands checked and logged, motion commands sent
/// (always 0 in a dry run), and the problems the client-side limits found, in order.
struct DryRunReport {
  std::size_t checked = 0;
  std::size_t sent = 0;
  std::vector<std::string> violations;
};

/// One reply a motion command waits for, in order.
struct ExpectedReply {
  std::string what;  ///< for messages, e.g. "trajectory state (device 0)"
  ReplyMatcher matches;
  double timeout_s = 2.0;  ///< counted from the previous reply (or from sending)
};

class RmSession {
 public:
  /// Connects within connect_timeout_s. Throws RealmanError "connect host:port: ..." when it
  /// cannot (nothing was sent).
  explicit RmSession(SessionOptions options);
  RmSession(const RmSession&) = delete;
  RmSession& operator=(const RmSession&) = delete;

  const SessionOptions& options() const { return options_; }
  bool executes() const { return options_.execute; }

  /// A state query (never a motion command): sends `command` and returns the first message
  /// `is_reply` accepts, within reply_timeout_s. Allowed in dry run and after a fault.
  /// Throws RealmanFault (after stopping the arm) like a motion command.
  Json query(const OrderedJson& command, const ReplyMatcher& is_reply);

  /// A motion command: refused (RealmanFault, nothing sent) once the session is faulted; in
  /// dry run it is logged as "[dry-run] not sent: ..." and nullopt is returned. Otherwise sends
  /// it and waits for each expected reply in order; returns them.
  std::optional<std::vector<Json>> motion(const OrderedJson& command,
                                          const std::vector<ExpectedReply>& expected);

  /// Throws RealmanFault when the session is faulted (message names `command`).
  void require_no_fault(const std::string& command) const;
  bool faulted() const;
  /// The first fault, "" when none.
  std::string fault_message() const;

  /// Latches a fault found by a caller (e.g. an inconsistent reply), stops the arm and throws.
  [[noreturn]] void fail(const std::string& command, const std::string& reason);

  /// Sends set_arm_stop and waits up to stop_timeout_s for its reply; reconnects once when the
  /// connection is gone. Does not latch a fault. Never throws; returns what happened
  /// (acknowledged only on {"command":"set_arm_stop","arm_stop":true}).
  StopReport stop() noexcept;

  /// Logs one line through options().log.
  void log(const std::string& line) const;
  /// Messages received that matched no pending command (tolerated and logged).
  std::size_t unsolicited_count() const;

  /// Records a motion the client-side limits refused (kept in dry_run_report()).
  void record_violation(const std::string& problem);
  DryRunReport dry_run_report() const;

 private:
  using Clock = std::chrono::steady_clock;
  void send_locked(const std::string& command_name, const OrderedJson& command);
  Json wait_locked(const std::string& command_name, const std::string& what,
                   const ReplyMatcher& matches, double timeout_s);
  void check_reply_locked(const std::string& command_name, const Json& message);
  StopReport stop_locked() noexcept;
  /// Sends set_arm_stop and waits for its reply. false: the connection is dead (closed here).
  bool try_send_stop_locked(StopReport& outcome) noexcept;

  SessionOptions options_;
  mutable std::recursive_mutex mutex_;
  std::optional<TcpConnection> connection_;
  JsonFramer framer_;
  bool faulted_ = false;
  std::string fault_;
  std::size_t unsolicited_ = 0;
  DryRunReport report_;
  Clock::time_point first_dry_run_command_;
};

}  // namespace gv2r::hw::realman
