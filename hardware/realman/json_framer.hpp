#pragma once
// Splits a TCP byte stream into complete JSON objects. The RealMan controller sends one JSON
// object per message; messages can arrive split across reads, several in one read, and
// separated by "\r\n" (or any JSON whitespace). The framer only finds object boundaries
// (brace depth outside strings, string escapes); parsing is left to nlohmann::json.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gv2r::hw::realman {

/// The stream cannot be framed: bytes outside an object that are not whitespace, an object
/// that does not start with '{', or more buffered bytes than allowed.
class FramingError : public std::runtime_error {
 public:
  explicit FramingError(const std::string& message) : std::runtime_error(message) {}
};

/// An incomplete object grew beyond the framer's bound (a peer that never closes its object).
class OversizeError : public FramingError {
 public:
  explicit OversizeError(const std::string& message) : FramingError(message) {}
};

class JsonFramer {
 public:
  /// `max_buffered_bytes` bounds the bytes kept for one incomplete object (OversizeError).
  explicit JsonFramer(std::size_t max_buffered_bytes = 1 << 20)
      : max_buffered_bytes_(max_buffered_bytes) {}

  /// Appends received bytes.
  void feed(std::string_view bytes) { buffer_.append(bytes); }
  /// The next complete object's text (from '{' to its matching '}'), or nullopt when none is
  /// complete yet. Throws FramingError when the stream is not a sequence of objects.
  std::optional<std::string> next();
  /// Discards everything buffered (used to resynchronise after an error).
  void clear();
  /// Bytes buffered and not yet returned.
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::string buffer_;
  std::size_t max_buffered_bytes_;
  // Scan state of the object that starts at buffer_[0], kept across feeds.
  std::size_t scanned_ = 0;
  int depth_ = 0;
  bool in_string_ = false;
  bool escaped_ = false;
};

}  // namespace gv2r::hw::realman
