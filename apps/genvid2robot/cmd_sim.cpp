// `genvid2robot sim snapshot|replay|serve-rm|videogen|oracle-tracks`: the MuJoCo twin from the
// command line.
//   sim snapshot --task T --seed N [--perturb LEVEL] --out DIR
//       writes the first observation as a scene bundle (rgb, depth, camera.json, masks/,
//       task.json) plus config.yaml.
//   sim replay --task T --seed N [--perturb LEVEL] --joints FILE --out DIR [--no-video]
//       executes a joint trajectory (plan.json, or the format of sim/replay/joint_trajectory.hpp)
//       and writes
//       result.json, replay.mp4 and config.yaml; exit 0 when the task succeeded, 3 when not.
//   sim serve-rm --task T [--seed N] [--perturb LEVEL] --port P [--camera-port C]
//       [--timeout S]
//       serves the twin as a RealMan controller on 127.0.0.1:P (sim/serve/twin_rm_server.hpp)
//       and its camera on 127.0.0.1:C (default P + netcam.port_offset; hardware/netcam/) until
//       SIGINT / SIGTERM or S wall-clock seconds; prints one "serve-rm: ready ..." line first.
//       --port 0 picks a free pair of ports (printed).
//   sim videogen --task T [--seed N] [--perturb LEVEL] --count K --out DIR [--contact-sheet]
//       the generated-video stand-in (sim/videogen/video_generator.hpp): writes
//       DIR/observation/ (the first observation as a scene bundle), DIR/candidates/c<k>.mp4,
//       DIR/mono_depth/c<k>/NNNN.png, DIR/ground_truth/c<k>.json (evaluation only), the
//       semantic ORACLE's verdicts DIR/verdicts/c<k>.screen.json and DIR/config.yaml; with
//       --contact-sheet also DIR/contact_sheets/c<k>.png (sim/videogen/contact_sheet.hpp).
//   sim oracle-tracks --ground-truth DIR --anchors FILE --scene DIR --out DIR [--candidates DIR]
//       the tracking ORACLE (sim/evaluation/oracle_tracks.hpp, evaluation only): for every
//       ground_truth/<name>.json, the anchors' true tracks as <name>.tracks.npy and
//       <name>.visibility.npy in OUT (the CoTracker file format); with --candidates also copies
//       <name>.mp4 there, so that OUT is a candidate folder for `run --candidates OUT
//       --set tracking.tracker=external` (or `verify --tracks OUT`); --clean-only skips the
//       candidates with artifacts (`run --candidates` screens nothing).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/anchors/anchor_set.hpp"
#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "core/tracking/external_tracks.hpp"
#include "hardware/realman/realman_settings.hpp"
#include "hardware/realman/urdf_joint_limits.hpp"
#include "sim/backend/sim_backend.hpp"
#include "sim/evaluation/oracle_tracks.hpp"
#include "sim/replay/replay.hpp"
#include "sim/serve/twin_rm_server.hpp"
#include "sim/twin/twin.hpp"
#include "sim/videogen/contact_sheet.hpp"
#include "sim/videogen/semantic_oracle.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::app {
namespace {

struct SimArguments {
  std::string task;
  std::string seed = "0";
  std::string perturb = "fixed";
  std::string out;
  std::string joints;
  bool no_video = false;
  int port = -1;
  int camera_port = -1;
  double timeout_s = 0.0;
  int count = 4;
  std::string ground_truth, anchors, scene, candidates;  // oracle-tracks
  bool clean_only = false;
  bool contact_sheet = false;
  ConfigOptions config;

