#pragma once
// The calibration residual of the simulated camera: the T_base_camera the pipeline is given
// differs from the true one by a rigid error of fixed magnitude and seeded direction,
// expressed in the camera frame: T_reported = T_true * Delta.

#include <cstdint>

#include "core/geometry/pose.hpp"

namespace gv2r::sim {

struct CalibrationResidualOptions {
  bool enabled = true;
  double translation_m = 0.003;  ///< |Delta translation|
  double rotation_rad = 0.005;   ///< angle of Delta rotation (0.29 deg)
  bool operator==(const CalibrationResidualOptions&) const = default;
};

/// The reported extrinsics; equal to the truth when disabled. Deterministic in `seed`.
core::Pose reported_T_base_camera(const core::Pose& T_base_camera_true,
                                  const CalibrationResidualOptions& options, std::uint64_t seed);

}  // namespace gv2r::sim
