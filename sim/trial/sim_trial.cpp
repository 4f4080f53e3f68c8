#include "sim/trial/sim_trial.hpp"

#include <memory>
#include <optional>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/accept_all_screen.hpp"
#include "core/pipeline/directory_candidate_source.hpp"
#include "hardware/execution/execution_video.hpp"
#include "hardware/execution/failed_trial.hpp"
#include "sim/backend/sim_backend.hpp"
#include "sim/evaluation/execution_truth.hpp"
#include "sim/evaluation/motion_error.hpp"
#include "sim/evaluation/screen_errors.hpp"
#include "sim/evaluation/witness_video.hpp"
#include "sim/tasks/layout.hpp"
#include "sim/twin/twin_options.hpp"
#include "sim/videogen/semantic_oracle.hpp"
#include "sim/videogen/shared_candidates.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim {
namespace fs = std::filesystem;

namespace {

Eigen::Vector3d anchor_centroid(const core::AnchorSet& anchors) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const core::Anchor& a : anchors) sum += a.p_camera;
  return anchors.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(anchors.size()));
}

// What the stand-in put into each drawn candidate (for the analysis of accepted corruptions).
nlohmann::json candidate_truths(const hw::TrialResult& result, const fs::path& ground_truth_dir) {
  nlohmann::json out = nlohmann::json::array();
  for (const hw::ScreenRecord& s : result.screened) {
    const nlohmann::json gt = read_ground_truth(ground_truth_dir, s.name);
    nlohmann::json kinds = nlohmann::json::array();
    for (const auto& a : gt.value("artifacts", nlohmann::json::array()))
      kinds.push_back({{"kind", a.value("kind", "")}, {"severity", a.value("severity", 0.0)}});
    out.push_back({{"name", s.name},
                   {"clean", gt.value("clean", false)},
                   {"wrong_semantics", gt.value("wrong_semantics", false)},
                   {"artifacts", kinds}});
  }
  return out;
}

hw::TrialSetup trial_setup(const SimTrialRequest& request, const core::Config& config,
                           LayoutLevel level) {
  hw::TrialSetup setup = hw::TrialSetup::from_config(config);
  setup.task = request.task;
  setup.method = request.method;
  setup.seed = request.seed;
  setup.perturb = layout_level_name(level);
  setup.out_dir = request.out_dir;
  return setup;
}

// Phase 2 inputs: the stand-in (seeded by the scene) or the user's videos.
struct CandidateInputs {
  std::unique_ptr<core::CandidateSource> candidates;
  std::unique_ptr<core::SemanticScreen> screen;
  fs::path videogen_dir;
  bool stand_in = false;
  SimVideoGenerator* own_generator = nullptr;
  SharedVideoGenerator* shared_generator = nullptr;
};

void add_shared_generator(const SimTrialRequest& request, const core::Config& config,
                          const std::shared_ptr<Twin>& twin, LayoutLevel level,
                          CandidateInputs& inputs) {
  const std::string key =
      candidate_cache_key(config, request.task, layout_level_name(level), request.seed);
  std::shared_ptr<CandidateCache> cache = request.shared_candidates(key);
  core::require_input(cache != nullptr && cache->key() == key,
                      "run: the shared candidate cache does not match this trial's "
                      "scene and videogen configuration (" +
                          key + ")");
  inputs.videogen_dir = cache->dir();
  auto generator = std::make_unique<SharedVideoGenerator>(
      twin, VideoGenOptions::from_config(config), std::move(cache));
  inputs.shared_generator = generator.get();
  inputs.candidates = std::move(generator);
}

