// `genvid2robot run`: one whole trial of a method against a backend (docs/architecture.md):
// snapshot -> anchors -> candidates -> tracking -> verification -> grasp -> induction -> IK
// feasibility -> approach, grasp, execution with bounded depth compensation -> task check.
//   run --task T --backend sim [--seed N] [--perturb LEVEL] [--method M] [--out DIR]
//       [--candidates DIR] [--no-video]
//   run --task T --backend real --robot-host IP [--robot-port P] [--camera realsense|replay|sim]
//       [--camera-host H] [--camera-port Q] [--calibration FILE] --scene DIR --candidates DIR
//       [--mono-depth DIR] [--verdicts DIR] [--execute] [--method M] [--out DIR]
// writes DIR/trial.json (outcome, failure class and the stage reached, candidates, errors,
// timings, config; also when the run throws), DIR/log.txt (the verbose log),
// DIR/execution.mp4, DIR/observation/, DIR/verify/batch<k>/, DIR/plan.json and, in the twin,
// DIR/videogen/ (the stand-in's candidates and, apart, its ground truth), DIR/report.html
// (run_report.hpp; its path printed last). Exit 0 when the task
// succeeded (real: the execution completed; dry run: every motion command of the rehearsed
// execution within the client's limits, none sent), 3 when the run produced no executable
// trajectory, the task failed or a dry run found violations, 2 on bad input, 4 on a hardware
// fault (the arm was stopped; the message says whether the stop was acknowledged).

#include <filesystem>

#include "apps/genvid2robot/command_log.hpp"
#include "apps/genvid2robot/command_registry.hpp"
#include "apps/genvid2robot/method_estimators.hpp"
#include "apps/genvid2robot/run_report.hpp"
#include "apps/genvid2robot/run_summary.hpp"
#include "core/common/error.hpp"
#include "hardware/execution/file_trial.hpp"
#include "hardware/realman/real_backend.hpp"
#include "hardware/realman/realman_arm.hpp"
#include "hardware/realman/realman_error.hpp"
#include "sim/backend/sim_backend.hpp"
#include "sim/trial/sim_trial.hpp"

