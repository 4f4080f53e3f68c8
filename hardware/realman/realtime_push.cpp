#include "hardware/realman/realtime_push.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "hardware/realman/tcp_connection.hpp"

namespace gv2r::hw::realman {

RealtimePush::RealtimePush(Snapshot snapshot) : snapshot_(std::move(snapshot)) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw ConnectionError(std::string("udp socket: ") + std::strerror(errno));
  thread_ = std::thread([this] { run(); });
}

RealtimePush::~RealtimePush() {
  shutdown();
  if (fd_ >= 0) ::close(fd_);
}

void RealtimePush::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

RealtimePushConfig RealtimePush::config() const {
  std::lock_guard lock(mutex_);
  return config_;
}

void RealtimePush::configure(const RealtimePushConfig& config) {
  {
    std::lock_guard lock(mutex_);
    config_ = config;
  }
  wake_.notify_all();
}

void RealtimePush::send_one(const RealtimePushConfig& config) {
  sockaddr_in target{};
  target.sin_family = AF_INET;
  target.sin_port = htons(static_cast<uint16_t>(config.port));
  if (::inet_pton(AF_INET, config.ip.c_str(), &target.sin_addr) != 1) return;
  const std::string bytes = snapshot_();
  // A datagram nobody listens for is lost, as on the controller's network: errors are ignored.
  if (::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
               reinterpret_cast<const sockaddr*>(&target), sizeof(target)) >= 0)
    ++sent_;
}

void RealtimePush::run() {
  std::unique_lock lock(mutex_);
  auto next = std::chrono::steady_clock::now();
  while (!stopping_) {
    const RealtimePushConfig config = config_;
    if (!config.enable) {
      wake_.wait(lock, [&] { return stopping_ || config_.enable; });
      next = std::chrono::steady_clock::now();
      continue;
    }
    lock.unlock();
    send_one(config);
    lock.lock();
    next += std::chrono::milliseconds(5 * config.cycle);
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    wake_.wait_until(lock, next, [&] { return stopping_; });
  }
}

}  // namespace gv2r::hw::realman
