#pragma once
// Stages 1-2 of a method as one exchangeable step of a run: from the observation O0 and one
// batch of screened candidate videos to per-candidate statistics, a selection and the
// selected relative motion dT_base(t) of the manipulated object (VerifyRun). GenVid2Robot's
// estimator is rigid-geometric verification (run_verify); the reproduced baselines
// (experiments/baselines/) estimate motion their own way and share everything after it
// (grasp source, IK checker, execution), as in the paper.

#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "core/pipeline/verify_run.hpp"

namespace gv2r::core {

class MotionEstimator {
 public:
  virtual ~MotionEstimator() = default;
  /// Method name as in docs/architecture.md ("genvid2robot", "rigvid_style", ...).
  virtual std::string method() const = 0;
  /// Estimates the motion of every candidate of `batch` and selects at most one
  /// (result.selected; result.motion is empty when none is selected). `options.out_dir`
  /// receives the method's diagnostics when not empty. Throws InputError on bad input.
  virtual VerifyRun estimate(const SceneBundle& observation,
                             const std::vector<CandidateVideo>& batch, const Config& config,
                             const VerifyRunOptions& options) = 0;
};

/// GenVid2Robot's Phases 1-3: anchors, tracking, per-frame PnP/RANSAC verification,
/// selection and smoothing (run_verify over the batch's videos).
std::unique_ptr<MotionEstimator> make_rigid_verification_estimator();

}  // namespace gv2r::core
