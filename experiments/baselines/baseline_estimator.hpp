#pragma once
// The skeleton of the reproduced-style baselines' motion estimate, Phases 1-3 (rigvid_style,
// novaflow_style, rekep_style), a template method. BaselineEstimator::estimate
//  1. begins the call: the method's parameters and input checks (begin(), which returns the
//     call's BaselineSteps);
//  2. samples the method's points on the observation's object (timed as `anchors`; they are
//     the result's anchors) and prepares what every candidate needs from them;
//  3. processes the batch in order until one candidate yields a motion
//     (select_first_processable): the method's depth alignment, tracking and motion fit of one
//     candidate (BaselineSteps::process);
//  4. times the whole call and writes the diagnostics (write_baseline_diagnostics).
// The state of one call lives in its BaselineSteps, so an estimator keeps none between calls.

#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/motion_estimator.hpp"
#include "experiments/baselines/baseline_run.hpp"

namespace gv2r::exp {

/// The steps a baseline fills in for one estimate() call, and the state they share.
class BaselineSteps {
 public:
  virtual ~BaselineSteps() = default;
  /// The method's points on the observation's object (the result's anchors).
  virtual core::AnchorSet sample_points() = 0;
  /// What every candidate needs from the sampled points (object origin, mask, ...); checks
  /// that the points suffice. Throws InputError.
  virtual void prepare(const core::AnchorSet& points) = 0;
  /// One candidate's motion, or the reason it has none; adds its time to `timings`. Throws
  /// InputError on bad files.
  virtual CandidateOutcome process(const core::CandidateVideo& candidate,
                                   const core::AnchorSet& points, core::VerifyTimings& timings) = 0;
};

class BaselineEstimator : public core::MotionEstimator {
 public:
  /// Steps 1-4 above. Throws InputError on bad files or config values.
  core::VerifyRun estimate(const core::SceneBundle& observation,
                           const std::vector<core::CandidateVideo>& batch,
                           const core::Config& config, const core::VerifyRunOptions& options) final;

 protected:
  /// The steps of one call: reads the method's config section and checks `batch`. Throws
  /// InputError.
  virtual std::unique_ptr<BaselineSteps> begin(const core::SceneBundle& observation,
                                               const std::vector<core::CandidateVideo>& batch,
                                               const core::Config& config,
                                               const core::VerifyRunOptions& options) const = 0;
};

}  // namespace gv2r::exp
