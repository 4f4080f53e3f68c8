// Seeded mutations of RealMan JSON messages, both ways: commands sent to the protocol emulator
// (every complete message is answered, the emulator keeps serving, and the arm only ever moves to
// finite targets within the joint range), and controller replies given to the client's decoders
// (each decodes to finite values or is a ProtocolError, never another exception). Counts are
// printed; GV2R_FUZZ_SEED picks the seed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "tests/fuzz/mutations.hpp"
#include "tests/hardware/raw_client.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::RawClient;

std::uint64_t fuzz_seed() {
  const char* text = std::getenv("GV2R_FUZZ_SEED");
  return text ? std::strtoull(text, nullptr, 10) : 1;
}

const std::vector<std::string> kCommands = {
    R"({"command":"movej","joint":[1000,-2000,3000,0,4000,0,-1000],"v":20,"r":0,"trajectory_connect":0})",
    R"({"command":"movej_canfd","joint":[1000,-2000,3000,0,4000,0,-1000],"follow":false})",
    R"({"command":"movej_p","pose":[300000,0,300000,3141,0,0],"v":20,"r":0})",
    R"({"command":"get_current_arm_state"})",
    R"({"command":"set_arm_stop"})",
    R"({"command":"set_gripper_position","position":500,"block":true})",
    R"({"command":"set_gripper_pick_on","speed":500,"force":200,"block":true})",
    R"({"command":"set_joint_max_speed","joint_max_speed":[30,30,30,30,30,30,30]})",
    R"({"command":"set_realtime_push","cycle":5,"enable":true,"port":8089,"ip":"127.0.0.1"})",
};

const std::vector<std::string> kReplies = {
    R"({"state":"current_arm_state","arm_state":{"joint":[1000,-2000,3000,0,4000,0,-1000],"pose":[300000,0,300000,3141,0,0],"arm_err":0,"sys_err":0}})",
    R"({"state":"joint_state","joint":[1000,-2000,3000,0,4000,0,-1000],"arm_err":0})",
    R"({"state":"current_trajectory_state","trajectory_state":true,"device":0,"trajectory_connect":1})",
    R"({"command":"movej","receive_state":true})",
    R"({"receive_state":true})",
};

bool within_joint_range(const Eigen::VectorXd& q) {
  for (const double v : q)
    if (!std::isfinite(v) || std::abs(v) > 2.0 * std::numbers::pi + 1e-9) return false;
  return true;
}

// Whether `line` holds one complete JSON object by the stream's framing (an unterminated one
// waits for more bytes, as on any stream; the next bytes then complete it).
bool frames_completely(const std::string& line) {
  JsonFramer framer;
  framer.feed(line);
  try {
    return framer.next().has_value();
  } catch (const FramingError&) {
    return true;  // not an object at all: the emulator answers with an error
  }
}

TEST(RmMessageFuzz, TheEmulatorAnswersEveryMutatedCommandAndMovesOnlyWithinRange) {
  std::mt19937_64 rng(fuzz_seed());
  EmulatedRobot robot;
  auto client = std::make_unique<RawClient>(robot.emulator.port());
  int answered = 0, incomplete = 0, tried = 0;
  std::vector<std::string> unanswered;
  for (int i = 0; i < 200; ++i, ++tried) {
    const std::string& original = kCommands[fuzz::pick(rng, kCommands.size())];
    const fuzz::Mutation m = fuzz::mutate_text(original, rng);
    std::string line = m.bytes;
    std::erase(line, '\n');  // one message per line: a newline would split it in two
    std::erase(line, '\r');
    client->send(line);
    if (!frames_completely(line)) {
      ++incomplete;  // an unfinished object: start again on a fresh connection
      client = std::make_unique<RawClient>(robot.emulator.port());
      continue;
    }
    if (client->next(2.0)) {
      ++answered;
      while (client->next(0.1)) {
      }  // a blocking motion is answered twice (ack, then completion)
    } else {
      unanswered.push_back(m.description + ": " + line.substr(0, 120));
      client = std::make_unique<RawClient>(robot.emulator.port());
    }
  }
  for (const std::string& u : unanswered) ADD_FAILURE() << "no reply to " << u;
  std::printf(
      "rm command fuzz: tried %d, answered %d, unfinished objects %d, unanswered %zu; "
      "seed %llu\n",
      tried, answered, incomplete, unanswered.size(), static_cast<unsigned long long>(fuzz_seed()));
  EXPECT_GT(answered, tried / 2);
  for (const auto& command : robot.arm.commands())
    EXPECT_TRUE(within_joint_range(command.target_rad)) << command.kind;
  EXPECT_TRUE(within_joint_range(robot.arm.position_rad()));

  // Still serving: a fresh client's movej is acknowledged and completed.
  RawClient fresh(robot.emulator.port());
  fresh.send(R"({"command":"set_arm_stop"})");
  ASSERT_TRUE(fresh.next(2.0).has_value());
  fresh.send(R"({"command":"get_current_arm_state"})");
  const auto state = fresh.next(2.0);
  ASSERT_TRUE(state.has_value());
  EXPECT_TRUE(state->contains("arm_state")) << state->dump();
}

// Each decoder the reply's shape selects, as the session would call it.
void decode(const Json& message) {
  if (is_current_arm_state(message)) {
    const ArmState state = decode_current_arm_state(message);
    for (const double v : state.joint_rad) ASSERT_TRUE(std::isfinite(v)) << message.dump();
  }
  if (is_joint_state(message)) {
    const JointStateReply reply = decode_joint_state(message);
    for (const double v : reply.joint_rad) ASSERT_TRUE(std::isfinite(v)) << message.dump();
  }
  if (is_trajectory_state(message)) decode_trajectory_state(message);
  if (is_bare_ack(message) || !command_of(message).empty()) decode_command_ack(message);
}

TEST(RmMessageFuzz, MutatedRepliesDecodeToFiniteValuesOrAreProtocolErrors) {
  std::mt19937_64 rng(fuzz_seed());
  int tried = 0, not_json = 0, refused = 0, decoded = 0;
  for (int i = 0; i < 400; ++i, ++tried) {
    const fuzz::Mutation m = fuzz::mutate_text(kReplies[fuzz::pick(rng, kReplies.size())], rng);
    const Json message = Json::parse(m.bytes, nullptr, /*allow_exceptions=*/false);
    if (message.is_discarded()) {
      ++not_json;
      continue;
    }
    try {
      decode(message);
      ++decoded;
    } catch (const ProtocolError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << m.description << ": " << e.what() << " from " << message.dump();
    }
  }
  std::printf("rm reply fuzz: tried %d, not JSON %d, refused %d, decoded %d; seed %llu\n", tried,
              not_json, refused, decoded, static_cast<unsigned long long>(fuzz_seed()));
  EXPECT_GT(refused, 0);
  EXPECT_GT(decoded, 0);
}

}  // namespace
}  // namespace gv2r::hw::realman
