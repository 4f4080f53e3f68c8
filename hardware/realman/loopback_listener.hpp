#pragma once
// A listening TCP socket bound to the loopback interface only (127.0.0.1). Used by the RM
// controller emulator, which must never be reachable from another machine.

#include <optional>
#include <string>

#include "hardware/realman/tcp_connection.hpp"
#include "hardware/realman/unique_fd.hpp"

namespace gv2r::hw::realman {

class LoopbackListener {
 public:
  /// Binds `address`:`port` and listens. `address` must be "127.0.0.1" or "localhost"
  /// (anything else throws core::InputError: the emulator is loopback-only). port 0 picks a
  /// free port (see port()). Throws ConnectionError when the port cannot be bound.
  LoopbackListener(const std::string& address, int port);

  /// The bound port.
  int port() const { return port_; }
  /// Waits up to timeout_s for a client; nullopt on timeout.
  std::optional<TcpConnection> accept(double timeout_s);
  /// Stops listening: later connection attempts are refused.
  void close() noexcept { fd_.reset(); }
  /// Refuses later connection attempts at once while keeping the descriptor (safe while
  /// another thread waits in accept(); close() it from that thread).
  void stop_accepting() noexcept;
  bool is_open() const { return fd_.valid(); }

 private:
  UniqueFd fd_;
  int port_ = 0;
};

}  // namespace gv2r::hw::realman