std::unique_ptr<core::SemanticScreen> stand_in_screen(const core::Config& config,
                                                      const fs::path& videogen_dir) {
  const std::string screen_kind = config.get<std::string>("run.semantic_screen");
  core::require_input(
      screen_kind == "oracle" || screen_kind == "none",
      "config: run.semantic_screen must be oracle or none, got '" + screen_kind + "'");
  if (screen_kind == "oracle")
    return std::make_unique<OracleSemanticScreen>(videogen_dir / "ground_truth",
                                                  OracleScreenOptions::from_config(config));
  return std::make_unique<core::AcceptAllScreen>();
}

CandidateInputs candidate_inputs(const SimTrialRequest& request, const core::Config& config,
                                 const std::shared_ptr<Twin>& twin, LayoutLevel level) {
  CandidateInputs inputs;
  inputs.videogen_dir = request.out_dir / "videogen";
  inputs.stand_in = request.candidates_dir.empty();
  if (!inputs.stand_in) {
    inputs.candidates = std::make_unique<core::DirectoryCandidateSource>(request.candidates_dir);
    inputs.screen = std::make_unique<core::AcceptAllScreen>();
    return inputs;
  }
  if (request.shared_candidates) {
    add_shared_generator(request, config, twin, level, inputs);
  } else {
    auto generator = std::make_unique<SimVideoGenerator>(twin, VideoGenOptions::from_config(config),
                                                         inputs.videogen_dir);
    inputs.own_generator = generator.get();
    inputs.candidates = std::move(generator);
  }
  inputs.screen = stand_in_screen(config, inputs.videogen_dir);
  return inputs;
}

// What the pipeline sees: the backend and the candidate inputs, never the twin itself.
hw::TrialInterfaces trial_interfaces(hw::Backend& backend, const std::shared_ptr<Twin>& twin,
                                     const CandidateInputs& inputs,
                                     core::MotionEstimator& estimator) {
  hw::TrialInterfaces interfaces;
  interfaces.backend = &backend;
  interfaces.snapshot = [twin] { return twin->observation(); };
  interfaces.candidates = inputs.candidates.get();
  interfaces.screen = inputs.screen.get();
  interfaces.estimator = &estimator;
  interfaces.task_check = [twin]() -> std::optional<hw::TaskCheckResult> {
    const TaskOutcome outcome = twin->task_outcome();
    return hw::TaskCheckResult{outcome.success, outcome.summary, outcome.metrics};
  };
  return interfaces;
}

void count_candidates(const CandidateInputs& inputs, SimTrialOutcome& outcome) {
  if (inputs.own_generator)
    outcome.candidates_rendered = static_cast<int>(inputs.own_generator->drawn());
  if (inputs.shared_generator) {
    outcome.candidates_rendered = static_cast<int>(inputs.shared_generator->rendered());
    outcome.candidates_reused =
        static_cast<int>(inputs.shared_generator->drawn() - inputs.shared_generator->rendered());
  }
}

// The stand-in's part of the evaluation: what was drawn, the screen's errors and the motion error
// of the selection.
void evaluate_stand_in(const CandidateInputs& inputs, const SimTrialOutcome& outcome,
                       nlohmann::json& evaluation) {
  const hw::TrialResult& r = outcome.result;
  const fs::path& videogen_dir = inputs.videogen_dir;
  evaluation["videogen"] = {{"dir", videogen_dir.string()},
                            {"shared", inputs.shared_generator != nullptr},
                            {"rendered", outcome.candidates_rendered},
                            {"reused", outcome.candidates_reused}};
  evaluation["candidates"] = candidate_truths(r, videogen_dir / "ground_truth");
  evaluation["semantic_screen"] = screen_errors(r, videogen_dir / "ground_truth").to_json();
  if (r.verification.selected && !r.verification.motion.empty()) {
    const nlohmann::json gt =
        read_ground_truth(videogen_dir / "ground_truth", *r.verification.selected);
    evaluation["motion_error"] = motion_error(r.verification.motion, r.observation.T_base_camera,
                                              gt, anchor_centroid(r.verification.anchors))
                                     .to_json();
  }
}

