#pragma once
// Serves any hw::RgbdCamera over the netcam protocol (hardware/netcam/netcam_protocol.hpp)
// on 127.0.0.1 only, plus extra JSON queries registered by name (e.g. the twin's
// "get_task_outcome" for evaluation). Several clients at once (the real backend's camera keeps
// its connection open while an evaluator queries), each on its own thread, requests of one
// client answered in order; the camera and the handlers are called one at a time.
//
// The camera and the query handlers are called from the connection threads (never two at
// once): when other threads use the same resources (the RM emulator driving the same twin),
// they must lock.

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hardware/camera.hpp"
#include "hardware/netcam/netcam_protocol.hpp"
#include "hardware/realman/loopback_listener.hpp"

namespace gv2r::hw::netcam {

/// Answers one extra request (its whole JSON object); the reply must carry "command" equal to
/// the request's. An exception becomes {"command":..,"error":what()}.
using QueryHandler = std::function<OrderedJson(const Json& request)>;

struct NetcamServerOptions {
  std::string bind_address = "127.0.0.1";  ///< anything but loopback is refused
  int port = 0;                            ///< 0: a free port (see NetcamServer::port())
  std::map<std::string, QueryHandler> queries;
  double send_timeout_s = 5.0;  ///< a reply that cannot be sent in this time drops the client
};

class NetcamServer {
 public:
  /// Starts listening and serving at once. Throws core::InputError for a non-loopback address
  /// or a query named like a built-in command, realman::ConnectionError when the port cannot
  /// be bound. `camera` must outlive the server.
  NetcamServer(RgbdCamera& camera, NetcamServerOptions options = {});
  ~NetcamServer();
  NetcamServer(const NetcamServer&) = delete;
  NetcamServer& operator=(const NetcamServer&) = delete;

  int port() const { return port_; }
  /// Names of the requests received, in order (malformed ones as "<malformed>").
  std::vector<std::string> received_names() const;
  /// Stops the server thread (also done by the destructor).
  void shutdown();

 private:
  void run();
  void serve(realman::TcpConnection connection);
  /// The reply bytes (header line and payload) for one request text.
  std::string answer(const std::string& text);

  RgbdCamera& camera_;
  NetcamServerOptions options_;
  realman::LoopbackListener listener_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;  // guards received_
  std::vector<std::string> received_;
  std::mutex calls_mutex_;  // one camera / handler call at a time
  std::thread thread_;      // accepts, starts and reaps the connection threads
  struct ConnectionThread {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<ConnectionThread> connection_threads_;
};

}  // namespace gv2r::hw::netcam
