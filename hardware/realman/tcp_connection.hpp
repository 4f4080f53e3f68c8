#pragma once
// A connected TCP stream socket with deadlines: non-blocking descriptor, every wait done
// with poll(), SIGPIPE suppressed (MSG_NOSIGNAL), Nagle off (small command messages).

#include <stdexcept>
#include <string>
#include <string_view>

#include "hardware/realman/unique_fd.hpp"

namespace gv2r::hw::realman {

/// A socket-level failure: cannot connect, send failed or timed out, the peer closed.
class ConnectionError : public std::runtime_error {
 public:
  explicit ConnectionError(const std::string& message) : std::runtime_error(message) {}
};

class TcpConnection {
 public:
  /// Connects to host:port (numeric IPv4/IPv6 address or host name) within timeout_s.
  /// Throws ConnectionError naming host:port and the reason.
  static TcpConnection connect(const std::string& host, int port, double timeout_s);

  /// Adopts an already connected socket (made non-blocking here).
  explicit TcpConnection(UniqueFd fd);
  TcpConnection(TcpConnection&&) noexcept = default;
  TcpConnection& operator=(TcpConnection&&) noexcept = default;

  bool is_open() const { return fd_.valid(); }
  /// Sends every byte within timeout_s. Throws ConnectionError on error, timeout or when closed.
  void send_all(std::string_view bytes, double timeout_s);

  enum class ReceiveStatus { data, timeout, closed };
  struct Received {
    ReceiveStatus status = ReceiveStatus::timeout;
    std::string bytes;  ///< what arrived (status == data)
    std::string error;  ///< why the stream ended (status == closed): "peer closed" or errno text
  };
  /// Waits up to timeout_s for bytes and returns what is available (at most max_bytes).
  /// Never throws: a closed or failed stream is reported as ReceiveStatus::closed.
  Received receive_some(double timeout_s, std::size_t max_bytes = 65536);

  /// Closes the socket now.
  void close() noexcept { fd_.reset(); }

 private:
  UniqueFd fd_;
};

}  // namespace gv2r::hw::realman
