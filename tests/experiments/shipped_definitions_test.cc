// The definitions shipped in experiments/*.yaml (the paper's tables) are valid against the
// current config and the method names of docs/architecture.md, and ask for the paper's trial
// counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "experiments/definition.hpp"
#include "experiments/method_registry.hpp"
#include "experiments/metrics.hpp"
#include "experiments/trial_plan.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;

MethodRegistry design_methods() {
  MethodRegistry registry;
  for (const char* name : {"genvid2robot", "rigvid_style", "novaflow_style", "rekep_style"})
    registry.add(
        {name, "placeholder", [](const TrialSpec&, const core::Config&) { return TrialRecord{}; }});
  return registry;
}

std::map<std::string, ExperimentDefinition> shipped() {
  const MethodRegistry registry = design_methods();
  std::map<std::string, ExperimentDefinition> definitions;
  for (const auto& entry : fs::directory_iterator(fs::path(GV2R_SOURCE_DIR) / "experiments"))
    if (entry.path().extension() == ".yaml")
      definitions[entry.path().stem().string()] =
          read_definition_file(entry.path(), DefinitionChecks{&registry, true});
  return definitions;
}

TEST(ShippedDefinitions, AllParseAndAreNamedLikeTheirFile) {
  const auto definitions = shipped();
  for (const char* name : {"main_comparison", "filter_ablation", "anchor_selection",
                           "candidate_filtering", "layout_perturbation", "depth_compensation",
                           "runtime_profile", "failure_analysis", "ci_smoke", "pouring_comparison"})
    EXPECT_TRUE(definitions.count(name)) << name;
  for (const auto& [stem, definition] : definitions) EXPECT_EQ(definition.name, stem);
}

TEST(ShippedDefinitions, PaperTrialCounts) {
  const auto definitions = shipped();
  const auto& main = definitions.at("main_comparison");
  EXPECT_EQ(main.trials_per_task, 20);
  EXPECT_EQ(main.tasks.size(), 4u);
  EXPECT_EQ(main.variants.size(), 4u);
  EXPECT_EQ(main.planned_trial_count(), 320);
  EXPECT_EQ(definitions.at("filter_ablation").planned_trial_count(), 160);
  EXPECT_EQ(definitions.at("failure_analysis").planned_trial_count(), 80);
  EXPECT_EQ(definitions.at("candidate_filtering").planned_trial_count(), 80);
  EXPECT_EQ(definitions.at("layout_perturbation").perturb,
            (std::vector<std::string>{"fixed", "mild", "moderate"}));
  const auto& ci = definitions.at("ci_smoke");
  EXPECT_EQ(ci.tasks.size(), 3u);
  EXPECT_EQ(ci.trials_per_task, 2);
  EXPECT_EQ(ci.variants.size(), 2u);
}

TEST(ShippedDefinitions, RuntimeProfileIsThePapersSetting) {
  // 153-frame 640x480 video, 18 semantic anchors (6 KMeans centres on each of the cup's three
  // parts), pinned in the definition's config so a reduced --set does not change it.
  const auto definitions = shipped();
  const auto& profile = definitions.at("runtime_profile");
  ASSERT_EQ(profile.variants.size(), 1u);
  auto expect_paper_setting = [](const core::Config& c) {
    EXPECT_EQ(c.get<int>("sim.image_width"), 640);
    EXPECT_EQ(c.get<int>("sim.image_height"), 480);
    EXPECT_EQ(c.get<int>("videogen.frames"), 153);
    EXPECT_EQ(c.get<std::string>("anchors.strategy"), "semantic");
    EXPECT_EQ(c.get<int>("anchors.clusters_per_part"), 6);
  };
  const core::Config defaults;
  expect_paper_setting(resolve_variant_config(defaults, profile, profile.variants.front()));
  core::Config reduced;
  reduced.set("sim.image_width=320");
  reduced.set("videogen.frames=40");
  expect_paper_setting(resolve_variant_config(reduced, profile, profile.variants.front()));
  // The paper's pouring, and delivery, whose trials reach grasp selection and IK in the twin.
  EXPECT_EQ(profile.tasks, (std::vector<std::string>{"pouring", "delivery"}));
}

