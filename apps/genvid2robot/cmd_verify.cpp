// `genvid2robot verify`: Stages 1-2 offline on files (scene bundle + candidate videos [+
// external tracks]) -> result.json, anchors, overlays. Exit 3 when no candidate is accepted.

#include <cstdio>

#include "apps/genvid2robot/command_log.hpp"
#include "apps/genvid2robot/command_registry.hpp"
#include "core/geometry/pose.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/verify/candidate_statistics.hpp"
#include "core/verify/selection_explanation.hpp"

namespace gv2r::app {
namespace {

struct VerifyOptions {
  std::string scene, candidates, tracks, out;
  bool no_overlays = false;
  ConfigOptions config;
  LogOptions log;
};

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[512];
  std::snprintf(text, sizeof(text), pattern, args...);
  return text;
}

void log_summary(const core::VerifyRun& run, const core::VerifyParams& params,
                 const std::string& out) {
  for (const auto& c : run.result.candidates) {
    core::log_result(format(
        "%-12s %-9s e_mean %5.2f px  e_max %6.2f px  r_valid %.3f  L_invalid %3d  C %7.3f%s%s",
        c.name.c_str(), c.accepted ? "ACCEPTED" : "rejected", c.e_mean, c.e_max, c.r_valid,
        c.L_invalid, c.score, c.reject_reason ? "  -- " : "",
        c.reject_reason ? c.reject_reason->c_str() : ""));
    const std::string invalid = core::invalid_frame_summary(c.frames);
    const core::PoseSpread spread = core::worst_pose_spread(c.frames);
    core::log_result(
        format("%-12s E_smooth %.3f px  worst pose 1-sigma %.2f deg / %.1f mm  invalid frames: %s",
               "", c.smoothness, spread.rotation_std_deg, spread.translation_std_mm,
               invalid.empty() ? "none" : invalid.c_str()));
  }
  core::log_result(core::selection_explanation(run.result.candidates, run.result.selected, params));
  core::log_result(
      format("timings: anchors %.3f s, tracking (incl. decode) %.3f s, pnp %.3f s, overlays %.3f "
             "s, total %.3f s",
             run.timings.anchors_s, run.timings.tracking_s, run.timings.pnp_s,
             run.timings.overlay_s, run.timings.total_s));
  core::log_result("wrote " + out + "/result.json, " + out + "/log.txt");
  if (run.result.selected) {
    const auto& last = run.result.motion.back().dT_base;
    core::log_final(
        format("selected: %s; recovered motion at the last frame (base frame): rotation %.2f deg, "
               "translation [%.1f %.1f %.1f] mm",
               run.result.selected->c_str(), core::rotation_angle(last.linear()) * 180.0 / M_PI,
               last.translation().x() * 1000, last.translation().y() * 1000,
               last.translation().z() * 1000));
  } else {
    core::log_final("selected: none -- no candidate passed the rigid-geometric consistency check");
  }
}

const bool kRegistered = register_command(
    {"verify", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<VerifyOptions>();
       auto* cmd = app.add_subcommand(
           "verify",
           "Phases 1-3 offline: sample anchors in the scene bundle, track them through every "
           "candidate video, verify rigid-geometric consistency by per-frame PnP/RANSAC, select "
           "the best accepted candidate; each stage is printed as it starts and ends, then why "
           "each "
           "candidate was accepted or rejected and why the selected one won; DIR/log.txt keeps "
           "the verbose log. Exit 0 when one is selected, 3 when none is accepted.");
       cmd->add_option("--scene", options->scene,
                       "Scene bundle directory (rgb.png, depth.png, "
                       "camera.json, masks/)")
           ->required();
       cmd->add_option("--candidates", options->candidates,
                       "Directory of candidate videos (<name>.mp4 or <name>/ frame folders)")
           ->required();
       cmd->add_option("--tracks", options->tracks,
                       "Directory of external tracks <name>.tracks.npy [T,K,2] or [1,T,K,2] + "
                       "<name>.visibility.npy [T,K] or [1,T,K] (CoTracker output, anchors.json "
                       "order); "
                       "switches the tracker to 'external'");
       add_output_dir_option(*cmd, options->out, "Output directory")->required();
       cmd->add_flag("--no-overlays", options->no_overlays,
                     "Do not write overlays/<name>.mp4 (tracked vs reprojected anchors)");
       options->config.add_to(*cmd);
       options->log.add_to(*cmd);
       return [options] {
         CommandLog log(options->log);
         const core::Config config = options->config.resolve();
         log.write_to(options->out);
         const core::SceneBundle scene = core::read_scene_bundle(options->scene);
         core::VerifyRunOptions run_options;
         run_options.out_dir = options->out;
         run_options.write_overlays = !options->no_overlays;
         run_options.tracks_dir = options->tracks;
         const auto run = core::run_verify(scene, options->candidates, config, run_options);
         log_summary(run, core::VerifyParams::from_config(config), options->out);
         return run.result.selected ? 0 : 3;
       };
     }});

}  // namespace
}  // namespace gv2r::app
