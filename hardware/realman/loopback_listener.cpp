#include "hardware/realman/loopback_listener.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/common/error.hpp"

namespace gv2r::hw::realman {

LoopbackListener::LoopbackListener(const std::string& address, int port) {
  core::require_input(address == "127.0.0.1" || address == "localhost",
                      "emulator bind address '" + address +
                          "': refused, the RM emulator listens on 127.0.0.1 only");
  core::require_input(port >= 0 && port <= 65535,
                      "emulator port " + std::to_string(port) + ": out of range 0-65535");
  fd_ = UniqueFd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!fd_.valid()) throw ConnectionError(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd_.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in bind_address{};
  bind_address.sin_family = AF_INET;
  bind_address.sin_port = htons(static_cast<uint16_t>(port));
  bind_address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(&bind_address), sizeof(bind_address)) !=
      0)
    throw ConnectionError("127.0.0.1:" + std::to_string(port) + ": cannot bind (" +
                          std::strerror(errno) + ")");
  if (::listen(fd_.get(), 4) != 0)
    throw ConnectionError(std::string("listen: ") + std::strerror(errno));
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

std::optional<TcpConnection> LoopbackListener::accept(double timeout_s) {
  if (!fd_.valid()) return std::nullopt;
  pollfd entry{fd_.get(), POLLIN, 0};
  const int ready = ::poll(&entry, 1, static_cast<int>(std::ceil(std::max(0.0, timeout_s) * 1e3)));
  if (ready <= 0) return std::nullopt;
  UniqueFd client(::accept4(fd_.get(), nullptr, nullptr, SOCK_CLOEXEC));
  if (!client.valid()) return std::nullopt;
  return TcpConnection(std::move(client));
}

void LoopbackListener::stop_accepting() noexcept {
  if (fd_.valid()) ::shutdown(fd_.get(), SHUT_RDWR);
}

}  // namespace gv2r::hw::realman
