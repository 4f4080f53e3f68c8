// The emulator answers the commands of RealMan's SDK with the documented reply shapes: the
// connection handshake, the UDP real-time push (datagrams received on a bound port, at the
// configured cycle), get_joint_degree, movej_p through inverse kinematics, set_joint_max_speed
// (slower movej) and the refusal of out-of-limit targets.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <numbers>

#include "hardware/realman/rm_emulator.hpp"
#include "raw_client.hpp"
#include "realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::home;
using testing::RawClient;

constexpr double kDeg = std::numbers::pi / 180.0;

// A fake RM75 behind an emulator that knows the joint limits, the (linear) forward kinematics
// and its exact inverse.
struct SdkRobot {
  static RmEmulatorOptions options() {
    RmEmulatorOptions o;
    o.joint_limits = testing::test_limits().joints;
    o.fk_base_tcp = testing::linear_fake_fk;
    o.ik_base_tcp = [](const core::Pose& T, const Eigen::VectorXd& seed) {
      Eigen::VectorXd q = seed;
      q[0] = T.translation().x() / 0.3;
      q[1] = T.translation().y() / 0.3;
      q[2] = (T.translation().z() - 0.5) / 0.3;
      return std::optional<Eigen::VectorXd>(q);
    };
    return o;
  }
  fake::KinematicFakeArm arm{home()};
  fake::KinematicFakeGripper gripper{0.08};
  RmEmulator emulator{arm, gripper, options()};
};

// A UDP socket bound to a free port on 127.0.0.1.
class UdpReceiver {
 public:
  UdpReceiver() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address));
    socklen_t length = sizeof(address);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
  }
  ~UdpReceiver() { ::close(fd_); }
  int port() const { return port_; }
  std::optional<std::string> receive(double timeout_s) {
    pollfd entry{fd_, POLLIN, 0};
    if (::poll(&entry, 1, static_cast<int>(timeout_s * 1000)) <= 0) return std::nullopt;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) return std::nullopt;
    return std::string(buffer, static_cast<std::size_t>(n));
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

TEST(RmEmulatorSdk, AnswersTheConnectHandshakeInTheSdksOrder) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"get_arm_software_info"})");
  client.send(R"({"command":"get_arm_current_trajectory"})");
  client.send(R"({"command":"get_realtime_push"})");
  const auto info = client.next();
  const auto trajectory = client.next();
  const auto push = client.next();
  ASSERT_TRUE(info && trajectory && push);
  EXPECT_EQ((*info)["command"], "arm_software_info");
  EXPECT_EQ((*info)["Product_version"], "RM75-B");
  EXPECT_TRUE((*info)["ctrl_info"]["version"].is_string());
  EXPECT_EQ((*trajectory)["state"], "arm_current_trajectory");
  EXPECT_EQ((*trajectory)["type"], "none");
  EXPECT_EQ((*trajectory)["data"].size(), 7u);
  EXPECT_EQ((*push)["command"], "get_realtime_push");
  EXPECT_EQ((*push)["enable"], false);
  EXPECT_EQ((*push)["cycle"], 1);
  EXPECT_EQ((*push)["port"], 8089);
  EXPECT_EQ((*push)["ip"], "127.0.0.1");
  EXPECT_TRUE(robot.emulator.violations().empty());
}

TEST(RmEmulatorSdk, RealtimePushSendsTheArmStateToTheConfiguredPortAtItsCycle) {
  SdkRobot robot;
  robot.arm.move_to_joints((Eigen::VectorXd(7) << 0.1, -0.2, 0.3, 0, 0, 0, 0).finished(), 1.0);
  UdpReceiver udp;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"set_realtime_push","cycle":4,"enable":true,"port":)" +
              std::to_string(udp.port()) + R"(,"ip":"127.0.0.1"})");
  EXPECT_EQ(*client.next(), Json::parse(R"({"command":"set_realtime_push","state":true})"));
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  Json last;
  for (int k = 0; k < 11; ++k) {
    const auto datagram = udp.receive(1.0);
    ASSERT_TRUE(datagram.has_value()) << "datagram " << k;
    arrivals.push_back(std::chrono::steady_clock::now());
    last = Json::parse(*datagram);
  }
  EXPECT_EQ(last["state"], "realtime_arm_joint_state");
  EXPECT_EQ(last["joint_status"]["joint_position"][1], -11459);  // -0.2 rad in 0.001 deg
  EXPECT_EQ(last["waypoint"]["position"][0], 30000);             // 0.3 * 0.1 m in 1e-6 m
  EXPECT_EQ(last["arm_err"], 0);
  const double mean_ms =
      std::chrono::duration<double, std::milli>(arrivals.back() - arrivals.front()).count() / 10;
  EXPECT_GT(mean_ms, 15.0);  // cycle 4 = 20 ms
  EXPECT_LT(mean_ms, 60.0);  // loaded CI machines wake late; a cycle of 1 would give 5
  client.send(R"({"command":"get_realtime_push"})");
  EXPECT_EQ((*client.next())["cycle"], 4);
  client.send(R"({"command":"set_realtime_push","enable":false})");
  EXPECT_EQ((*client.next())["state"], true);
  while (udp.receive(0.1)) {
  }
  const std::size_t sent = robot.emulator.realtime_push_sent();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(robot.emulator.realtime_push_sent(), sent);  // off: nothing more is sent
}

