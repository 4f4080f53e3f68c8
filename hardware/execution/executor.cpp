#include "hardware/execution/executor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/error.hpp"

namespace gv2r::hw {
namespace {

double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }

// Joint position of a timed trajectory at time t (linear between samples, clamped at the ends).
Eigen::VectorXd sample_at(const core::JointTrajectory& trajectory, double t) {
  const auto& times = trajectory.time_s;
  if (t <= times.front()) return trajectory.q.front();
  if (t >= times.back()) return trajectory.q.back();
  const size_t upper =
      static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const size_t lower = upper - 1;
  const double s = (t - times[lower]) / (times[upper] - times[lower]);
  return (1.0 - s) * trajectory.q[lower] + s * trajectory.q[upper];
}

// Streams targets at the arm's period and reads the camera every measure period (the
// execution video and, in the follow phase, the depth measurement).
class Streamer {
 public:
  Streamer(Backend& backend, const core::KinematicChain& chain, const ExecutionOptions& options,
           ExecutionObserver* observer, ExecutionResult& result)
      : backend_(backend),
        chain_(chain),
        options_(options),
        observer_(observer),
        control_(result.control),
        measured_(result.measured),
        period_s_(backend.arm->stream_period_s()),
        // 2 % under the arm's cap, so rounding never trips it.
        max_step_rad_(0.98 * backend.arm->max_stream_speed_rad_s() * period_s_) {
    last_ = backend.arm->joint_state().position_rad;
    record();
  }

  double period_s() const { return period_s_; }
  double clock_s() const { return clock_s_; }
  /// The phase the following control samples are recorded under (a string literal).
  void set_phase(const char* phase) { phase_ = phase; }
  const Eigen::VectorXd& last() const { return last_; }

  /// Streams q, rate-limited to the arm's speed cap: a larger step (a correction that jumps,
  /// a plan a little over the cap after smoothing) is shortened along its direction and the
  /// rest is caught up in the following periods.
  void stream(const Eigen::VectorXd& q) {
    Eigen::VectorXd step = q - last_;
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > max_step_rad_) step *= max_step_rad_ / largest;
    const Eigen::VectorXd target = last_ + step;
    backend_.arm->stream_joint_target(target);
    last_ = target;
    clock_s_ += period_s_;
    record();
  }

  void stream_linear_to(const Eigen::VectorXd& target, double duration_s) {
    const Eigen::VectorXd start = last_;
    const int steps = std::max(1, static_cast<int>(std::ceil(duration_s / period_s_)));
    for (int i = 1; i <= steps; ++i) {
      stream(start + smoothstep(static_cast<double>(i) / steps) * (target - start));
      maybe_capture();
    }
  }

  void hold(double duration_s) {
    const Eigen::VectorXd q = last_;
    const int steps = std::max(1, static_cast<int>(std::ceil(duration_s / period_s_)));
    for (int i = 0; i < steps; ++i) {
      stream(q);
      maybe_capture();
    }
  }

  /// Reads the camera (and the arm's joint state, for the record) when a measure period has
  /// passed; returns the frame then.
  std::optional<RgbdFrame> maybe_capture() {
    if (clock_s_ + 1e-9 < next_capture_s_) return std::nullopt;
    next_capture_s_ = clock_s_ + options_.measure_period_s;
    const Eigen::VectorXd q = backend_.arm->joint_state().position_rad;
    measured_.push_back({clock_s_, phase_, q, chain_.fk(q)});
    RgbdFrame frame = backend_.camera->capture();
    if (observer_) observer_->on_frame(frame);
    return frame;
  }

 private:
  void record() { control_.push_back({clock_s_, phase_, last_, chain_.fk(last_)}); }

  Backend& backend_;
  const core::KinematicChain& chain_;
  const ExecutionOptions& options_;
  ExecutionObserver* observer_;
  std::vector<ControlSample>& control_;
  std::vector<ControlSample>& measured_;
  const char* phase_ = "pregrasp";
  double period_s_;
  double max_step_rad_;
  Eigen::VectorXd last_;
  double clock_s_ = 0.0, next_capture_s_ = 0.0;
};

