// UNTESTED HERE (no librealsense2 on the development machines): compiled only with
// -DGV2R_WITH_REALSENSE=ON. See realsense_camera.hpp.

#include "hardware/realsense/realsense_camera.hpp"

#include <cmath>
#include <iostream>
#include <librealsense2/rs.hpp>
#include <opencv2/core.hpp>

#include "core/common/error.hpp"

namespace gv2r::hw::realsense {

struct RealsenseCamera::Device {
  rs2::pipeline pipeline;
  rs2::align align_to_color{RS2_STREAM_COLOR};
  rs2::pipeline_profile profile;
  core::Intrinsics intrinsics;
  core::Pose T_base_camera = core::Pose::Identity();
  float depth_scale_m = 0.001f;
  std::string serial;
  unsigned timeout_ms = 2000;
};

RealsenseCamera::RealsenseCamera(const CameraCalibration& calibration, RealsenseOptions options)
    : device_(std::make_unique<Device>()) {
  rs2::config config;
  if (!options.serial.empty()) config.enable_device(options.serial);
  config.enable_stream(RS2_STREAM_COLOR, options.width, options.height, RS2_FORMAT_BGR8,
                       options.fps);
  config.enable_stream(RS2_STREAM_DEPTH, options.width, options.height, RS2_FORMAT_Z16,
                       options.fps);
  device_->profile = device_->pipeline.start(config);
  rs2::device device = device_->profile.get_device();
  device_->serial = device.get_info(RS2_CAMERA_INFO_SERIAL_NUMBER);
  if (!calibration.camera_serial.empty() && calibration.camera_serial != device_->serial) {
    device_->pipeline.stop();
    throw core::InputError("calibration file: camera_serial " + calibration.camera_serial +
                           " does not match the connected RealSense " + device_->serial);
  }
  device_->depth_scale_m = device.first<rs2::depth_sensor>().get_depth_scale();

  const rs2_intrinsics color = device_->profile.get_stream(RS2_STREAM_COLOR)
                                   .as<rs2::video_stream_profile>()
                                   .get_intrinsics();
  device_->intrinsics.width = color.width;
  device_->intrinsics.height = color.height;
  device_->intrinsics.fx = color.fx;
  device_->intrinsics.fy = color.fy;
  device_->intrinsics.cx = color.ppx;
  device_->intrinsics.cy = color.ppy;
  for (float coefficient : color.coeffs)
    if (std::abs(coefficient) > 1e-6f) {
      std::cerr << "genvid2robot: realsense: warning: colour distortion coefficients are not "
                   "zero; the pipeline's pinhole model ignores them\n";
      break;
    }
  device_->T_base_camera = calibration.T_base_camera;
  device_->timeout_ms = static_cast<unsigned>(std::lround(options.frame_timeout_s * 1000.0));
}

RealsenseCamera::~RealsenseCamera() {
  try {
    device_->pipeline.stop();
  } catch (...) {
  }
}

RgbdFrame RealsenseCamera::capture() {
  rs2::frameset frames = device_->pipeline.wait_for_frames(device_->timeout_ms);
  frames = device_->align_to_color.process(frames);
  rs2::video_frame color = frames.get_color_frame();
  rs2::depth_frame depth = frames.get_depth_frame();
  if (!color || !depth) throw std::runtime_error("realsense: frameset without colour or depth");

  RgbdFrame frame;
  frame.stamp_s = color.get_timestamp() / 1000.0;
  // Wrap the SDK buffers (valid while the frames live), then copy out.
  const cv::Mat bgr(color.get_height(), color.get_width(), CV_8UC3,
                    const_cast<void*>(color.get_data()),
                    static_cast<size_t>(color.get_stride_in_bytes()));
  frame.rgb = bgr.clone();
  const cv::Mat z16(depth.get_height(), depth.get_width(), CV_16UC1,
                    const_cast<void*>(depth.get_data()),
                    static_cast<size_t>(depth.get_stride_in_bytes()));
  z16.convertTo(frame.depth_m, CV_32F, device_->depth_scale_m);  // 0 stays 0 = no measurement
  return frame;
}

core::Intrinsics RealsenseCamera::intrinsics() const { return device_->intrinsics; }
core::Pose RealsenseCamera::T_base_camera() const { return device_->T_base_camera; }
std::string RealsenseCamera::serial() const { return device_->serial; }

}  // namespace gv2r::hw::realsense
