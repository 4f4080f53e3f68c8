#pragma once
// Shared helpers of the experiments tests: fresh output folders, small definitions and fake
// trial functions whose outcomes are known in advance.

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/io/text_file.hpp"
#include "experiments/definition.hpp"
#include "experiments/method_registry.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp::testing {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string read_text(const fs::path& path) {
  return core::read_file_text(path).value_or(std::string());
}

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// Deterministic fake outcome. Method "fake_good" succeeds except lifting trial 1; method
/// "fake_bad" succeeds only on pouring trial 0. Both fill every metric from the seed.
inline TrialRecord fake_outcome(const TrialSpec& spec) {
  TrialRecord record;
  const bool good = spec.method == "fake_good";
  record.success = good ? !(spec.task == "lifting" && spec.trial_index == 1)
                        : (spec.task == "pouring" && spec.trial_index == 0);
  record.failure = record.success ? core::TrialFailure::none
                                  : (good ? core::TrialFailure::workspace_limit
                                          : core::TrialFailure::no_accepted_candidate);
  record.candidates_drawn = 1 + static_cast<int>(spec.seed % 3);
  record.candidates_accepted = record.success ? 1 : 0;
  record.reprojection_error_px = 1.0 + 0.5 * static_cast<double>(spec.seed % 4);
  record.anchor_survival = good ? 0.9 : 0.7;
  record.valid_pnp_rate = good ? 0.85 : 0.6;
  record.rotation_error_deg = 2.0;
  record.translation_error_mm = 5.0;
  record.times.video_s = 0.5;
  record.times.anchors_s = 0.25;
  record.times.tracking_s = 0.125;
  record.times.pnp_s = 0.0625;
  record.times.grasp_s = 0.03125;
  record.times.ik_s = 0.015625;
  record.times.execution_s = 1.0;
  return record;
}

inline MethodRegistry fake_registry() {
  MethodRegistry registry;
  registry.add({"fake_good", "test method: mostly succeeds",
                [](const TrialSpec& spec, const core::Config&) { return fake_outcome(spec); }});
  registry.add({"fake_bad", "test method: mostly fails",
                [](const TrialSpec& spec, const core::Config&) { return fake_outcome(spec); }});
  return registry;
}

/// 2 tasks x 2 trials x 2 variants, the CI-sized definition.
inline std::string small_definition_yaml(const std::string& name = "small") {
  return "name: " + name +
         "\n"
         "description: test definition\n"
         "tasks: [pouring, lifting]\n"
         "trials_per_task: 2\n"
         "base_seed: 100\n"
         "variants:\n"
         "  - {name: good, label: Good, method: fake_good}\n"
         "  - name: bad\n"
         "    method: fake_bad\n"
         "    overrides: {verify.filter: false}\n"
         "tables:\n"
         "  - {name: success, rows: variant, columns: task, total_column: true, bold_best: true}\n"
         "  - {name: diagnostics, rows: variant, columns: metric,\n"
         "     metrics: [candidates_drawn, pass_rate, reprojection_error_px, anchor_survival]}\n"
         "  - {name: failures, rows: failure, columns: task, total_row: true}\n";
}

inline ExperimentDefinition small_definition(const MethodRegistry& registry,
                                             const std::string& name = "small") {
  return parse_definition(small_definition_yaml(name), "small.yaml",
                          DefinitionChecks{&registry, true});
}

}  // namespace gv2r::exp::testing
