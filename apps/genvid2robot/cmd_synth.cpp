// `genvid2robot synth`: writes a synthetic offline test case (scene bundle + candidate videos
// with known motion + gt.json) that `verify` reads unchanged.

#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/synthetic/synthetic_candidates.hpp"

namespace gv2r::app {
namespace {

struct SynthOptions {
  std::string out;
  core::SyntheticCaseOptions scene;
};

const bool kRegistered = register_command(
    {"synth", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<SynthOptions>();
       auto* cmd = app.add_subcommand(
           "synth",
           "Write a synthetic test case: a textured box observed by a D435-like camera "
           "(scene/), candidate videos rigid.mp4, nonrigid.mp4 (parts move relative to each other) "
           "and occluded.mp4 (long occlusion) in candidates/, and gt.json (evaluation only)");
       cmd->add_option("--out", options->out, "Output directory")->required();
       cmd->add_option("--seed", options->scene.seed, "Texture seed")->capture_default_str();
       cmd->add_option("--frames", options->scene.frames, "Frames per candidate video")
           ->capture_default_str();
       cmd->add_option("--width", options->scene.width, "Image width (px)")->capture_default_str();
       cmd->add_option("--height", options->scene.height, "Image height (px)")
           ->capture_default_str();
       cmd->add_option("--rotation-deg", options->scene.rotation_deg,
                       "Total rotation of the true rigid motion (degrees)")
           ->capture_default_str();
       cmd->add_option("--candidates", options->scene.candidates,
                       "Which candidates to write (rigid, nonrigid, occluded)")
           ->capture_default_str();
       return [options] {
         const auto result = core::write_synthetic_case(options->out, options->scene);
         std::cout << "scene:      " << result.scene_dir.string() << "\n"
                   << "candidates: " << result.candidates_dir.string() << "\n"
                   << "truth:      " << (std::filesystem::path(options->out) / "gt.json").string()
                   << "\n";
         return 0;
       };
     }});

}  // namespace
}  // namespace gv2r::app
