// A third-party client of `genvid2robot sim serve-rm`, written from RealMan's JSON protocol
// documentation alone (plain POSIX sockets and nlohmann::json, none of the project's client
// code): the SDK's connect handshake, the UDP state push, a blocking movej and its completion
// report, 50 streamed movej_canfd steps, the gripper, stop, an out-of-limit refusal and an
// unknown command, with an idle second connection open throughout.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include "serve_process.hpp"

namespace gv2r::sim {
namespace {

using nlohmann::json;

// One TCP connection to the controller: commands end with "\r\n", replies are JSON objects
// ending with "\r\n".
class ControllerLink {
 public:
  explicit ControllerLink(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  }
  ~ControllerLink() { ::close(fd_); }
  bool connected() const { return connected_; }
  void send(const json& command) {
    const std::string line = command.dump() + "\r\n";
    ASSERT_EQ(::send(fd_, line.data(), line.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(line.size()));
  }
  /// The next reply, nullopt after timeout_s.
  std::optional<json> receive(double timeout_s = 5.0) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
    for (;;) {
      const std::size_t end = buffer_.find("\r\n");
      if (end != std::string::npos) {
        const std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 2);
        if (line.empty()) continue;
        return json::parse(line);
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd entry{fd_, POLLIN, 0};
      if (::poll(&entry, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char chunk[4096];
      const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }
  /// Sends `command` and returns its first reply.
  json ask(const json& command) {
    send(command);
    const auto reply = receive();
    if (!reply) throw std::runtime_error("no reply to " + command.dump());
    return *reply;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  std::string buffer_;
};

std::vector<long long> joints_of(const json& array) { return array.get<std::vector<long long>>(); }

// The SDK's connect: these three commands, in this order, each must be answered.
void handshake(ControllerLink& link) {
  const json info = link.ask({{"command", "get_arm_software_info"}});
  EXPECT_TRUE(info.contains("Product_version")) << info;
  EXPECT_TRUE(info["ctrl_info"].is_object()) << info;
  const json trajectory = link.ask({{"command", "get_arm_current_trajectory"}});
  EXPECT_EQ(trajectory["state"], "arm_current_trajectory") << trajectory;
  EXPECT_EQ(trajectory["data"].size(), 7u) << trajectory;
  const json push = link.ask({{"command", "get_realtime_push"}});
  EXPECT_EQ(push["command"], "get_realtime_push") << push;
  for (const char* key : {"cycle", "enable", "port", "ip"})
    EXPECT_TRUE(push.contains(key)) << key << " in " << push;
}

// Binds a UDP port on 127.0.0.1, asks for the push there and returns one datagram.
json one_pushed_state(ControllerLink& link) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  socklen_t length = sizeof(address);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  const json set = link.ask({{"command", "set_realtime_push"},
                             {"cycle", 2},
                             {"enable", true},
                             {"port", ntohs(address.sin_port)},
                             {"ip", "127.0.0.1"}});
  EXPECT_EQ(set, json::parse(R"({"command":"set_realtime_push","state":true})"));
  pollfd entry{fd, POLLIN, 0};
  json state;
  if (::poll(&entry, 1, 2000) > 0) {
    char buffer[65536];
    const ssize_t n = ::recv(fd, buffer, sizeof(buffer), 0);
    if (n > 0) state = json::parse(std::string(buffer, static_cast<std::size_t>(n)));
  }
  ::close(fd);
  link.ask({{"command", "set_realtime_push"}, {"enable", false}});
  return state;
}

// 50 streamed steps of 0.2 degree on joint 1 from `q`, one per 20 ms; Gen 2 answers each.
// Returns the joints afterwards.
std::vector<long long> stream_fifty_steps(ControllerLink& link, std::vector<long long> step) {
  for (int k = 0; k < 50; ++k) {
    step[0] += 200;
    const json reply = link.ask({{"command", "movej_canfd"}, {"joint", step}, {"follow", false}});
    EXPECT_EQ(reply["state"], "joint_state") << reply;
    EXPECT_EQ(reply["arm_err"], 0) << "step " << k << ": " << reply;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return joints_of(link.ask({{"command", "get_joint_degree"}})["joint"]);
}

// Gripper: pick (blocking: ack then the gripper's trajectory state), its state, open.
void pick_and_open(ControllerLink& link) {
  link.send({{"command", "set_gripper_pick_on"}, {"speed", 500}, {"force", 200}, {"block", true}});
  EXPECT_EQ((*link.receive())["state"], true);
  EXPECT_EQ((*link.receive(10.0))["device"], 1);
  const json closed = link.ask({{"command", "get_gripper_state"}});
  EXPECT_LT(closed["actpos"].get<int>(), 100) << closed;
  link.send({{"command", "set_gripper_position"}, {"position", 1000}, {"block", true}});
  EXPECT_EQ((*link.receive())["state"], true);
  EXPECT_EQ((*link.receive(10.0))["device"], 1);
  EXPECT_GT(link.ask({{"command", "get_gripper_state"}})["actpos"].get<int>(), 900);
}

TEST(ThirdPartyClient, DrivesTheServedTwinAsRealMansSdkWould) {
  ServeProcess serve({"sim", "serve-rm", "--task", "lifting", "--seed", "3", "--port", "0",
                      "--timeout", "120", "--set", "sim.image_width=160", "--set",
                      "sim.image_height=120"});
  const std::string ready = serve.line();
  std::smatch match;
  ASSERT_TRUE(std::regex_search(ready, match, std::regex("RealMan JSON on 127\\.0\\.0\\.1:(\\d+)")))
      << ready;
  const int port = std::stoi(match[1]);
  ControllerLink idle(port);  // connected, never sends: must lock no one out
  ControllerLink link(port);
  ASSERT_TRUE(idle.connected() && link.connected());
  handshake(link);

  const json start = link.ask({{"command", "get_current_arm_state"}});
  ASSERT_EQ(start["state"], "current_arm_state") << start;
  std::vector<long long> q = joints_of(start["arm_state"]["joint"]);
  ASSERT_EQ(q.size(), 7u);
  const json pushed = one_pushed_state(link);
  ASSERT_EQ(pushed["state"], "realtime_arm_joint_state") << pushed;
  const auto pushed_q = joints_of(pushed["joint_status"]["joint_position"]);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(pushed_q[i], q[i], 50) << "joint " << i + 1;

  // Blocking movej: receive_state, then the completion report the SDK waits for.
  std::vector<long long> target = q;
  target[0] += 15000;
  target[3] -= 8000;
  link.send(
      {{"command", "movej"}, {"joint", target}, {"v", 30}, {"r", 0}, {"trajectory_connect", 0}});
  EXPECT_EQ(*link.receive(), json::parse(R"({"command":"movej","receive_state":true})"));
  const auto done = link.receive(30.0);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ((*done)["state"], "current_trajectory_state");
  EXPECT_EQ((*done)["trajectory_state"], true);
  EXPECT_EQ((*done)["device"], 0);
  q = joints_of(link.ask({{"command", "get_joint_degree"}})["joint"]);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(q[i], target[i], 600) << "joint " << i + 1;

  const auto streamed = stream_fifty_steps(link, q);
  EXPECT_NEAR(streamed[0], q[0] + 10000, 1500);  // 10 degrees, less the tracking lag
  pick_and_open(link);

  EXPECT_EQ(link.ask({{"command", "set_arm_stop"}}),
            json::parse(R"({"command":"set_arm_stop","arm_stop":true})"));

  // Out of limit (joint 2 beyond 130 degrees): refused, no completion, no motion.
  std::vector<long long> beyond = streamed;
  beyond[1] = 140000;
  const json refusal = link.ask(
      {{"command", "movej"}, {"joint", beyond}, {"v", 30}, {"r", 0}, {"trajectory_connect", 0}});
  EXPECT_EQ(refusal["command"], "movej");
  EXPECT_EQ(refusal["receive_state"], false) << refusal;
  EXPECT_FALSE(link.receive(0.3).has_value());
  const auto after = joints_of(link.ask({{"command", "get_joint_degree"}})["joint"]);
  EXPECT_NEAR(after[1], streamed[1], 100);

  const json unknown = link.ask({{"command", "get_arm_favourite_colour"}});
  EXPECT_EQ(unknown["receive_state"], false) << unknown;

  idle.send({{"command", "get_joint_degree"}});  // the idle connection is served as well
  EXPECT_EQ(idle.receive()->value("state", ""), "joint_degree");
  serve.terminate();
  EXPECT_EQ(serve.wait(), 0) << serve.rest();
}

}  // namespace
}  // namespace gv2r::sim
