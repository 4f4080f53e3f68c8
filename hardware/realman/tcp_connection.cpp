#include "hardware/realman/tcp_connection.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>

namespace gv2r::hw::realman {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point deadline_after(double timeout_s) {
  return Clock::now() +
         std::chrono::microseconds(static_cast<long long>(std::max(0.0, timeout_s) * 1e6));
}

// Milliseconds left until `deadline` for poll(), rounded up so a tiny remainder still waits.
int poll_ms_until(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  return static_cast<int>(std::ceil(std::chrono::duration<double, std::milli>(left).count()));
}

void set_non_blocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0)
    throw ConnectionError(std::string("cannot make the socket non-blocking: ") +
                          std::strerror(errno));
}

std::string errno_text(int error) { return std::strerror(error); }

// Waits for `events` on fd until the deadline; returns the revents (0 on timeout).
short wait_for(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd entry{fd, events, 0};
    const int ready = ::poll(&entry, 1, poll_ms_until(deadline));
    if (ready > 0) return entry.revents;
    if (ready == 0) return 0;
    if (errno != EINTR) return POLLERR;
  }
}

}  // namespace

TcpConnection::TcpConnection(UniqueFd fd) : fd_(std::move(fd)) {
  if (!fd_.valid()) throw ConnectionError("invalid socket descriptor");
  set_non_blocking(fd_.get());
  const int one = 1;
  ::setsockopt(fd_.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

TcpConnection TcpConnection::connect(const std::string& host, int port, double timeout_s) {
  const std::string where = host + ":" + std::to_string(port);
  if (port <= 0 || port > 65535) throw ConnectionError(where + ": port out of range 1-65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const int lookup = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (lookup != 0) throw ConnectionError(where + ": cannot resolve (" + gai_strerror(lookup) + ")");
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> addresses(found, &::freeaddrinfo);

  const auto deadline = deadline_after(timeout_s);
  std::string last_error = "no address";
  for (addrinfo* a = addresses.get(); a != nullptr; a = a->ai_next) {
    UniqueFd fd(::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol));
    if (!fd.valid()) {
      last_error = errno_text(errno);
      continue;
    }
    set_non_blocking(fd.get());
    if (::connect(fd.get(), a->ai_addr, a->ai_addrlen) == 0) return TcpConnection(std::move(fd));
    if (errno != EINPROGRESS) {
      last_error = errno_text(errno);
      continue;
    }
    const short revents = wait_for(fd.get(), POLLOUT, deadline);
    if (revents == 0) {
      last_error = "connect timed out after " + std::to_string(timeout_s) + " s";
      continue;
    }
    int error = 0;
    socklen_t length = sizeof(error);
    ::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &error, &length);
    if (error == 0) return TcpConnection(std::move(fd));
    last_error = errno_text(error);
  }
  throw ConnectionError(where + ": cannot connect (" + last_error + ")");
}

void TcpConnection::send_all(std::string_view bytes, double timeout_s) {
  if (!fd_.valid()) throw ConnectionError("send on a closed connection");
  const auto deadline = deadline_after(timeout_s);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_.get(), bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const short revents = wait_for(fd_.get(), POLLOUT, deadline);
      if (revents == 0) throw ConnectionError("send timed out");
      if (revents & (POLLERR | POLLHUP | POLLNVAL)) throw ConnectionError("connection lost");
      continue;
    }
    throw ConnectionError("send failed (" + errno_text(errno) + ")");
  }
}

TcpConnection::Received TcpConnection::receive_some(double timeout_s, std::size_t max_bytes) {
  Received result;
  if (!fd_.valid()) {
    result.status = ReceiveStatus::closed;
    result.error = "connection closed";
    return result;
  }
  const auto deadline = deadline_after(timeout_s);
  std::string buffer(max_bytes, '\0');
  for (;;) {
    const ssize_t n = ::recv(fd_.get(), buffer.data(), buffer.size(), 0);
    if (n > 0) {
      buffer.resize(static_cast<std::size_t>(n));
      result.status = ReceiveStatus::data;
      result.bytes = std::move(buffer);
      return result;
    }
    if (n == 0) {
      result.status = ReceiveStatus::closed;
      result.error = "peer closed the connection";
      return result;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      result.status = ReceiveStatus::closed;
      result.error = errno_text(errno);
      return result;
    }
    const short revents = wait_for(fd_.get(), POLLIN, deadline);
    if (revents == 0) {
      result.status = ReceiveStatus::timeout;
      return result;
    }
    // POLLHUP/POLLERR: the next recv reports the end of stream or the error.
  }
}

}  // namespace gv2r::hw::realman
