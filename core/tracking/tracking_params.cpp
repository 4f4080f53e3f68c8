#include "core/tracking/tracking_params.hpp"

#include "core/common/error.hpp"

namespace gv2r::core {

TrackerKind parse_tracker_kind(const std::string& text, const std::string& what) {
  if (text == "lk") return TrackerKind::lk;
  if (text == "dis") return TrackerKind::dis;
  if (text == "external") return TrackerKind::external;
  throw InputError(what + ": '" + text + "' is not a tracker (lk | dis | external)");
}

const char* tracker_kind_name(TrackerKind kind) {
  switch (kind) {
    case TrackerKind::lk:
      return "lk";
    case TrackerKind::dis:
      return "dis";
    case TrackerKind::external:
      return "external";
  }
  return "lk";
}

TrackingParams TrackingParams::from_config(const Config& config) {
  TrackingParams p;
  p.tracker = parse_tracker_kind(config.get<std::string>("tracking.tracker"));
  p.window_px = config.get<int>("tracking.window_px");
  p.pyramid_levels = config.get<int>("tracking.pyramid_levels");
  p.max_iterations = config.get<int>("tracking.max_iterations");
  p.epsilon_px = config.get<double>("tracking.epsilon_px");
  p.fb_max_error_px = config.get<double>("tracking.fb_max_error_px");
  p.min_template_ncc = config.get<double>("tracking.min_template_ncc");
  p.full_template_ncc = config.get<double>("tracking.full_template_ncc");
  p.min_texture = config.get<double>("tracking.min_texture");
  p.reacquire_neighbours = config.get<int>("tracking.reacquire_neighbours");
  p.min_confidence = config.get<double>("tracking.min_confidence");
  p.predict_turn = config.get<bool>("tracking.predict_turn");
  p.template_update = config.get<bool>("tracking.template_update");
  p.mask_templates = config.get<bool>("tracking.mask_templates");
  p.dis_preset = config.get<std::string>("tracking.dis_preset");
  p.fit_mode = parse_fit_mode(config.get<std::string>("tracking.fit_mode"));
  p.aspect_tolerance = config.get<double>("tracking.aspect_tolerance");

  require_input(
      p.window_px >= 5 && p.window_px % 2 == 1,
      "config: tracking.window_px must be odd and >= 5, got " + std::to_string(p.window_px));
  require_input(p.pyramid_levels >= 0 && p.pyramid_levels <= 8,
                "config: tracking.pyramid_levels must be in 0..8");
  require_input(p.max_iterations >= 1, "config: tracking.max_iterations must be >= 1");
  require_input(p.epsilon_px > 0, "config: tracking.epsilon_px must be > 0");
  require_input(p.fb_max_error_px > 0, "config: tracking.fb_max_error_px must be > 0");
  require_input(p.min_template_ncc >= 0 && p.min_template_ncc < p.full_template_ncc &&
                    p.full_template_ncc <= 1,
                "config: tracking.min_template_ncc and full_template_ncc must satisfy "
                "0 <= min_template_ncc < full_template_ncc <= 1");
  require_input(p.min_texture >= 0, "config: tracking.min_texture must be >= 0");
  require_input(p.reacquire_neighbours >= 2, "config: tracking.reacquire_neighbours must be >= 2");
  require_input(p.min_confidence >= 0 && p.min_confidence <= 1,
                "config: tracking.min_confidence must be in [0, 1]");
  require_input(
      p.dis_preset == "ultrafast" || p.dis_preset == "fast" || p.dis_preset == "medium",
      "config: tracking.dis_preset '" + p.dis_preset + "' is not one of ultrafast | fast | medium");
  require_input(p.aspect_tolerance >= 0 && p.aspect_tolerance < 1,
                "config: tracking.aspect_tolerance must be in [0, 1)");
  return p;
}

}  // namespace gv2r::core
