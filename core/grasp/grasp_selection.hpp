#pragma once
// Phase 4a: mask-constrained grasp selection (paper Eq. grasp_selection)
//   S_j = s_j - lambda_m E_m(j) - lambda_r E_r(j) - lambda_c E_c(j),  j* = argmax over the
// mask-valid candidates, with
//   E_m  mask inconsistency: the fraction of the scene points in the grasp's contact region
//        (between the pads, within the finger span) that fall outside the object mask; a
//        candidate is mask-valid when that region has enough points and E_m is small enough;
//   E_r  reachability / near-singularity: 1 when the grasp or its pre-grasp pose fails the IK
//        back-check, else max(0, 1 - w / w_ref) with w the manipulability at the grasp;
//   E_c  collision: the colliding fraction of gripper probes (fingers opened to width plus
//        clearance, and body) against the scene occupancy and the table plane.
// Trajectory-aware mode (beyond the paper, on by default): the top-k candidates by S_j have
// their whole induced trajectory checked (IK + smoothing, core/trajectory) and the best one
// that passes is chosen; when none passes, the argmax of S_j is returned (its trajectory will
// be reported infeasible). Off: the paper-faithful argmax.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/grasp/grasp_candidate.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/trajectory_planner.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

struct GraspSelectionOptions {
  double lambda_mask = 1.0;        ///< lambda_m
  double lambda_reach = 0.5;       ///< lambda_r
  double lambda_collision = 2.0;   ///< lambda_c
  double mask_min_fraction = 0.8;  ///< mask-valid: at least this fraction of the region in the mask
  int mask_min_points = 10;        ///< ... and at least this many region points
  int region_stride_px = 1;        ///< pixel stride when collecting the contact region
  double contact_band_m = 0.004;   ///< the region extends this far beyond the pads' contact
  double manipulability_ref = 0.02;   ///< w_ref of E_r
  double pregrasp_distance_m = 0.08;  ///< pre-grasp pose: this far back along the approach
  double finger_clearance_m = 0.01;   ///< opening for E_c: width + 2 * clearance
  double probe_spacing_m = 0.008;
  double table_clearance_m = 0.005;
  /// Grasp and pre-grasp arm configurations keep every joint frame from the second on at least
  /// this far above the table plane (not in the paper: the gripper probes check the hand, this
  /// keeps the forearm and wrist off the table); 0 disables.
  double arm_table_clearance_m = 0.07;
  bool trajectory_aware = true;
  int trajectory_aware_top_k = 25;
  int ik_restarts = 4;  ///< random restarts of the grasp-pose IK
  uint64_t ik_seed = 0;
  Eigen::VectorXd home_joints;  ///< first IK seed (ik.home_joints_rad)

  /// Reads the `grasp` and `ik` sections. Throws InputError.
  static GraspSelectionOptions from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const GraspSelectionOptions&) const = default;
};

struct ScoredGrasp {
  GraspCandidate candidate;
  Pose T_base_pregrasp = Pose::Identity();
  int region_points = 0;
  double mask_fraction = 0.0;
  bool mask_valid = false;
  bool arm_clears_table = false;  ///< see GraspSelectionOptions::arm_table_clearance_m
  double E_m = 1.0, E_r = 1.0, E_c = 1.0;
  double S = 0.0;
  bool reachable = false;       ///< grasp and pre-grasp pass the IK back-check
  double manipulability = 0.0;  ///< at the grasp solution
  Eigen::VectorXd q_grasp, q_pregrasp;
  bool trajectory_checked = false;
  bool trajectory_feasible = false;
  int trajectory_feasible_frames = 0;
};

struct GraspSelection {
  /// Every candidate, mask-valid ones first, each group by decreasing S.
  std::vector<ScoredGrasp> scored;
  std::optional<size_t> selected;  ///< index into `scored`; empty when no candidate is mask-valid
  const ScoredGrasp* best() const { return selected ? &scored[*selected] : nullptr; }
};

/// The motion a trajectory-aware selection checks candidates against.
struct TrajectoryContext {
  const std::vector<MotionSample>* motion = nullptr;
  TrajectoryOptions options;
};

/// Scores `candidates` and selects one. `trajectory` may be null (then the selection is the
/// argmax whatever options.trajectory_aware says).
GraspSelection select_grasp(const GraspScene& scene, const GripperModel& gripper,
                            const KinematicChain& chain,
                            const std::vector<GraspCandidate>& candidates,
                            const GraspSelectionOptions& options, const IkOptions& ik_options,
                            const TrajectoryContext* trajectory);

}  // namespace gv2r::core
