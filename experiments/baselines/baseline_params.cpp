#include "experiments/baselines/baseline_params.hpp"

#include <string>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

void require_smoothing(const std::string& section, int window, int order) {
  core::require_input(window >= 1 && window % 2 == 1,
                      "config: " + section + ".smooth_window must be odd and >= 1 (got " +
                          std::to_string(window) + ")");
  core::require_input(order >= 0 && order < window,
                      "config: " + section + ".smooth_order must be in [0, " +
                          "smooth_window) (got " + std::to_string(order) + ")");
}

void require_fraction(const std::string& key, double value) {
  core::require_input(value > 0.0 && value <= 1.0,
                      "config: " + key + " must be in (0, 1] (got " + std::to_string(value) + ")");
}

double png_scale_from_config(const core::Config& config) {
  const double scale = config.get<double>("baselines.mono_depth_png_scale");
  core::require_input(scale > 0.0, "config: baselines.mono_depth_png_scale must be > 0 (got " +
                                       std::to_string(scale) + ")");
  return scale;
}

}  // namespace

RigvidParams RigvidParams::from_config(const core::Config& config) {
  RigvidParams p;
  p.align_window_px = config.get<int>("baselines.rigvid.align_window_px");
  p.min_align_pixels = config.get<int>("baselines.rigvid.min_align_pixels");
  p.min_points = config.get<int>("baselines.rigvid.min_points");
  p.min_valid_fraction = config.get<double>("baselines.rigvid.min_valid_fraction");
  p.png_scale = png_scale_from_config(config);
  p.smooth_window = config.get<int>("baselines.rigvid.smooth_window");
  p.smooth_order = config.get<int>("baselines.rigvid.smooth_order");
  core::require_input(p.align_window_px == 0 || (p.align_window_px >= 3 && p.align_window_px % 2),
                      "config: baselines.rigvid.align_window_px must be 0 or odd >= 3 (got " +
                          std::to_string(p.align_window_px) + ")");
  core::require_input(p.min_align_pixels >= 2,
                      "config: baselines.rigvid.min_align_pixels must be >= 2 (got " +
                          std::to_string(p.min_align_pixels) + ")");
  core::require_input(p.min_points >= 3, "config: baselines.rigvid.min_points must be >= 3 (got " +
                                             std::to_string(p.min_points) + ")");
  require_fraction("baselines.rigvid.min_valid_fraction", p.min_valid_fraction);
  require_smoothing("baselines.rigvid", p.smooth_window, p.smooth_order);
  return p;
}

NovaflowParams NovaflowParams::from_config(const core::Config& config) {
  NovaflowParams p;
  p.grid_stride_px = config.get<int>("baselines.novaflow.grid_stride_px");
  p.boundary_margin_px = config.get<double>("baselines.novaflow.boundary_margin_px");
  p.dis_preset = config.get<std::string>("baselines.novaflow.dis_preset");
  p.min_points = config.get<int>("baselines.novaflow.min_points");
  p.min_valid_fraction = config.get<double>("baselines.novaflow.min_valid_fraction");
  p.png_scale = png_scale_from_config(config);
  p.smooth_window = config.get<int>("baselines.novaflow.smooth_window");
  p.smooth_order = config.get<int>("baselines.novaflow.smooth_order");
  core::require_input(p.grid_stride_px >= 1,
                      "config: baselines.novaflow.grid_stride_px must be >= 1 (got " +
                          std::to_string(p.grid_stride_px) + ")");
  core::require_input(p.boundary_margin_px >= 0.0,
                      "config: baselines.novaflow.boundary_margin_px must be >= 0");
  core::require_input(
      p.dis_preset == "ultrafast" || p.dis_preset == "fast" || p.dis_preset == "medium",
      "config: baselines.novaflow.dis_preset '" + p.dis_preset +
          "' is not one of ultrafast | fast | medium");
  core::require_input(p.min_points >= 3,
                      "config: baselines.novaflow.min_points must be >= 3 (got " +
                          std::to_string(p.min_points) + ")");
  require_fraction("baselines.novaflow.min_valid_fraction", p.min_valid_fraction);
  require_smoothing("baselines.novaflow", p.smooth_window, p.smooth_order);
  return p;
}

RekepParams RekepParams::from_config(const core::Config& config) {
  RekepParams p;
  p.intermediate_subgoals = config.get<int>("baselines.rekep.intermediate_subgoals");
  p.min_keypoints = config.get<int>("baselines.rekep.min_keypoints");
  core::require_input(p.intermediate_subgoals >= 0 && p.intermediate_subgoals <= 2,
                      "config: baselines.rekep.intermediate_subgoals must be 0, 1 or 2 (got " +
                          std::to_string(p.intermediate_subgoals) + ")");
  core::require_input(p.min_keypoints >= 4,
                      "config: baselines.rekep.min_keypoints must be >= 4 (got " +
                          std::to_string(p.min_keypoints) + ")");
  return p;
}

}  // namespace gv2r::exp
