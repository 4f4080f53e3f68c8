#include "hardware/realman/rm_emulator.hpp"

#include <chrono>
#include <cmath>

#include "hardware/realman/json_framer.hpp"

namespace gv2r::hw::realman {
namespace {

constexpr int kDeviceJoints = 0;
constexpr int kDeviceGripper = 1;
constexpr int kDeviceLift = 3;
constexpr double kControllerStepLimitRad = std::numbers::pi / 18.0;

bool is_gripper_motion(const std::string& name) {
  return name == "set_gripper_release" || name == "set_gripper_pick" ||
         name == "set_gripper_pick_on" || name == "set_gripper_position";
}

}  // namespace

RmEmulator::RmEmulator(Arm& arm, Gripper& gripper, RmEmulatorOptions options)
    : arm_(arm),
      gripper_(gripper),
      options_(std::move(options)),
      listener_(options_.bind_address, options_.port),
      port_(listener_.port()) {
  thread_ = std::thread([this] { run(); });
}

RmEmulator::~RmEmulator() { shutdown(); }

void RmEmulator::shutdown() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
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

void RmEmulator::run() {
  while (!stopping_) {
    if (!listener_.is_open()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto connection = listener_.accept(0.05);
    if (!connection) continue;
    int number = 0;
    {
      std::lock_guard lock(mutex_);
      number = ++connections_;
    }
    serve(*connection, number);
  }
}

void RmEmulator::serve(TcpConnection& connection, int connection_number) {
  JsonFramer framer;
  current_ = &connection;
  while (!stopping_ && connection.is_open()) {
    auto received = connection.receive_some(0.05);
    if (received.status == TcpConnection::ReceiveStatus::closed) break;
    if (received.status != TcpConnection::ReceiveStatus::data) continue;
    {
      std::lock_guard lock(mutex_);
      received_bytes_ += received.bytes;
    }
    framer.feed(received.bytes);
    for (;;) {
      std::optional<std::string> text;
      try {
        text = framer.next();
      } catch (const FramingError& e) {
        violation(std::string("unframeable bytes from the client: ") + e.what());
        continue;
      }
      if (!text || !connection.is_open()) break;
      handle(connection, *text, connection_number);
    }
  }
  current_ = nullptr;
}

void RmEmulator::emit(const OrderedJson& message) {
  // Error replies quote what the client sent, which need not be valid UTF-8.
  outbox_.push_back(message.dump(-1, ' ', false, OrderedJson::error_handler_t::replace) + "\r\n");
}

void RmEmulator::refuse(const std::string& name, const std::string& reason) {
  emit(command_error_message(name, reason));
  write_outbox();
}

void RmEmulator::flush_point() {
  if (active_delivery_.mode != EmulatorDelivery::coalesced) write_outbox();
}

void RmEmulator::write_outbox() {
  if (outbox_.empty() || current_ == nullptr || !current_->is_open()) {
    outbox_.clear();
    return;
  }
  std::string bytes;
  for (const auto& text : outbox_) bytes += text;
  outbox_.clear();
  try {
    if (active_delivery_.mode == EmulatorDelivery::split) {
      const std::size_t chunk = std::max<std::size_t>(1, active_delivery_.split_chunk_bytes);
      for (std::size_t i = 0; i < bytes.size(); i += chunk) {
        current_->send_all(std::string_view(bytes).substr(i, chunk), 1.0);
        std::this_thread::sleep_for(std::chrono::microseconds(300));
      }
    } else {
      current_->send_all(bytes, 1.0);
    }
  } catch (const ConnectionError&) {
    current_->close();
  }
}

bool RmEmulator::inject_fault(TcpConnection& connection, const EmulatorFaultPlan& fault,
                              const std::string& name) {
  switch (fault.fault) {
    case EmulatorFault::stop_answering:
      silent_ = true;
      return true;
    case EmulatorFault::close_connection:
      connection.close();
      if (!fault.accept_reconnect) listener_.close();
      return true;
    case EmulatorFault::malformed_json:
      outbox_.push_back("{\"state\":\"joint_state\",\"joint\":[0,0,0,0,0,0,0],\"arm_err\":0,}\r\n");
      write_outbox();
      return true;
    case EmulatorFault::raw_reply:
      outbox_.push_back(fault.raw_reply + "\r\n");
      write_outbox();
      return true;
    case EmulatorFault::arm_error:
      latched_arm_err_ = fault.arm_error_code;
      if (name == "movej_canfd") {
        emit(joint_state_message(arm_.joint_state().position_rad, latched_arm_err_));
      } else {
        emit(command_ack_message(is_gripper_motion(name) ? "set_gripper" : name,
                                 is_gripper_motion(name) ? "state" : "receive_state", true));
        emit(current_arm_state_message(arm_.joint_state().position_rad, WirePose{},
                                       latched_arm_err_, 0));
      }
      write_outbox();
      return true;
    case EmulatorFault::none:
      break;
  }
  return false;
}

void RmEmulator::handle(TcpConnection& connection, const std::string& text, int connection_number) {
  Json message;
  try {
    message = Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error, or out_of_range for a number beyond double: an error reply, never a crash.
    violation("malformed JSON command: " + text);
    refuse("", std::string("malformed JSON command (") + e.what() + ")");
    return;
  }
  const std::string name = command_of(message);
  const bool motion = is_motion_command(name);
  EmulatorFaultPlan fault;
  bool strike = false;
  {
    std::lock_guard lock(mutex_);
    received_.push_back({text, message, name, connection_number});
    fault = fault_;
    active_delivery_ = delivery_;
    if (motion && !silent_) {
      ++motion_commands_;
      strike = fault.fault != EmulatorFault::none &&
               motion_commands_ - fault_base_motion_commands_ == fault.after_motion_commands + 1;
    }
  }
  received_cv_.notify_all();
  if (name.empty()) {
    violation("message without a string 'command': " + text);
    refuse("", "message without a string 'command'");
    return;
  }

  if (silent_) {
    if (name == "set_arm_stop") arm_.stop();  // a stop is always honoured, never answered
    return;
  }
  if (strike && inject_fault(connection, fault, name)) return;
  if (active_delivery_.interleave_unsolicited) {
    if (name == "movej") emit(trajectory_state_message(true, kDeviceJoints, 0));
    emit(trajectory_state_message(true, kDeviceLift, 0));
  }
  try {
    dispatch(message, name);
  } catch (const std::exception& e) {
    // A malformed command (ProtocolError) or one the arm refused: refused, with the reason.
    violation(name + ": " + e.what());
    outbox_.clear();
    emit(command_error_message(name, e.what()));
  }
  write_outbox();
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

void RmEmulator::dispatch(const Json& message, const std::string& name) {
  const int dof = arm_.dof();
  auto joints_of = [&](const std::string& what) {
    Eigen::VectorXd q = decode_joint_array(message, what);
    if (q.size() != dof)
      throw ProtocolError("field 'joint' has " + std::to_string(q.size()) + " values, the arm " +
                          std::to_string(dof));
    return q;
  };

  if (name == "get_current_arm_state") {
    const Eigen::VectorXd q = arm_.joint_state().position_rad;
    const WirePose pose =
        options_.fk_base_tcp ? wire_pose_from(options_.fk_base_tcp(q)) : WirePose{};
    emit(current_arm_state_message(q, pose, latched_arm_err_, 0));
  } else if (name == "movej") {
    const Eigen::VectorXd target = joints_of("movej");
    const int v = decode_int(message, "v", "movej");
    decode_int(message, "r", "movej");
    const int connect = decode_int(message, "trajectory_connect", "movej");
    if (v < 0 || v > 100) throw ProtocolError("field 'v' must be in 0..100");
    emit(command_ack_message("movej", "receive_state", latched_arm_err_ == 0));
    flush_point();
    if (latched_arm_err_ != 0) return;
    bool ok = true;
    try {
      arm_.move_to_joints(target, std::max(v, 1) / 100.0);
    } catch (const std::exception&) {
      ok = false;
    }
    emit(trajectory_state_message(ok, kDeviceJoints, connect));
  } else if (name == "movej_canfd") {
    const Eigen::VectorXd target = joints_of("movej_canfd");
    decode_bool(message, "follow", "movej_canfd");
    const Eigen::VectorXd current = arm_.joint_state().position_rad;
    int arm_err = latched_arm_err_;
    if ((target - current).cwiseAbs().maxCoeff() > kControllerStepLimitRad + 1e-6) {
      violation("movej_canfd: step above 10 degrees refused");
      arm_err = kStepLimitError;
    } else if (arm_err == 0) {
      arm_.stream_joint_target(target);
    }
    if (options_.reply_to_canfd)
      emit(joint_state_message(arm_.joint_state().position_rad, arm_err));
  } else if (is_gripper_motion(name)) {
    const bool block = decode_bool(message, "block", name);
    int position = 0;
    if (name == "set_gripper_position") {
      position = decode_int(message, "position", name);
      if (position < 1 || position > 1000)
        throw ProtocolError("field 'position' must be in 1..1000");
    } else {
      const int speed = decode_int(message, "speed", name);
      if (speed < 1 || speed > 1000) throw ProtocolError("field 'speed' must be in 1..1000");
    }
    int force = 500;
    if (name == "set_gripper_pick" || name == "set_gripper_pick_on") {
      force = decode_int(message, "force", name);
      if (force < 50 || force > 1000) throw ProtocolError("field 'force' must be in 50..1000");
    }
    emit(command_ack_message("set_gripper", "state", true));
    flush_point();
    const double force_n = force / 1000.0 * options_.gripper_force_full_scale_n;
    if (name == "set_gripper_release" || (name == "set_gripper_position" && position >= 900)) {
      gripper_.open();
    } else {
      gripper_.close(force_n);
      last_force_n_ = force_n;
    }
    if (block) emit(trajectory_state_message(true, kDeviceGripper, 0));
  } else if (name == "get_gripper_state") {
    GripperState state;
    state.enabled = true;
    state.status = 1;
    state.mode = gripper_mode();
    state.actpos = actpos();
    state.current_force_g =
        state.mode == 6 ? static_cast<int>(std::lround(last_force_n_ / 9.80665 * 1000.0)) : 0;
    state.temperature_c = 30;
    emit(gripper_state_message(state));
  } else if (name == "set_arm_stop") {
    arm_.stop();
    emit(command_ack_message("set_arm_stop", "arm_stop", true));
  } else if (name == "clear_system_err") {
    latched_arm_err_ = 0;
    emit(command_ack_message("clear_system_err", "clear_state", true));
  } else {
    throw ProtocolError("unknown command '" + name + "'");
  }
}

}  // namespace gv2r::hw::realman
