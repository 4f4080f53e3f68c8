// The definitions shipped in experiments/*.yaml (the paper's tables) are valid against the
// current config and the method names of DESIGN.md, and ask for the paper's trial counts.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "experiments/definition.hpp"
#include "experiments/method_registry.hpp"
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
                           "runtime_profile", "failure_analysis", "ci_smoke"})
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
  EXPECT_EQ(ci.tasks.size(), 2u);
  EXPECT_EQ(ci.trials_per_task, 2);
  EXPECT_EQ(ci.variants.size(), 2u);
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
