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

namespace {

// The arm (joint frames 2..7) above the table plane by the clearance; no table, no test.
// The forward-kinematics buffers live in the check, reused across calls.
IkAcceptance arm_table_check(const GraspScene& scene, const KinematicChain& chain,
                             double clearance_m) {
  return [&scene, &chain, clearance_m, T_base_joint = std::vector<Pose>(),
          T_base_tip = Pose()](const Eigen::VectorXd& q) mutable {
    if (!scene.table() || clearance_m <= 0.0) return true;
    chain.fk_all(q, T_base_joint, T_base_tip);
    for (size_t i = 1; i < T_base_joint.size(); ++i)
      if (scene.table()->signed_distance(T_base_joint[i].translation()) < clearance_m) return false;
    return true;
  };
}

// E_m: the contact region between the pads (width plus the contact band each side).
void score_mask_consistency(const GraspScene& scene, const GripperModel& gripper,
                            const GraspSelectionOptions& options, ScoredGrasp& scored) {
  const GraspCandidate& candidate = scored.candidate;
  OrientedBox region;
  region.size_m = {std::min(candidate.width_m + 2 * options.contact_band_m, gripper.max_opening_m),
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
}

// E_c: the gripper opened around the object.
double collision_cost(const GraspScene& scene, const GripperModel& gripper,
                      const GripperProbes& probes, const GraspSelectionOptions& options,
                      const GraspCandidate& candidate) {
  const double opening =
      std::min(gripper.max_opening_m, candidate.width_m + 2 * options.finger_clearance_m);
  return probes.check(scene, candidate.T_base_tcp, opening, options.table_clearance_m, false)
      .fraction();
}

// What the reachability term solves IK with, shared by every candidate.
struct ReachCheck {
  const KinematicChain& chain;
  const Eigen::VectorXd& home;  ///< first IK seed, within the limits
  const GraspSelectionOptions& options;
  const IkOptions& ik_options;
  IkWorkspace& workspace;
  const IkAcceptance& arm_clears_table;
};

// E_r: grasp and pre-grasp IK, manipulability at the grasp. `rng_seed` seeds the grasp IK's
// random restarts.
void score_reachability(const ReachCheck& check, uint64_t rng_seed, ScoredGrasp& scored) {
  const GraspSelectionOptions& options = check.options;
  const IkResult grasp_ik =
      solve_ik_multistart(check.chain, scored.candidate.T_base_tcp, check.home, options.ik_restarts,
                          rng_seed, check.ik_options, check.workspace, check.arm_clears_table);
  const IkResult pregrasp_ik =
      solve_ik(check.chain, scored.T_base_pregrasp, grasp_ik.q, check.ik_options, check.workspace);
  scored.q_grasp = grasp_ik.q;
  scored.q_pregrasp = pregrasp_ik.q;
  scored.arm_clears_table =
      check.arm_clears_table(grasp_ik.q) && check.arm_clears_table(pregrasp_ik.q);
  scored.reachable = grasp_ik.feasible && pregrasp_ik.feasible && scored.arm_clears_table;
  scored.manipulability = check.chain.manipulability(grasp_ik.q);
  scored.E_r = scored.reachable
                   ? std::max(0.0, 1.0 - scored.manipulability / options.manipulability_ref)
                   : 1.0;
}

// Mask-valid candidates first, each group by decreasing S (stable: ties keep their order).
void sort_by_score(std::vector<ScoredGrasp>& scored) {
  std::stable_sort(scored.begin(), scored.end(), [](const ScoredGrasp& a, const ScoredGrasp& b) {
    if (a.mask_valid != b.mask_valid) return a.mask_valid;
    return a.S > b.S;
  });
}

// Checks the whole induced trajectory of the top-k reachable candidates in score order and
// selects the first that passes; the selection stays as it is when none does.
void select_first_feasible_trajectory(const KinematicChain& chain,
                                      const TrajectoryContext& trajectory, int top_k,
                                      IkWorkspace& workspace, GraspSelection& selection) {
  int checked = 0;
  for (size_t i = 0; i < selection.scored.size() && checked < top_k; ++i) {
    ScoredGrasp& scored = selection.scored[i];
    if (!scored.mask_valid) break;
    if (!scored.reachable) continue;
    ++checked;
    const TcpTrajectory tcp =
        induce_tcp_trajectory(*trajectory.motion, scored.candidate.T_base_tcp);
    const TrajectoryPlan plan =
        plan_joint_trajectory(chain, tcp, scored.q_grasp, trajectory.options, workspace);
    scored.trajectory_checked = true;
    scored.trajectory_feasible = plan.feasible;
    scored.trajectory_feasible_frames = plan.ik.feasible_count;
    if (plan.feasible) {
      selection.selected = i;
      break;
    }
  }
}

}  // namespace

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
  const IkAcceptance arm_clears_table =
      arm_table_check(scene, chain, options.arm_table_clearance_m);
  const ReachCheck reach{chain, home, options, ik_options, workspace, arm_clears_table};
  GraspSelection selection;
  selection.scored.reserve(candidates.size());

  for (size_t j = 0; j < candidates.size(); ++j) {
    ScoredGrasp scored;
    scored.candidate = candidates[j];
    score_mask_consistency(scene, gripper, options, scored);
    scored.E_c = collision_cost(scene, gripper, probes, options, scored.candidate);
    scored.T_base_pregrasp =
        scored.candidate.T_base_tcp * Eigen::Translation3d(0, 0, -options.pregrasp_distance_m);
    if (scored.mask_valid) score_reachability(reach, options.ik_seed + j, scored);
    scored.S = scored.candidate.score - options.lambda_mask * scored.E_m -
               options.lambda_reach * scored.E_r - options.lambda_collision * scored.E_c;
    selection.scored.push_back(std::move(scored));
  }
  sort_by_score(selection.scored);
  if (selection.scored.empty() || !selection.scored.front().mask_valid) return selection;
  selection.selected = 0;  // the paper's argmax

  if (!options.trajectory_aware || trajectory == nullptr || trajectory->motion == nullptr)
    return selection;
  select_first_feasible_trajectory(chain, *trajectory, options.trajectory_aware_top_k, workspace,
                                   selection);
  return selection;
}

}  // namespace gv2r::core
