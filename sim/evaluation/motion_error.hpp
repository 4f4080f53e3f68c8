#pragma once
// Evaluation only (never part of the pipeline): how far the motion a method recovered from a
// candidate video is from the motion the video really shows (the stand-in's ground truth,
// ground_truth/<name>.json written by sim/videogen).
//
// Both motions are compared in the camera frame of O0, where the video lives: the recovered
// dT_camera(t) = T_base_camera^-1 dT_base(t) T_base_camera with the calibrated (reported)
// T_base_camera the pipeline used, the true one is the ground truth's "dT_camera". The
// translation error is measured at a reference point (the anchors' centroid, camera frame),
// because the translation of a relative motion depends on the origin it is expressed in.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::sim {

struct MotionError {
  int frames = 0;  ///< frames compared (those present in both)
  double rotation_deg_mean = 0.0, rotation_deg_max = 0.0;
  double translation_mm_mean = 0.0, translation_mm_max = 0.0;
  nlohmann::json to_json() const;
};

/// Compares `recovered` (base frame, as selected by the method) with `ground_truth` (a parsed
/// ground_truth/<name>.json: "motion":[{"t", "dT_camera":[16]}...]). Throws core::InputError
/// when the ground truth is malformed or no frame is shared.
MotionError motion_error(const std::vector<core::MotionSample>& recovered,
                         const core::Pose& T_base_camera_reported,
                         const nlohmann::json& ground_truth,
                         const Eigen::Vector3d& p_camera_reference);

}  // namespace gv2r::sim
