#pragma once
// The motion-continuity rule of verification (an addition to the paper): a generated object
// can jump -- teleport -- between two frames and be rigid on both sides, which per-frame
// PnP/RANSAC cannot see. Between consecutive valid frames, the step of the recovered motion
// (the anchors' centroid's displacement, mm per frame, and the rotation, deg per frame) is
// compared with the median step of its neighbours; a step more than max_jump_ratio times that
// median (or than the floor, when the neighbours hardly move) is a jump.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/verify/verification_result.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {

/// One step of the recovered motion between consecutive valid frames.
struct MotionStep {
  int from_t = 0, to_t = 0;
  double translation_mm_per_frame = 0.0;  ///< of the anchors' centroid
  double rotation_deg_per_frame = 0.0;
};

/// The steps between consecutive valid frames (a gap of invalid frames is spread evenly).
std::vector<MotionStep> motion_steps(const std::vector<FrameEstimate>& frames,
                                     const Eigen::Vector3d& centroid);

/// Why the motion jumps ("the motion jumps between frames 38 and 39: 86 mm in one frame, 21x
/// the median step of its neighbours"), or nullopt when it does not.
std::optional<std::string> motion_jump_failure(const std::vector<FrameEstimate>& frames,
                                               const std::vector<Eigen::Vector3d>& anchor_points,
                                               const VerifyParams& params);

}  // namespace gv2r::core
