#include "core/tracking/tracking_params.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

TEST(TrackingParams, ReadsOverrides) {
  Config config;
  config.set("tracking.tracker=dis");
  config.set("tracking.fit_mode=crop");
  config.set("tracking.window_px=31");
  const TrackingParams p = TrackingParams::from_config(config);
  EXPECT_EQ(p.tracker, TrackerKind::dis);
  EXPECT_EQ(p.fit_mode, FitMode::crop);
  EXPECT_EQ(p.window_px, 31);
}

TEST(TrackingParams, OutOfRangeValuesAreInputErrorsNamingTheKey) {
  for (const char* assignment :
       {"tracking.tracker=cotracker", "tracking.fit_mode=stretch", "tracking.window_px=20",
        "tracking.window_px=3", "tracking.pyramid_levels=-1", "tracking.fb_max_error_px=0",
        "tracking.min_template_ncc=0.9", "tracking.min_confidence=1.5", "tracking.dis_preset=slow",
        "tracking.reacquire_neighbours=1", "tracking.aspect_tolerance=-0.1"}) {
    Config config;
    config.set(assignment);
    const std::string key = std::string(assignment).substr(0, std::string(assignment).find('='));
    try {
      TrackingParams::from_config(config);
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gv2r::core
