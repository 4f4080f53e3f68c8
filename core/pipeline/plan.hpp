#pragma once
// Phase 4 planning on files: from the observation (scene bundle), the verified motion
// (result.json) and the configuration to an executable joint trajectory —
//   grasp candidates (built-in antipodal sampler, or AnyGrasp/graspnetAPI candidates given by
//   the caller) -> mask-constrained selection S_j (trajectory-aware by default)
//   -> TCP induction T_base_tcp(t) = dT_base(t) T_base_tcp(0)
//   -> per-frame IK feasibility, velocity-limited timing, joint smoothing, FK back-check.
// This is what `genvid2robot plan` runs; plan.json is its on-disk form.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/grasp/grasp_candidate.hpp"
#include "core/grasp/grasp_selection.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/trajectory/tcp_induction.hpp"
#include "core/trajectory/trajectory_planner.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

struct PlanTimings {
  double grasp_s = 0.0;  ///< candidate generation (built-in) and selection
  double ik_s = 0.0;     ///< IK feasibility, timing, smoothing and back-check of the plan
  double total_s = 0.0;
};

struct Plan {
  bool feasible = false;
  /// Why there is no executable trajectory: "no_accepted_candidate" (the verification selected
  /// nothing), "no_grasp" (no mask-valid grasp candidate) or "workspace_limit" (the selected
  /// grasp, its pre-grasp or a frame of its trajectory fails IK feasibility).
  std::optional<std::string> failure;
  std::optional<std::string> selected_candidate;  ///< the verified video's name
  std::vector<std::string> joint_names;
  GraspSelection grasps;         ///< every scored candidate; grasps.best() is the chosen one
  TcpTrajectory tcp_trajectory;  ///< nominal, one sample per motion frame
  TrajectoryPlan trajectory;     ///< per-frame IK and the smoothed, timed joint trajectory
  PlanTimings timings;
};

/// Plans Phase 4. `external_grasps` (base frame, e.g. read_anygrasp_npy) replaces the built-in
/// sampler when given. Throws InputError on invalid configuration values.
Plan make_plan(const SceneBundle& scene, const VerificationResult& verification,
               const Config& config, const KinematicChain& chain, const GripperModel& gripper,
               const std::vector<GraspCandidate>* external_grasps = nullptr);

/// plan.json: {"feasible", "failure", "selected_candidate", "joint_names", "grasp" (the chosen
/// one or null: T_base_tcp, T_base_pregrasp, width_m, s, S, E_m, E_r, E_c, q_grasp, ...),
/// "grasp_candidates" (counts and the best `listed_candidates`), "tcp_trajectory" [{t,
/// T_base_tcp, verified}], "frames" [{index, t, feasible, position_error_m, rotation_error_rad,
/// q, causes}], "infeasible_frames", "joint_trajectory" {joint_names, points [{t, q}] (the schema
/// of core/trajectory/joint_trajectory_file.hpp), waypoint_time_s, duration_s,
/// max_velocity_ratio, back_check {...}}, "timings_s"}. Poses are 16 numbers,
/// row-major; radians, metres, seconds.
nlohmann::json plan_to_json(const Plan& plan, int listed_candidates = 10);

/// Writes <out_dir>/plan.json and <out_dir>/config.yaml (the resolved configuration).
void write_plan(const std::filesystem::path& out_dir, const Plan& plan, const Config& config);

}  // namespace gv2r::core