  sim::TwinOptions twin_options(const core::Config& resolved) const {
    return sim::TwinOptions::from_config(resolved, task, sim::parse_layout_level(perturb),
                                         sim::parse_seed(seed));
  }
};

void add_scene_options(CLI::App& command, SimArguments& args) {
  command.add_option("--task", args.task, "pouring | lifting | delivery | sweeping")->required();
  command.add_option("--seed", args.seed, "Scene seed (layout, textures, sensor noise)")
      ->required();
  command.add_option("--perturb", args.perturb, "Layout perturbation: fixed | mild | moderate");
  add_output_dir_option(command, args.out, "Output directory")->required();
  args.config.add_to(command);
}

int run_snapshot(const SimArguments& args) {
  const core::Config config = args.config.resolve();
  sim::Twin twin(args.twin_options(config));
  const std::filesystem::path out(args.out);
  core::write_scene_bundle(out, twin.observation());
  config.write_resolved(out);
  std::cout << "sim snapshot: " << args.task << " seed " << args.seed << " (" << args.perturb
            << ") -> " << out.string() << "\n";
  return 0;
}

int run_replay(const SimArguments& args) {
  const core::Config config = args.config.resolve();
  const sim::ReplayOptions options = sim::ReplayOptions::from_config(config);
  sim::Twin twin(args.twin_options(config));
  const sim::JointTrajectory trajectory = sim::read_joint_trajectory(args.joints, twin.robot());
  const std::filesystem::path out(args.out);
  std::filesystem::create_directories(out);
  const std::string video = args.no_video ? "" : "replay.mp4";
  const sim::ReplayResult result = sim::replay_joint_trajectory(
      twin, trajectory, options, video.empty() ? std::filesystem::path() : out / video);
  core::write_json_file(out / "result.json",
                        sim::replay_result_json(result, twin, trajectory, video));
  config.write_resolved(out);
  std::cout << "sim replay: " << args.task << " seed " << args.seed << ": "
            << (result.outcome.success ? "success" : "task not achieved") << " ("
            << result.outcome.summary << ") -> " << (out / "result.json").string() << "\n";
  return result.outcome.success ? 0 : 3;
}

std::atomic<bool> g_stop_serving{false};

extern "C" void request_stop(int) { g_stop_serving = true; }

// The emulator options of serve-rm: the client's gripper scale and stream replies, the arm
// model's joint limits (an out-of-limit target is refused as the controller does) and its
// inverse kinematics for movej_p.
hw::realman::RmEmulatorOptions twin_emulator_options(const hw::realman::RealmanSettings& realman,
                                                     const core::Config& config) {
  hw::realman::RmEmulatorOptions options;
  options.gripper_stroke_m = realman.gripper.stroke_m;
  options.gripper_force_full_scale_n = realman.gripper.force_full_scale_n;
  options.reply_to_canfd = realman.arm.stream_replies;
  options.joint_limits =
      hw::realman::read_joint_limits(realman.urdf_path, hw::realman::rm75_arm_joint_names());
  auto chain = std::make_shared<core::KinematicChain>(
      core::KinematicChain::from_urdf_file(realman.urdf_path));
  auto workspace = std::make_shared<core::IkWorkspace>(*chain);
  const core::IkOptions ik = core::IkOptions::from_config(config);
  options.ik_base_tcp = [chain, workspace, ik](
                            const core::Pose& target,
                            const Eigen::VectorXd& seed) -> std::optional<Eigen::VectorXd> {
    const core::IkResult result = core::solve_ik(*chain, target, seed, ik, *workspace);
    if (!result.feasible) return std::nullopt;
    return result.q;
  };
  return options;
}

int run_serve_rm(const SimArguments& args) {
  const core::Config config = args.config.resolve();
  core::require_input(args.port >= 0 && args.port <= 65535,
                      "--port " + std::to_string(args.port) + ": must be in 0..65535");
  core::require_input(
      args.camera_port >= -1 && args.camera_port <= 65535,
      "--camera-port " + std::to_string(args.camera_port) + ": must be in 0..65535");
  core::require_input(args.timeout_s >= 0.0, "--timeout: must be >= 0 seconds");
  const hw::realman::RealmanSettings realman = hw::realman::realman_settings(config);
  sim::TwinOptions twin_options = args.twin_options(config);
  // One movej_canfd of the client advances the twin by one client period.
  twin_options.arm.stream_period_s = realman.arm.stream_period_s;
  auto twin = std::make_shared<sim::Twin>(twin_options);

  sim::TwinRmServerOptions options;
  options.rm_port = args.port;
  options.camera_port = args.camera_port;
  options.camera_port_offset = config.get<int>("netcam.port_offset");
  options.emulator = twin_emulator_options(realman, config);
  std::unique_ptr<sim::TwinRmServer> server;
  try {
    server = std::make_unique<sim::TwinRmServer>(twin, options);
  } catch (const hw::realman::ConnectionError& e) {
    throw core::InputError("--port " + std::to_string(args.port) + ": " + e.what());
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::cout << "serve-rm: ready: " << args.task << " seed " << args.seed << " (" << args.perturb
            << "), RealMan JSON on 127.0.0.1:" << server->rm_port()
            << ", camera frames and get_task_outcome on 127.0.0.1:" << server->camera_port()
            << std::endl;
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop_serving) {
    if (args.timeout_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            args.timeout_s)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  server->shutdown();
  const std::string outcome = server->with_twin([](sim::Twin& t) {
    const sim::TaskOutcome o = t.task_outcome();
    return std::string(o.success ? "success" : "task not achieved") + " (" + o.summary + ")";
  });
  std::cout << "serve-rm: stopped after " << server->emulator().received().size()
            << " RealMan commands; task: " << outcome << std::endl;
  return 0;
}

int run_videogen(const SimArguments& args) {
  core::require_input(args.count >= 1,
                      "--count: must be at least 1 (got " + std::to_string(args.count) + ")");
  const core::Config config = args.config.resolve();
  const sim::VideoGenOptions options = sim::VideoGenOptions::from_config(config);
  auto twin = std::make_shared<sim::Twin>(args.twin_options(config));
  const std::filesystem::path out(args.out);
  core::write_scene_bundle(out / "observation", twin->observation());
  sim::SimVideoGenerator generator(twin, options, out);
  const auto videos = generator.draw(static_cast<std::size_t>(args.count));
  // The semantic screen ORACLE's verdicts in the VLM verdict-file format (VerdictFileScreen),
  // so that `run --backend real --verdicts DIR/verdicts` can use them.
  sim::OracleSemanticScreen oracle(generator.ground_truth_dir(),
                                   sim::OracleScreenOptions::from_config(config));
  for (const core::CandidateVideo& video : videos) {
    const core::ScreenVerdict verdict = oracle.screen(video, twin->task().scene().instruction);
    core::write_json_file(out / "verdicts" / (video.name + ".screen.json"),
                          {{"pass", verdict.pass}, {"reason", verdict.reason}});
  }
  if (args.contact_sheet)
    sim::write_contact_sheets(videos, generator.ground_truth_dir(), out / "contact_sheets");
  config.write_resolved(out);
  std::cout << "sim videogen: " << args.task << " seed " << args.seed << " (" << args.perturb
            << "): " << videos.size() << " candidates -> " << generator.candidates_dir().string()
            << ", observation -> " << (out / "observation").string() << ", oracle verdicts -> "
            << (out / "verdicts").string() << " (ground truth, for evaluation only, in "
            << generator.ground_truth_dir().string() << ")\n";
  return 0;
}

int run_oracle_tracks(const SimArguments& args) {
  namespace fs = std::filesystem;
  const fs::path gt_dir(args.ground_truth), out(args.out);
  core::require_input(fs::is_directory(gt_dir),
                      "--ground-truth " + args.ground_truth + ": not a directory");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(gt_dir))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  core::require_input(!files.empty(),
                      "--ground-truth " + args.ground_truth + ": no <name>.json ground truth");
  const core::AnchorSet anchors = core::read_anchors_json(args.anchors);
  const core::SceneBundle scene = core::read_scene_bundle(args.scene);
  int copied = 0, written = 0;
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    const nlohmann::json ground_truth = core::read_json_file(file);
    if (args.clean_only && !ground_truth.value("clean", false)) continue;
    const core::Tracks tracks = sim::oracle_tracks(ground_truth, anchors, scene.intrinsics);
    ++written;
    core::write_external_tracks({out / (name + ".tracks.npy"), out / (name + ".visibility.npy")},
                                tracks);
    if (args.candidates.empty()) continue;
    const fs::path video = fs::path(args.candidates) / (name + ".mp4");
    core::require_input(fs::is_regular_file(video), "--candidates " + args.candidates + ": no " +
                                                        name + ".mp4 for " + file.string());
    fs::copy_file(video, out / video.filename(), fs::copy_options::overwrite_existing);
    ++copied;
  }
  core::require_input(written > 0, "--ground-truth " + args.ground_truth + ": no clean candidate");
  std::cout << "sim oracle-tracks: " << written << " candidates, " << anchors.size()
            << " anchors: ORACLE tracks (true motion, evaluation only) -> " << out.string();
  if (copied > 0) std::cout << " with " << copied << " videos";
  std::cout << "\n";
  return 0;
}

