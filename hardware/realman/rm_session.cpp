#include "hardware/realman/rm_session.hpp"

#include <cstdio>
#include <iostream>

#include "hardware/realman/realman_error.hpp"

namespace gv2r::hw::realman {
namespace {

std::string excerpt(const std::string& text, std::size_t max_chars = 120) {
  return text.size() <= max_chars ? text : text.substr(0, max_chars) + "...";
}

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g s", value);
  return text;
}

}  // namespace

RmSession::RmSession(SessionOptions options) : options_(std::move(options)) {
  try {
    connection_.emplace(
        TcpConnection::connect(options_.host, options_.port, options_.connect_timeout_s));
  } catch (const ConnectionError& e) {
    throw RealmanError(std::string("connect ") + e.what());
  }
  log(std::string("[rm] connected to ") + options_.host + ":" + std::to_string(options_.port) +
      (options_.execute ? " (execute: motion commands are sent)"
                        : " (dry run: motion commands are logged, not sent)"));
}

void RmSession::log(const std::string& line) const {
  if (options_.log) {
    options_.log(line);
  } else {
    std::cerr << "genvid2robot: realman: " << line << "\n";
  }
}

bool RmSession::faulted() const {
  std::lock_guard lock(mutex_);
  return faulted_;
}

std::string RmSession::fault_message() const {
  std::lock_guard lock(mutex_);
  return fault_;
}

std::size_t RmSession::unsolicited_count() const {
  std::lock_guard lock(mutex_);
  return unsolicited_;
}

void RmSession::record_violation(const std::string& problem) {
  std::lock_guard lock(mutex_);
  report_.violations.push_back(problem);
}

DryRunReport RmSession::dry_run_report() const {
  std::lock_guard lock(mutex_);
  return report_;
}

void RmSession::require_no_fault(const std::string& command) const {
  std::lock_guard lock(mutex_);
  if (faulted_)
    throw RealmanFault(command + ": refused, the RealMan client is faulted since \"" + fault_ +
                       "\"; no motion command is sent after a fault");
}

Json RmSession::query(const OrderedJson& command, const ReplyMatcher& is_reply) {
  std::lock_guard lock(mutex_);
  const std::string name = command.value("command", "");
  if (is_motion_command(name)) throw RealmanError(name + ": is a motion command, not a query");
  send_locked(name, command);
  return wait_locked(name, "reply", is_reply, options_.reply_timeout_s);
}

std::optional<std::vector<Json>> RmSession::motion(const OrderedJson& command,
                                                   const std::vector<ExpectedReply>& expected) {
  std::lock_guard lock(mutex_);
  const std::string name = command.value("command", "");
  require_no_fault(name);
  if (!options_.execute) {
    const auto now = Clock::now();
    if (report_.checked++ == 0) first_dry_run_command_ = now;
    char at[48];
    std::snprintf(at, sizeof(at), " (at +%.3f s)",
                  std::chrono::duration<double>(now - first_dry_run_command_).count());
    log("[dry-run] not sent: " + command.dump() + at);
    return std::nullopt;
  }
  send_locked(name, command);
  ++report_.sent;
  std::vector<Json> replies;
  for (const auto& reply : expected)
    replies.push_back(wait_locked(name, reply.what, reply.matches, reply.timeout_s));
  return replies;
}

void RmSession::send_locked(const std::string& command_name, const OrderedJson& command) {
  if (!connection_ || !connection_->is_open()) fail(command_name, "not connected");
  if (options_.log_sent_commands) log("[rm] -> " + command.dump());
  try {
    connection_->send_all(frame(command), options_.reply_timeout_s);
  } catch (const ConnectionError& e) {
    connection_->close();
    fail(command_name, std::string("sending failed (") + e.what() + ")");
  }
}

void RmSession::check_reply_locked(const std::string& command_name, const Json& message) {
  try {
    if (is_trajectory_state(message) && !decode_trajectory_state(message).succeeded)
      fail(command_name, "the controller reports the trajectory failed: " + message.dump());
    if ((!command_of(message).empty() || is_bare_ack(message)) &&
        !decode_command_ack(message).accepted)
      fail(command_name, "the controller refused the command: " + message.dump());
  } catch (const ProtocolError& e) {
    fail(command_name,
         std::string("malformed reply (") + e.what() + "): " + excerpt(message.dump()));
  }
}

