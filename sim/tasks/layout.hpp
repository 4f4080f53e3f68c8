#pragma once
// Layout perturbation levels (the paper's "fixed / mild / moderate" initial layouts): each
// object's nominal position is shifted uniformly within +-position_m in x and y and its yaw
// within +-yaw_rad, reproducibly from the seed.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/random.hpp"

namespace gv2r::sim {

enum class LayoutLevel { kFixed, kMild, kModerate };

/// "fixed" | "mild" | "moderate"; throws core::InputError naming `what` otherwise.
LayoutLevel parse_layout_level(const std::string& text, const std::string& what = "--perturb");
std::string layout_level_name(LayoutLevel level);

struct LayoutRange {
  double position_m = 0.0;  ///< half-width of the uniform x and y offsets
  double yaw_rad = 0.0;     ///< half-width of the uniform yaw offset
  bool operator==(const LayoutRange&) const = default;
};

struct LayoutOptions {
  LayoutRange mild{0.02, 0.1745};      ///< +-2 cm, +-10 deg
  LayoutRange moderate{0.05, 0.4363};  ///< +-5 cm, +-25 deg
  LayoutRange range(LayoutLevel level) const;
  bool operator==(const LayoutOptions&) const = default;
};

/// Planar placement of an object on the table (base frame, metres / radians).
struct Placement {
  double x = 0, y = 0, yaw = 0;
};

/// Samples perturbed placements; objects keep a minimum separation (footprint radii plus a
/// margin) by rejection sampling with the same seeded stream.
class LayoutSampler {
 public:
  LayoutSampler(LayoutLevel level, const LayoutOptions& options, std::uint64_t seed);
  /// Perturbs `nominal`; `footprint_radius_m` is the object's radius on the table.
  Placement place(const Placement& nominal, double footprint_radius_m);
  LayoutLevel level() const { return level_; }

 private:
  struct Placed {
    Placement placement;
    double radius;
  };
  LayoutLevel level_;
  LayoutRange range_;
  core::Random random_;
  std::vector<Placed> placed_;
};

}  // namespace gv2r::sim
