// `genvid2robot sim snapshot|replay|videogen`: the MuJoCo twin from the command line.
//   sim snapshot --task T --seed N [--perturb LEVEL] --out DIR
//       writes the first observation as a scene bundle (rgb, depth, camera.json, masks/,
//       task.json) plus config.yaml.
//   sim replay --task T --seed N [--perturb LEVEL] --joints FILE --out DIR [--no-video]
//       executes a joint trajectory (format: sim/replay/joint_trajectory.hpp) and writes
//       result.json, replay.mp4 and config.yaml; exit 0 when the task succeeded, 3 when not.
//   sim videogen --task T [--seed N] [--perturb LEVEL] --count K --out DIR
//       the generated-video stand-in (sim/videogen/video_generator.hpp): writes
//       DIR/observation/ (the first observation as a scene bundle), DIR/candidates/c<k>.mp4,
//       DIR/mono_depth/c<k>/NNNN.png, DIR/ground_truth/c<k>.json (evaluation only) and
//       DIR/config.yaml.

#include <filesystem>
#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/scene_bundle.hpp"
#include "sim/backend/sim_backend.hpp"
#include "sim/replay/replay.hpp"
#include "sim/twin/twin.hpp"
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
  int count = 4;
  ConfigOptions config;

  sim::TwinOptions twin_options(const core::Config& resolved) const {
    return sim::twin_options_from_config(resolved, task, sim::parse_layout_level(perturb),
                                         sim::parse_seed(seed));
  }
};

void add_scene_options(CLI::App& command, SimArguments& args) {
  command.add_option("--task", args.task, "pouring | lifting | delivery | sweeping")->required();
  command.add_option("--seed", args.seed, "Scene seed (layout, textures, sensor noise)")
      ->required();
  command.add_option("--perturb", args.perturb, "Layout perturbation: fixed | mild | moderate");
  command.add_option("--out", args.out, "Output directory")->required();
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
  const sim::ReplayOptions options = sim::replay_options_from_config(config);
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
  config.write_resolved(out);
  std::cout << "sim videogen: " << args.task << " seed " << args.seed << " (" << args.perturb
            << "): " << videos.size() << " candidates -> " << generator.candidates_dir().string()
            << ", observation -> " << (out / "observation").string()
            << " (ground truth, for evaluation only, in " << generator.ground_truth_dir().string()
            << ")\n";
  return 0;
}

const bool kRegistered = register_command(
    {"sim", [](CLI::App& app) -> std::function<int()> {
       sim::register_backend();
       auto* sim_cmd =
           app.add_subcommand("sim", "The MuJoCo digital twin: snapshot, replay, videogen");
       sim_cmd->require_subcommand(1);
       auto args = std::make_shared<SimArguments>();
       auto* snapshot = sim_cmd->add_subcommand(
           "snapshot", "Write the first observation of a task scene as a scene bundle");
       add_scene_options(*snapshot, *args);
       auto* replay = sim_cmd->add_subcommand(
           "replay", "Execute a joint trajectory on the twin; write result.json and replay.mp4");
       add_scene_options(*replay, *args);
       replay->add_option("--joints", args->joints, "Joint trajectory JSON")->required();
       replay->add_flag("--no-video", args->no_video, "Do not render replay.mp4");
       auto* videogen = sim_cmd->add_subcommand(
           "videogen", "Generated-video stand-in: render candidate videos with ground truth");
       videogen->add_option("--task", args->task, "pouring | lifting | delivery | sweeping")
           ->required();
       videogen->add_option("--seed", args->seed, "Scene seed (default 0)");
       videogen->add_option("--perturb", args->perturb,
                            "Layout perturbation: fixed | mild | moderate");
       videogen->add_option("--count", args->count, "Number of candidate videos to write")
           ->required();
       videogen->add_option("--out", args->out, "Output directory")->required();
       args->config.add_to(*videogen);
       return [args, snapshot, replay, videogen]() -> int {
         if (snapshot->parsed()) return run_snapshot(*args);
         if (videogen->parsed()) return run_videogen(*args);
         if (replay->parsed()) return run_replay(*args);
         return 2;
       };
     }});

}  // namespace
}  // namespace gv2r::app
