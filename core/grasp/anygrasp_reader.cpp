#include "core/grasp/anygrasp_reader.hpp"

#include <cmath>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/npy.hpp"

namespace gv2r::core {

GraspCandidate anygrasp_to_candidate(double score, double width_m, double depth_m,
                                     const Eigen::Matrix3d& R_camera_grasp,
                                     const Eigen::Vector3d& t_camera, const Pose& T_base_camera,
                                     const GripperModel& gripper) {
  const Eigen::Vector3d approach = R_camera_grasp.col(0);
  Pose T_camera_tcp = Pose::Identity();
  T_camera_tcp.linear().col(0) = R_camera_grasp.col(1);
  T_camera_tcp.linear().col(1) = R_camera_grasp.col(2);
  T_camera_tcp.linear().col(2) = approach;
  T_camera_tcp.translation() = t_camera + (depth_m - gripper.fingertip_z_m) * approach;
  return {T_base_camera * T_camera_tcp, width_m, score, "anygrasp"};
}

std::vector<GraspCandidate> read_anygrasp_npy(const std::filesystem::path& path,
                                              const Pose& T_base_camera,
                                              const GripperModel& gripper) {
  const NpyArray array = read_npy(path);
  std::ostringstream shape;
  shape << "(";
  for (size_t i = 0; i < array.shape.size(); ++i) shape << (i ? ", " : "") << array.shape[i];
  shape << ")";
  require_input(array.shape.size() == 2 && array.shape[1] == 17,
                path.string() +
                    ": expected an N x 17 grasp array (graspnetAPI GraspGroup: score, "
                    "width, height, depth, rotation 9, translation 3, object_id), got "
                    "shape " +
                    shape.str());
  std::vector<GraspCandidate> candidates;
  const int64_t rows = array.shape[0];
  for (int64_t r = 0; r < rows; ++r) {
    const double* row = array.values.data() + r * 17;
    const std::string where = path.string() + ": grasp row " + std::to_string(r);
    for (int c = 0; c < 17; ++c)
      require_input(std::isfinite(row[c]), where + " has a non-finite value");
    require_input(row[1] >= 0.0, where + ": width must not be negative");
    Eigen::Matrix3d R;
    R << row[4], row[5], row[6], row[7], row[8], row[9], row[10], row[11], row[12];
    // float32 files carry ~1e-7 rounding; anything beyond a loose tolerance is not a rotation.
    require_input(
        (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-3 && R.determinant() > 0.0,
        where + ": rotation is not orthonormal with det +1");
    // Re-orthonormalise before use.
    R = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    candidates.push_back(anygrasp_to_candidate(
        row[0], row[1], row[3], R, {row[13], row[14], row[15]}, T_base_camera, gripper));
  }
  return candidates;
}

}  // namespace gv2r::core