TEST(ShippedDefinitions, DiagnosticTablesReadTheirColumns) {
  const auto definitions = shipped();
  const auto& anchors = definitions.at("anchor_selection").tables.front();
  EXPECT_EQ(anchors.metrics, (std::vector<std::string>{"anchor_survival", "valid_pnp_rate",
                                                       "reprojection_error_px"}));
  const auto& filtering = definitions.at("candidate_filtering").tables.front();
  EXPECT_EQ(filtering.metrics,
            (std::vector<std::string>{"candidates_drawn", "pass_rate", "reprojection_error_px"}));
  // The semantic screen's statistics of every method of the main comparison.
  const auto& main_tables = definitions.at("main_comparison").tables;
  const auto screening = std::find_if(main_tables.begin(), main_tables.end(),
                                      [](const auto& t) { return t.name == "screening"; });
  ASSERT_NE(screening, main_tables.end());
  EXPECT_EQ(screening->metrics,
            (std::vector<std::string>{"screen_false_accept_rate", "screen_false_reject_rate",
                                      "wrong_semantics_selected"}));
  for (const auto& id : screening->metrics) EXPECT_NE(find_metric(id), nullptr) << id;
  // The two variants of depth_compensation differ in the compensation alone.
  const auto& depth = definitions.at("depth_compensation");
  ASSERT_EQ(depth.variants.size(), 2u);
  EXPECT_TRUE(resolve_variant_config(core::Config(), depth, depth.variants[0])
                  .get<bool>("depth_compensation.enabled"));
  EXPECT_FALSE(resolve_variant_config(core::Config(), depth, depth.variants[1])
                   .get<bool>("depth_compensation.enabled"));
}

TEST(ShippedDefinitions, GenVid2RobotTrialsAreSharedAcrossDefinitions) {
  // Same base seed and variant name: failure_analysis and candidate_filtering can be
  // tabulated from main_comparison's trials.csv (`tables --definition`).
  const auto definitions = shipped();
  const auto main_plan = plan_trials(definitions.at("main_comparison"));
  for (const char* name : {"failure_analysis", "candidate_filtering", "filter_ablation"}) {
    const auto& definition = definitions.at(name);
    EXPECT_EQ(definition.base_seed, definitions.at("main_comparison").base_seed) << name;
    for (const auto& trial : plan_trials(definition)) {
      if (trial.id.variant != "genvid2robot") continue;
      const bool in_main = std::any_of(main_plan.begin(), main_plan.end(), [&](const auto& m) {
        return m.id == trial.id && m.seed == trial.seed;
      });
      EXPECT_TRUE(in_main) << name << " " << trial.id.to_string();
    }
  }
}

TEST(ShippedDefinitions, PouringComparisonIsTheMainComparisonsPouringColumnOnTheDefaults) {
  const auto definitions = shipped();
  const auto& pouring = definitions.at("pouring_comparison");
  const auto& main = definitions.at("main_comparison");
  EXPECT_EQ(pouring.tasks, (std::vector<std::string>{"pouring"}));
  EXPECT_EQ(pouring.base_seed, main.base_seed);
  EXPECT_EQ(pouring.trials_per_task, main.trials_per_task);
  EXPECT_TRUE(pouring.config.empty());
  for (const auto& variant : pouring.variants)
    EXPECT_TRUE(variant.overrides.empty()) << variant.name;
}

TEST(ShippedDefinitions, AblationsChangeOnlyTheirParameter) {
  const auto definitions = shipped();
  const auto& filter = definitions.at("filter_ablation");
  ASSERT_NE(filter.find_variant("without_filter"), nullptr);
  EXPECT_EQ(filter.find_variant("without_filter")->overrides,
            (std::vector<ConfigOverride>{{"verify.filter", "false"}}));
  const auto& anchors = definitions.at("anchor_selection");
  EXPECT_EQ(anchors.find_variant("random_points")->overrides,
            (std::vector<ConfigOverride>{{"anchors.strategy", "random"}}));
  EXPECT_EQ(anchors.find_variant("uniform_mask_points")->overrides,
            (std::vector<ConfigOverride>{{"anchors.strategy", "uniform_mask"}}));
}

}  // namespace
}  // namespace gv2r::exp
