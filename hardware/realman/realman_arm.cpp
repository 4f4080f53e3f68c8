#include "hardware/realman/realman_arm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "hardware/realman/realman_error.hpp"

namespace gv2r::hw::realman {
namespace {

// Reported joints may exceed the URDF limits by this much (encoder and limit-switch slack);
// farther out is no position the arm can be in.
constexpr double kReportedJointSlackRad = 0.1;

}  // namespace

RealManArm::RealManArm(std::shared_ptr<RmSession> session, SafetyGuard guard,
                       RealManArmOptions options)
    : session_(std::move(session)),
      guard_(std::move(guard)),
      options_(options),
      jump_check_(guard_.limits().joints.velocity_rad_s) {
  if (!session_) throw RealmanError("RealManArm: no session");
  if (!(options_.stream_period_s > 0.0))
    throw RealmanError("RealManArm: stream period must be > 0");
}

ArmState RealManArm::arm_state() {
  const Json reply = session_->query(get_current_arm_state_command(), is_current_arm_state);
  ArmState state;
  try {
    state = decode_current_arm_state(reply);
  } catch (const ProtocolError& e) {
    session_->fail("get_current_arm_state", std::string("malformed reply (") + e.what() + ")");
  }
  check_reported_joints("get_current_arm_state", state.joint_rad);
  return state;
}

void RealManArm::check_reported_joints(const std::string& command,
                                       const Eigen::VectorXd& joint_rad) {
  if (joint_rad.size() != dof())
    session_->fail(command, "the controller reports " + std::to_string(joint_rad.size()) +
                                " joints, the arm model has " + std::to_string(dof()));
  const JointLimits& limits = guard_.limits().joints;
  for (int i = 0; i < dof(); ++i) {
    const double q = joint_rad[i];
    if (std::isfinite(q) && q >= limits.lower_rad[i] - kReportedJointSlackRad &&
        q <= limits.upper_rad[i] + kReportedJointSlackRad)
      continue;
    char range[96];
    std::snprintf(range, sizeof(range), " = %.6g rad, outside its limits [%.4f, %.4f]", q,
                  limits.lower_rad[i], limits.upper_rad[i]);
    session_->fail(command, "implausible reply: the controller reports " +
                                limits.names[static_cast<size_t>(i)] + range);
  }
  const std::string jump =
      jump_check_.check(joint_rad, Clock::now(), options_.stream_period_s, limits.names);
  if (!jump.empty()) session_->fail(command, "implausible reply: " + jump);
}

JointState RealManArm::joint_state() {
  JointState state;
  // In a dry run nothing moves: after a first command the joints are those the commands would
  // have left the arm at, so that the rehearsal continues from there.
  state.position_rad =
      !session_->executes() && last_target_rad_ ? *last_target_rad_ : arm_state().joint_rad;
  state.stamp_s = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  return state;
}

Eigen::VectorXd RealManArm::reference_position() {
  if (last_target_rad_) return *last_target_rad_;
  return joint_state().position_rad;
}

void RealManArm::refuse(const std::string& command, const std::vector<std::string>& problems) {
  // A refused frame in the middle of a stream leaves the arm between targets: stop it.
  if (streaming_ && session_->executes()) session_->stop();
  streaming_ = false;
  PlanCheck check{problems};
  session_->record_violation(command + ": " + check.summary());
  throw SafetyViolation(
      command + ": refused by the client-side safety limits, nothing sent: " + check.summary());
}

int RealManArm::movej_speed_percent(double speed_fraction) const {
  const SafetyLimits& limits = guard_.limits();
  const double joint_limit = limits.joints.velocity_rad_s.minCoeff();
  const double speed = std::min(speed_fraction * joint_limit, limits.max_joint_speed_rad_s);
  const int percent =
      static_cast<int>(std::floor(100.0 * speed / options_.controller_max_speed_rad_s));
  return std::clamp(percent, 1, 100);
}

void RealManArm::move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) {
  const std::string name = "movej";
  session_->require_no_fault(name);
  if (!(speed_fraction > 0.0 && speed_fraction <= 1.0))
    refuse(name, {"speed_fraction " + std::to_string(speed_fraction) + " not in (0, 1]"});
  const Eigen::VectorXd from = reference_position();
  const auto problems = guard_.joint_move_problems(from, target_rad);
  if (!problems.empty()) refuse(name, problems);
  streaming_ = false;
  const OrderedJson command = movej_command(target_rad, movej_speed_percent(speed_fraction),
                                            options_.blend_radius_percent, 0);
  const double reply_timeout = session_->options().reply_timeout_s;
  session_->motion(
      command,
      {{"acknowledgement", [](const Json& m) { return is_ack_for(m, "movej"); }, reply_timeout},
       {"trajectory state (device 0)", [](const Json& m) { return is_trajectory_state_for(m, 0); },
        options_.motion_timeout_s}});
  // The controller timed this move, not the client: the next report starts a new reference.
  jump_check_.reset();
  last_target_rad_ = target_rad;
}

