#pragma once
// What a trial folder (the output of `genvid2robot run`, docs/architecture.md "Data flow")
// holds, read for the trial report. Only trial.json is required; every other piece is
// optional and, when absent or unreadable, leaves a one-line note saying what is missing.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::exp {

/// One verified batch: verify/batch<k>/result.json.
struct VerifiedBatch {
  std::string name;  ///< "batch0"
  core::VerificationResult result;
};

struct TrialFolder {
  std::filesystem::path dir;
  nlohmann::json trial;  ///< trial.json
  core::Config config;   ///< the defaults with trial.json "config" merged in
  std::optional<core::SceneBundle> observation;
  std::vector<VerifiedBatch> batches;      ///< in batch order
  std::optional<nlohmann::json> plan;      ///< plan.json
  std::filesystem::path candidates_dir;    ///< candidate videos; empty when not found
  std::filesystem::path ground_truth_dir;  ///< the twin's per-candidate truth; empty when none
  /// What could not be read, one line each ("observation/: ..."), by piece: "observation",
  /// "verify", "plan", "candidates", "ground_truth".
  std::vector<std::pair<std::string, std::string>> problems;

  /// The problem recorded for `piece`, or empty.
  std::string problem(const std::string& piece) const;
  /// The verified batch whose result holds candidate `name` (nullptr when none).
  const VerifiedBatch* batch_of(const std::string& name) const;
  /// The selected candidate's batch (the last batch holding trial.json "selected").
  const VerifiedBatch* selected_batch() const;
};

/// Reads `dir`. Throws InputError ("<dir>: not a trial folder (no trial.json)", or naming
/// trial.json's problem) when `dir` is not a folder with a readable trial.json object that has
/// "task" and "candidates".
TrialFolder read_trial_folder(const std::filesystem::path& dir);

}  // namespace gv2r::exp
