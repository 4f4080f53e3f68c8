#pragma once
// From the selected candidate's raw per-frame poses to the motion handed to Phase 4: short
// invalid intervals filled by SE(3) interpolation (kept verified:false), translation and
// rotation (unit quaternions after sign alignment) smoothed by Savitzky-Golay, and the result
// expressed in the robot base frame: dT_base = T_base_camera dT_camera T_base_camera^-1.

#include <vector>

#include "core/geometry/pose.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

/// Fills invalid frames: between two valid frames by interpolation, before the first valid
/// frame from the identity (frame 0 is the observation), after the last valid one by holding
/// it. Returns one camera-frame pose per frame and whether it was verified. Requires at least
/// one valid frame.
std::vector<std::pair<Pose, bool>> fill_invalid_frames(const std::vector<FrameEstimate>& frames);

/// Flips quaternion signs so that consecutive quaternions have a non-negative dot product.
void align_quaternion_signs(std::vector<Eigen::Quaterniond>& rotations);

/// Savitzky-Golay smoothing of a pose sequence (translation and sign-aligned quaternions,
/// renormalised).
std::vector<Pose> smooth_poses(const std::vector<Pose>& poses, int window, int order);

/// The complete Phase-3 output motion of one accepted candidate, in the base frame.
std::vector<MotionSample> selected_motion(const CandidateResult& candidate,
                                          const Pose& T_base_camera, int smooth_window,
                                          int smooth_order);

}  // namespace gv2r::core
