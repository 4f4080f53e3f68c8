#include "experiments/baselines/baseline_estimator.hpp"

namespace gv2r::exp {

core::VerifyRun BaselineEstimator::estimate(const core::SceneBundle& observation,
                                            const std::vector<core::CandidateVideo>& batch,
                                            const core::Config& config,
                                            const core::VerifyRunOptions& options) {
  const auto start = Clock::now();
  const std::unique_ptr<BaselineSteps> steps = begin(observation, batch, config, options);
  core::VerifyRun run;
  const auto t0 = Clock::now();
  run.result.anchors = steps->sample_points();
  run.timings.anchors_s = seconds_since(t0);
  steps->prepare(run.result.anchors);
  select_first_processable(
      batch,
      [&](const core::CandidateVideo& candidate, core::VerifyTimings& timings) {
        return steps->process(candidate, run.result.anchors, timings);
      },
      run);
  run.timings.total_s = seconds_since(start);
  write_baseline_diagnostics(options, run, config);
  return run;
}

}  // namespace gv2r::exp
