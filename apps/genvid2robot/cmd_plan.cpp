// `genvid2robot plan`: Phase 4 on files. Scene bundle + verification result (result.json from
// `verify`, or --candidates DIR to run verify first, into <out>/verify/)
// [+ AnyGrasp/graspnetAPI grasps .npy] -> plan.json (selected grasp, TCP trajectory,
// joint trajectory with timestamps, per-frame feasibility) and config.yaml. Exit 3 when no
// feasible plan exists; exit 2 when result.json selects a candidate the acceptance gate (the
// resolved `verify` parameters) does not accept.

#include <cstdio>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/grasp/anygrasp_reader.hpp"
#include "core/pipeline/plan.hpp"
#include "core/pipeline/verification_gate.hpp"
#include "core/pipeline/verify_run.hpp"

namespace gv2r::app {
namespace {

struct PlanOptions {
  std::string scene, verification, candidates, out, grasps;
  std::string urdf = core::KinematicChain::default_urdf_path().string();
  ConfigOptions config;
};

void print_summary(const core::Plan& plan, const std::string& out) {
  if (const auto* g = plan.grasps.best()) {
    const Eigen::Vector3d p = g->candidate.T_base_tcp.translation();
    const Eigen::Vector3d a = g->candidate.T_base_tcp.linear().col(2);
    std::printf(
        "grasp: %s, %zu candidates, S %.3f (s %.3f, E_m %.3f, E_r %.3f, E_c %.3f), width %.1f mm, "
        "TCP [%.3f %.3f %.3f] m, approach [%.2f %.2f %.2f]\n",
        g->candidate.source.c_str(), plan.grasps.scored.size(), g->S, g->candidate.score, g->E_m,
        g->E_r, g->E_c, g->candidate.width_m * 1000, p.x(), p.y(), p.z(), a.x(), a.y(), a.z());
  } else {
    std::printf("grasp: none (%zu candidates)\n", plan.grasps.scored.size());
  }
  const auto& ik = plan.trajectory.ik;
  if (!ik.frames.empty()) {
    const auto& smoothed = plan.trajectory.smoothed;
    std::printf(
        "trajectory: %d/%zu frames IK-feasible; smoothed %zu samples over %.2f s, peak joint speed "
        "%.0f%% of the URDF limit, back-check max %.2f mm / %.3f rad\n",
        ik.feasible_count, ik.frames.size(), smoothed.trajectory.q.size(),
        smoothed.trajectory.time_s.empty() ? 0.0 : smoothed.trajectory.time_s.back(),
        100 * smoothed.max_velocity_ratio, 1000 * smoothed.max_position_error_m,
        smoothed.max_rotation_error_rad);
  }
  std::printf("plan: %s%s%s\n", plan.feasible ? "feasible" : "NOT feasible",
              plan.failure ? " -- " : "", plan.failure ? plan.failure->c_str() : "");
  std::printf("timings: grasp %.1f ms, ik+smoothing %.1f ms, total %.1f ms\n",
              1e3 * plan.timings.grasp_s, 1e3 * plan.timings.ik_s, 1e3 * plan.timings.total_s);
  std::printf("wrote %s/plan.json\n", out.c_str());
}

const bool kRegistered = register_command(
    {"plan", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<PlanOptions>();
       auto* cmd = app.add_subcommand(
           "plan",
           "Phase 4: grasp selection (built-in antipodal sampler or --grasps), TCP induction, "
           "IK feasibility, joint smoothing -> plan.json. Exit 0 when the plan is feasible, 3 "
           "when no feasible plan exists, 2 when result.json selects a candidate the "
           "acceptance gate does not accept (resolved verify parameters).");
       cmd->add_option("--scene", options->scene, "Scene bundle directory")->required();
       auto* verification =
           cmd->add_option("--verification", options->verification,
                           "Verification result (result.json written by `verify`)");
       auto* candidates = cmd->add_option(
           "--candidates", options->candidates,
           "Candidate videos: run verify on them first (its outputs go to <out>/verify/)");
       verification->excludes(candidates);
       add_output_dir_option(*cmd, options->out, "Output directory")->required();
       cmd->add_option("--grasps", options->grasps,
                       "AnyGrasp / graspnetAPI grasp group saved with numpy (N x 17 .npy, camera "
                       "frame); replaces the built-in sampler");
       cmd->add_option("--urdf", options->urdf, "Robot description")->capture_default_str();
       options->config.add_to(*cmd);
       return [options] {
         const core::Config config = options->config.resolve();
         const core::SceneBundle scene = core::read_scene_bundle(options->scene);
         core::require_input(!options->verification.empty() || !options->candidates.empty(),
                             "plan: give --verification FILE or --candidates DIR");
         core::VerificationResult verification;
         if (!options->candidates.empty()) {
           core::VerifyRunOptions verify_options;
           verify_options.out_dir = std::filesystem::path(options->out) / "verify";
           verify_options.write_overlays = false;
           verification =
               core::run_verify(scene, options->candidates, config, verify_options).result;
           std::printf("verify: selected %s\n",
                       verification.selected ? verification.selected->c_str() : "none");
         } else {
           // An edited or stale result.json must not walk past the gate (whose pixel
           // thresholds hold at the observation's width, as in verify).
           verification = core::read_verification_for_planning(
               options->verification,
               core::VerifyParams::from_config(config).at_image_width(scene.intrinsics.width));
         }
         const auto chain = core::KinematicChain::from_urdf_file(
             options->urdf, core::ToolFrame::from_config(config));
         const auto gripper =
             core::GripperModel::from_urdf_file(gripper_urdf(config, options->urdf));
         std::vector<core::GraspCandidate> grasps;
         if (!options->grasps.empty())
           grasps = core::read_anygrasp_npy(options->grasps, scene.T_base_camera, gripper);
         const core::Plan plan = core::make_plan(scene, verification, config, chain, gripper,
                                                 options->grasps.empty() ? nullptr : &grasps);
         core::write_plan(options->out, plan, config);
         print_summary(plan, options->out);
         return plan.feasible ? 0 : 3;
       };
     }});

}  // namespace
}  // namespace gv2r::app
