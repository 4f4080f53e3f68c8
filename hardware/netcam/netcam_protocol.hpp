#pragma once
// The "netcam" protocol: RGB-D frames (and a few emulator-only queries) over a loopback TCP
// connection, so that a camera living in another process (the twin behind
// `genvid2robot sim serve-rm`) can be used by the real backend (`camera=sim`). It is NOT a
// RealMan protocol and runs on its own port, so the RealMan port stays protocol-faithful.
//
// Framing: every request and every reply header is one compact JSON object followed by
// "\r\n" (like the RealMan protocol; a compact dump never contains a raw newline). A reply
// header may announce a binary payload that follows the "\r\n" immediately.
//
//   -> {"command":"get_camera_info"}
//   <- {"command":"get_camera_info","width":640,"height":480,"fx":..,"fy":..,"cx":..,"cy":..,
//       "T_base_camera":[16 numbers, row-major, metres]}
//   -> {"command":"capture_frame"}
//   <- {"command":"capture_frame","stamp_s":0.52,"width":640,"height":480,
//       "rgb_format":"bgr8","depth_format":"float32_le_m","rgb_bytes":921600,
//       "depth_bytes":1228800}\r\n<rgb_bytes bytes><depth_bytes bytes>
//      rgb: width*height*3 bytes, row-major, B,G,R per pixel (OpenCV's order);
//      depth: width*height IEEE-754 float32 little-endian, metres, row-major, 0 = invalid.
//   -> {"command":<any other name>, ...}  answered by a query handler registered on the
//      server (e.g. the twin's "get_task_outcome"); JSON only.
//   Any failure: {"command":<name>,"error":"<one line>"} and no payload.
//
// Units: metres, pixels, seconds (stamp_s is the camera's own clock, simulated time for the
// twin).

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"
#include "hardware/camera.hpp"

namespace gv2r::hw::netcam {

/// A reply or payload that does not follow the protocol.
class NetcamProtocolError : public std::runtime_error {
 public:
  explicit NetcamProtocolError(const std::string& message) : std::runtime_error(message) {}
};

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

inline constexpr const char* kGetCameraInfo = "get_camera_info";
inline constexpr const char* kCaptureFrame = "capture_frame";

/// One framed message: compact JSON + "\r\n".
std::string frame_line(const OrderedJson& message);
/// {"command":name}.
OrderedJson request(const std::string& name);
/// {"command":name,"error":message}.
OrderedJson error_reply(const std::string& name, const std::string& message);

/// The get_camera_info reply and its decoder (throws NetcamProtocolError naming the field).
OrderedJson camera_info_reply(const core::Intrinsics& intrinsics, const core::Pose& T_base_camera);
struct CameraInfo {
  core::Intrinsics intrinsics;
  core::Pose T_base_camera = core::Pose::Identity();
};
CameraInfo decode_camera_info(const Json& reply);

/// The capture_frame header and the payload bytes of `frame` (rgb CV_8UC3, depth_m CV_32F of
/// the same size). Throws NetcamProtocolError when the frame has another type or size.
struct EncodedFrame {
  OrderedJson header;
  std::string payload;  ///< rgb bytes then depth bytes
};
EncodedFrame encode_frame(const RgbdFrame& frame);

/// What a capture_frame header announces.
struct FrameHeader {
  double stamp_s = 0.0;
  int width = 0, height = 0;
  std::size_t rgb_bytes = 0, depth_bytes = 0;
  std::size_t payload_bytes() const { return rgb_bytes + depth_bytes; }
};
/// Checks formats and that the byte counts match the size. Throws NetcamProtocolError.
FrameHeader decode_frame_header(const Json& header);
/// Builds the frame from the payload (exactly header.payload_bytes() bytes).
RgbdFrame decode_frame(const FrameHeader& header, std::string_view payload);

/// The "error" of a reply, or "" when it has none. Throws NetcamProtocolError when the reply
/// answers another command than `expected_command`.
std::string reply_error(const Json& reply, const std::string& expected_command);

}  // namespace gv2r::hw::netcam
