// `genvid2robot synth`: writes an offline test case (scene bundle + candidate videos with known
// motion + gt.json) that `verify` reads unchanged: a synthetic textured box, or, with
// --from-scene, an object of a real RGB-D frame re-rendered under known motions.

#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/synthetic/rerender_case.hpp"
#include "core/synthetic/synthetic_candidates.hpp"

namespace gv2r::app {
namespace {

struct SynthOptions {
  std::string out;
  core::SyntheticCaseOptions scene;
  std::string from_scene;
  core::RerenderCaseOptions rerender;
  std::string aspect;
  std::string framing = "extend";
  CLI::Option* width = nullptr;
  CLI::Option* height = nullptr;
};

void add_box_options(CLI::App* cmd, SynthOptions& o) {
  cmd->add_option("--seed", o.scene.seed, "Texture seed (box)")->capture_default_str();
  cmd->add_option("--rotation-deg", o.scene.rotation_deg,
                  "Total rotation of the true rigid motion (degrees, box)")
      ->capture_default_str();
  cmd->add_option("--candidates", o.scene.candidates,
                  "Which candidates to write (box: rigid, nonrigid, occluded)")
      ->capture_default_str();
}

void add_rerender_options(CLI::App* cmd, SynthOptions& o) {
  cmd->add_option("--from-scene", o.from_scene,
                  "Re-render an object of this real scene bundle (e.g. "
                  "shared/data/rigvid-wateringcan/scene) instead of the box");
  cmd->add_option("--object", o.rerender.object,
                  "With --from-scene: the object to move (can, plant, cloth_patch)")
      ->capture_default_str();
  cmd->add_option("--candidate-scale", o.rerender.candidate_scale,
                  "With --from-scene: candidate video size = observation size x this")
      ->capture_default_str();
  cmd->add_option("--aspect", o.aspect,
                  "With --from-scene: candidate aspect ratio W:H (default: the observation's)");
  cmd->add_option("--framing", o.framing,
                  "With --aspect: extend (the whole view in the video's centred window; verify "
                  "with --set tracking.fit_mode=crop) or crop (a centred cut of the view)")
      ->capture_default_str();
  cmd->add_option("--motions", o.rerender.kinds,
                  "With --from-scene: candidates to write (lift, tilt, pour, turn, approach, "
                  "bend, stretch, occluded)")
      ->delimiter(',')
      ->capture_default_str();
}

int run_box(const SynthOptions& o) {
  const auto result = core::write_synthetic_case(o.out, o.scene);
  std::cout << "scene:      " << result.scene_dir.string() << "\n"
            << "candidates: " << result.candidates_dir.string() << "\n"
            << "truth:      " << (std::filesystem::path(o.out) / "gt.json").string() << "\n";
  return 0;
}

int run_rerender(SynthOptions o) {
  o.rerender.scene_dir = o.from_scene;
  o.rerender.frames = o.scene.frames;
  if (o.width->count() > 0) o.rerender.observation_width = o.scene.width;
  if (o.height->count() > 0) o.rerender.observation_height = o.scene.height;
  if (!o.aspect.empty()) {
    const auto colon = o.aspect.find(':');
    core::require_input(colon != std::string::npos, "--aspect: expected W:H, got " + o.aspect);
    try {
      o.rerender.aspect_width = std::stoi(o.aspect.substr(0, colon));
      o.rerender.aspect_height = std::stoi(o.aspect.substr(colon + 1));
    } catch (const std::exception&) {
      throw core::InputError("--aspect: expected W:H, got " + o.aspect);
    }
  }
  core::require_input(o.framing == "extend" || o.framing == "crop",
                      "--framing: expected extend or crop, got " + o.framing);
  o.rerender.framing =
      o.framing == "crop" ? core::AspectFraming::crop : core::AspectFraming::extend;
  const auto result = core::write_rerender_case(o.out, o.rerender);
  std::cout << "scene:      " << result.scene_dir.string() << " (" << result.observation.width
            << "x" << result.observation.height << ")\n"
            << "candidates: " << result.candidates_dir.string() << " (" << result.candidate.width
            << "x" << result.candidate.height << ")\n"
            << "truth:      " << (std::filesystem::path(o.out) / "gt.json").string() << "\n";
  return 0;
}

const bool kRegistered = register_command(
    {"synth", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<SynthOptions>();
       auto* cmd = app.add_subcommand(
           "synth",
           "Write an offline test case: a textured box observed by a D435-like camera "
           "(scene/), candidate videos rigid.mp4, nonrigid.mp4 (parts move relative to each other) "
           "and occluded.mp4 (long occlusion) in candidates/, and gt.json (evaluation only). "
           "With --from-scene, an object of a real RGB-D frame re-rendered in 2.5D instead: "
           "scene/ at the observation size (default 640x360), candidates lift, tilt, pour, turn, "
           "approach (rigid), bend, stretch (non-rigid) and occluded");
       add_output_dir_option(*cmd, options->out, "Output directory")->required();
       cmd->add_option("--frames", options->scene.frames, "Frames per candidate video")
           ->capture_default_str();
       options->width =
           cmd->add_option("--width", options->scene.width,
                           "Image width (px; --from-scene: observation width, default 640)")
               ->capture_default_str();
       options->height =
           cmd->add_option("--height", options->scene.height,
                           "Image height (px; --from-scene: observation height, default 360)")
               ->capture_default_str();
       add_box_options(cmd, *options);
       add_rerender_options(cmd, *options);
       return [options] {
         return options->from_scene.empty() ? run_box(*options) : run_rerender(*options);
       };
     }});

}  // namespace
}  // namespace gv2r::app
