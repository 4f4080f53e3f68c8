#pragma once
// The semantic screen's verdicts of one trial against the stand-in's ground truth (evaluation
// only): how many drawn candidates were semantically wrong (a wrong_semantics or identity
// artifact, has_semantic_failure), how many of those the screen passed (false accepts) and how
// many right ones it failed (false rejects), and whether the selected candidate was a wrong one.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "hardware/execution/trial_runner.hpp"

namespace gv2r::sim {

struct ScreenErrors {
  int screened = 0;            ///< candidates the screen judged (every drawn one)
  int rejected = 0;            ///< of those, failed by the screen
  int semantically_wrong = 0;  ///< of those, carrying a semantic failure
  int false_accepts = 0;       ///< wrong ones the screen passed
  int false_rejects = 0;       ///< right ones the screen failed
  /// The selected candidate carries a semantic failure; nullopt when none was selected.
  std::optional<bool> selected_wrong_semantics;
  /// {"screened", "rejected", "semantically_wrong", "false_accepts", "false_rejects",
  ///  "selected_wrong_semantics" (true | false | null)}.
  nlohmann::json to_json() const;
};

/// Counts over result.screened, reading <ground_truth_dir>/<name>.json of each candidate.
/// Throws core::InputError when a ground truth is missing or malformed.
ScreenErrors screen_errors(const hw::TrialResult& result,
                           const std::filesystem::path& ground_truth_dir);

}  // namespace gv2r::sim
