#include "core/pipeline/plan.hpp"

#include <chrono>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/grasp/antipodal_sampler.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/io/json_file.hpp"
#include "core/trajectory/joint_trajectory_file.hpp"

namespace gv2r::core {
namespace {

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json optional_string(const std::optional<std::string>& s) {
  return s ? nlohmann::json(*s) : nlohmann::json(nullptr);
}

nlohmann::json scored_json(const ScoredGrasp& g) {
  nlohmann::json j = {{"source", g.candidate.source},
                      {"T_base_tcp", pose_to_row_major(g.candidate.T_base_tcp)},
                      {"T_base_pregrasp", pose_to_row_major(g.T_base_pregrasp)},
                      {"width_m", g.candidate.width_m},
                      {"s", g.candidate.score},
                      {"S", g.S},
                      {"E_m", g.E_m},
                      {"E_r", g.E_r},
                      {"E_c", g.E_c},
                      {"mask_fraction", g.mask_fraction},
                      {"mask_valid", g.mask_valid},
                      {"reachable", g.reachable},
                      {"arm_clears_table", g.arm_clears_table},
                      {"manipulability", g.manipulability},
                      {"trajectory_checked", g.trajectory_checked},
                      {"trajectory_feasible", g.trajectory_feasible}};
  if (g.q_grasp.size() > 0) j["q_grasp"] = vector_json(g.q_grasp);
  if (g.q_pregrasp.size() > 0) j["q_pregrasp"] = vector_json(g.q_pregrasp);
  return j;
}

}  // namespace

Plan make_plan(const SceneBundle& scene, const VerificationResult& verification,
               const Config& config, const KinematicChain& chain, const GripperModel& gripper,
               const std::vector<GraspCandidate>* external_grasps) {
  const auto start = std::chrono::steady_clock::now();
  // Read every option first so that a bad value is reported before any work.
  const GraspSceneOptions scene_options = GraspSceneOptions::from_config(config);
  const AntipodalOptions sampler_options = AntipodalOptions::from_config(config);
  const GraspSelectionOptions selection_options = GraspSelectionOptions::from_config(config);
  const TrajectoryOptions trajectory_options = TrajectoryOptions::from_config(config);

  Plan plan;
  plan.joint_names = chain.joint_names();
  plan.selected_candidate = verification.selected;
  if (!verification.selected || verification.motion.empty()) {
    plan.failure = "no_accepted_candidate";
    plan.timings.total_s = seconds_since(start);
    return plan;
  }

  const auto grasp_start = std::chrono::steady_clock::now();
  const GraspScene grasp_scene = GraspScene::from_bundle(scene, scene_options);
  const std::vector<GraspCandidate> candidates =
      external_grasps ? *external_grasps
                      : sample_antipodal_grasps(grasp_scene, gripper, sampler_options);
  const TrajectoryContext context{&verification.motion, trajectory_options};
  plan.grasps = select_grasp(grasp_scene, gripper, chain, candidates, selection_options,
                             trajectory_options.ik, &context);
  plan.timings.grasp_s = seconds_since(grasp_start);
  const ScoredGrasp* grasp = plan.grasps.best();
  if (!grasp) {
    plan.failure = "no_grasp";
    plan.timings.total_s = seconds_since(start);
    return plan;
  }

  const auto ik_start = std::chrono::steady_clock::now();
  plan.tcp_trajectory = induce_tcp_trajectory(verification.motion, grasp->candidate.T_base_tcp);
  IkWorkspace workspace(chain);
  plan.trajectory = plan_joint_trajectory(chain, plan.tcp_trajectory, grasp->q_grasp,
                                          trajectory_options, workspace);
  plan.timings.ik_s = seconds_since(ik_start);
  plan.feasible = grasp->reachable && plan.trajectory.feasible;
  if (!plan.feasible) plan.failure = "workspace_limit";
  plan.timings.total_s = seconds_since(start);
  return plan;
}

nlohmann::json plan_to_json(const Plan& plan, int listed_candidates) {
  nlohmann::json j;
  j["feasible"] = plan.feasible;
  j["failure"] = optional_string(plan.failure);
  j["selected_candidate"] = optional_string(plan.selected_candidate);
  j["joint_names"] = plan.joint_names;
  const ScoredGrasp* grasp = plan.grasps.best();
  j["grasp"] = grasp ? scored_json(*grasp) : nlohmann::json(nullptr);

  int mask_valid = 0;
  nlohmann::json top = nlohmann::json::array();
  for (const auto& g : plan.grasps.scored) {
    if (g.mask_valid) ++mask_valid;
    if (static_cast<int>(top.size()) < listed_candidates) top.push_back(scored_json(g));
  }
  j["grasp_candidates"] = {
      {"total", plan.grasps.scored.size()}, {"mask_valid", mask_valid}, {"best", top}};

  nlohmann::json tcp = nlohmann::json::array();
  for (const auto& sample : plan.tcp_trajectory)
    tcp.push_back({{"t", sample.t},
                   {"T_base_tcp", pose_to_row_major(sample.T_base_tcp)},
                   {"verified", sample.verified}});
  j["tcp_trajectory"] = tcp;

  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : plan.trajectory.ik.frames)
    frames.push_back({{"index", f.index},
                      {"t", f.t},
                      {"feasible", f.feasible},
                      {"position_error_m", f.position_error_m},
                      {"rotation_error_rad", f.rotation_error_rad},
                      {"q", vector_json(f.q)},
                      {"causes", f.causes}});
  j["frames"] = frames;
  j["infeasible_frames"] = plan.trajectory.ik.infeasible_indices();

  const SmoothedTrajectory& smoothed = plan.trajectory.smoothed;
  nlohmann::json trajectory = joint_trajectory_to_json(plan.joint_names, smoothed.trajectory);
  trajectory.update(
      {{"waypoint_time_s", smoothed.waypoint_time_s},
       {"duration_s", smoothed.trajectory.time_s.empty() ? 0.0 : smoothed.trajectory.time_s.back()},
       {"max_velocity_ratio", smoothed.max_velocity_ratio},
       {"within_duration", plan.trajectory.within_duration},
       {"back_check",
        {{"feasible", smoothed.feasible},
         {"max_position_error_m", smoothed.max_position_error_m},
         {"max_rotation_error_rad", smoothed.max_rotation_error_rad},
         {"infeasible_samples", smoothed.infeasible_samples}}}});
  j["joint_trajectory"] = trajectory;
  j["timings_s"] = {
      {"grasp", plan.timings.grasp_s}, {"ik", plan.timings.ik_s}, {"total", plan.timings.total_s}};
  return j;
}

void write_plan(const std::filesystem::path& out_dir, const Plan& plan, const Config& config) {
  std::filesystem::create_directories(out_dir);
  write_json_file(out_dir / "plan.json", plan_to_json(plan));
  config.write_resolved(out_dir);
}

}  // namespace gv2r::core
