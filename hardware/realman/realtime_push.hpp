#pragma once
// The controller's UDP real-time state push as the RM controller emulator sends it: one JSON
// datagram ("state":"realtime_arm_joint_state") every `cycle` x 5 ms to the configured
// ip:port, while enabled. The emulator is loopback-only, so the only target accepted is
// 127.0.0.1 (set_realtime_push with another ip is refused by the emulator).

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace gv2r::hw::realman {

/// The push configuration, as get_realtime_push reports it and set_realtime_push changes it.
struct RealtimePushConfig {
  int cycle = 1;        ///< period in multiples of 5 ms (1..100)
  bool enable = false;  ///< the emulator starts with the push off (nothing is sent unasked)
  int port = 8089;
  std::string ip = "127.0.0.1";
  int force_coordinate = -1;  ///< -1: no force sensor
  nlohmann::ordered_json custom = nlohmann::ordered_json::object();
};

class RealtimePush {
 public:
  /// The bytes of one datagram, built when it is sent.
  using Snapshot = std::function<std::string()>;

  explicit RealtimePush(Snapshot snapshot);
  ~RealtimePush();
  RealtimePush(const RealtimePush&) = delete;
  RealtimePush& operator=(const RealtimePush&) = delete;

  RealtimePushConfig config() const;
  /// Replaces the configuration (validated by the caller); takes effect at the next cycle.
  void configure(const RealtimePushConfig& config);
  /// Datagrams sent so far.
  std::size_t sent() const { return sent_; }
  void shutdown();

 private:
  void run();
  void send_one(const RealtimePushConfig& config);

  Snapshot snapshot_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  RealtimePushConfig config_;
  bool stopping_ = false;
  std::atomic<std::size_t> sent_{0};
  int fd_ = -1;
  std::thread thread_;
};

}  // namespace gv2r::hw::realman
