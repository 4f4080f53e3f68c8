#pragma once
// A bare client of the RM controller emulator for its tests: sends raw lines, reads framed
// JSON messages.

#include <chrono>
#include <optional>
#include <string>

#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "hardware/realman/tcp_connection.hpp"

namespace gv2r::hw::realman::testing {

class RawClient {
 public:
  explicit RawClient(int port) : connection_(TcpConnection::connect("127.0.0.1", port, 1.0)) {}
  void send(const std::string& line) { connection_.send_all(line + "\r\n", 1.0); }
  /// The next message, or nullopt after timeout_s (or when the connection closed).
  std::optional<Json> next(double timeout_s = 1.0) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
    for (;;) {
      if (auto text = framer_.next()) return Json::parse(*text);
      const double left =
          std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) return std::nullopt;
      auto received = connection_.receive_some(left);
      if (received.status == TcpConnection::ReceiveStatus::closed) {
        closed_ = true;
        return std::nullopt;
      }
      if (received.status == TcpConnection::ReceiveStatus::data) framer_.feed(received.bytes);
    }
  }
  /// Whether the emulator closed the connection (seen by next()).
  bool closed() const { return closed_; }
  TcpConnection& connection() { return connection_; }

 private:
  TcpConnection connection_;
  JsonFramer framer_;
  bool closed_ = false;
};

}  // namespace gv2r::hw::realman::testing
