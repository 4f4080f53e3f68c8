#include "hardware/realman/rm_emulator.hpp"

#include <chrono>
#include <cmath>

#include "hardware/realman/rm_controller_replies.hpp"

namespace gv2r::hw::realman {
namespace {

constexpr int kDeviceJoints = 0;
constexpr int kDeviceLift = 3;

bool is_gripper_motion(const std::string& name) { return name.starts_with("set_gripper_"); }

}  // namespace

RmEmulator::RmEmulator(Arm& arm, Gripper& gripper, RmEmulatorOptions options)
    : arm_(arm),
      gripper_(gripper),
      options_(std::move(options)),
      listener_(options_.bind_address, options_.port),
      port_(listener_.port()) {
  push_ = std::make_unique<RealtimePush>([this] { return push_datagram(); });
  thread_ = std::thread([this] { run(); });
}

RmEmulator::~RmEmulator() { shutdown(); }

void RmEmulator::shutdown() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  if (push_) push_->shutdown();
}

void RmEmulator::set_fault(const EmulatorFaultPlan& plan) {
  std::lock_guard lock(mutex_);
  fault_ = plan;
  fault_base_motion_commands_ = motion_commands_;
}

void RmEmulator::set_delivery(const EmulatorDeliveryPlan& plan) {
  std::lock_guard lock(mutex_);
  delivery_ = plan;
}

std::vector<ReceivedCommand> RmEmulator::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

std::vector<std::string> RmEmulator::received_names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> names;
  for (const auto& command : received_) names.push_back(command.name);
  return names;
}

std::string RmEmulator::received_bytes() const {
  std::lock_guard lock(mutex_);
  return received_bytes_;
}

std::vector<std::string> RmEmulator::violations() const {
  std::lock_guard lock(mutex_);
  return violations_;
}

int RmEmulator::connections() const {
  std::lock_guard lock(mutex_);
  return connections_;
}

bool RmEmulator::wait_for_command(const std::string& name, double timeout_s) const {
  std::unique_lock lock(mutex_);
  return received_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    for (const auto& command : received_)
      if (command.name == name) return true;
    return false;
  });
}

void RmEmulator::violation(const std::string& problem) {
  std::lock_guard lock(mutex_);
  violations_.push_back(problem);
}

void RmEmulator::reap_workers(bool all) {
  for (auto it = workers_.begin(); it != workers_.end();) {
    if (all || *it->done) {
      if (it->thread.joinable()) it->thread.join();
      it = workers_.erase(it);
    } else {
      ++it;
    }
  }
}

