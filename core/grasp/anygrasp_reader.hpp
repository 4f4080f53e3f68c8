#pragma once
// Grasp candidates from AnyGrasp / graspnetAPI: a GraspGroup saved with numpy is an N x 17
// float array, one row per grasp: score, width, height, depth, rotation (9, row-major),
// translation (3), object_id — in the camera frame, the approach along the rotation's first
// column and the closing (width) direction along its second. graspnetAPI places the fingertips
// `depth` beyond the translation along the approach.
//
// Conversion to the project's TCP convention (z = approach, x = closing, y = z cross x):
//   R_camera_tcp = [c2 c3 c1] for R_camera_grasp = [c1 c2 c3],
//   p_camera_tcp = t + (depth - fingertip_z) * c1,
// so our fingertips (GripperModel::fingertip_z_m beyond the TCP) land where the detector put
// its fingertips. Candidates are returned in the base frame.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/grasp/grasp_candidate.hpp"
#include "core/kinematics/gripper_model.hpp"

namespace gv2r::core {

/// Converts one graspnetAPI grasp (camera frame) to a base-frame candidate.
GraspCandidate anygrasp_to_candidate(double score, double width_m, double depth_m,
                                     const Eigen::Matrix3d& R_camera_grasp,
                                     const Eigen::Vector3d& t_camera, const Pose& T_base_camera,
                                     const GripperModel& gripper);

/// Reads an N x 17 .npy (float32 or float64). Throws InputError naming the file when the array
/// is not two-dimensional with 17 columns, or a row has a non-finite value, a negative width,
/// or a rotation that is not orthonormal with det +1 (the row is named). N = 0 gives no
/// candidates.
std::vector<GraspCandidate> read_anygrasp_npy(const std::filesystem::path& path,
                                              const Pose& T_base_camera,
                                              const GripperModel& gripper);

}  // namespace gv2r::core