// A failure while the arm may be moving: stop it and say whether the stop was confirmed.
void record_fault(Backend& backend, const std::string& what, ExecutionResult& result) {
  result.stop = backend.arm->stop_and_confirm();
  result.failure = core::TrialFailure::error;
  result.failure_detail = what + " -- stop after the fault: " + result.stop->description;
}

}  // namespace

ExecutionOptions ExecutionOptions::from_config(const core::Config& config,
                                               const std::string& task) {
  ExecutionOptions o;
  o.approach_speed_fraction = config.get<double>("execution.approach_speed_fraction");
  o.descent_duration_s = config.get<double>("execution.descent_duration_s");
  o.grip_force_n = config.get<double>("execution.grip_force_n");
  o.settle_s = config.get<double>("execution.settle_s");
  o.retreat_duration_s = config.get<double>("execution.retreat_duration_s");
  const auto release = config.get<std::vector<std::string>>("execution.release_tasks");
  o.release_at_end = std::find(release.begin(), release.end(), task) != release.end();
  o.depth_compensation = config.get<bool>("depth_compensation.enabled");
  o.depth = core::DepthCompensationParams::from_config(config);
  o.measure_period_s = config.get<double>("depth_compensation.measure_period_s");
  o.measurement.window_radius_px = config.get<int>("depth_compensation.window_radius_px");
  o.measurement.gate_m = config.get<double>("depth_compensation.gate_m");
  o.measurement.min_anchors = config.get<int>("depth_compensation.min_anchors");
  o.measurement.relocalize = config.get<bool>("depth_compensation.relocalize");
  o.relocalizer.window_px = config.get<int>("tracking.window_px");
  o.relocalizer.pyramid_levels = config.get<int>("tracking.pyramid_levels");
  o.relocalizer.min_texture = config.get<double>("tracking.min_texture");
  o.relocalizer.min_ncc = config.get<double>("depth_compensation.relocalize_min_ncc");
  o.relocalizer.max_offset_px = config.get<double>("depth_compensation.relocalize_max_offset_px");
  o.ik = core::IkOptions::from_config(config);
  using core::require_input;
  require_input(o.approach_speed_fraction > 0 && o.approach_speed_fraction <= 1,
                "config: execution.approach_speed_fraction must be in (0, 1]");
  require_input(o.descent_duration_s > 0, "config: execution.descent_duration_s must be > 0");
  require_input(o.grip_force_n > 0, "config: execution.grip_force_n must be > 0");
  require_input(o.settle_s >= 0, "config: execution.settle_s must be >= 0");
  require_input(o.retreat_duration_s > 0, "config: execution.retreat_duration_s must be > 0");
  require_input(o.measure_period_s > 0, "config: depth_compensation.measure_period_s must be > 0");
  require_input(o.measurement.window_radius_px >= 0,
                "config: depth_compensation.window_radius_px must be >= 0");
  require_input(o.measurement.gate_m > 0, "config: depth_compensation.gate_m must be > 0");
  require_input(o.measurement.min_anchors >= 1,
                "config: depth_compensation.min_anchors must be >= 1");
  require_input(o.relocalizer.min_ncc > 0 && o.relocalizer.min_ncc <= 1,
                "config: depth_compensation.relocalize_min_ncc must be in (0, 1]");
  require_input(o.relocalizer.max_offset_px > 0,
                "config: depth_compensation.relocalize_max_offset_px must be > 0");
  return o;
}

namespace {

// One execution of a verified plan (executor.hpp), phase by phase, filling `result`.
class PlanExecution {
 public:
  PlanExecution(Backend& backend, const core::KinematicChain& chain, const core::Plan& plan,
                const core::AnchorSet& anchors, const cv::Mat& first_rgb,
                const ExecutionOptions& options, ExecutionObserver* observer,
                ExecutionResult& result)
      : backend_(backend),
        chain_(chain),
        grasp_(*plan.grasps.best()),
        trajectory_(plan.trajectory.smoothed.trajectory),
        anchors_(anchors),
        first_rgb_(first_rgb),
        options_(options),
        observer_(observer),
        result_(result),
        workspace_(chain),
        T_base_camera_(backend.camera->T_base_camera()),
        T_camera_base_(T_base_camera_.inverse()),
        K_(backend.camera->intrinsics()),
        r_base_(T_base_camera_.linear() * Eigen::Vector3d::UnitZ()) {
    for (const core::Anchor& a : anchors) p_base_anchors_.push_back(T_base_camera_ * a.p_camera);
  }