namespace gv2r::app {
namespace {

struct RunArguments {
  std::string task;
  std::string backend = "sim";
  std::string seed = "0";
  std::string perturb = "fixed";
  std::string method = "genvid2robot";
  std::string out;
  std::string candidates;
  std::string urdf = core::KinematicChain::default_urdf_path().string();
  bool no_video = false;
  // --backend real
  std::string robot_host, robot_port, camera = "replay", camera_host, camera_port, calibration;
  std::string scene, mono_depth, verdicts;
  bool execute = false;
  ConfigOptions config;
  LogOptions log;
};

// A fault while the arm could be moving is exit 4 (after trial.json and the summary).
void throw_if_hardware_fault(const hw::TrialResult& result) {
  if (result.execution && result.execution->failure == core::TrialFailure::error)
    throw core::HardwareFault(result.execution->failure_detail);
}

// The end of a dry run: the execution went through the client, which checked every motion
// command against its limits, the workspace box and the step caps and sent none. Exit 0 when
// the whole plan is within the limits, 3 with the violations (or when there was no feasible
// plan, or the rehearsal stopped early), 4 on a controller fault.
int report_dry_run(const hw::Backend& backend, const hw::FileTrialOutcome& outcome) {
  if (!outcome.result.plan || !outcome.result.plan->feasible) {
    core::log_final("dry run (no --execute): no feasible plan; nothing checked, nothing sent");
    return 3;
  }
  const auto* arm = dynamic_cast<const hw::realman::RealManArm*>(backend.arm.get());
  core::require_input(arm != nullptr, "dry run: the real backend has no RealMan arm");
  const hw::realman::DryRunReport report = arm->session()->dry_run_report();
  if (!report.violations.empty()) {
    core::log_final("dry run: " + std::to_string(report.checked) + " commands checked, " +
                    std::to_string(report.sent) + " sent, " +
                    std::to_string(report.violations.size()) + " violation" +
                    (report.violations.size() == 1 ? "" : "s") + " of the limits:");
    for (const auto& violation : report.violations) core::log_final("  " + violation);
    return 3;
  }
  throw_if_hardware_fault(outcome.result);
  const auto& execution = outcome.result.execution;
  if (!execution || !execution->completed) {
    core::log_final("dry run: " + std::to_string(report.checked) + " commands checked, " +
                    std::to_string(report.sent) + " sent; the rehearsal stopped early: " +
                    (execution ? execution->failure_detail : "no execution"));
    return 3;
  }
  core::log_final("dry run: " + std::to_string(report.checked) + " commands checked, " +
                  std::to_string(report.sent) + " sent, plan within limits");
  return 0;
}

// The same pipeline against the RM75 over RealMan's JSON protocol (hardware/realman) with the
// first observation, videos and verdicts from files.
int run_real(const RunArguments& args, const core::Config& config, const std::filesystem::path& out,
             core::MotionEstimator& estimator, const core::KinematicChain& chain,
             const core::GripperModel& gripper) {
  core::require_input(!args.robot_host.empty(), "--robot-host: required with --backend real");
  hw::realman::RealBackendHooks hooks;
  hooks.fk_base_tcp = [&chain](const Eigen::VectorXd& q) { return chain.fk(q); };
  hw::realman::register_real_backend(hooks);
  hw::BackendOptions options;
  options.config = config;
  options.values = {{"robot_host", args.robot_host},
                    {"execute", args.execute ? "true" : "false"},
                    {"camera", args.camera}};
  const std::vector<std::pair<std::string, std::string>> optional_values = {
      {"robot_port", args.robot_port},
      {"camera_host", args.camera_host},
      {"camera_port", args.camera_port},
      {"calibration", args.calibration},
      {"scene", args.scene}};
  for (const auto& [key, value] : optional_values)
    if (!value.empty()) options.values[key] = value;
  hw::Backend backend = hw::make_backend("real", options);
  hw::FileTrialRequest request;
  request.setup = hw::TrialSetup::from_config(config);
  request.setup.task = args.task;
  request.setup.method = args.method;
  request.setup.perturb = "real";
  request.setup.out_dir = out;
  request.setup.execute = args.execute;
  request.scene_dir = args.scene;
  request.candidates_dir = args.candidates;
  request.mono_depth_dir = args.mono_depth;
  request.verdicts_dir = args.verdicts;
  request.write_execution_video = !args.no_video;
  // Plan within the client's joint-speed cap (realman.max_joint_speed_rad_s), with 20 % margin
  // for the depth correction and smoothing overshoot, so no streamed step is refused mid-way.
  core::Config planning = config;
  const double cap = config.get<double>("realman.max_joint_speed_rad_s");
  const double fastest = chain.velocity_limits().minCoeff();
  const double scale = config.get<double>("trajectory.velocity_scale");
  if (scale * fastest > 0.8 * cap) {
    const double capped = 0.8 * cap / fastest;
    planning.set("trajectory.velocity_scale=" + std::to_string(capped));
    core::log_info("note: trajectory.velocity_scale " + std::to_string(scale) + " -> " +
                   std::to_string(capped) + " (joint-speed cap " + std::to_string(cap) + " rad/s)");
  }
  hw::FileTrialOutcome outcome;
  try {
    outcome = hw::run_file_trial(backend, request, estimator, chain, gripper, planning);
  } catch (const hw::realman::RealmanFault& e) {
    throw core::HardwareFault(e.what());  // the session has already sent set_arm_stop
  }
  planning.write_resolved(out);
  log_run_summary(outcome.result, outcome.trial_json, core::VerifyParams::from_config(config), out);
  if (!args.execute) return report_dry_run(backend, outcome);
  throw_if_hardware_fault(outcome.result);
  return outcome.result.success ? 0 : 3;
}

int run(const RunArguments& args) {
  CommandLog log(args.log);
  const core::Config config = args.config.resolve();
  core::require_input(args.backend == "sim" || args.backend == "real",
                      "--backend " + args.backend + ": expected sim or real");
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("out") / ("run-" + args.task)
                                        : std::filesystem::path(args.out);
  log.write_to(out);
  auto estimator = make_method_estimator(args.method);
  const auto chain =
      core::KinematicChain::from_urdf_file(args.urdf, core::ToolFrame::from_config(config));
  const auto gripper = core::GripperModel::from_urdf_file(gripper_urdf(config, args.urdf));
  if (args.backend == "real") return run_real(args, config, out, *estimator, chain, gripper);
  sim::SimTrialRequest request;
  request.task = args.task;
  request.method = args.method;
  request.seed = sim::parse_seed(args.seed);
  request.perturb = args.perturb;
  request.out_dir = out;
  request.candidates_dir = args.candidates;
  request.write_execution_video = !args.no_video;
  const sim::SimTrialOutcome outcome =
      sim::run_sim_trial(request, config, *estimator, chain, gripper);
  config.write_resolved(out);
  log_run_summary(outcome.result, outcome.trial_json, core::VerifyParams::from_config(config), out);
  throw_if_hardware_fault(outcome.result);
  return outcome.result.success ? 0 : 3;
}

const bool kRegistered = register_command(
    {"run", [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<RunArguments>();
       auto* cmd = app.add_subcommand(
           "run",
           "One whole trial: snapshot, anchors, candidate videos, tracking, rigid verification, "
           "grasp, induction, IK, execution with bounded depth compensation, task check -> "
           "trial.json, log.txt, execution.mp4 and report.html (the trial report, its path printed "
           "last). Each stage is printed as it starts and ends (stderr; a progress bar on a "
           "terminal), then why each candidate was accepted or rejected and why the selected one "
           "won. Exit 0 on task success, 3 when no executable "
           "trajectory was found or the task failed, 4 on a hardware fault (the arm is "
           "stopped; the message says whether the stop was acknowledged).");
       cmd->add_option("--task", args->task, "pouring | lifting | delivery | sweeping")->required();
       cmd->add_option("--backend", args->backend,
                       "sim (the MuJoCo twin) | real (RM75 over RealMan JSON/TCP)")
           ->capture_default_str();
       cmd->add_option("--seed", args->seed, "Scene and candidate seed")->capture_default_str();
       cmd->add_option("--perturb", args->perturb, "Initial layout: fixed | mild | moderate")
           ->capture_default_str();
       cmd->add_option("--method", args->method, method_names_help())->capture_default_str();
       add_output_dir_option(*cmd, args->out, "Output directory (default out/run-<task>)");
       cmd->add_option("--candidates", args->candidates,
                       "Directory of candidate videos from a real video model "
                       "(docs/architecture.md) instead of the twin's generated-video stand-in");
       cmd->add_option("--urdf", args->urdf, "Robot description")->capture_default_str();
       cmd->add_flag("--no-video", args->no_video,
                     "Do not write the execution videos (execution.mp4 and, in the twin, "
                     "execution_witness.mp4)");
       cmd->add_option("--robot-host", args->robot_host, "real: RM75 controller address");
       cmd->add_option("--robot-port", args->robot_port, "real: controller port (realman.port)");
       cmd->add_option("--camera", args->camera,
                       "real: realsense | replay (a recorded bundle) | sim (the camera of `sim "
                       "serve-rm`)")
           ->capture_default_str();
       cmd->add_option("--camera-host", args->camera_host, "real, camera sim: frame server host");
       cmd->add_option("--camera-port", args->camera_port, "real, camera sim: frame server port");
       cmd->add_option("--calibration", args->calibration,
                       "real: hand-eye calibration file with T_base_camera (docs/real-robot.md)");
       cmd->add_option("--scene", args->scene,
                       "real: the first observation O0 as a scene bundle with SAM part masks "
                       "and task.json (the camera must still see this scene)");
       cmd->add_option("--mono-depth", args->mono_depth,
                       "real: estimated depth videos <name>/NNNN.png (for the baselines)");
       cmd->add_option("--verdicts", args->verdicts,
                       "real: VLM verdict files <name>.screen.json {\"pass\",\"reason\"}");
       cmd->add_flag("--execute", args->execute,
                     "real: let motion commands reach the arm (without it: a dry run that "
                     "rehearses the execution through the client, checking and logging every "
                     "motion command and sending none)");
       args->config.add_to(*cmd);
       args->log.add_to(*cmd);
       return [args] {
         const std::string out = args->out.empty() ? "out/run-" + args->task : args->out;
         return run_with_trial_report(out, args->urdf, [args] { return run(*args); });
       };
     }});

}  // namespace
}  // namespace gv2r::app
