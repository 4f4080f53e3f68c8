#include "sim/replay/replay.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"

namespace gv2r::sim {

ReplayOptions ReplayOptions::from_config(const core::Config& config) {
  ReplayOptions options;
  options.start_speed_fraction = config.get<double>("sim.replay.start_speed_fraction");
  options.settle_s = config.get<double>("sim.replay.settle_s");
  options.video_fps = config.get<double>("sim.replay.video_fps");
  core::require_input(options.start_speed_fraction > 0.0 && options.start_speed_fraction <= 1.0,
                      "config: key 'sim.replay.start_speed_fraction' must be in (0, 1]");
  core::require_input(std::isfinite(options.settle_s) && options.settle_s >= 0.0,
                      "config: key 'sim.replay.settle_s' must not be negative");
  core::require_input(
      std::isfinite(options.video_fps) && options.video_fps > 0.0 && options.video_fps <= 120.0,
      "config: key 'sim.replay.video_fps' must be in (0, 120]");
  return options;
}

namespace {

class VideoRecorder {
 public:
  VideoRecorder(Twin& twin, const std::filesystem::path& path, double fps)
      : twin_(twin), period_s_(1.0 / fps), next_s_(twin.time_s()) {
    if (path.empty()) return;
    const cv::Size size(twin.options().image_width, twin.options().image_height);
    writer_.open(path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
    core::require_input(writer_.isOpened(), path.string() + ": cannot write the video");
  }
  /// Records every frame that is due at the twin's current time.
  void poll() {
    if (!writer_.isOpened()) return;
    while (twin_.time_s() + 1e-9 >= next_s_) {
      RenderOptions options;
      options.depth = false;
      options.segmentation = false;
      writer_.write(twin_.render(options).rgb);
      ++frames_;
      next_s_ += period_s_;
    }
  }
  int frames() const { return frames_; }

 private:
  Twin& twin_;
  cv::VideoWriter writer_;
  double period_s_, next_s_;
  int frames_ = 0;
};

}  // namespace

ReplayResult replay_joint_trajectory(Twin& twin, const JointTrajectory& trajectory,
                                     const ReplayOptions& options,
                                     const std::filesystem::path& video_path) {
  VideoRecorder recorder(twin, video_path, options.video_fps);
  ReplayResult result;
  const double period = twin.options().arm.stream_period_s;
  const auto& joints = twin.robot().arm_joints;
  auto stream = [&](const Eigen::VectorXd& q) {
    twin.stream_arm_target(q);
    result.max_tracking_error_rad =
        std::max(result.max_tracking_error_rad, (twin.arm_position() - q).cwiseAbs().maxCoeff());
    recorder.poll();
  };
  recorder.poll();

  // Quintic move to the first point (peak speed 1.875 |dq| / T per joint).
  const Eigen::VectorXd start = twin.arm_position();
  const Eigen::VectorXd first = trajectory.points.front().q_rad;
  double duration = 0.0;
  for (size_t i = 0; i < joints.size(); ++i) {
    const auto idx = static_cast<Eigen::Index>(i);
    duration = std::max(duration, 1.875 * std::fabs(first(idx) - start(idx)) /
                                      (options.start_speed_fraction * joints[i].velocity_rad_s));
  }
  twin.stop_arm();
  const int move_steps = static_cast<int>(std::ceil(duration / period));
  for (int k = 1; k <= move_steps; ++k) {
    const double tau = static_cast<double>(k) / move_steps;
    stream(start + (first - start) * (tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau)));
  }

  // The trajectory itself: its time 0 is now.
  size_t next_point = 0;
  auto issue_gripper_commands = [&](double t) {
    while (next_point < trajectory.points.size() && trajectory.points[next_point].t_s <= t + 1e-9) {
      const auto& point = trajectory.points[next_point];
      if (point.gripper == GripperAction::kOpen)
        twin.command_gripper(twin.robot().gripper.max_opening_m,
                             twin.options().gripper.default_force_n);
      if (point.gripper == GripperAction::kClose)
        twin.command_gripper(0.0, point.force_n.value_or(twin.options().gripper.default_force_n));
      ++next_point;
    }
  };
  const double t_first = trajectory.points.front().t_s;
  const int steps =
      static_cast<int>(std::ceil((trajectory.duration_s() - t_first) / period - 1e-9));
  issue_gripper_commands(t_first);
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(trajectory.duration_s(), t_first + k * period);
    stream(trajectory.sample(t));
    issue_gripper_commands(t);
  }
  const int hold_steps = static_cast<int>(std::lround(options.settle_s / period));
  for (int k = 0; k < hold_steps; ++k) stream(trajectory.points.back().q_rad);

  result.outcome = twin.task_outcome();
  result.sim_time_s = twin.time_s();
  result.video_frames = recorder.frames();
  return result;
}

nlohmann::json replay_result_json(const ReplayResult& result, const Twin& twin,
                                  const JointTrajectory& trajectory,
                                  const std::string& video_name) {
  const auto& params = twin.options().task_params;
  nlohmann::json out = {{"task", twin.task().name()},
                        {"seed", params.seed},
                        {"perturb", layout_level_name(params.level)},
                        {"success", result.outcome.success},
                        {"summary", result.outcome.summary},
                        {"metrics", result.outcome.metrics},
                        {"sim_time_s", result.sim_time_s},
                        {"trajectory_duration_s", trajectory.duration_s()},
                        {"trajectory_points", trajectory.points.size()},
                        {"max_tracking_error_rad", result.max_tracking_error_rad},
                        {"video_frames", result.video_frames}};
  out["video"] = video_name.empty() ? nlohmann::json() : nlohmann::json(video_name);
  return out;
}

}  // namespace gv2r::sim
