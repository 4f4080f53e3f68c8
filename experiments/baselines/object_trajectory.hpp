#pragma once
// The baselines' motion post-processing: relative motions dT_camera(t) viewed as an object
// trajectory T_camera_object(t) = dT_camera(t) T_camera_object(0) with the object frame at
// the tracked points' centroid (no mesh frame exists), smoothed or interpolated there, and
// expressed in the base frame as the MotionSample sequence the rest of the run consumes.

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::exp {

/// Savitzky-Golay smoothing (core/verify/motion_smoothing.hpp smooth_poses) of the object
/// trajectory whose frame-0 origin is `object_origin_camera` (metres, camera frame, identity
/// orientation), returned as relative motions again. window 1 returns the input.
std::vector<core::Pose> smooth_object_trajectory(const std::vector<core::Pose>& dT_camera,
                                                 const Eigen::Vector3d& object_origin_camera,
                                                 int window, int order);

/// Piecewise geodesic interpolation (core::interpolate) of the object trajectory between
/// key frames: `key_frames` strictly increasing, starting at 0, with their relative motions
/// `key_dT_camera`; frames after the last key frame hold it. Returns `frame_count` motions.
/// Throws std::invalid_argument on inconsistent inputs.
std::vector<core::Pose> interpolate_object_trajectory(const std::vector<int>& key_frames,
                                                      const std::vector<core::Pose>& key_dT_camera,
                                                      const Eigen::Vector3d& object_origin_camera,
                                                      int frame_count);

/// dT_base(t) = T_base_camera dT_camera(t) T_base_camera^-1, one sample per frame, t = index,
/// verified = measured[t] (same size as dT_camera).
std::vector<core::MotionSample> base_frame_motion(const std::vector<core::Pose>& dT_camera,
                                                  const std::vector<bool>& measured,
                                                  const core::Pose& T_base_camera);

/// The baselines' measured-pose path: invalid frames filled (core fill_invalid_frames, kept
/// verified:false), the object trajectory smoothed (smooth_object_trajectory), expressed in
/// the base frame. Requires a valid frame (std::invalid_argument otherwise).
std::vector<core::MotionSample> smoothed_base_motion(const std::vector<core::FrameEstimate>& frames,
                                                     const Eigen::Vector3d& object_origin_camera,
                                                     int window, int order,
                                                     const core::Pose& T_base_camera);

}  // namespace gv2r::exp
