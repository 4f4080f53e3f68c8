#include "core/config/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/error.hpp"
#include "tests/fixtures/input_error.hpp"

namespace gv2r::core {
namespace {

TEST(Config, DefaultsHoldThePapersValues) {
  const Config config;
  EXPECT_EQ(config.get<int>("anchors.clusters_per_part"), 5);
  EXPECT_DOUBLE_EQ(config.get<double>("verify.ransac_threshold_px"), 8.0);
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 5.0);
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_max_px"), 12.0);
}

TEST(Config, SetOverridesAKnownKey) {
  Config config;
  config.set("verify.eps_mean_px=3.5");
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 3.5);
  config.set("verify.filter=false");
  EXPECT_FALSE(config.get<bool>("verify.filter"));
}

TEST(Config, UnknownKeysAndBadValuesAreInputErrors) {
  Config config;
  EXPECT_THROW(config.set("verify.eps_mean=3"), InputError);
  EXPECT_THROW(config.set("nonsense"), InputError);
  EXPECT_THROW(config.set("verify={a: 1}"), InputError);
  config.set("verify.eps_mean_px=abc");
  EXPECT_THROW(config.get<double>("verify.eps_mean_px"), InputError);
  EXPECT_THROW(config.merge_yaml("verify: {no_such_key: 1}", "user.yaml"), InputError);
  try {
    config.merge_yaml("anchors: {seeed: 1}", "user.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("anchors.seeed"), std::string::npos);
  }
}

TEST(Config, DuplicateKeysAreInputErrorsNamingTheKeyAndLine) {
  Config config;
  const auto error_of = [&](const std::string& yaml) {
    return fixtures::input_error_of([&] { config.merge_yaml(yaml, "user.yaml"); });
  };
  EXPECT_EQ(error_of("verify:\n  eps_mean_px: 3\n  eps_mean_px: 4\n"),
            "user.yaml: duplicate key 'verify.eps_mean_px' (line 3)");
  EXPECT_EQ(error_of("verify: {filter: false}\nanchors: {seed: 2}\nverify: {filter: true}\n"),
            "user.yaml: duplicate key 'verify' (line 3)");
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 5.0);  // nothing was merged
  EXPECT_TRUE(config.get<bool>("verify.filter"));

  const std::filesystem::path path = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / "dup.yaml";
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << "tracking:\n  window_px: 15\n  tracker: lk\n  window_px: 31\n";
  EXPECT_EQ(fixtures::input_error_of([&] { config.merge_file(path); }),
            path.string() + ": duplicate key 'tracking.window_px' (line 4)");
  // The same key in two sections is no duplicate.
  config.merge_yaml("verify: {min_confidence: 0.4}\ntracking: {min_confidence: 0.6}\n", "ok.yaml");
  EXPECT_DOUBLE_EQ(config.get<double>("verify.min_confidence"), 0.4);
}

TEST(Config, ResolvedYamlRoundTrips) {
  Config config;
  config.set("anchors.clusters_per_part=7");
  Config copy;
  copy.merge_yaml(config.to_yaml(), "resolved");
  EXPECT_EQ(copy.get<int>("anchors.clusters_per_part"), 7);
}

TEST(Config, CopiesAreIndependent) {
  Config original;
  Config copy = original;
  copy.set("verify.eps_mean_px=1.5");
  EXPECT_DOUBLE_EQ(original.get<double>("verify.eps_mean_px"), 5.0);
  Config assigned;
  assigned = copy;
  copy.set("verify.eps_mean_px=2.5");
  EXPECT_DOUBLE_EQ(assigned.get<double>("verify.eps_mean_px"), 1.5);
}

}  // namespace
}  // namespace gv2r::core