void RmEmulator::run() {
  while (!stopping_) {
    reap_workers(false);
    if (close_listener_ && listener_.is_open()) listener_.close();
    if (!listener_.is_open()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto connection = listener_.accept(0.05);
    if (!connection) continue;
    auto client = std::make_shared<Client>(Client{std::move(*connection), 0, {}, {}});
    {
      std::lock_guard lock(mutex_);
      client->number = ++connections_;
    }
    if (active_clients_ >= options_.max_clients) {
      violation("connection refused: " + std::to_string(options_.max_clients) +
                " clients already connected");
      refuse(*client, "",
             "too many connections (" + std::to_string(options_.max_clients) +
                 " clients already connected)");
      continue;  // the connection closes as `client` goes
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    ++active_clients_;
    std::thread worker([this, client, done] {
      serve(*client);
      --active_clients_;
      *done = true;
    });
    workers_.push_back({std::move(worker), done});
  }
  reap_workers(true);
}

void RmEmulator::serve(Client& client) {
  JsonFramer framer(options_.max_message_bytes);
  while (!stopping_ && client.connection.is_open()) {
    auto received = client.connection.receive_some(0.05);
    if (received.status == TcpConnection::ReceiveStatus::closed) break;
    if (received.status != TcpConnection::ReceiveStatus::data) continue;
    {
      std::lock_guard lock(mutex_);
      received_bytes_ += received.bytes;
    }
    if (!handle_bytes(client, framer, received.bytes)) break;
  }
  client.connection.close();
}

bool RmEmulator::handle_bytes(Client& client, JsonFramer& framer, const std::string& bytes) {
  framer.feed(bytes);
  for (;;) {
    std::optional<std::string> text;
    try {
      text = framer.next();
    } catch (const OversizeError& e) {
      violation(std::string("message too long, connection closed: ") + e.what());
      refuse(client, "", std::string("message too long (") + e.what() + "); closing");
      return false;
    } catch (const FramingError& e) {
      violation(std::string("unframeable bytes from the client: ") + e.what());
      refuse(client, "", std::string("not a JSON object (") + e.what() + ")");
      continue;
    }
    if (!text || !client.connection.is_open()) return client.connection.is_open();
    handle(client, *text);
  }
}

void RmEmulator::emit(Client& client, const OrderedJson& message) {
  // Error replies quote what the client sent, which need not be valid UTF-8.
  client.outbox.push_back(message.dump(-1, ' ', false, OrderedJson::error_handler_t::replace) +
                          "\r\n");
}

void RmEmulator::refuse(Client& client, const std::string& name, const std::string& reason) {
  emit(client, command_error_message(name, reason));
  write_outbox(client);
}

void RmEmulator::flush_point(Client& client) {
  if (client.delivery.mode != EmulatorDelivery::coalesced) write_outbox(client);
}

void RmEmulator::write_outbox(Client& client) {
  if (client.outbox.empty() || !client.connection.is_open()) {
    client.outbox.clear();
    return;
  }
  std::string bytes;
  for (const auto& text : client.outbox) bytes += text;
  client.outbox.clear();
  try {
    if (client.delivery.mode == EmulatorDelivery::split) {
      const std::size_t chunk = std::max<std::size_t>(1, client.delivery.split_chunk_bytes);
      for (std::size_t i = 0; i < bytes.size(); i += chunk) {
        client.connection.send_all(std::string_view(bytes).substr(i, chunk), 1.0);
        std::this_thread::sleep_for(std::chrono::microseconds(300));
      }
    } else {
      client.connection.send_all(bytes, 1.0);
    }
  } catch (const ConnectionError&) {
    client.connection.close();
  }
}

bool RmEmulator::inject_fault(Client& client, const EmulatorFaultPlan& fault,
                              const std::string& name) {
  switch (fault.fault) {
    case EmulatorFault::stop_answering:
      silent_ = true;
      return true;
    case EmulatorFault::close_connection:
      if (!fault.accept_reconnect) {
        listener_.stop_accepting();  // before the client can try to reconnect
        close_listener_ = true;
      }
      client.connection.close();
      return true;
    case EmulatorFault::malformed_json:
      client.outbox.push_back(
          "{\"state\":\"joint_state\",\"joint\":[0,0,0,0,0,0,0],\"arm_err\":0,}\r\n");
      write_outbox(client);
      return true;
    case EmulatorFault::raw_reply:
      client.outbox.push_back(fault.raw_reply + "\r\n");
      write_outbox(client);
      return true;
    case EmulatorFault::arm_error:
      latched_arm_err_ = fault.arm_error_code;
      if (name == "movej_canfd") {
        emit(client, joint_state_message(arm_.joint_state().position_rad, latched_arm_err_));
      } else {
        emit(client,
             command_ack_message(is_gripper_motion(name) ? "set_gripper" : name,
                                 is_gripper_motion(name) ? "state" : "receive_state", true));
        emit(client, current_arm_state_message(arm_.joint_state().position_rad, WirePose{},
                                               latched_arm_err_, 0));
      }
      write_outbox(client);
      return true;
    case EmulatorFault::none:
      break;
  }
  return false;
}

void RmEmulator::handle(Client& client, const std::string& text) {
  Json message;
  try {
    message = Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error, or out_of_range for a number beyond double: an error reply, never a crash.
    violation("malformed JSON command: " + text.substr(0, 200));
    refuse(client, "", std::string("malformed JSON command (") + e.what() + ")");
    return;
  }
  const std::string name = command_of(message);
  const bool motion = is_motion_command(name);
  std::lock_guard dispatch_lock(dispatch_mutex_);
  EmulatorFaultPlan fault;
  bool strike = false;
  {
    std::lock_guard lock(mutex_);
    received_.push_back({text, message, name, client.number});
    fault = fault_;
    client.delivery = delivery_;
    if (motion && !silent_) {
      ++motion_commands_;
      strike = fault.fault != EmulatorFault::none &&
               motion_commands_ - fault_base_motion_commands_ == fault.after_motion_commands + 1;
    }
  }
  received_cv_.notify_all();
  if (name.empty()) {
    violation("message without a string 'command': " + text.substr(0, 200));
    refuse(client, "", "message without a string 'command'");
    return;
  }
  if (silent_) {
    if (name == "set_arm_stop") arm_.stop();  // a stop is always honoured, never answered
    return;
  }
  if (strike && inject_fault(client, fault, name)) return;
  if (client.delivery.interleave_unsolicited) {
    if (name == "movej") emit(client, trajectory_state_message(true, kDeviceJoints, 0));
    emit(client, trajectory_state_message(true, kDeviceLift, 0));
  }
  try {
    dispatch(client, message, name);
  } catch (const std::exception& e) {
    // A malformed command (ProtocolError) or one the arm refused: refused, with the reason.
    violation(name + ": " + e.what());
    client.outbox.clear();
    emit(client, command_error_message(name, e.what()));
  }
  write_outbox(client);
}

std::string RmEmulator::push_datagram() {
  std::lock_guard lock(dispatch_mutex_);
  const Eigen::VectorXd q = arm_.joint_state().position_rad;
  return realtime_arm_joint_state_message(q, tcp_pose(q), latched_arm_err_, "idle").dump();
}

}  // namespace gv2r::hw::realman
