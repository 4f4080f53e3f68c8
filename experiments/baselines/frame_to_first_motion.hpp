#pragma once
// The part RIGVid-style and NovaFlow-style share after tracking: every frame of the candidate
// lifted with its calibrated estimated depth and fitted frame-to-first (FrameToFirstFit), the
// candidate's statistics, and -- when enough frames got a pose -- the smoothed object motion
// in the base frame (smoothed_base_motion). No reprojection gate.

#include <functional>
#include <string>

#include "core/tracking/tracks.hpp"
#include "experiments/baselines/baseline_run.hpp"
#include "experiments/baselines/depth_video.hpp"

namespace gv2r::exp {

struct FrameToFirstMotionParams {
  int min_points = 4;               ///< lifted points a frame's pose needs
  double min_confidence = 0.5;      ///< tracks below this confidence are not lifted
  double min_valid_fraction = 0.5;  ///< frames with a pose the candidate needs
  int smooth_window = 1, smooth_order = 0;
  std::string valid_fraction_key;  ///< named in the reject reason, e.g.
                                   ///< "baselines.rigvid.min_valid_fraction"
  std::string points_what;         ///< what the points are, e.g. "anchors"
};

/// Estimated depth -> metric camera depth (the method's one calibration of the video).
using DepthCalibration = std::function<cv::Mat(const cv::Mat& estimated_depth)>;

/// Throws core::InputError when `depth` holds fewer frames than `tracks`.
CandidateOutcome frame_to_first_motion(const std::string& name, const core::Tracks& tracks,
                                       const DepthVideo& depth, const DepthCalibration& calibrate,
                                       const core::Intrinsics& K,
                                       const Eigen::Vector3d& object_origin_camera,
                                       const core::Pose& T_base_camera,
                                       const FrameToFirstMotionParams& params);

/// Follows the points through the candidate's video.
using TrackPoints = std::function<core::Tracks(core::VideoSource& video)>;

/// A depth-lifting baseline's candidate step after its depth calibration: the candidate's video
/// opened (open_candidate_video) and tracked by `track` (time added to timings.tracking_s), then
/// frame_to_first_motion about `object_origin_camera` (time added to timings.pnp_s).
CandidateOutcome track_and_fit_frame_to_first(
    const core::CandidateVideo& candidate, const core::SceneBundle& observation,
    const core::TrackingParams& tracking, const TrackPoints& track, const DepthVideo& depth,
    const DepthCalibration& calibrate, const Eigen::Vector3d& object_origin_camera,
    const FrameToFirstMotionParams& params, core::VerifyTimings& timings);

}  // namespace gv2r::exp
