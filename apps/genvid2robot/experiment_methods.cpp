// Registers the methods of docs/architecture.md with the experiment runner
// (experiments/method_registry): each runs one trial in the twin (sim::run_sim_trial) with its own
// motion estimator (Phases 1-3) and the shared grasp source, IK checker and execution, and reports
// a row of trials.csv. Registered here, in a file linked into the binary, so the linker keeps it.

#include <cmath>

#include "apps/genvid2robot/method_estimators.hpp"
#include "experiments/method_registry.hpp"
#include "sim/trial/sim_trial.hpp"
#include "sim/videogen/shared_candidates.hpp"

namespace gv2r::app {
namespace {

double number(const nlohmann::json& j, const char* a, const char* b) {
  if (!j.is_object() || !j.contains(a) || !j[a].is_object() || !j[a].contains(b) ||
      !j[a][b].is_number())
    return exp::kNotMeasured;
  return j[a][b].get<double>();
}

// The semantic screen's errors against the stand-in's ground truth (sim/evaluation/
// screen_errors.hpp); left not measured without them (real candidate videos).
void add_screen_errors(const nlohmann::json& evaluation, exp::TrialRecord& record) {
  if (!evaluation.contains("semantic_screen")) return;
  const nlohmann::json& s = evaluation["semantic_screen"];
  record.screen_rejected = s.at("rejected").get<double>();
  record.semantically_wrong = s.at("semantically_wrong").get<double>();
  record.screen_false_accepts = s.at("false_accepts").get<double>();
  record.screen_false_rejects = s.at("false_rejects").get<double>();
  if (s.at("selected_wrong_semantics").is_boolean())
    record.selected_wrong_semantics = s["selected_wrong_semantics"].get<bool>();
}

exp::TrialRecord to_record(const sim::SimTrialOutcome& outcome, const core::Config& config) {
  const hw::TrialResult& r = outcome.result;
  const nlohmann::json& j = outcome.trial_json;
  exp::TrialRecord record;
  record.success = r.success;
  record.failure = r.failure;
  record.candidates_drawn = r.candidates_drawn;
  // Means over the candidates the method estimated (those the screen passed). A baseline's
  // candidates left "not evaluated" after its selection have no frames and are not counted;
  // the reprojection error only over candidates with a valid frame (its e_mean is over those).
  double e_sum = 0, r_valid_sum = 0, survival_sum = 0;
  int e_count = 0, frame_count = 0, survival_count = 0;
  for (const core::CandidateResult& c : r.estimated) {
    if (c.accepted) ++record.candidates_accepted;
    if (c.frames.empty()) continue;
    r_valid_sum += c.r_valid;
    ++frame_count;
    if (std::isfinite(c.e_mean) && c.r_valid > 0) {
      e_sum += c.e_mean;
      ++e_count;
    }
    if (std::isfinite(c.anchor_survival)) {
      survival_sum += c.anchor_survival;
      ++survival_count;
    }
  }
  if (e_count > 0) record.reprojection_error_px = e_sum / e_count;
  if (frame_count > 0) record.valid_pnp_rate = r_valid_sum / frame_count;
  if (survival_count > 0) record.anchor_survival = survival_sum / survival_count;
  record.rotation_error_deg = number(j, "motion_error", "rotation_deg");
  record.translation_error_mm = number(j, "motion_error", "translation_mm");
  if (j["execution_error"].is_object()) {
    const double e = number(j, "execution_error", "depth_axis_mm");
    if (config.get<bool>("depth_compensation.enabled"))
      record.depth_error_compensated_mm = e;
    else
      record.depth_error_uncompensated_mm = e;
  }
  add_screen_errors(outcome.evaluation, record);
  const hw::TrialTimings& t = r.timings;
  record.times.video_s = t.video_s;
  record.times.anchors_s = t.anchors_s;
  record.times.tracking_s = t.tracking_s;
  record.times.pnp_s = t.pnp_s;
  if (r.plan) {
    record.times.grasp_s = t.grasp_s;
    record.times.ik_s = t.ik_s;
  }
  if (r.execution) record.times.execution_s = t.execution_s;
  if (r.failure == core::TrialFailure::error) record.error = r.failure_detail;
  return record;
}

exp::TrialFunction trial_function(const std::string& method) {
  return [method](const exp::TrialSpec& spec, const core::Config& config) {
    static const auto chain =
        core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
    static const auto gripper =
        core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
    auto estimator = make_method_estimator(method);
    sim::SimTrialRequest request;
    request.task = spec.task;
    request.method = method;
    request.seed = spec.seed;
    request.perturb = spec.perturb;
    request.out_dir = spec.trial_dir;
    request.write_execution_video = false;
    // Every variant of this trial judges the same candidates: rendered once into the trial's
    // shared folder (one cache per scene/videogen configuration), reused by the others.
    if (spec.shared && config.get<bool>("experiments.share_candidates"))
      request.shared_candidates = [shared = spec.shared](const std::string& key) {
        return shared->object<sim::CandidateCache>(
            key, [&] { return std::make_shared<sim::CandidateCache>(shared->path() / key, key); });
      };
    return to_record(sim::run_sim_trial(request, config, *estimator, chain, gripper), config);
  };
}

const bool kRegistered = [] {
  exp::register_method({"genvid2robot",
                        "GenVid2Robot: semantic anchors, per-frame PnP/RANSAC rigid verification, "
                        "grasp-time TCP transfer, bounded depth compensation (in the twin)",
                        trial_function("genvid2robot")});
  exp::register_method({"rigvid_style",
                        "RIGVid-style (reproduced): semantic screening only, tracked points lifted "
                        "with affinely aligned estimated depth, per-frame 6D pose",
                        trial_function("rigvid_style")});
  exp::register_method({"novaflow_style",
                        "NovaFlow-style (reproduced): dense DIS object flow, median-scaled "
                        "estimated depth, frame-to-first Kabsch, no reprojection gate",
                        trial_function("novaflow_style")});
  exp::register_method({"rekep_style",
                        "ReKep-style (reproduced): keypoint goal relations from the final frame, "
                        "subgoal poses interpolated",
                        trial_function("rekep_style")});
  return true;
}();

}  // namespace
}  // namespace gv2r::app
