#include "hardware/realman/tcp_connection.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "hardware/realman/loopback_listener.hpp"

namespace gv2r::hw::realman {
namespace {

TEST(TcpConnection, SendsAndReceivesOverLoopback) {
  LoopbackListener listener("127.0.0.1", 0);
  TcpConnection client = TcpConnection::connect("127.0.0.1", listener.port(), 1.0);
  auto server = listener.accept(1.0);
  ASSERT_TRUE(server.has_value());
  const std::string sent = "{\"command\":\"get_current_arm_state\"}\r\n";
  client.send_all(sent, 1.0);
  std::string got;
  while (got.size() < sent.size()) {
    auto received = server->receive_some(1.0);
    ASSERT_EQ(received.status, TcpConnection::ReceiveStatus::data);
    got += received.bytes;
  }
  EXPECT_EQ(got, sent);
}

TEST(TcpConnection, ReceiveTimesOutWhenNothingArrives) {
  LoopbackListener listener("127.0.0.1", 0);
  TcpConnection client = TcpConnection::connect("127.0.0.1", listener.port(), 1.0);
  auto server = listener.accept(1.0);
  ASSERT_TRUE(server.has_value());
  EXPECT_EQ(client.receive_some(0.05).status, TcpConnection::ReceiveStatus::timeout);
}

TEST(TcpConnection, PeerCloseIsReported) {
  LoopbackListener listener("127.0.0.1", 0);
  TcpConnection client = TcpConnection::connect("127.0.0.1", listener.port(), 1.0);
  {
    auto server = listener.accept(1.0);
    ASSERT_TRUE(server.has_value());
  }  // closed here
  const auto received = client.receive_some(1.0);
  EXPECT_EQ(received.status, TcpConnection::ReceiveStatus::closed);
  EXPECT_FALSE(received.error.empty());
}

TEST(TcpConnection, ConnectToAClosedPortFailsNamingTheAddress) {
  int port = 0;
  {
    LoopbackListener listener("127.0.0.1", 0);
    port = listener.port();
  }
  try {
    TcpConnection::connect("127.0.0.1", port, 0.5);
    FAIL() << "expected ConnectionError";
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(port)), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(TcpConnection::connect("127.0.0.1", 0, 0.5), ConnectionError);
}

}  // namespace
}  // namespace gv2r::hw::realman
