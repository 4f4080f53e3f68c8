#include "sim/tasks/layout.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::sim {

LayoutLevel parse_layout_level(const std::string& text, const std::string& what) {
  if (text == "fixed") return LayoutLevel::kFixed;
  if (text == "mild") return LayoutLevel::kMild;
  if (text == "moderate") return LayoutLevel::kModerate;
  throw core::InputError(what + " " + text +
                         ": unknown perturbation level (fixed, mild, moderate)");
}

std::string layout_level_name(LayoutLevel level) {
  switch (level) {
    case LayoutLevel::kFixed:
      return "fixed";
    case LayoutLevel::kMild:
      return "mild";
    case LayoutLevel::kModerate:
      return "moderate";
  }
  return "fixed";
}

LayoutRange LayoutOptions::range(LayoutLevel level) const {
  switch (level) {
    case LayoutLevel::kMild:
      return mild;
    case LayoutLevel::kModerate:
      return moderate;
    case LayoutLevel::kFixed:
      break;
  }
  return {};
}

LayoutSampler::LayoutSampler(LayoutLevel level, const LayoutOptions& options, std::uint64_t seed)
    : level_(level), range_(options.range(level)), random_(core::Random::derive(seed, 1)) {}

Placement LayoutSampler::place(const Placement& nominal, double footprint_radius_m) {
  constexpr double kMarginM = 0.02;
  constexpr int kAttempts = 100;
  Placement candidate = nominal;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    candidate.x = nominal.x + random_.uniform(-range_.position_m, range_.position_m);
    candidate.y = nominal.y + random_.uniform(-range_.position_m, range_.position_m);
    candidate.yaw = nominal.yaw + random_.uniform(-range_.yaw_rad, range_.yaw_rad);
    bool clear = true;
    for (const auto& other : placed_) {
      const double distance =
          std::hypot(candidate.x - other.placement.x, candidate.y - other.placement.y);
      if (distance < footprint_radius_m + other.radius + kMarginM) clear = false;
    }
    if (clear) break;
    // After many rejections fall back to the nominal placement, which is always clear.
    if (attempt == kAttempts - 1) candidate = nominal;
  }
  placed_.push_back({candidate, footprint_radius_m});
  return candidate;
}

}  // namespace gv2r::sim
