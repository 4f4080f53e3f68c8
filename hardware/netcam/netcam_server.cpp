#include "hardware/netcam/netcam_server.hpp"

#include "core/common/error.hpp"
#include "hardware/realman/json_framer.hpp"

namespace gv2r::hw::netcam {

NetcamServer::NetcamServer(RgbdCamera& camera, NetcamServerOptions options)
    : camera_(camera),
      options_(std::move(options)),
      listener_(options_.bind_address, options_.port),
      port_(listener_.port()) {
  for (const auto& [name, handler] : options_.queries)
    core::require_input(name != kGetCameraInfo && name != kCaptureFrame,
                        "netcam query '" + name + "': a built-in command of the protocol");
  thread_ = std::thread([this] { run(); });
}

NetcamServer::~NetcamServer() { shutdown(); }

void NetcamServer::shutdown() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<std::string> NetcamServer::received_names() const {
  std::lock_guard lock(mutex_);
  return received_;
}

void NetcamServer::run() {
  while (!stopping_) {
    auto connection = listener_.accept(0.05);
    if (connection) {
      auto done = std::make_shared<std::atomic<bool>>(false);
      connection_threads_.push_back(
          {std::thread([this, done, c = std::move(*connection)]() mutable {
             serve(std::move(c));
             *done = true;
           }),
           done});
    }
    // Reap the threads of closed connections.
    std::erase_if(connection_threads_, [](ConnectionThread& t) {
      if (!*t.done) return false;
      t.thread.join();
      return true;
    });
  }
  for (auto& t : connection_threads_) t.thread.join();
}

void NetcamServer::serve(realman::TcpConnection connection) {
  realman::JsonFramer framer;
  while (!stopping_ && connection.is_open()) {
    auto received = connection.receive_some(0.05);
    if (received.status == realman::TcpConnection::ReceiveStatus::closed) return;
    if (received.status != realman::TcpConnection::ReceiveStatus::data) continue;
    framer.feed(received.bytes);
    for (;;) {
      std::optional<std::string> text;
      try {
        text = framer.next();
      } catch (const realman::FramingError& e) {
        // Not a stream of JSON objects: answer once and drop the client.
        try {
          connection.send_all(frame_line(error_reply("", e.what())), options_.send_timeout_s);
        } catch (const realman::ConnectionError&) {
        }
        connection.close();
        return;
      }
      if (!text) break;
      try {
        connection.send_all(answer(*text), options_.send_timeout_s);
      } catch (const realman::ConnectionError&) {
        connection.close();
        return;
      }
    }
  }
}

std::string NetcamServer::answer(const std::string& text) {
  Json message;
  try {
    message = Json::parse(text);
  } catch (const Json::exception&) {
    // parse_error, or out_of_range for a number beyond double: an error reply, never a crash.
    std::lock_guard lock(mutex_);
    received_.push_back("<malformed>");
    return frame_line(error_reply("", "malformed JSON request"));
  }
  const std::string name =
      message.contains("command") && message["command"].is_string() ? message["command"] : "";
  {
    std::lock_guard lock(mutex_);
    received_.push_back(name.empty() ? "<malformed>" : name);
  }
  if (name.empty()) return frame_line(error_reply("", "request without a string 'command'"));
  std::lock_guard calls(calls_mutex_);
  try {
    if (name == kGetCameraInfo)
      return frame_line(camera_info_reply(camera_.intrinsics(), camera_.T_base_camera()));
    if (name == kCaptureFrame) {
      const EncodedFrame encoded = encode_frame(camera_.capture());
      return frame_line(encoded.header) + encoded.payload;
    }
    const auto query = options_.queries.find(name);
    if (query == options_.queries.end())
      return frame_line(error_reply(name, "unknown command '" + name + "'"));
    OrderedJson reply = query->second(message);
    reply["command"] = name;
    return frame_line(reply);
  } catch (const std::exception& e) {
    return frame_line(error_reply(name, e.what()));
  }
}

}  // namespace gv2r::hw::netcam
