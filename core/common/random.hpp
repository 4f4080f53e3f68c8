#pragma once
// A seeded random source whose sequence is the same on every platform (std::mt19937_64 is
// specified exactly; the standard distributions are not, so they are not used).

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace gv2r::core {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Seed derived from a base seed and a stream label, so that independent streams
  /// (layout, textures, depth noise) do not share sequences.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// A stream label (or a fingerprint) from text: 64-bit FNV-1a, the same on every platform.
  static std::uint64_t label(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Integer uniform in [0, n).
  int index(int n) { return static_cast<int>(uniform() * n); }
  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace gv2r::core
