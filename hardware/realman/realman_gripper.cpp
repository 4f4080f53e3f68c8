#include "hardware/realman/realman_gripper.hpp"

#include <algorithm>
#include <cmath>

#include "hardware/realman/realman_error.hpp"

namespace gv2r::hw::realman {
namespace {
constexpr int kDeviceGripper = 1;
constexpr int kModeStoppedOnForce = 6;
}  // namespace

RealManGripper::RealManGripper(std::shared_ptr<RmSession> session, RealManGripperOptions options)
    : session_(std::move(session)), options_(options) {
  if (!session_) throw RealmanError("RealManGripper: no session");
  if (!(options_.stroke_m > 0.0) || !(options_.force_full_scale_n > 0.0) || options_.speed < 1 ||
      options_.speed > 1000 || !(options_.motion_timeout_s > 0.0))
    throw RealmanError(
        "RealManGripper: stroke, force full scale and timeout must be > 0, "
        "speed in 1..1000");
}

int RealManGripper::force_units(double force_n) const {
  if (!std::isfinite(force_n)) return 50;
  return std::clamp(static_cast<int>(std::lround(1000.0 * force_n / options_.force_full_scale_n)),
                    50, 1000);
}

int RealManGripper::position_units(double width_m) const {
  if (!std::isfinite(width_m)) return 1;
  return std::clamp(static_cast<int>(std::lround(1000.0 * width_m / options_.stroke_m)), 1, 1000);
}

void RealManGripper::move(const OrderedJson& command) {
  const std::string name = command.value("command", "");
  session_->motion(command,
                   {{"acknowledgement", [name](const Json& m) { return is_ack_for(m, name); },
                     session_->options().reply_timeout_s},
                    {"trajectory state (device 1)",
                     [](const Json& m) { return is_trajectory_state_for(m, kDeviceGripper); },
                     options_.motion_timeout_s}});
}

void RealManGripper::open() {
  move(set_gripper_release_command(options_.speed, true));
  dry_run_closed_ = false;
}

void RealManGripper::close(double force_n) {
  move(set_gripper_pick_command(options_.speed, force_units(force_n), true,
                                options_.continuous_pick));
  dry_run_closed_ = true;
}

void RealManGripper::set_opening(double width_m) {
  move(set_gripper_position_command(position_units(width_m), true));
}

GripperState RealManGripper::state() {
  const Json reply = session_->query(get_gripper_state_command(), is_gripper_state);
  try {
    return decode_gripper_state(reply);
  } catch (const ProtocolError& e) {
    session_->fail("get_gripper_state", std::string("malformed reply (") + e.what() + ")");
  }
}

double RealManGripper::width_m() { return options_.stroke_m * state().actpos / 1000.0; }

bool RealManGripper::holding_object() {
  if (!session_->executes()) return dry_run_closed_;
  return state().mode == kModeStoppedOnForce;
}

}  // namespace gv2r::hw::realman
