#pragma once
// Twin options for tests: the default configuration at a reduced image size.

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "sim/twin/twin_options.hpp"

namespace gv2r::sim::testing {

inline TwinOptions test_options(const std::string& task, LayoutLevel level = LayoutLevel::kFixed,
                                std::uint64_t seed = 1, int width = 160, int height = 120) {
  ::unsetenv("DISPLAY");  // the twin must never need a display
  core::Config config;
  config.set("sim.image_width=" + std::to_string(width));
  config.set("sim.image_height=" + std::to_string(height));
  return TwinOptions::from_config(config, task, level, seed);
}

/// Options with every sensor degradation off (ground-truth depth from capture()).
inline TwinOptions noiseless(TwinOptions options) {
  options.depth_noise.noise = false;
  options.depth_noise.holes = false;
  options.depth_noise.quantisation_m = 0.0;
  options.calibration.enabled = false;
  return options;
}

inline std::filesystem::path fresh_output_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gv2r::sim::testing