void RealManArm::stream_joint_target(const Eigen::VectorXd& target_rad) {
  const std::string name = "movej_canfd";
  session_->require_no_fault(name);
  const auto now = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.stream_period_s));
  // A long pause starts a new stream from the measured joints (the arm may have been stopped
  // or moved meanwhile); after a short one the last target is still the reference.
  const auto resync = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
      std::max(options_.stream_resync_s, 3 * options_.stream_period_s)));
  if (streaming_ && now - last_stream_send_ > resync) {
    streaming_ = false;
    if (session_->executes()) last_target_rad_.reset();
  }
  const Eigen::VectorXd from = reference_position();
  auto problems = guard_.configuration_problems(target_rad);
  if (problems.empty()) problems = guard_.step_problems(from, target_rad, options_.stream_period_s);
  if (!problems.empty()) refuse(name, problems);
  if (!streaming_) next_period_start_ = now;

  std::vector<ExpectedReply> expected;
  if (options_.stream_replies)
    expected.push_back({"joint_state reply", is_joint_state, session_->options().reply_timeout_s});
  const auto replies =
      session_->motion(movej_canfd_command(target_rad, options_.stream_follow), expected);
  if (replies && !replies->empty()) {
    JointStateReply reply;
    try {
      reply = decode_joint_state(replies->front());
    } catch (const ProtocolError& e) {
      session_->fail(name, std::string("malformed reply (") + e.what() + ")");
    }
    check_reported_joints(name, reply.joint_rad);
  }
  last_target_rad_ = target_rad;
  streaming_ = true;
  last_stream_send_ = Clock::now();
  next_period_start_ += period;
  if (next_period_start_ < last_stream_send_) next_period_start_ = last_stream_send_;
  std::this_thread::sleep_until(next_period_start_);
}

void RealManArm::stop() noexcept { stop_and_confirm(); }

StopReport RealManArm::stop_and_confirm() noexcept {
  streaming_ = false;
  last_target_rad_.reset();
  jump_check_.reset();
  return session_->stop();
}

PlanCheck RealManArm::validate_plan(const std::vector<Eigen::VectorXd>& plan_rad,
                                    bool from_current) {
  if (!from_current) return guard_.validate_plan(plan_rad, options_.stream_period_s);
  const Eigen::VectorXd start = joint_state().position_rad;
  return guard_.validate_plan(plan_rad, options_.stream_period_s, &start);
}

void RealManArm::execute_plan(const std::vector<Eigen::VectorXd>& plan_rad,
                              double approach_speed_fraction) {
  session_->require_no_fault("execute_plan");
  const PlanCheck check = validate_plan(plan_rad, true);
  if (!check.ok())
    throw SafetyViolation("plan refused before any motion (" +
                          std::to_string(check.problems.size()) + " problems): " + check.summary());
  last_target_rad_.reset();  // the approach starts from the measured joints
  move_to_joints(plan_rad.front(), approach_speed_fraction);
  for (std::size_t k = 1; k < plan_rad.size(); ++k) stream_joint_target(plan_rad[k]);
}

}  // namespace gv2r::hw::realman
