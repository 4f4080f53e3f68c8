#pragma once
// The interface between the experiment runner and a method: what the runner asks for
// (TrialSpec), what a trial reports (TrialRecord, one row of trials.csv) and the function
// type that runs one trial (TrialFunction).

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/config/config.hpp"
#include "core/pipeline/trial_failure.hpp"
#include "experiments/shared_trial_dir.hpp"
#include "experiments/trial_identity.hpp"

namespace gv2r::exp {

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

/// What the runner asks a method to do: one trial of one variant.
struct TrialSpec {
  std::string experiment;  // definition name
  std::string variant;     // variant name (a method + config overrides)
  std::string method;      // registered method name, e.g. "genvid2robot"
  std::string task;        // pouring | lifting | delivery | sweeping
  std::string perturb;     // fixed | mild | moderate
  int trial_index = 0;
  std::uint64_t seed = 0;  // derive_trial_seed(base_seed, task, trial_index): same for all variants
  std::string trial_key;   // make_trial_key(task, perturb, trial_index): same for all variants
  /// This variant's own output folder for the trial (trial.json, videos); not created.
  std::filesystem::path trial_dir;
  /// The folder shared by all variants of this trial (see SharedTrialDir::ensure). Never null
  /// when the runner calls; a trial function called directly may get nullptr.
  std::shared_ptr<SharedTrialDir> shared;

  TrialId id() const { return {variant, task, perturb, trial_index}; }
};

/// Wall-clock seconds per pipeline module (the paper's runtime table rows); NaN = not run.
struct ModuleTimes {
  double video_s = kNotMeasured;      // candidate video generation / preparation
  double anchors_s = kNotMeasured;    // Phase 1 anchor generation
  double tracking_s = kNotMeasured;   // anchor tracking through the candidates
  double pnp_s = kNotMeasured;        // PnP/RANSAC verification
  double grasp_s = kNotMeasured;      // grasp selection
  double ik_s = kNotMeasured;         // IK feasibility + smoothing
  double execution_s = kNotMeasured;  // approach, grasp, execution (simulated time spent)
  /// Sum of the measured pre-execution modules (video .. ik), the paper's "total latency";
  /// NaN when none was measured.
  double pre_execution_s() const;
};

/// One finished trial: a row of trials.csv. Fields a method does not measure stay NaN.
struct TrialRecord {
  // Identity. The runner fills these from the TrialSpec; a trial function need not.
  std::string variant;
  std::string method;
  std::string task;
  std::string perturb;
  int trial_index = 0;
  std::uint64_t seed = 0;

  // Outcome. success == true exactly when failure == none.
  bool success = false;
  core::TrialFailure failure = core::TrialFailure::task_not_achieved;

  // Phase 1-3 statistics (anchors, tracking, verification).
  int candidates_drawn =
      0;  // generated candidates evaluated before one was accepted or the budget ran out
  int candidates_accepted = 0;                  // of those, how many passed verification
  double reprojection_error_px = kNotMeasured;  // mean e_mean over the candidates drawn, px
  double anchor_survival = kNotMeasured;        // fraction of anchors still tracked (visible), 0..1
  double valid_pnp_rate = kNotMeasured;         // fraction of frames with a valid PnP pose, 0..1
  // Recovered vs true object motion (evaluation only, from the twin's ground truth).
  double rotation_error_deg = kNotMeasured;
  double translation_error_mm = kNotMeasured;
  // Execution TCP error along the camera depth axis, mm, with and without the bounded depth
  // compensation (a trial fills the one(s) it measured).
  double depth_error_compensated_mm = kNotMeasured;
  double depth_error_uncompensated_mm = kNotMeasured;
  // The semantic screen against the twin stand-in's ground truth (evaluation only), counts over
  // the candidates drawn; NaN = not measured (real candidate videos, rows from before them).
  double screen_rejected = kNotMeasured;       // candidates the screen failed
  double semantically_wrong = kNotMeasured;    // candidates with a semantic failure
  double screen_false_accepts = kNotMeasured;  // wrong ones the screen passed
  double screen_false_rejects = kNotMeasured;  // right ones the screen failed
  // The selected candidate was semantically wrong; nullopt when none was selected or unknown.
  std::optional<bool> selected_wrong_semantics;

  ModuleTimes times;
  double wall_time_s = kNotMeasured;  // whole trial, measured by the runner

  std::string error;  // message when the trial function threw (failure == error); else empty
  // The build that ran the trial (core::build_commit(), set by the runner); "" when the
  // trials.csv it was read from predates the column.
  std::string commit;

  TrialId id() const { return {variant, task, perturb, trial_index}; }
};

/// Runs one trial. `config` is the variant's resolved configuration (defaults, the user's
/// --config/--set, the definition's `config` and the variant's overrides), built for this
/// call alone. The runner calls the function CONCURRENTLY from up to `-j N` worker threads,
/// with different specs -- possibly two variants of the same trial at once, which is why the
/// shared folder has a lock. The function must therefore be reentrant: no unsynchronised
/// mutable global state, each call owns its engines (twin, renderer). A std::exception it
/// throws marks that trial failed (core::TrialFailure::error, the message kept) and the run goes
/// on; core::InputError (bad configuration, which would fail every trial) and AbortRun stop the run
/// and propagate.
using TrialFunction = std::function<TrialRecord(const TrialSpec& spec, const core::Config& config)>;

/// Thrown by a trial function to stop the whole run at once (nothing more is recorded; the
/// trials finished so far stay in trials.csv and `--resume` continues).
class AbortRun : public std::runtime_error {
 public:
  explicit AbortRun(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gv2r::exp