Json RmSession::wait_locked(const std::string& command_name, const std::string& what,
                            const ReplyMatcher& matches, double timeout_s) {
  const auto deadline =
      Clock::now() + std::chrono::microseconds(static_cast<long long>(timeout_s * 1e6));
  for (;;) {
    // Everything already framed is examined first: replies can arrive several per read.
    for (;;) {
      std::optional<std::string> text;
      try {
        text = framer_.next();
      } catch (const FramingError& e) {
        fail(command_name, std::string("malformed data from the controller (") + e.what() + ")");
      }
      if (!text) break;
      Json message;
      try {
        message = Json::parse(*text);
      } catch (const Json::exception& e) {
        // parse_error, and out_of_range for a number beyond double (e.g. 1e999).
        fail(command_name, "malformed JSON from the controller (" + std::string(e.what()) +
                               "): " + excerpt(*text));
      }
      if (const auto error = reported_error(message))
        fail(command_name, "the controller reports " + *error + ": " + excerpt(*text));
      if (matches(message)) {
        check_reply_locked(command_name, message);
        return message;
      }
      ++unsolicited_;
      log("[rm] unsolicited while waiting for the " + command_name + " " + what + ": " +
          excerpt(*text));
    }
    const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left_s <= 0.0)
      fail(command_name, "no " + what + " within " + seconds(timeout_s) + " (reply timeout)");
    auto received = connection_->receive_some(left_s);
    if (received.status == TcpConnection::ReceiveStatus::closed) {
      connection_->close();
      fail(command_name,
           "connection lost while waiting for the " + what + " (" + received.error + ")");
    }
    if (received.status == TcpConnection::ReceiveStatus::data) framer_.feed(received.bytes);
  }
}

void RmSession::fail(const std::string& command, const std::string& reason) {
  std::lock_guard lock(mutex_);
  const std::string first = command + ": " + reason;
  if (!faulted_) fault_ = first;
  faulted_ = true;
  framer_.clear();
  const StopReport outcome = stop_locked();
  log("[rm] FAULT " + first + "; " + outcome.description);
  throw RealmanFault(first + "; " + outcome.description +
                     "; no further motion command will be sent");
}

StopReport RmSession::stop() noexcept {
  std::lock_guard lock(mutex_);
  const StopReport outcome = stop_locked();
  log("[rm] stop: " + outcome.description);
  return outcome;
}

bool RmSession::try_send_stop_locked(StopReport& outcome) noexcept {
  outcome.acknowledged = false;
  try {
    connection_->send_all(frame(set_arm_stop_command()), options_.stop_timeout_s);
  } catch (const std::exception& e) {
    outcome.description = std::string("set_arm_stop could not be sent (") + e.what() + ")";
    connection_->close();
    return false;
  }
  // Wait for {"command":"set_arm_stop",...}; anything else, even garbage, is skipped.
  const auto deadline = Clock::now() + std::chrono::microseconds(
                                           static_cast<long long>(options_.stop_timeout_s * 1e6));
  for (;;) {
    for (;;) {
      std::optional<std::string> text;
      try {
        text = framer_.next();
      } catch (const std::exception&) {
        continue;  // the framer cleared itself; keep reading
      }
      if (!text) break;
      try {
        const Json message = Json::parse(*text);
        if (command_of(message) == "set_arm_stop") {
          outcome.acknowledged = decode_command_ack(message).accepted;
          outcome.description = outcome.acknowledged
                                    ? "arm stopped (set_arm_stop acknowledged)"
                                    : "set_arm_stop sent but the controller answered false";
          return true;
        }
      } catch (const std::exception&) {
      }
    }
    const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left_s <= 0.0) {
      outcome.description =
          "set_arm_stop sent, no acknowledgement within " + seconds(options_.stop_timeout_s);
      return true;
    }
    auto received = connection_->receive_some(left_s);
    if (received.status == TcpConnection::ReceiveStatus::closed) {
      // The link was already dead: the stop may not have been delivered.
      outcome.description =
          "set_arm_stop not acknowledged, the connection closed (" + received.error + ")";
      connection_->close();
      return false;
    }
    if (received.status == TcpConnection::ReceiveStatus::data) framer_.feed(received.bytes);
  }
}

StopReport RmSession::stop_locked() noexcept {
  StopReport outcome;
  try {
    bool delivered = connection_ && connection_->is_open() && try_send_stop_locked(outcome);
    if (!delivered) {
      // The link is gone: a controller accepts a new connection, so try once on a fresh one.
      framer_.clear();
      try {
        connection_.emplace(
            TcpConnection::connect(options_.host, options_.port, options_.stop_timeout_s));
        delivered = try_send_stop_locked(outcome);
        if (delivered) outcome.description += " on a new connection";
      } catch (const std::exception& e) {
        connection_.reset();
        outcome = {false, "set_arm_stop could not be sent (" + std::string(e.what()) + ")"};
      }
    }
  } catch (...) {
    outcome = {false, "set_arm_stop failed unexpectedly"};
  }
  // Whatever kept the stop from being confirmed, the operator must act.
  if (!outcome.acknowledged) outcome.description += std::string(": ") + kEmergencyStopAdvice;
  return outcome;
}

}  // namespace gv2r::hw::realman