  /// Phases 1-5; stops early (result_.failure set) when the grasp fails or the object is lost.
  void run() {
    if (!approach_and_grasp()) return fail("the gripper closed on nothing");
    follow();
    if (!backend_.gripper->holding_object())
      return fail("the object was lost during the follow phase");
    settle_and_release();
    result_.completed = true;
  }

 private:
  void fail(const std::string& detail) {
    result_.failure = core::TrialFailure::grasp_failure;
    result_.failure_detail = detail;
    backend_.arm->stop();
  }

  // 1-3: approach, descent, grasp. False when nothing is held after closing.
  bool approach_and_grasp() {
    backend_.gripper->open();
    backend_.arm->move_to_joints(grasp_.q_pregrasp, options_.approach_speed_fraction);
    streamer_.emplace(backend_, chain_, options_, observer_, result_);
    result_.control_period_s = streamer_->period_s();
    streamer_->set_phase("descent");
    streamer_->stream_linear_to(grasp_.q_grasp, options_.descent_duration_s);
    streamer_->set_phase("close");
    streamer_->hold(0.2);
    backend_.gripper->close(options_.grip_force_n);
    return backend_.gripper->holding_object();
  }

  // 4: follow the trajectory with the bounded depth correction.
  void follow() {
    Streamer& streamer = *streamer_;
    streamer.set_phase("to_start");
    streamer.stream_linear_to(trajectory_.q.front(), 0.2);
    streamer.set_phase("follow");
    // The first follow target (trajectory time 0) is due at the end of the next period.
    result_.follow_start_s = streamer.clock_s() + streamer.period_s();
    T_start_inverse_ = chain_.fk(trajectory_.q.front()).inverse();
    const double duration = trajectory_.time_s.back();
    result_.follow_duration_s = duration;
    if (options_.measurement.relocalize && !first_rgb_.empty())
      relocalizer_.emplace(first_rgb_, anchors_, options_.relocalizer);
    Eigen::VectorXd q_cmd = trajectory_.q.front();
    const int steps = static_cast<int>(std::ceil(duration / streamer.period_s()));
    for (int i = 0; i <= steps; ++i) {
      const double t = std::min(duration, i * streamer.period_s());
      const Eigen::VectorXd q_nominal = sample_at(trajectory_, t);
      const core::Pose T_base_tcp_nominal = chain_.fk(q_nominal);
      if (auto frame = streamer.maybe_capture()) measure(*frame, t, T_base_tcp_nominal);
      if (correction_m_ != 0.0) {
        core::Pose T_cmd = T_base_tcp_nominal;
        T_cmd.translation() += correction_m_ * r_base_;
        const core::IkResult ik = core::solve_ik(chain_, T_cmd, q_cmd, options_.ik, workspace_);
        q_cmd = ik.feasible ? ik.q : q_nominal;
      } else {
        q_cmd = q_nominal;
      }
      streamer.stream(q_cmd);
    }
    if (result_.measured_samples > 0)
      result_.depth_error_rms_m = std::sqrt(sum_squares_ / result_.measured_samples);
  }

