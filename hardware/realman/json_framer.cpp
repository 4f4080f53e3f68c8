#include "hardware/realman/json_framer.hpp"

namespace gv2r::hw::realman {
namespace {

bool is_json_whitespace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

void JsonFramer::clear() {
  buffer_.clear();
  scanned_ = 0;
  depth_ = 0;
  in_string_ = false;
  escaped_ = false;
}

std::optional<std::string> JsonFramer::next() {
  // Drop the separators before the next object.
  if (scanned_ == 0) {
    std::size_t start = 0;
    while (start < buffer_.size() && is_json_whitespace(buffer_[start])) ++start;
    buffer_.erase(0, start);
    if (buffer_.empty()) return std::nullopt;
    if (buffer_[0] != '{') {
      const std::string excerpt = buffer_.substr(0, 40);
      clear();
      throw FramingError("expected a JSON object, got '" + excerpt + "'");
    }
  }
  for (; scanned_ < buffer_.size(); ++scanned_) {
    const char c = buffer_[scanned_];
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
      } else if (c == '\\') {
        escaped_ = true;
      } else if (c == '"') {
        in_string_ = false;
      }
      continue;
    }
    if (c == '"') {
      in_string_ = true;
    } else if (c == '{' || c == '[') {
      ++depth_;
    } else if (c == '}' || c == ']') {
      --depth_;
      if (depth_ == 0) {
        std::string object = buffer_.substr(0, scanned_ + 1);
        buffer_.erase(0, scanned_ + 1);
        scanned_ = 0;
        return object;
      }
      if (depth_ < 0) {
        clear();
        throw FramingError("unbalanced closing bracket in the stream");
      }
    }
  }
  if (buffer_.size() > max_buffered_bytes_) {
    clear();
    throw OversizeError("incomplete JSON object exceeds " + std::to_string(max_buffered_bytes_) +
                        " bytes");
  }
  return std::nullopt;
}

}  // namespace gv2r::hw::realman