// The execution as filmed: the camera the pipeline reads (execution.mp4) and the twin's
// third-person witness camera (execution_witness.mp4), at every camera read.
struct ExecutionVideos {
  ExecutionVideos(const SimTrialRequest& request, const core::Config& config,
                  const std::shared_ptr<Twin>& twin) {
    if (!request.write_execution_video) return;
    const double fps = 1.0 / config.get<double>("depth_compensation.measure_period_s");
    camera.emplace(request.out_dir / "execution.mp4", fps);
    witness.emplace(twin, request.out_dir / "execution_witness.mp4", fps);
  }
  void attach(hw::TrialInterfaces& interfaces) {
    if (camera) interfaces.observers.push_back(&*camera);
    if (witness) interfaces.observers.push_back(&*witness);
  }
  // Writes the last frames and names the videos written in the evaluation.
  void finish(nlohmann::json& evaluation) {
    if (!camera) return;
    camera->flush();
    witness->flush();
    evaluation["execution_video"] = camera->frames() > 0 ? "execution.mp4" : "";
    evaluation["witness_video"] = witness->frames() > 0 ? "execution_witness.mp4" : "";
  }
  std::optional<hw::ExecutionVideo> camera;
  std::optional<WitnessVideo> witness;
};

// The trial itself; run_sim_trial records its failure when it throws.
SimTrialOutcome run_trial_in_twin(const SimTrialRequest& request, const core::Config& config,
                                  core::MotionEstimator& estimator,
                                  const core::KinematicChain& chain,
                                  const core::GripperModel& gripper) {
  const LayoutLevel level = parse_layout_level(request.perturb);
  const hw::TrialSetup setup = trial_setup(request, config, level);
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, request.task, level, request.seed));
  hw::Backend backend = make_sim_backend(twin);
  const CandidateInputs inputs = candidate_inputs(request, config, twin, level);

  // Evaluation observers hold the twin; the pipeline only ever sees `backend`.
  const std::string object = twin->task().scene().manipulated_object;
  ExecutionTruthRecorder truth(twin, object);
  ExecutionVideos videos(request, config, twin);
  hw::TrialInterfaces interfaces = trial_interfaces(backend, twin, inputs, estimator);
  interfaces.observers.push_back(&truth);
  videos.attach(interfaces);

  SimTrialOutcome outcome;
  outcome.result = hw::run_trial(interfaces, chain, gripper, config, setup);

  // Evaluation against the ground truth, after the fact.
  const hw::TrialResult& r = outcome.result;
  nlohmann::json& evaluation = outcome.evaluation;
  evaluation = nlohmann::json::object();
  count_candidates(inputs, outcome);
  if (inputs.stand_in) evaluate_stand_in(inputs, outcome, evaluation);
  const ExecutionError execution_error =
      r.verification.anchors.empty() ? truth.result()
                                     : truth.result(anchor_centroid(r.verification.anchors));
  if (execution_error.samples > 0)
    evaluation["execution_error"] =
        execution_error.to_json(config.get<bool>("depth_compensation.enabled"));
  videos.finish(evaluation);
  outcome.trial_json = hw::trial_to_json(r, setup, config, evaluation);
  core::write_json_file(request.out_dir / "trial.json", outcome.trial_json);
  return outcome;
}

}  // namespace

SimTrialOutcome run_sim_trial(const SimTrialRequest& request, const core::Config& config,
                              core::MotionEstimator& estimator, const core::KinematicChain& chain,
                              const core::GripperModel& gripper) {
  core::require_input(!request.out_dir.empty(), "run: an output directory is required");
  hw::TrialSetup identity;
  identity.task = request.task;
  identity.method = request.method;
  identity.seed = request.seed;
  identity.perturb = request.perturb;
  return hw::with_failed_trial_record(request.out_dir, identity, [&] {
    return run_trial_in_twin(request, config, estimator, chain, gripper);
  });
}

}  // namespace gv2r::sim
