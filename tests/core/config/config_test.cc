#include "core/config/config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/common/error.hpp"
#include "core/config/config_schema.hpp"
#include "core/pipeline/config_check.hpp"
#include "tests/fixtures/input_error.hpp"

namespace gv2r::core {
namespace {

TEST(Config, DefaultsHoldThePapersValues) {
  const Config config;
  // anchors.clusters_per_part is the project's own (20; the paper's K_m is 5), see default.yaml.
  EXPECT_EQ(config.get<int>("anchors.clusters_per_part"), 20);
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
  EXPECT_THROW(config.set("verify.eps_mean_px=abc"), InputError);
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 5.0);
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

std::string set_error(const std::string& assignment) {
  Config config;
  try {
    config.set(assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ConfigValues, AValueNotOfItsDefaultsKindIsRefusedNamingKeyKindAndValue) {
  const std::string number = set_error("verify.eps_mean_px=abc");
  EXPECT_TRUE(contains(number, "verify.eps_mean_px: expected a number, got 'abc'")) << number;
  const std::string flag = set_error("verify.filter=nope");
  EXPECT_TRUE(contains(flag, "verify.filter: expected a boolean (true | false), got 'nope'"))
      << flag;
  const std::string integer = set_error("tracking.window_px=21.5");
  EXPECT_TRUE(contains(integer, "tracking.window_px: expected an integer, got '21.5'")) << integer;
  const std::string list = set_error("sim.camera_position_m=[0.7, 0.1]");
  EXPECT_TRUE(contains(list, "sim.camera_position_m: expected a list of 3 numbers"));
  EXPECT_TRUE(contains(list, "(2 elements)")) << list;
  const std::string joints = set_error("ik.home_joints_rad=[0, 0, 0, 0, 0, 0, x]");
  EXPECT_TRUE(contains(joints, "expected a list of 7 numbers")) << joints;
  EXPECT_TRUE(contains(set_error("verify.eps_max_px=.inf"), "expected a number"));
}

TEST(ConfigValues, ValuesOfTheRightKindAreAccepted) {
  Config config;
  config.set("verify.eps_mean_px=4");  // an integer where a number is expected
  config.set("verify.filter=false");
  config.set("sim.camera_position_m=[0.7, -0.3, 0.5]");
  config.set("grasp.insertion_depths_m=[0.01, 0.02, 0.03]");  // a list of any length
  config.set("execution.release_tasks=[delivery, sweeping]");
  config.set("realman.host=10.0.0.2");
  config.set("experiments.gnuplot=");  // no value: a string key takes it
  EXPECT_DOUBLE_EQ(config.get<double>("verify.eps_mean_px"), 4.0);
  EXPECT_EQ(config.get<std::vector<double>>("grasp.insertion_depths_m").size(), 3u);
  EXPECT_EQ(config.get<std::string>("realman.host"), "10.0.0.2");
}

TEST(ConfigValues, EveryProblemOfAFileIsReportedAtOnce) {
  Config config;
  std::vector<std::string> problems;
  config.merge_yaml("verify: {eps_mean_px: abc, filter: nope, eps_mean: 3}\nsim: {image_width: x}",
                    "user.yaml", problems);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_TRUE(contains(problems[2], "unknown key 'verify.eps_mean'"));
  EXPECT_TRUE(contains(problems[2], "did you mean verify.eps_mean_px?")) << problems[2];
  EXPECT_TRUE(contains(problems[3], "user.yaml: sim.image_width: expected an integer"));
  try {
    config.merge_yaml("verify: {eps_mean_px: abc, filter: nope}", "user.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(contains(message, "2 problems")) << message;
    EXPECT_TRUE(contains(message, "verify.eps_mean_px") && contains(message, "verify.filter"));
    EXPECT_FALSE(contains(message, "\n"));
  }
}

TEST(ConfigValues, UnknownKeysNameTheClosestKnownKey) {
  EXPECT_TRUE(contains(set_error("verify.eps_mean=3"), "did you mean verify.eps_mean_px?"));
  EXPECT_TRUE(contains(set_error("tracking.traker=lk"), "did you mean tracking.tracker?"));
  EXPECT_EQ(closest_key("sim.camera_positon_m"), "sim.camera_position_m");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(ConfigValues, EnumerationsAcceptOnlyTheirParsersNames) {
  const Config defaults;
  for (const auto& choice : config_choices()) {
    ASSERT_TRUE(defaults.has(choice.key)) << choice.key;
    const std::string value = defaults.get<std::string>(choice.key);
    EXPECT_NE(std::find(choice.names.begin(), choice.names.end(), value), choice.names.end())
        << choice.key << " default " << value;
    if (!choice.parse) continue;
    for (const auto& name : choice.names) EXPECT_NO_THROW(choice.parse(name)) << name;
    EXPECT_THROW(choice.parse("cotracker"), InputError) << choice.key;
  }
  EXPECT_TRUE(config_problems(defaults).empty());
  Config config;
  config.set("tracking.tracker=cotracker");
  config.set("verify.ransac_solver=epnp");
  const auto problems = config_problems(config);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "tracking.tracker: expected one of lk | dis | external, got 'cotracker'");
  EXPECT_TRUE(contains(problems[1], "verify.ransac_solver: expected one of p3p | opencv_epnp"));
}

TEST(ConfigValues, RangeChecksOfTheSectionsRunBeforeAnyWork) {
  Config config;
  config.set("tracking.window_px=4");
  config.set("verify.min_anchors=3");
  config.set("verify.eps_mean_px=-3");
  config.set("verify.eta_valid=1.5");
  const auto problems = config_problems(config);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0], "verify.eps_mean_px: expected a number > 0, got -3");
  EXPECT_EQ(problems[1], "verify.eta_valid: expected a number in [0, 1], got 1.5");
  EXPECT_TRUE(contains(problems[2], "tracking.window_px"));
  // The verify section's own checks report its first problem (here eps_mean_px again).
  EXPECT_EQ(problems[3].rfind("verify.", 0), 0u) << problems[3];
}

TEST(ConfigValues, KeyCommentsComeFromDefaultYaml) {
  EXPECT_EQ(key_comment("verify.eps_mean_px").value_or("?"), "epsilon_mean");
  const std::string survival = key_comment("verify.min_anchor_survival").value_or("");
  EXPECT_TRUE(contains(survival, "or fewer than this fraction of ALL anchors"));
  EXPECT_TRUE(contains(survival, "remnant of the anchor set")) << survival;
  EXPECT_EQ(key_comment("sim.camera_mounts.pouring.position_m").value_or("?"), "");
  EXPECT_TRUE(contains(key_comment("realman").value_or(""), "The real RM75 backend"));
  EXPECT_FALSE(key_comment("verify.no_such_key").has_value());
}

// default.yaml is the one place that says where a value comes from: every key is covered by a
// [paper: ...] or [ours: ...] tag (its own or its section's), the tags are not part of the
// comment, and the paper's values are exactly these keys.
TEST(ConfigValues, EveryKeySaysWhereItsValueComesFrom) {
  std::set<std::string> from_paper;
  for (const std::string& key : default_leaf_keys()) {
    const auto provenance = key_provenance(key);
    ASSERT_TRUE(provenance.has_value()) << key << ": no [paper: ...] or [ours: ...] tag";
    EXPECT_FALSE(provenance->detail.empty()) << key;
    const std::string comment = key_comment(key).value_or("");
    EXPECT_FALSE(contains(comment, "[paper:") || contains(comment, "[ours:")) << key;
    if (!provenance->from_paper) continue;
    from_paper.insert(key);
    EXPECT_EQ(provenance->declared_at, key);
    EXPECT_TRUE(contains(provenance->detail, "Eq. ") || contains(provenance->detail, "Sec. "))
        << key << ": " << provenance->detail;
  }
  const std::set<std::string> expected = {"anchors.strategy",
                                          "verify.filter",
                                          "verify.ransac_threshold_px",
                                          "verify.min_anchors",
                                          "verify.eps_mean_px",
                                          "verify.eps_max_px",
                                          "ik.backcheck_position_m",
                                          "ik.backcheck_rotation_rad",
                                          "depth_compensation.enabled",
                                          "depth_compensation.gain",
                                          "depth_compensation.max_correction_m",
                                          "run.candidates_per_batch"};
  EXPECT_EQ(from_paper, expected);
  const auto timestep = key_provenance("sim.timestep_s");
  ASSERT_TRUE(timestep.has_value());
  EXPECT_FALSE(timestep->from_paper);
  EXPECT_EQ(timestep->declared_at, "sim");
  EXPECT_FALSE(key_provenance("verify.no_such_key").has_value());
}

}  // namespace
}  // namespace gv2r::core