const bool kRegistered = register_command(
    {"sim", [](CLI::App& app) -> std::function<int()> {
       sim::register_backend();
       auto* sim_cmd = app.add_subcommand(
           "sim", "The MuJoCo digital twin: snapshot, replay, videogen, serve-rm, oracle-tracks");
       sim_cmd->require_subcommand(1);
       auto args = std::make_shared<SimArguments>();
       auto* snapshot = sim_cmd->add_subcommand(
           "snapshot", "Write the first observation of a task scene as a scene bundle");
       add_scene_options(*snapshot, *args);
       auto* replay = sim_cmd->add_subcommand(
           "replay", "Execute a joint trajectory on the twin; write result.json and replay.mp4");
       add_scene_options(*replay, *args);
       replay
           ->add_option("--joints", args->joints,
                        "Joint trajectory JSON: plan.json from `plan`, or {joint_names, "
                        "points [{t, q, gripper}]} (sim/replay/joint_trajectory.hpp)")
           ->required();
       replay->add_flag("--no-video", args->no_video, "Do not render replay.mp4");
       auto* serve = sim_cmd->add_subcommand(
           "serve-rm",
           "Serve the twin as a RealMan RM75 controller (JSON/TCP) and its camera, on "
           "127.0.0.1 only");
       serve->add_option("--task", args->task, "pouring | lifting | delivery | sweeping")
           ->required();
       serve->add_option("--seed", args->seed, "Scene seed (default 0)");
       serve->add_option("--perturb", args->perturb,
                         "Layout perturbation: fixed | mild | moderate");
       serve->add_option("--port", args->port, "RealMan JSON port on 127.0.0.1 (0: a free one)")
           ->required();
       serve->add_option("--camera-port", args->camera_port,
                         "Camera frame port (default: --port + netcam.port_offset)");
       serve->add_option(
           "--timeout", args->timeout_s,
           "Stop after this many wall-clock seconds (default 0: until SIGINT/SIGTERM)");
       args->config.add_to(*serve);
       auto* videogen = sim_cmd->add_subcommand(
           "videogen", "Generated-video stand-in: render candidate videos with ground truth");
       videogen->add_option("--task", args->task, "pouring | lifting | delivery | sweeping")
           ->required();
       videogen->add_option("--seed", args->seed, "Scene seed (default 0)");
       videogen->add_option("--perturb", args->perturb,
                            "Layout perturbation: fixed | mild | moderate");
       videogen->add_option("--count", args->count, "Number of candidate videos to write")
           ->required();
       add_output_dir_option(*videogen, args->out, "Output directory")->required();
       videogen->add_flag("--contact-sheet", args->contact_sheet,
                          "Also write contact_sheets/<name>.png per candidate: evenly spaced "
                          "frames and a timeline naming each artifact (kind, severity, frames)");
       args->config.add_to(*videogen);
       auto* oracle = sim_cmd->add_subcommand(
           "oracle-tracks",
           "Tracking ORACLE for evaluation: the anchors' true tracks from the stand-in's ground "
           "truth, as CoTracker-format files");
       oracle
           ->add_option("--ground-truth", args->ground_truth,
                        "Folder of ground_truth/<name>.json (sim videogen or run output)")
           ->required();
       oracle
           ->add_option("--anchors", args->anchors,
                        "anchors.json of the run (e.g. <run>/verify/batch0/anchors.json)")
           ->required();
       oracle->add_option("--scene", args->scene, "The first observation (camera.json intrinsics)")
           ->required();
       add_output_dir_option(*oracle, args->out,
                             "Output folder for <name>.tracks.npy/.visibility.npy")
           ->required();
       oracle->add_option("--candidates", args->candidates,
                          "Also copy <name>.mp4 from this folder into --out");
       oracle->add_flag("--clean-only", args->clean_only,
                        "Only the candidates without artifacts (ground truth \"clean\"), e.g. to "
                        "see planning and execution on clean motion alone");
       return [args, snapshot, replay, serve, videogen, oracle]() -> int {
         if (oracle->parsed()) return run_oracle_tracks(*args);
         if (snapshot->parsed()) return run_snapshot(*args);
         if (videogen->parsed()) return run_videogen(*args);
         if (replay->parsed()) return run_replay(*args);
         if (serve->parsed()) return run_serve_rm(*args);
         return 2;
       };
     }});

}  // namespace
}  // namespace gv2r::app
