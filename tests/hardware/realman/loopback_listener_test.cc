#include "hardware/realman/loopback_listener.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::hw::realman {
namespace {

TEST(LoopbackListener, RefusesEveryNonLoopbackAddress) {
  for (const char* address : {"0.0.0.0", "192.168.1.18", "::", "10.0.0.1"}) {
    try {
      LoopbackListener listener(address, 0);
      FAIL() << "accepted " << address;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("127.0.0.1 only"), std::string::npos) << e.what();
    }
  }
}

TEST(LoopbackListener, PicksAFreePortAndAcceptsALocalClient) {
  LoopbackListener listener("127.0.0.1", 0);
  EXPECT_GT(listener.port(), 0);
  EXPECT_FALSE(listener.accept(0.01).has_value());
  TcpConnection client = TcpConnection::connect("127.0.0.1", listener.port(), 1.0);
  EXPECT_TRUE(listener.accept(1.0).has_value());
}

TEST(LoopbackListener, ClosedListenerRefusesConnections) {
  LoopbackListener listener("localhost", 0);
  const int port = listener.port();
  listener.close();
  EXPECT_THROW(TcpConnection::connect("127.0.0.1", port, 0.5), ConnectionError);
}

}  // namespace
}  // namespace gv2r::hw::realman