  // The held object's depth in one camera frame of the follow phase, and the correction it
  // sets (correction_m_) until the next frame.
  void measure(const RgbdFrame& frame, double t, const core::Pose& T_base_tcp_nominal) {
    ExecutionSample sample;
    sample.t_s = t;
    sample.T_base_tcp_nominal = T_base_tcp_nominal;
    // Where the held anchors should be if the object follows the nominal TCP rigidly.
    const core::Pose motion_base = T_base_tcp_nominal * T_start_inverse_;
    std::vector<Eigen::Vector3d> expected(p_base_anchors_.size());
    for (size_t k = 0; k < p_base_anchors_.size(); ++k)
      expected[k] = T_camera_base_ * (motion_base * p_base_anchors_[k]);
    std::vector<std::optional<Eigen::Vector2d>> found;
    sample.predicted_uv.resize(expected.size());
    for (size_t k = 0; k < expected.size(); ++k) sample.predicted_uv[k] = K_.project(expected[k]);
    if (relocalizer_) {
      found = relocalizer_->locate(frame.rgb, sample.predicted_uv);
      sample.found_uv = found;
    }
    if (auto depth = measure_held_object_depth(frame.depth_m, K_, expected, options_.measurement,
                                               relocalizer_ ? &found : nullptr)) {
      sample.measured = true;
      sample.depth_error_m = depth->depth_error_m;
      sample.anchors_used = depth->anchors_used;
      ++result_.measured_samples;
      sum_squares_ += depth->depth_error_m * depth->depth_error_m;
      // The law on (d_rs, d_exp) = (d_exp + e_d, d_exp); only the correction is used.
      const double d_exp = core::expected_depth(T_base_camera_, T_base_tcp_nominal.translation());
      if (options_.depth_compensation)
        correction_m_ = core::compensate_depth(T_base_tcp_nominal, d_exp + depth->depth_error_m,
                                               d_exp, T_base_camera_, options_.depth)
                            .correction_m;
    } else if (options_.depth_compensation) {
      correction_m_ = 0.0;  // no reliable measurement: no correction (paper)
    }
    sample.correction_m = correction_m_;
    sample.T_base_tcp_cmd = T_base_tcp_nominal;
    sample.T_base_tcp_cmd.translation() += correction_m_ * r_base_;
    result_.max_correction_m = std::max(result_.max_correction_m, std::fabs(correction_m_));
    if (observer_) observer_->on_sample(sample);
    result_.samples.push_back(sample);
  }

  // 5: hold, and for placing tasks release and retreat along the approach axis.
  void settle_and_release() {
    Streamer& streamer = *streamer_;
    streamer.set_phase("settle");
    streamer.hold(options_.settle_s);
    if (!options_.release_at_end) return;
    backend_.gripper->open();
    streamer.set_phase("retreat");
    core::Pose T_retreat = chain_.fk(streamer.last());
    const double back =
        (grasp_.T_base_pregrasp.translation() - grasp_.candidate.T_base_tcp.translation()).norm();
    T_retreat.translation() -= back * T_retreat.linear().col(2);
    const core::IkResult ik =
        core::solve_ik(chain_, T_retreat, streamer.last(), options_.ik, workspace_);
    if (ik.feasible) streamer.stream_linear_to(ik.q, options_.retreat_duration_s);
    streamer.hold(options_.settle_s);
  }

  Backend& backend_;
  const core::KinematicChain& chain_;
  const core::ScoredGrasp& grasp_;
  const core::JointTrajectory& trajectory_;
  const core::AnchorSet& anchors_;
  const cv::Mat& first_rgb_;
  const ExecutionOptions& options_;
  ExecutionObserver* observer_;
  ExecutionResult& result_;
  core::IkWorkspace workspace_;
  const core::Pose T_base_camera_, T_camera_base_;
  const core::Intrinsics K_;
  const Eigen::Vector3d r_base_;                 // the camera's optical axis in the base frame
  std::vector<Eigen::Vector3d> p_base_anchors_;  // first-frame anchors in the base frame
  std::optional<Streamer> streamer_;             // from the pre-grasp pose on
  std::optional<AnchorRelocalizer> relocalizer_;
  core::Pose T_start_inverse_;  // the TCP at the trajectory's start, inverted
  double correction_m_ = 0.0;
  double sum_squares_ = 0.0;
};

}  // namespace

ExecutionResult execute_plan(Backend& backend, const core::KinematicChain& chain,
                             const core::Plan& plan, const core::AnchorSet& anchors,
                             const cv::Mat& first_rgb, const ExecutionOptions& options,
                             ExecutionObserver* observer) {
  core::require_input(plan.feasible && plan.grasps.best() != nullptr &&
                          !plan.trajectory.smoothed.trajectory.q.empty(),
                      "execute: the plan is not feasible; only a verified, IK-feasible plan runs");
  core::require_input(backend.arm && backend.gripper && backend.camera,
                      "execute: the backend lacks an arm, a gripper or a camera");
  ExecutionResult result;
  try {
    PlanExecution(backend, chain, plan, anchors, first_rgb, options, observer, result).run();
  } catch (const std::exception& fault) {
    // Whatever failed (link, controller, camera, a bug), the arm must not keep moving.
    record_fault(backend, fault.what(), result);
  } catch (...) {
    record_fault(backend, "unknown exception", result);
  }
  return result;
}

}  // namespace gv2r::hw
