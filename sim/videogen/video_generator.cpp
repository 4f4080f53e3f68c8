#include "sim/videogen/video_generator.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "core/common/log.hpp"
#include "core/io/json_file.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {
namespace {

nlohmann::json pose_json(const core::Pose& T) { return core::pose_to_row_major(T); }

/// Objects that ride along with the manipulated one in the video (the cup's content).
std::vector<std::string> companions(const Twin& twin, const std::string& object) {
  std::vector<std::string> out;
  if (object != "cup") return out;
  for (const auto& name : twin.object_names())
    if (name.rfind("sphere_", 0) == 0) out.push_back(name);
  return out;
}

void write_mono_depth(const cv::Mat& depth_m, double a, double b, const MonoDepthOptions& o,
                      cv::RNG& rng, const std::filesystem::path& path) {
  cv::Mat noise(depth_m.size(), CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat png(depth_m.size(), CV_16U, cv::Scalar(0));
  for (int v = 0; v < depth_m.rows; ++v)
    for (int u = 0; u < depth_m.cols; ++u) {
      const double d = depth_m.at<float>(v, u);
      if (d <= 0) continue;
      const double value = a * d + b + o.noise_rel * d * noise.at<float>(v, u);
      png.at<uint16_t>(v, u) =
          static_cast<uint16_t>(std::clamp(std::lround(value / o.png_scale), 1L, 65535L));
    }
  if (!cv::imwrite(path.string(), png))
    throw core::InputError(path.string() + ": cannot write the mono depth frame");
}

std::vector<double> range_of(const core::Config& config, const std::string& key) {
  return {config.get<double>(key + "_min"), config.get<double>(key + "_max")};
}

/// The candidate's artifacts: the forced ones when given, else drawn from the configured rates.
std::vector<Artifact> candidate_artifacts(const VideoGenOptions& options, int frames,
                                          core::Random& random) {
  if (!options.forced_artifacts) return sample_artifacts(options.artifacts, frames, random);
  std::vector<Artifact> artifacts;
  for (const Artifact& request : *options.forced_artifacts)
    artifacts.push_back(make_artifact(request, frames, random));
  return artifacts;
}

/// The image artifacts of frame t on `rgb`; shake last, since it moves the whole image.
void apply_image_artifacts(const std::vector<Artifact>& artifacts, int t, int frames,
                           const ObjectRegion& region, const cv::Mat& background, cv::Mat& rgb) {
  for (const Artifact& a : artifacts)
    if (a.kind != ArtifactKind::kShake) apply_image_artifact(a, t, frames, region, background, rgb);
  for (const Artifact& a : artifacts)
    if (a.kind == ArtifactKind::kShake) apply_image_artifact(a, t, frames, region, background, rgb);
}

/// What one candidate shows: the scripted motion with its artifacts, and the affine distortion
/// of its mono depth.
struct CandidatePlan {
  MotionScript script;
  std::vector<Artifact> artifacts;
  std::vector<core::Pose> T_base_object;  ///< per frame, after the script artifacts
  double a_depth = 1.0;
  double b_depth = 0.0;
};

CandidatePlan plan_candidate(const Twin& twin, const VideoGenOptions& options,
                             std::uint64_t candidate_seed) {
  core::Random random(candidate_seed);
  CandidatePlan plan;
  plan.script = make_motion_script(twin, options.script, candidate_seed);
  plan.artifacts = candidate_artifacts(options, options.script.frames, random);
  plan.T_base_object = plan.script.T_base_object;
  for (const Artifact& a : plan.artifacts)
    plan.T_base_object = apply_script_artifact(a, plan.T_base_object);
  plan.a_depth = random.uniform(options.mono_depth.scale_min, options.mono_depth.scale_max);
  plan.b_depth = random.uniform(options.mono_depth.offset_min_m, options.mono_depth.offset_max_m);
  return plan;
}

/// Renders the frames of one candidate in the twin: the object (and what rides along) moved
/// along the plan, the image artifacts applied. Changes the twin's state; the caller restores it.
class FrameRenderer {
 public:
  FrameRenderer(Twin& twin, const VideoGenOptions& options, const CandidatePlan& plan,
                std::uint64_t candidate_seed)
      : twin_(twin),
        options_(options),
        plan_(plan),
        depth_rng_(candidate_seed),
        T_base_camera_(twin.T_base_camera_true()),
        riders_(companions(twin, plan.script.object)),
        T0_inverse_(plan.T_base_object.front().inverse()),
        imperfections_(options.imperfections,
                       core::Random::derive(candidate_seed, core::Random::label("imperfections")),
                       options.script.frames, options.fps) {
    for (const auto& rider : riders_) T_base_rider0_.push_back(twin.object_pose(rider));
    with_depth_.show_robot = false;
    rgb_only_ = with_depth_;
    rgb_only_.depth = false;
    rgb_only_.segmentation = false;
  }

  const core::Pose& T_base_camera() const { return T_base_camera_; }
  const CandidateImperfections& imperfections() const { return imperfections_; }

  /// Writes frame t to `writer` and its mono depth into `mono_depth_dir`; returns its motion.
  nlohmann::json render(int t, cv::VideoWriter& writer,
                        const std::filesystem::path& mono_depth_dir) {
    const int frames = options_.script.frames;
    const core::Pose dT_base = plan_.T_base_object[t] * T0_inverse_;
    place(dT_base, false);
    RenderedFrame frame = twin_.render(with_depth_);
    const ObjectRegion region = object_region(twin_.part_masks(frame, plan_.script.object));
    cv::Mat background;
    for (const Artifact& a : plan_.artifacts)
      if (needs_background(a, t) && background.empty()) {
        place(dT_base, true);
        background = twin_.render(rgb_only_).rgb;
        place(dT_base, false);
      }
    imperfections_.apply_to_object(t, region, frame.rgb);
    apply_image_artifacts(plan_.artifacts, t, frames, region, background, frame.rgb);
    imperfections_.apply_to_image(t, region, frame.rgb);
    writer.write(frame.rgb);
    char file[32];
    std::snprintf(file, sizeof(file), "%04d.png", t);
    write_mono_depth(frame.depth_m, plan_.a_depth, plan_.b_depth, options_.mono_depth, depth_rng_,
                     mono_depth_dir / file);
    const core::Pose dT_camera = T_base_camera_.inverse() * dT_base * T_base_camera_;
    return {{"t", t},
            {"T_base_object", pose_json(plan_.T_base_object[t])},
            {"dT_base", pose_json(dT_base)},
            {"dT_camera", pose_json(dT_camera)},
            {"imperfections", imperfections_.frame_record(t, frame.rgb.cols)}};
  }

 private:
  /// Moves the object and its riders by dT_base from their first poses, or out of view.
  void place(const core::Pose& dT_base, bool hidden) {
    core::Pose away = core::Pose::Identity();
    away.translation() = Eigen::Vector3d(0, 0, -5.0);
    twin_.set_object_pose(plan_.script.object,
                          hidden ? away : dT_base * plan_.T_base_object.front());
    for (size_t r = 0; r < riders_.size(); ++r)
      twin_.set_object_pose(riders_[r],
                            hidden ? away * core::Pose(Eigen::Translation3d(0.02 * r, 0, 0))
                                   : dT_base * T_base_rider0_[r]);
  }

  Twin& twin_;
  const VideoGenOptions& options_;
  const CandidatePlan& plan_;
  cv::RNG depth_rng_;
  const core::Pose T_base_camera_;
  const std::vector<std::string> riders_;
  std::vector<core::Pose> T_base_rider0_;
  const core::Pose T0_inverse_;
  RenderOptions with_depth_;
  RenderOptions rgb_only_;
  CandidateImperfections imperfections_;
};

}  // namespace

VideoGenOptions VideoGenOptions::from_config(const core::Config& config) {
  VideoGenOptions o;
  o.script = MotionScriptOptions::from_config(config);
  o.fps = config.get<double>("videogen.fps");
  o.seed = config.get<std::uint64_t>("videogen.seed");
  o.artifacts.clean_fraction = config.get<double>("videogen.clean_fraction");
  o.artifacts.max_artifacts = config.get<int>("videogen.max_artifacts");
  o.artifacts.severity_min = config.get<double>("videogen.severity_min");
  o.artifacts.severity_max = config.get<double>("videogen.severity_max");
  o.artifacts.weights.clear();
  for (const ArtifactKind kind : artifact_kinds()) {
    const std::string key = "videogen.artifact_weights." + artifact_kind_name(kind);
    const double w = config.get<double>(key);
    core::require_input(w >= 0, "config " + key + ": must be >= 0");
    o.artifacts.weights.push_back(w);
  }
  o.imperfections = ImperfectionOptions::from_config(config);
  const auto scale = range_of(config, "videogen.mono_depth.scale");
  const std::vector<double> offset = {config.get<double>("videogen.mono_depth.offset_min_m"),
                                      config.get<double>("videogen.mono_depth.offset_max_m")};
  o.mono_depth.scale_min = scale[0], o.mono_depth.scale_max = scale[1];
  o.mono_depth.offset_min_m = offset[0], o.mono_depth.offset_max_m = offset[1];
  o.mono_depth.noise_rel = config.get<double>("videogen.mono_depth.noise_rel");
  o.mono_depth.png_scale = config.get<double>("videogen.mono_depth.png_scale");
  core::require_input(o.fps > 0, "config videogen.fps: must be positive");
  core::require_input(o.artifacts.clean_fraction >= 0 && o.artifacts.clean_fraction <= 1,
                      "config videogen.clean_fraction: must be in [0, 1]");
  const int kinds = static_cast<int>(artifact_kinds().size());
  core::require_input(o.artifacts.max_artifacts >= 1 && o.artifacts.max_artifacts <= kinds,
                      "config videogen.max_artifacts: must be in 1.." + std::to_string(kinds));
  core::require_input(0 <= o.artifacts.severity_min &&
                          o.artifacts.severity_min <= o.artifacts.severity_max &&
                          o.artifacts.severity_max <= 1,
                      "config videogen.severity_min/max: need 0 <= min <= max <= 1");
  core::require_input(
      0 < o.mono_depth.scale_min && o.mono_depth.scale_min <= o.mono_depth.scale_max,
      "config videogen.mono_depth.scale_min/max: need 0 < min <= max");
  core::require_input(o.mono_depth.offset_min_m <= o.mono_depth.offset_max_m,
                      "config videogen.mono_depth.offset_min_m/max_m: need min <= max");
  core::require_input(o.mono_depth.noise_rel >= 0,
                      "config videogen.mono_depth.noise_rel: must be >= 0");
  core::require_input(o.mono_depth.png_scale > 0,
                      "config videogen.mono_depth.png_scale: must be positive");
  return o;
}

SimVideoGenerator::SimVideoGenerator(std::shared_ptr<Twin> twin, VideoGenOptions options,
                                     std::filesystem::path out_dir)
    : twin_(std::move(twin)), options_(std::move(options)), out_(std::move(out_dir)) {
  core::require_input(twin_ != nullptr, "videogen: no twin");
  std::error_code error;
  for (const auto& dir : {candidates_dir(), ground_truth_dir(), mono_depth_dir()}) {
    std::filesystem::create_directories(dir, error);
    if (error)
      throw core::InputError(dir.string() + ": cannot create directory (" + error.message() + ")");
  }
}

std::string SimVideoGenerator::describe() const {
  return "sim videogen (stand-in: scripted " + twin_->task().name() +
         " motion rendered in the twin with seeded artifacts), seed " +
         std::to_string(options_.seed);
}

std::vector<core::CandidateVideo> SimVideoGenerator::draw(std::size_t count) {
  std::vector<core::CandidateVideo> out;
  for (std::size_t k = 0; k < count; ++k) {
    core::log_progress("videogen", static_cast<int>(k), static_cast<int>(count));
    out.push_back(render(drawn_++));
    core::log_info("videogen: rendered " + out.back().name + " (" + std::to_string(k + 1) + "/" +
                   std::to_string(count) + ")");
  }
  core::log_progress("videogen", static_cast<int>(count), static_cast<int>(count));
  return out;
}

core::CandidateVideo SimVideoGenerator::files(std::size_t index) const {
  std::string name = "c";  // (not "c" + ...: GCC 12 warns falsely, -Wrestrict)
  name += std::to_string(index);
  return {name, candidates_dir() / (name + ".mp4"), mono_depth_dir() / name};
}

core::CandidateVideo SimVideoGenerator::render(std::size_t index) {
  Twin& twin = *twin_;
  const core::CandidateVideo video = files(index);
  const std::string& name = video.name;
  const std::uint64_t candidate_seed = core::Random::derive(
      core::Random::derive(options_.seed, twin.options().task_params.seed), index);
  const CandidatePlan plan = plan_candidate(twin, options_, candidate_seed);

  std::filesystem::create_directories(video.mono_depth);
  const core::Intrinsics K = twin.intrinsics();
  cv::VideoWriter writer(video.video.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                         options_.fps, cv::Size(K.width, K.height));
  if (!writer.isOpened())
    throw core::InputError(video.video.string() + ": cannot open the video writer");
  FrameRenderer renderer(twin, options_, plan, candidate_seed);
  const TwinState saved = twin.save_state();
  nlohmann::json motion = nlohmann::json::array();
  try {
    for (int t = 0; t < options_.script.frames; ++t)
      motion.push_back(renderer.render(t, writer, video.mono_depth));
  } catch (...) {
    twin.restore_state(saved);
    throw;
  }
  twin.restore_state(saved);
  writer.release();

  nlohmann::json truth =
      ground_truth(name, plan.script, candidate_seed, plan.artifacts, renderer.T_base_camera(),
                   plan.a_depth, plan.b_depth, std::move(motion));
  truth["imperfections"] = renderer.imperfections().to_json();
  core::write_json_file(ground_truth_dir() / (name + ".json"), truth);
  return video;
}

nlohmann::json SimVideoGenerator::ground_truth(const std::string& name, const MotionScript& script,
                                               std::uint64_t candidate_seed,
                                               const std::vector<Artifact>& artifacts,
                                               const core::Pose& T_base_camera, double a_depth,
                                               double b_depth, nlohmann::json motion) const {
  const Twin& twin = *twin_;
  const core::Intrinsics K = twin.intrinsics();
  const int frames = options_.script.frames;
  bool wrong_semantics = false;
  for (const Artifact& a : artifacts) wrong_semantics |= is_semantic_failure(a.kind);
  nlohmann::json artifacts_json = nlohmann::json::array();
  for (const Artifact& a : artifacts) artifacts_json.push_back(to_json(a));
  return {{"name", name},
          {"task", script.task},
          {"object", script.object},
          {"instruction", twin.task().scene().instruction},
          {"seed", candidate_seed},
          {"generator_seed", options_.seed},
          {"scene_seed", twin.options().task_params.seed},
          {"frames", frames},
          {"fps", options_.fps},
          {"width", K.width},
          {"height", K.height},
          {"T_base_camera", pose_json(T_base_camera)},
          {"script", script.parameters},
          {"clean", artifacts.empty()},
          {"wrong_semantics", wrong_semantics},
          {"artifacts", artifacts_json},
          {"mono_depth",
           {{"a", a_depth},
            {"b_m", b_depth},
            {"noise_rel", options_.mono_depth.noise_rel},
            {"png_scale", options_.mono_depth.png_scale},
            {"model", "png * png_scale = a * depth_m + b_m + noise_rel * depth_m * N(0,1)"}}},
          {"motion", motion}};
}

nlohmann::json read_ground_truth(const std::filesystem::path& ground_truth_dir,
                                 const std::string& name) {
  return core::read_json_file(ground_truth_dir / (name + ".json"));
}

}  // namespace gv2r::sim
