#pragma once
// Executing a joint trajectory on the twin (`sim replay`): the arm first streams a quintic
// move from where it is to the first point (peak joint speed start_speed_fraction of the
// limits), then streams the trajectory (linear between points) at the arm's stream period,
// issuing gripper commands as their points are reached, holds the last point for settle_s,
// and evaluates the task. Optionally records the camera view (robot visible) as mp4.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/config/config.hpp"
#include "sim/replay/joint_trajectory.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {

struct ReplayOptions {
  double start_speed_fraction = 0.3;
  double settle_s = 1.0;
  double video_fps = 20.0;  ///< frames per second of simulated time

  /// Reads sim.replay.*; throws core::InputError for bad values.
  static ReplayOptions from_config(const core::Config& config);
  bool operator==(const ReplayOptions&) const = default;
};

struct ReplayResult {
  TaskOutcome outcome;
  double sim_time_s = 0.0;              ///< simulated time at the check
  double max_tracking_error_rad = 0.0;  ///< streamed target vs joints, at each period's end
  int video_frames = 0;
};

/// Runs the trajectory. `video_path` empty = no video. Throws core::InputError when the video
/// cannot be written, std::runtime_error when the twin refuses a target.
ReplayResult replay_joint_trajectory(Twin& twin, const JointTrajectory& trajectory,
                                     const ReplayOptions& options,
                                     const std::filesystem::path& video_path);

/// result.json of `sim replay`.
nlohmann::json replay_result_json(const ReplayResult& result, const Twin& twin,
                                  const JointTrajectory& trajectory, const std::string& video_name);

}  // namespace gv2r::sim
