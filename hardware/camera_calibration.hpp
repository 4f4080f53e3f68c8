#pragma once
// The hand-eye calibration file: where the camera is in the robot base frame.
//
//   {
//     "T_base_camera": [16 numbers, row-major],   required: maps camera coordinates to base
//     "method": "eye-to-hand, 20 poses, OpenCV calibrateRobotWorldHandEye (Shah)",
//                                                 required: how it was obtained
//     "camera_serial": "123622270136",            optional: the camera it belongs to
//     "date": "2025-03-14",                       optional
//     "residual_translation_mm": 1.9,             optional, >= 0
//     "residual_rotation_deg": 0.4,               optional, >= 0
//     "notes": anything                           optional, ignored
//   }
//
// Any other key is an error (a misspelt key must not be silently ignored).

#include <filesystem>
#include <optional>
#include <string>

#include "core/geometry/pose.hpp"

namespace gv2r::hw {

struct CameraCalibration {
  core::Pose T_base_camera = core::Pose::Identity();
  std::string method;
  std::string camera_serial;  ///< empty when not given
  std::string date;           ///< empty when not given
  std::optional<double> residual_translation_mm;
  std::optional<double> residual_rotation_deg;
};

/// Reads and validates a calibration file. Every problem is reported at once in one
/// core::InputError line naming the file and the fields.
CameraCalibration read_camera_calibration(const std::filesystem::path& path);
/// Writes a calibration file (pretty JSON, atomically).
void write_camera_calibration(const std::filesystem::path& path,
                              const CameraCalibration& calibration);

}  // namespace gv2r::hw
