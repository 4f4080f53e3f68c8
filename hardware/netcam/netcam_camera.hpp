#pragma once
// Client side of the netcam protocol (hardware/netcam/netcam_protocol.hpp): a hw::RgbdCamera
// whose frames come from a NetcamServer in another process, e.g. the twin's camera behind
// `genvid2robot sim serve-rm` (the real backend's `camera=sim`), and one-off queries such as
// the twin's emulator-only "get_task_outcome" (for tests and evaluation, never the pipeline).

#include <optional>
#include <stdexcept>
#include <string>

#include "hardware/camera.hpp"
#include "hardware/netcam/netcam_protocol.hpp"
#include "hardware/realman/tcp_connection.hpp"

namespace gv2r::hw::netcam {

/// The server cannot be reached, did not answer in time, answered with an error or broke the
/// protocol. The message names host:port and the request.
class NetcamError : public std::runtime_error {
 public:
  explicit NetcamError(const std::string& message) : std::runtime_error(message) {}
};

struct NetcamClientOptions {
  std::string host = "127.0.0.1";
  int port = 8081;
  double connect_timeout_s = 3.0;
  /// Longest wait for one reply; the twin's first frame also creates its GL context.
  double reply_timeout_s = 10.0;
};

/// One connection to a NetcamServer. Not thread-safe (one caller at a time).
class NetcamClient {
 public:
  /// Connects. Throws NetcamError.
  explicit NetcamClient(NetcamClientOptions options);
  const NetcamClientOptions& options() const { return options_; }
  /// Sends `request` and returns its JSON reply (no payload). Throws NetcamError on a
  /// transport failure, a protocol violation or an "error" reply.
  Json query(const OrderedJson& request);
  /// capture_frame: header + payload. Throws NetcamError.
  RgbdFrame capture_frame();

 private:
  std::string where() const;
  Json read_header(const std::string& command);
  std::string read_bytes(std::size_t count, const std::string& command);
  void send(const OrderedJson& request, const std::string& command);
  [[noreturn]] void fail(const std::string& command, const std::string& reason);

  NetcamClientOptions options_;
  std::optional<realman::TcpConnection> connection_;
  std::string buffer_;  ///< received bytes not consumed yet
};

/// The camera of a NetcamServer: intrinsics and T_base_camera are read once at construction
/// (get_camera_info), capture() fetches a frame per call. Throws NetcamError.
class NetcamCamera : public RgbdCamera {
 public:
  explicit NetcamCamera(NetcamClientOptions options);
  RgbdFrame capture() override;
  core::Intrinsics intrinsics() const override { return info_.intrinsics; }
  core::Pose T_base_camera() const override { return info_.T_base_camera; }

 private:
  NetcamClient client_;
  CameraInfo info_;
};

/// Connects, sends one request and returns the reply (e.g. {"command":"get_task_outcome"}).
/// Throws NetcamError.
Json netcam_query(const NetcamClientOptions& options, const OrderedJson& request);

}  // namespace gv2r::hw::netcam
