#include "core/grasp/grasp_selection.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/grasp/gripper_collision.hpp"

namespace gv2r::core {

GraspSelectionOptions GraspSelectionOptions::from_config(const Config& config) {
  GraspSelectionOptions o;
  o.lambda_mask = config.get<double>("grasp.lambda_mask");
  o.lambda_reach = config.get<double>("grasp.lambda_reach");
  o.lambda_collision = config.get<double>("grasp.lambda_collision");
  o.mask_min_fraction = config.get<double>("grasp.mask_min_fraction");
  o.mask_min_points = config.get<int>("grasp.mask_min_points");
  o.contact_band_m = config.get<double>("grasp.contact_band_m");
  o.manipulability_ref = config.get<double>("grasp.manipulability_ref");
  o.pregrasp_distance_m = config.get<double>("grasp.pregrasp_distance_m");
  o.finger_clearance_m = config.get<double>("grasp.finger_clearance_m");
  o.probe_spacing_m = config.get<double>("grasp.probe_spacing_m");
  o.table_clearance_m = config.get<double>("grasp.table_clearance_m");
  o.arm_table_clearance_m = config.get<double>("grasp.arm_table_clearance_m");
  o.trajectory_aware = config.get<bool>("grasp.trajectory_aware");
  o.trajectory_aware_top_k = config.get<int>("grasp.trajectory_aware_top_k");
  o.ik_restarts = config.get<int>("grasp.ik_restarts");
  o.ik_seed = config.get<uint64_t>("ik.seed");
  const auto home = config.get<std::vector<double>>("ik.home_joints_rad");
  o.home_joints =
      Eigen::Map<const Eigen::VectorXd>(home.data(), static_cast<Eigen::Index>(home.size()));
  require_input(o.manipulability_ref > 0.0, "config: grasp.manipulability_ref must be > 0");
  require_input(o.mask_min_fraction >= 0.0 && o.mask_min_fraction <= 1.0,
                "config: grasp.mask_min_fraction must be in [0, 1]");
  require_input(o.ik_restarts >= 0, "config: grasp.ik_restarts must be >= 0");
  require_input(o.arm_table_clearance_m >= 0, "config: grasp.arm_table_clearance_m must be >= 0");
  return o;
}

GraspSelection select_grasp(const GraspScene& scene, const GripperModel& gripper,
                            const KinematicChain& chain,
                            const std::vector<GraspCandidate>& candidates,
                            const GraspSelectionOptions& options, const IkOptions& ik_options,
                            const TrajectoryContext* trajectory) {
  require_input(options.home_joints.size() == chain.dof(),
                "config: ik.home_joints_rad must have " + std::to_string(chain.dof()) + " values");
  const Eigen::VectorXd home = chain.clamp_to_limits(options.home_joints);
  const GripperProbes probes(gripper, options.probe_spacing_m);
  IkWorkspace workspace(chain);
  // The arm (joint frames 2..7) above the table plane by the clearance; no table, no test.
  std::vector<Pose> T_base_joint;
  Pose T_base_tip;
  const IkAcceptance arm_clears_table = [&](const Eigen::VectorXd& q) {
    if (!scene.table() || options.arm_table_clearance_m <= 0.0) return true;
    chain.fk_all(q, T_base_joint, T_base_tip);
    for (size_t i = 1; i < T_base_joint.size(); ++i)
      if (scene.table()->signed_distance(T_base_joint[i].translation()) <
          options.arm_table_clearance_m)
        return false;
    return true;
  };
  GraspSelection selection;
  selection.scored.reserve(candidates.size());

  for (size_t j = 0; j < candidates.size(); ++j) {
    const GraspCandidate& candidate = candidates[j];
    ScoredGrasp scored;
    scored.candidate = candidate;
    // E_m: the contact region between the pads (width plus the contact band each side).
    OrientedBox region;
    region.size_m = {
        std::min(candidate.width_m + 2 * options.contact_band_m, gripper.max_opening_m),
        gripper.finger_width_m, gripper.finger_length_m};
    region.T_frame_box = Pose::Identity();
    region.T_frame_box.translation() =
        Eigen::Vector3d(0, 0, 0.5 * (gripper.fingertip_z_m + gripper.finger_root_z_m));
    int in_mask = 0;
    scene.for_each_point_in_box(candidate.T_base_tcp * region.T_frame_box, region.size_m,
                                options.region_stride_px, [&](const Eigen::Vector3d&, bool mask) {
                                  ++scored.region_points;
                                  if (mask) ++in_mask;
                                });
    scored.mask_fraction =
        scored.region_points > 0 ? static_cast<double>(in_mask) / scored.region_points : 0.0;
    scored.E_m = 1.0 - scored.mask_fraction;
    scored.mask_valid = scored.region_points >= options.mask_min_points &&
                        scored.mask_fraction >= options.mask_min_fraction;

    // E_c: the gripper opened around the object.
    const double opening =
        std::min(gripper.max_opening_m, candidate.width_m + 2 * options.finger_clearance_m);
    scored.E_c =
        probes.check(scene, candidate.T_base_tcp, opening, options.table_clearance_m, false)
            .fraction();

    // E_r: grasp and pre-grasp IK, manipulability at the grasp.
    scored.T_base_pregrasp =
        candidate.T_base_tcp * Eigen::Translation3d(0, 0, -options.pregrasp_distance_m);
    if (scored.mask_valid) {
      const IkResult grasp_ik =
          solve_ik_multistart(chain, candidate.T_base_tcp, home, options.ik_restarts,
                              options.ik_seed + j, ik_options, workspace, arm_clears_table);
      const IkResult pregrasp_ik =
          solve_ik(chain, scored.T_base_pregrasp, grasp_ik.q, ik_options, workspace);
      scored.q_grasp = grasp_ik.q;
      scored.q_pregrasp = pregrasp_ik.q;
      scored.arm_clears_table = arm_clears_table(grasp_ik.q) && arm_clears_table(pregrasp_ik.q);
      scored.reachable = grasp_ik.feasible && pregrasp_ik.feasible && scored.arm_clears_table;
      scored.manipulability = chain.manipulability(grasp_ik.q);
      scored.E_r = scored.reachable
                       ? std::max(0.0, 1.0 - scored.manipulability / options.manipulability_ref)
                       : 1.0;
    }
    scored.S = candidate.score - options.lambda_mask * scored.E_m -
               options.lambda_reach * scored.E_r - options.lambda_collision * scored.E_c;
    selection.scored.push_back(std::move(scored));
  }
  std::stable_sort(selection.scored.begin(), selection.scored.end(),
                   [](const ScoredGrasp& a, const ScoredGrasp& b) {
                     if (a.mask_valid != b.mask_valid) return a.mask_valid;
                     return a.S > b.S;
                   });
  if (selection.scored.empty() || !selection.scored.front().mask_valid) return selection;
  selection.selected = 0;  // the paper's argmax

  if (!options.trajectory_aware || trajectory == nullptr || trajectory->motion == nullptr)
    return selection;
  int checked = 0;
  for (size_t i = 0; i < selection.scored.size() && checked < options.trajectory_aware_top_k; ++i) {
    ScoredGrasp& scored = selection.scored[i];
    if (!scored.mask_valid) break;
    if (!scored.reachable) continue;
    ++checked;
    const TcpTrajectory tcp =
        induce_tcp_trajectory(*trajectory->motion, scored.candidate.T_base_tcp);
    const TrajectoryPlan plan =
        plan_joint_trajectory(chain, tcp, scored.q_grasp, trajectory->options, workspace);
    scored.trajectory_checked = true;
    scored.trajectory_feasible = plan.feasible;
    scored.trajectory_feasible_frames = plan.ik.feasible_count;
    if (plan.feasible) {
      selection.selected = i;
      break;
    }
  }
  return selection;
}

}  // namespace gv2r::core
