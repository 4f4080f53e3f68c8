#include "hardware/netcam/netcam_camera.hpp"

#include <chrono>

namespace gv2r::hw::netcam {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_left(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

}  // namespace

NetcamClient::NetcamClient(NetcamClientOptions options) : options_(std::move(options)) {
  try {
    connection_.emplace(
        realman::TcpConnection::connect(options_.host, options_.port, options_.connect_timeout_s));
  } catch (const realman::ConnectionError& e) {
    throw NetcamError(std::string("netcam: cannot connect to ") + e.what());
  }
}

std::string NetcamClient::where() const {
  return options_.host + ":" + std::to_string(options_.port);
}

void NetcamClient::fail(const std::string& command, const std::string& reason) {
  if (connection_) connection_->close();
  buffer_.clear();
  throw NetcamError("netcam " + where() + " " + command + ": " + reason);
}

void NetcamClient::send(const OrderedJson& request, const std::string& command) {
  if (!connection_ || !connection_->is_open()) fail(command, "not connected");
  try {
    connection_->send_all(frame_line(request), options_.reply_timeout_s);
  } catch (const realman::ConnectionError& e) {
    fail(command, std::string("sending failed (") + e.what() + ")");
  }
}

std::string NetcamClient::read_bytes(std::size_t count, const std::string& command) {
  const auto deadline = Clock::now() + std::chrono::microseconds(
                                           static_cast<long long>(options_.reply_timeout_s * 1e6));
  while (buffer_.size() < count) {
    const double left_s = seconds_left(deadline);
    if (left_s <= 0.0) fail(command, "payload incomplete after the reply timeout");
    auto received = connection_->receive_some(left_s, 1 << 20);
    if (received.status == realman::TcpConnection::ReceiveStatus::closed)
      fail(command, "connection lost (" + received.error + ")");
    buffer_ += received.bytes;
  }
  std::string bytes = buffer_.substr(0, count);
  buffer_.erase(0, count);
  return bytes;
}

Json NetcamClient::read_header(const std::string& command) {
  const auto deadline = Clock::now() + std::chrono::microseconds(
                                           static_cast<long long>(options_.reply_timeout_s * 1e6));
  std::size_t end = std::string::npos;
  while ((end = buffer_.find('\n')) == std::string::npos) {
    if (buffer_.size() > (1 << 20)) fail(command, "reply header longer than 1 MiB");
    const double left_s = seconds_left(deadline);
    if (left_s <= 0.0) fail(command, "no reply within the reply timeout");
    auto received = connection_->receive_some(left_s);
    if (received.status == realman::TcpConnection::ReceiveStatus::closed)
      fail(command, "connection lost (" + received.error + ")");
    buffer_ += received.bytes;
  }
  const std::string line = buffer_.substr(0, end + 1);
  buffer_.erase(0, end + 1);
  Json reply;
  try {
    reply = Json::parse(line);
    const std::string error = reply_error(reply, command);
    if (!error.empty()) fail(command, "the server reports: " + error);
  } catch (const Json::exception&) {
    // parse_error, or out_of_range for a number beyond double.
    fail(command, "malformed reply header: " + line.substr(0, 120));
  } catch (const NetcamProtocolError& e) {
    fail(command, e.what());
  }
  return reply;
}

Json NetcamClient::query(const OrderedJson& request) {
  const std::string command = request.value("command", "");
  send(request, command);
  return read_header(command);
}

RgbdFrame NetcamClient::capture_frame() {
  send(request(kCaptureFrame), kCaptureFrame);
  const Json header_json = read_header(kCaptureFrame);
  FrameHeader header;
  try {
    header = decode_frame_header(header_json);
  } catch (const NetcamProtocolError& e) {
    fail(kCaptureFrame, e.what());
  }
  const std::string payload = read_bytes(header.payload_bytes(), kCaptureFrame);
  return decode_frame(header, payload);
}

NetcamCamera::NetcamCamera(NetcamClientOptions options) : client_(std::move(options)) {
  const Json reply = client_.query(request(kGetCameraInfo));
  try {
    info_ = decode_camera_info(reply);
  } catch (const NetcamProtocolError& e) {
    throw NetcamError("netcam " + client_.options().host + ":" +
                      std::to_string(client_.options().port) + " " + e.what());
  }
}

RgbdFrame NetcamCamera::capture() {
  RgbdFrame frame = client_.capture_frame();
  if (frame.rgb.cols != info_.intrinsics.width || frame.rgb.rows != info_.intrinsics.height)
    throw NetcamError("netcam capture_frame: frame size " + std::to_string(frame.rgb.cols) + "x" +
                      std::to_string(frame.rgb.rows) + " differs from the camera info " +
                      std::to_string(info_.intrinsics.width) + "x" +
                      std::to_string(info_.intrinsics.height));
  return frame;
}

Json netcam_query(const NetcamClientOptions& options, const OrderedJson& request) {
  NetcamClient client(options);
  return client.query(request);
}

}  // namespace gv2r::hw::netcam
