// The project's RealMan client against recorded reply sequences of controller generations
// that differ: the Gen 3 / Gen 4 completion report {"state":"current_trajectory_state",
// "trajectory_state":..,"device":0,"trajectory_connect":0} after {"command":"movej",
// "receive_state":..}, and the older forms without "device" / "trajectory_connect", or bare
// {"receive_state":..} and {"trajectory_state":..}. A blocking move completes on each, and a
// refusal or a failed trajectory is a fault in each.

#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <thread>

#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/loopback_listener.hpp"
#include "hardware/realman/realman_arm.hpp"
#include "hardware/realman/realman_error.hpp"
#include "realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

// A controller that answers each command name with recorded reply lines, one connection at a
// time (the client reconnects to stop the arm after a lost link).
class RecordedController {
 public:
  explicit RecordedController(std::map<std::string, std::vector<std::string>> replies)
      : replies_(std::move(replies)), listener_("127.0.0.1", 0) {
    thread_ = std::thread([this] { run(); });
  }
  ~RecordedController() {
    stopping_ = true;
    thread_.join();
  }
  int port() const { return listener_.port(); }
  std::vector<std::string> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  void run() {
    while (!stopping_) {
      auto connection = listener_.accept(0.05);
      if (!connection) continue;
      JsonFramer framer;
      while (!stopping_ && connection->is_open()) {
        auto bytes = connection->receive_some(0.05);
        if (bytes.status == TcpConnection::ReceiveStatus::closed) break;
        if (bytes.status != TcpConnection::ReceiveStatus::data) continue;
        framer.feed(bytes.bytes);
        while (auto text = framer.next()) answer(*connection, command_of(Json::parse(*text)));
      }
    }
  }
  void answer(TcpConnection& connection, const std::string& name) {
    {
      std::lock_guard lock(mutex_);
      received_.push_back(name);
    }
    const auto it = replies_.find(name);
    if (it == replies_.end()) return;
    for (const auto& line : it->second) connection.send_all(line + "\r\n", 1.0);
  }

  std::map<std::string, std::vector<std::string>> replies_;
  LoopbackListener listener_;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> received_;
  std::thread thread_;
};

const char* kArmState = R"({"state":"current_arm_state","arm_state":{"joint":[0,0,0,0,0,0,0],)"
                        R"("pose":[0,0,500000,0,0,0],"arm_err":0,"sys_err":0}})";
const char* kStopAck = R"({"command":"set_arm_stop","arm_stop":true})";

struct Generation {
  const char* name;
  std::vector<std::string> movej_success;  ///< ack then completion
  std::vector<std::string> movej_refused;
  std::vector<std::string> movej_failed;
};

void PrintTo(const Generation& g, std::ostream* out) { *out << g.name; }

class RecordedReplies : public ::testing::TestWithParam<Generation> {
 protected:
  static Eigen::VectorXd target() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q[0] = 0.1;
    q[2] = 0.2;
    return q;
  }
  // Runs one movej against `movej_replies`; returns the fault message, "" when it completed.
  static std::string run_movej(const std::vector<std::string>& movej_replies,
                               std::vector<std::string>* received = nullptr) {
    RecordedController controller({{"get_current_arm_state", {kArmState}},
                                   {"movej", movej_replies},
                                   {"set_arm_stop", {kStopAck}}});
    auto session = std::make_shared<RmSession>(testing::fast_session(controller.port(), true));
    RealManArm arm(session, SafetyGuard(testing::test_limits()), testing::fast_arm_options());
    std::string fault;
    try {
      arm.move_to_joints(target(), 0.5);
    } catch (const RealmanFault& e) {
      fault = e.what();
    }
    if (received) *received = controller.received();
    return fault;
  }
};

TEST_P(RecordedReplies, ABlockingMovejCompletesOnTheCompletionReport) {
  std::vector<std::string> received;
  EXPECT_EQ(run_movej(GetParam().movej_success, &received), "");
  EXPECT_EQ(received, (std::vector<std::string>{"get_current_arm_state", "movej"}));
}

TEST_P(RecordedReplies, ARefusedMovejIsAFaultAndStopsTheArm) {
  std::vector<std::string> received;
  const std::string fault = run_movej(GetParam().movej_refused, &received);
  EXPECT_NE(fault.find("movej: the controller refused the command"), std::string::npos) << fault;
  ASSERT_FALSE(received.empty());
  EXPECT_EQ(received.back(), "set_arm_stop");
}

TEST_P(RecordedReplies, AFailedTrajectoryIsAFaultAndStopsTheArm) {
  std::vector<std::string> received;
  const std::string fault = run_movej(GetParam().movej_failed, &received);
  EXPECT_NE(fault.find("movej: the controller reports the trajectory failed"), std::string::npos)
      << fault;
  ASSERT_FALSE(received.empty());
  EXPECT_EQ(received.back(), "set_arm_stop");
}

TEST_P(RecordedReplies, NoCompletionReportIsATimeoutFault) {
  const std::string fault = run_movej({GetParam().movej_success.front()});
  EXPECT_NE(fault.find("no trajectory state (device 0)"), std::string::npos) << fault;
}

INSTANTIATE_TEST_SUITE_P(
    Generations, RecordedReplies,
    ::testing::Values(
        Generation{
            "gen3",
            {R"({"command":"movej","receive_state":true})",
             R"({"state":"current_trajectory_state","trajectory_state":true,"device":0,"trajectory_connect":0})"},
            {R"({"command":"movej","receive_state":false})"},
            {R"({"command":"movej","receive_state":true})",
             R"({"state":"current_trajectory_state","trajectory_state":false,"device":0,"trajectory_connect":0})"}},
        Generation{"gen2_no_device",
                   {R"({"command":"movej","receive_state":true})",
                    R"({"state":"current_trajectory_state","trajectory_state":true})"},
                   {R"({"command":"movej","receive_state":false})"},
                   {R"({"command":"movej","receive_state":true})",
                    R"({"state":"current_trajectory_state","trajectory_state":false})"}},
        Generation{"bare",
                   {R"({"receive_state":true})", R"({"trajectory_state":true})"},
                   {R"({"receive_state":false})"},
                   {R"({"receive_state":true})", R"({"trajectory_state":false})"}}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gv2r::hw::realman