TEST(RmEmulatorSdk, RealtimePushToAnotherHostIsRefused) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  client.send(
      R"({"command":"set_realtime_push","cycle":1,"enable":true,"port":8089,"ip":"192.168.1.10"})");
  const auto reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["receive_state"], false);
  EXPECT_FALSE(robot.emulator.realtime_push_config().enable);
}

TEST(RmEmulatorSdk, JointDegreeReportsTheArmsJoints) {
  SdkRobot robot;
  robot.arm.move_to_joints((Eigen::VectorXd(7) << 10 * kDeg, 0, 0, 0, 0, 0, -5 * kDeg).finished(),
                           1.0);
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"get_joint_degree"})");
  EXPECT_EQ(*client.next(),
            Json::parse(R"({"state":"joint_degree","joint":[10000,0,0,0,0,0,-5000]})"));
}

TEST(RmEmulatorSdk, MovejPSolvesThePoseReportsPoseStateAndCompletes) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  // x = 0.3 q1 -> q1 = 0.2 rad; z = 0.5 + 0.3 q3 -> q3 = 0.1 rad.
  client.send(
      R"({"command":"movej_p","pose":[60000,0,530000,0,0,0],"v":30,"r":0,"trajectory_connect":0})");
  const auto pose_state = client.next();
  const auto done = client.next();
  ASSERT_TRUE(pose_state && done);
  EXPECT_EQ((*pose_state)["state"], "pose_state");
  EXPECT_EQ((*pose_state)["arm_err"], 0);
  EXPECT_EQ((*done)["state"], "current_trajectory_state");
  EXPECT_EQ((*done)["trajectory_state"], true);
  EXPECT_NEAR(robot.arm.position_rad()[0], 0.2, 1e-9);
  EXPECT_NEAR(robot.arm.position_rad()[2], 0.1, 1e-9);
}

TEST(RmEmulatorSdk, MovejPToAnUnreachablePoseIsAnArmErrorAndNoMotion) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  // q1 = 10 rad: beyond joint_1's limit.
  client.send(R"({"command":"movej_p","pose":[3000000,0,500000,0,0,0],"v":30,"r":0})");
  const auto pose_state = client.next();
  ASSERT_TRUE(pose_state.has_value());
  EXPECT_EQ((*pose_state)["arm_err"], RmEmulator::kUnreachableError);
  EXPECT_FALSE(client.next(0.1).has_value());  // no completion report
  EXPECT_TRUE(robot.arm.commands().empty());
}

TEST(RmEmulatorSdk, SetJointMaxSpeedSlowsTheNextMovej) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  // joint 2 at 15 RPM = pi/2 rad/s, half its URDF limit of 3.14 rad/s.
  client.send(R"({"command":"set_joint_max_speed","joint_max_speed":[2,15000]})");
  EXPECT_EQ(*client.next(),
            Json::parse(R"({"command":"set_joint_max_speed","joint_max_speed":true})"));
  client.send(
      R"({"command":"movej","joint":[1000,0,0,0,0,0,0],"v":80,"r":0,"trajectory_connect":0})");
  client.next();
  client.next();
  ASSERT_EQ(robot.arm.commands().size(), 1u);
  EXPECT_NEAR(robot.arm.commands()[0].speed_fraction,
              0.8 * (std::numbers::pi / 2) / testing::test_limits().joints.velocity_rad_s[1], 1e-6);
  client.send(R"({"command":"set_joint_max_speed","joint_max_speed":[9,15000]})");
  EXPECT_EQ((*client.next())["receive_state"], false);
}

TEST(RmEmulatorSdk, OutOfLimitTargetsAreRefusedWithoutMotion) {
  SdkRobot robot;
  RawClient client(robot.emulator.port());
  // joint_2 is limited to +-130 degrees.
  client.send(
      R"({"command":"movej","joint":[0,140000,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})");
  const auto refusal = client.next();
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ((*refusal)["command"], "movej");
  EXPECT_EQ((*refusal)["receive_state"], false);
  EXPECT_NE((*refusal)["error"].get<std::string>().find("joint 2"), std::string::npos);
  EXPECT_FALSE(client.next(0.1).has_value());  // no completion report
  EXPECT_TRUE(robot.arm.commands().empty());
  EXPECT_DOUBLE_EQ(robot.arm.position_rad()[1], 0.0);
}

}  // namespace
}  // namespace gv2r::hw::realman
