#pragma once
// RgbdCamera on an Intel RealSense (D4xx) through librealsense2.
//
// UNTESTED HERE: librealsense2 is not a Debian package on the development machines, so this
// file is compiled only with -DGV2R_WITH_REALSENSE=ON (off by default, never in CI). Keep it
// small; see docs/real-robot.md for how to try it on a machine with the SDK and a camera.
//
// Colour is BGR8, depth Z16 aligned to colour (rs2::align to RS2_STREAM_COLOR), so the
// colour intrinsics read from the device describe both. Depth is converted to metres with the
// device's depth scale. T_base_camera comes from the hand-eye calibration file; when that file
// names a camera_serial, it must match the device's serial number.
// The header does not include librealsense2 (pimpl), so users need not have the SDK headers.

#include <memory>
#include <string>

#include "hardware/camera.hpp"
#include "hardware/camera_calibration.hpp"

namespace gv2r::hw::realsense {

struct RealsenseOptions {
  std::string serial;  ///< empty: the first device found
  int width = 640;
  int height = 480;
  int fps = 30;
  double frame_timeout_s = 2.0;  ///< wait_for_frames timeout
};

class RealsenseCamera : public RgbdCamera {
 public:
  /// Opens the device and starts colour + depth streams. Throws core::InputError when the
  /// calibration names another camera, std::runtime_error (rs2::error) when the device cannot
  /// be opened with these settings.
  RealsenseCamera(const CameraCalibration& calibration, RealsenseOptions options = {});
  ~RealsenseCamera() override;
  RealsenseCamera(const RealsenseCamera&) = delete;
  RealsenseCamera& operator=(const RealsenseCamera&) = delete;

  RgbdFrame capture() override;
  core::Intrinsics intrinsics() const override;
  core::Pose T_base_camera() const override;
  std::string serial() const;

 private:
  struct Device;
  std::unique_ptr<Device> device_;
};

}  // namespace gv2r::hw::realsense
