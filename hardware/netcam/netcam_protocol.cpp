#include "hardware/netcam/netcam_protocol.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

namespace gv2r::hw::netcam {
namespace {

constexpr const char* kRgbFormat = "bgr8";
constexpr const char* kDepthFormat = "float32_le_m";

// Reverses the bytes of every 4-byte word (float32 on a big-endian host).
void swap_words(char* data, std::size_t bytes) {
  for (std::size_t i = 0; i + 3 < bytes; i += 4) {
    std::swap(data[i], data[i + 3]);
    std::swap(data[i + 1], data[i + 2]);
  }
}

template <typename T>
T field(const Json& message, const char* key, const std::string& what) {
  const auto it = message.find(key);
  if (it == message.end()) throw NetcamProtocolError(what + ": missing field '" + key + "'");
  try {
    return it->get<T>();
  } catch (const Json::exception&) {
    throw NetcamProtocolError(what + ": field '" + key + "' has the wrong type");
  }
}

}  // namespace

std::string frame_line(const OrderedJson& message) { return message.dump() + "\r\n"; }

OrderedJson request(const std::string& name) { return OrderedJson{{"command", name}}; }

OrderedJson error_reply(const std::string& name, const std::string& message) {
  return OrderedJson{{"command", name}, {"error", message}};
}

OrderedJson camera_info_reply(const core::Intrinsics& intrinsics, const core::Pose& T_base_camera) {
  OrderedJson reply;
  reply["command"] = kGetCameraInfo;
  reply["width"] = intrinsics.width;
  reply["height"] = intrinsics.height;
  reply["fx"] = intrinsics.fx;
  reply["fy"] = intrinsics.fy;
  reply["cx"] = intrinsics.cx;
  reply["cy"] = intrinsics.cy;
  reply["T_base_camera"] = core::pose_to_row_major(T_base_camera);
  return reply;
}

CameraInfo decode_camera_info(const Json& reply) {
  const std::string what = kGetCameraInfo;
  CameraInfo info;
  info.intrinsics.width = field<int>(reply, "width", what);
  info.intrinsics.height = field<int>(reply, "height", what);
  info.intrinsics.fx = field<double>(reply, "fx", what);
  info.intrinsics.fy = field<double>(reply, "fy", what);
  info.intrinsics.cx = field<double>(reply, "cx", what);
  info.intrinsics.cy = field<double>(reply, "cy", what);
  if (info.intrinsics.width <= 0 || info.intrinsics.height <= 0 || !(info.intrinsics.fx > 0) ||
      !(info.intrinsics.fy > 0))
    throw NetcamProtocolError(what + ": the image size and focal lengths must be positive");
  const auto values = field<std::vector<double>>(reply, "T_base_camera", what);
  try {
    info.T_base_camera = core::pose_from_row_major(values, what + " T_base_camera");
  } catch (const std::exception& e) {
    throw NetcamProtocolError(e.what());
  }
  return info;
}

EncodedFrame encode_frame(const RgbdFrame& frame) {
  if (frame.rgb.type() != CV_8UC3 || frame.depth_m.type() != CV_32F ||
      frame.rgb.size() != frame.depth_m.size() || frame.rgb.empty())
    throw NetcamProtocolError(
        "capture_frame: the camera delivered no CV_8UC3 rgb + CV_32F depth of one size");
  const cv::Mat rgb = frame.rgb.isContinuous() ? frame.rgb : frame.rgb.clone();
  const cv::Mat depth = frame.depth_m.isContinuous() ? frame.depth_m : frame.depth_m.clone();
  const std::size_t rgb_bytes = rgb.total() * rgb.elemSize();
  const std::size_t depth_bytes = depth.total() * depth.elemSize();
  EncodedFrame encoded;
  encoded.header["command"] = kCaptureFrame;
  encoded.header["stamp_s"] = frame.stamp_s;
  encoded.header["width"] = rgb.cols;
  encoded.header["height"] = rgb.rows;
  encoded.header["rgb_format"] = kRgbFormat;
  encoded.header["depth_format"] = kDepthFormat;
  encoded.header["rgb_bytes"] = rgb_bytes;
  encoded.header["depth_bytes"] = depth_bytes;
  encoded.payload.resize(rgb_bytes + depth_bytes);
  std::memcpy(encoded.payload.data(), rgb.data, rgb_bytes);
  std::memcpy(encoded.payload.data() + rgb_bytes, depth.data, depth_bytes);
  if constexpr (std::endian::native == std::endian::big)
    swap_words(encoded.payload.data() + rgb_bytes, depth_bytes);
  return encoded;
}

FrameHeader decode_frame_header(const Json& header) {
  const std::string what = kCaptureFrame;
  FrameHeader decoded;
  decoded.stamp_s = field<double>(header, "stamp_s", what);
  decoded.width = field<int>(header, "width", what);
  decoded.height = field<int>(header, "height", what);
  decoded.rgb_bytes = field<std::size_t>(header, "rgb_bytes", what);
  decoded.depth_bytes = field<std::size_t>(header, "depth_bytes", what);
  if (field<std::string>(header, "rgb_format", what) != kRgbFormat)
    throw NetcamProtocolError(what + ": rgb_format must be '" + kRgbFormat + "'");
  if (field<std::string>(header, "depth_format", what) != kDepthFormat)
    throw NetcamProtocolError(what + ": depth_format must be '" + kDepthFormat + "'");
  if (decoded.width <= 0 || decoded.height <= 0 || decoded.width > 16384 || decoded.height > 16384)
    throw NetcamProtocolError(what + ": image size " + std::to_string(decoded.width) + "x" +
                              std::to_string(decoded.height) + " out of range");
  const std::size_t pixels = static_cast<std::size_t>(decoded.width) * decoded.height;
  if (decoded.rgb_bytes != 3 * pixels || decoded.depth_bytes != 4 * pixels)
    throw NetcamProtocolError(what + ": rgb_bytes / depth_bytes do not match " +
                              std::to_string(decoded.width) + "x" + std::to_string(decoded.height));
  return decoded;
}

RgbdFrame decode_frame(const FrameHeader& header, std::string_view payload) {
  if (payload.size() != header.payload_bytes())
    throw NetcamProtocolError("capture_frame: payload has " + std::to_string(payload.size()) +
                              " bytes, the header announced " +
                              std::to_string(header.payload_bytes()));
  RgbdFrame frame;
  frame.stamp_s = header.stamp_s;
  frame.rgb.create(header.height, header.width, CV_8UC3);
  frame.depth_m.create(header.height, header.width, CV_32F);
  std::memcpy(frame.rgb.data, payload.data(), header.rgb_bytes);
  std::memcpy(frame.depth_m.data, payload.data() + header.rgb_bytes, header.depth_bytes);
  if constexpr (std::endian::native == std::endian::big)
    swap_words(reinterpret_cast<char*>(frame.depth_m.data), header.depth_bytes);
  return frame;
}

std::string reply_error(const Json& reply, const std::string& expected_command) {
  if (!reply.is_object() || !reply.contains("command") || !reply["command"].is_string() ||
      reply["command"].get<std::string>() != expected_command)
    throw NetcamProtocolError("expected a reply to '" + expected_command +
                              "', got: " + reply.dump().substr(0, 120));
  const auto it = reply.find("error");
  if (it == reply.end()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

}  // namespace gv2r::hw::netcam
