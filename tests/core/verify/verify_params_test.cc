#include "core/verify/verify_params.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/config/config.hpp"
#include "tests/fixtures/input_error.hpp"

namespace gv2r::core {
namespace {

// The message of loading `load` with `key=value` set on the defaults.
template <typename Load>
std::string error_with(const std::string& key, const std::string& value, Load load) {
  Config config;
  config.set(key + "=" + value);
  return fixtures::input_error_of([&] { load(config); });
}

struct Setting {
  std::string key;
  std::vector<std::string> refused;   // each an InputError naming the key
  std::vector<std::string> accepted;  // each loads
};

void expect_ranges(const std::vector<Setting>& settings, void (*load)(const Config&)) {
  for (const auto& setting : settings) {
    for (const auto& value : setting.refused) {
      const std::string message = error_with(setting.key, value, load);
      EXPECT_EQ(message.rfind(setting.key + ": must", 0), 0u)
          << setting.key << "=" << value << ": '" << message << "'";
    }
    for (const auto& value : setting.accepted)
      EXPECT_EQ(error_with(setting.key, value, load), "") << setting.key << "=" << value;
  }
}

TEST(VerifyParams, ThresholdsOutsideTheirRangeAreRefusedNamingTheKey) {
  expect_ranges(
      {
          {"verify.eps_mean_px", {"-5", "0"}, {"0.5", "50"}},
          {"verify.eps_max_px", {"-12", "0"}, {"1", "30"}},
          {"verify.eta_valid", {"2", "1", "0", "-0.5"}, {"0.5", "0.95"}},
          {"verify.max_invalid_run", {"0", "-3"}, {"1", "100"}},
          {"verify.min_inlier_ratio", {"-0.1", "1.5"}, {"0", "1"}},
          {"verify.min_anchor_survival", {"-0.1", "1.01"}, {"0", "1"}},
          {"verify.min_confidence", {"-1", "2"}, {"0", "1"}},
          {"verify.ransac_confidence", {"0", "1", "1.5"}, {"0.5", "0.999"}},
          {"verify.warm_start_min_inlier_ratio", {"-0.5", "1.5"}, {"0", "1"}},
          {"verify.degeneracy_min_sigma_m", {"-0.001"}, {"0", "0.01"}},
          {"verify.lambda_smooth", {"-1"}, {"0", "2"}},
      },
      [](const Config& config) { VerifyParams::from_config(config); });
  // Not a number is refused as it is set, naming the key.
  Config config;
  try {
    config.set("verify.eps_mean_px=.nan");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("verify.eps_mean_px"), std::string::npos) << e.what();
  }
}

TEST(AnchorParams, CountsAndMarginsOutsideTheirRangeAreRefusedNamingTheKey) {
  expect_ranges(
      {
          {"anchors.boundary_margin_px", {"-1"}, {"0", "8"}},
          {"anchors.max_samples_per_part", {"0", "19"}, {"20", "100"}},
          {"anchors.min_separation_px", {"-2"}, {"0"}},
          {"anchors.kmeans_iterations", {"0"}, {"1"}},
          {"anchors.kmeans_attempts", {"0", "-1"}, {"1"}},
      },
      [](const Config& config) { AnchorParams::from_config(config); });
}

}  // namespace
}  // namespace gv2r::core
