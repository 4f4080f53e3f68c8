#pragma once
// Seeded mutations of input files for the fuzz suite: byte-level damage for binary files
// (video, PNG, .npy), token-level edits for text (JSON, YAML), and PNG headers that claim a
// huge image (with a valid CRC, so that the decoder believes them). Each mutation returns the
// new bytes and says what it did, so a failing case can be reproduced from its description.
// Header-only.

#include <algorithm>
#include <cstdint>
#include <random>
#include <regex>
#include <string>
#include <vector>

namespace gv2r::fuzz {

struct Mutation {
  std::string bytes;
  std::string description;
};

inline size_t pick(std::mt19937_64& rng, size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng);
}

/// One of: flip bits, overwrite bytes, truncate, insert, delete, duplicate or zero a range.
inline Mutation mutate_bytes(std::string bytes, std::mt19937_64& rng) {
  const size_t n = bytes.size();
  const size_t at = pick(rng, n);
  const size_t len = std::min(n - at, 1 + pick(rng, 64));
  switch (pick(rng, 7)) {
    case 0: {
      const size_t flips = 1 + pick(rng, 16);
      for (size_t i = 0; i < flips; ++i)
        bytes[pick(rng, n)] ^= static_cast<char>(1 << pick(rng, 8));
      return {bytes, "flip " + std::to_string(flips) + " bits"};
    }
    case 1:
      for (size_t i = at; i < at + len; ++i) bytes[i] = static_cast<char>(pick(rng, 256));
      return {bytes, "random bytes at " + std::to_string(at) + "+" + std::to_string(len)};
    case 2:
      return {bytes.substr(0, at), "truncate at " + std::to_string(at)};
    case 3: {
      std::string noise(len, '\0');
      for (char& c : noise) c = static_cast<char>(pick(rng, 256));
      return {bytes.insert(at, noise),
              "insert " + std::to_string(len) + " at " + std::to_string(at)};
    }
    case 4:
      return {bytes.erase(at, len), "delete " + std::to_string(len) + " at " + std::to_string(at)};
    case 5:
      return {bytes.insert(at, bytes.substr(at, len)),
              "duplicate " + std::to_string(len) + " at " + std::to_string(at)};
    default:
      std::fill(bytes.begin() + static_cast<long>(at), bytes.begin() + static_cast<long>(at + len),
                '\0');
      return {bytes, "zero " + std::to_string(len) + " at " + std::to_string(at)};
  }
}

/// Replaces the `which`-th match of `pattern` in `text` with `replacement`.
inline std::string replace_match(const std::string& text, const std::regex& pattern, size_t which,
                                 const std::string& replacement) {
  size_t index = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it, ++index)
    if (index == which)
      return text.substr(0, static_cast<size_t>(it->position())) + replacement +
             text.substr(static_cast<size_t>(it->position() + it->length()));
  return text;
}

inline size_t count_matches(const std::string& text, const std::regex& pattern) {
  return static_cast<size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), pattern),
                                           std::sregex_iterator()));
}

/// Token-level edits of JSON or YAML text: a number or a string replaced by a hostile value,
/// a line deleted or repeated, deep nesting, or (one time in five) byte damage.
inline Mutation mutate_text(const std::string& text, std::mt19937_64& rng) {
  static const std::regex number(R"(-?\b\d+(\.\d+)?([eE][-+]?\d+)?\b)");
  static const std::regex quoted(R"("[^"\n]*")");
  static const char* const kNumbers[] = {
      "0",          "-1",          "1e308", "1e999", "-1e999",
      "nan",        ".nan",        "NaN",   "inf",   "99999999999999999999",
      "2147483648", "-2147483649", "0.5",   "\"7\"", "[]",
      "{}",         "null",        "true"};
  static const char* const kStrings[] = {"\"\"", "\"../../..\"", "\"\\u0000\"", "123",
                                         "null", "[1, 2]",       "\"x\"",       "\"tcp\""};
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  switch (pick(rng, 6)) {
    case 0: {
      const size_t which = pick(rng, count_matches(text, number));
      const std::string value = kNumbers[pick(rng, std::size(kNumbers))];
      return {replace_match(text, number, which, value),
              "number #" + std::to_string(which) + " -> " + value};
    }
    case 1: {
      const size_t which = pick(rng, count_matches(text, quoted));
      const std::string value = kStrings[pick(rng, std::size(kStrings))];
      return {replace_match(text, quoted, which, value),
              "string #" + std::to_string(which) + " -> " + value};
    }
    case 2:
    case 3: {
      const size_t line = pick(rng, lines);
      size_t begin = 0;
      for (size_t i = 0; i < line; ++i) begin = text.find('\n', begin) + 1;
      const size_t end = std::min(text.size(), text.find('\n', begin) + 1);
      const std::string body = text.substr(begin, end - begin);
      const bool remove = pick(rng, 2) == 0;
      return {text.substr(0, begin) + (remove ? "" : body + body) + text.substr(end),
              (remove ? "delete line " : "repeat line ") + std::to_string(line)};
    }
    case 4: {
      const size_t depth = 1000 + pick(rng, 20000);
      const size_t which = pick(rng, count_matches(text, number));
      return {replace_match(text, number, which,
                            std::string(depth, '[') + "1" + std::string(depth, ']')),
              "number #" + std::to_string(which) + " nested " + std::to_string(depth) + " deep"};
    }
    default:
      return mutate_bytes(text, rng);
  }
}

inline uint32_t crc32(const std::string& bytes, size_t begin, size_t end) {
  uint32_t crc = 0xffffffffu;
  for (size_t i = begin; i < end; ++i) {
    crc ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/// A PNG whose IHDR claims `width` x `height` (CRC recomputed); the pixel data is unchanged.
inline Mutation png_claiming(std::string png, uint32_t width, uint32_t height) {
  auto put = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i)
      png[at + static_cast<size_t>(i)] = static_cast<char>(v >> (24 - 8 * i));
  };
  if (png.size() < 33) return {png, "too short for an IHDR"};
  put(16, width);
  put(20, height);
  put(29, crc32(png, 12, 29));
  return {png, "IHDR claims " + std::to_string(width) + "x" + std::to_string(height)};
}

}  // namespace gv2r::fuzz
