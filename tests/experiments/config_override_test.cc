#include "experiments/config_override.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

TEST(ConfigOverride, ValidOverridesApply) {
  core::Config config;
  apply_config_overrides(config,
                         {{"verify.filter", "false"},
                          {"anchors.strategy", "random"},
                          {"verify.eps_mean_px", "4"},
                          {"experiments.chart_width_px", "640"}},
                         "test");
  EXPECT_FALSE(config.get<bool>("verify.filter"));
  EXPECT_EQ(config.get<std::string>("anchors.strategy"), "random");
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 4.0);
  EXPECT_EQ(config.get<int>("experiments.chart_width_px"), 640);
}

TEST(ConfigOverride, ProblemsNameTheKey) {
  const core::Config config;
  EXPECT_EQ(check_config_override(config, {"verify.filtr", "false"}),
            "unknown config key 'verify.filtr'");
  EXPECT_EQ(check_config_override(config, {"nosection.key", "1"}),
            "unknown config key 'nosection.key'");
  EXPECT_EQ(check_config_override(config, {"verify", "1"}),
            "config key 'verify' is a section, not a value");
  EXPECT_EQ(check_config_override(config, {"verify.filter", "maybe"}),
            "config key 'verify.filter' takes a boolean (default true), got 'maybe'");
  EXPECT_EQ(check_config_override(config, {"verify.eps_mean_px", "five"}),
            "config key 'verify.eps_mean_px' takes a number (default 5.0), got 'five'");
  EXPECT_EQ(check_config_override(config, {"anchors.strategy", "[a, b]"}),
            "config key 'anchors.strategy' takes a single value (default semantic), got '[a, b]'");
  EXPECT_EQ(check_config_override(config, {"verify.filter..x", "1"}),
            "unknown config key 'verify.filter..x'");
}

TEST(ConfigOverride, ApplyThrowsInputErrorWithOrigin) {
  core::Config config;
  try {
    apply_config_overrides(config, {{"verify.filtr", "false"}}, "x.yaml: variants[0].overrides");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "x.yaml: variants[0].overrides: unknown config key 'verify.filtr'");
  }
  EXPECT_TRUE(config.get<bool>("verify.filter"));
}

}  // namespace
}  // namespace gv2r::exp
