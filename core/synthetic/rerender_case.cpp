#include "core/synthetic/rerender_case.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "core/geometry/support_plane.hpp"
#include "core/io/json_file.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/synthetic/rerender_motions.hpp"
#include "core/synthetic/wateringcan_scene_objects.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

namespace {

// The occluded span and the real texture pasted over the object there: the checked
// tablecloth right of the pot in the shared frame (fractions of the image).
constexpr double kOccludedFrom = 0.3, kOccludedTo = 0.8;
const cv::Rect2d kOccluderSource(0.6875, 0.833, 0.234, 0.153);

bool is_rigid_kind(const std::string& kind) {
  const auto names = rigid_motion_names();
  return std::find(names.begin(), names.end(), kind) != names.end();
}

void check_kind(const std::string& kind) {
  const auto nonrigid = nonrigid_motion_names();
  require_input(is_rigid_kind(kind) || kind == "occluded" ||
                    std::find(nonrigid.begin(), nonrigid.end(), kind) != nonrigid.end(),
                "rerender: candidate kind '" + kind +
                    "' is unknown (lift, tilt, pour, turn, approach, bend, stretch, occluded)");
}

// The observation bundle at its written size, with `mask` as its only part.
SceneBundle observation_bundle(const SceneBundle& scene, const cv::Mat& mask,
                               const std::string& object, const cv::Size& size) {
  SceneBundle out;
  out.intrinsics = scene.intrinsics.scaled_to(size.width, size.height);
  cv::resize(scene.rgb, out.rgb, size, 0, 0, cv::INTER_AREA);
  cv::resize(scene.depth_m, out.depth_m, size, 0, 0, cv::INTER_NEAREST);
  cv::Mat part;
  cv::resize(mask, part, size, 0, 0, cv::INTER_AREA);
  out.parts.push_back({object, part >= 128});
  out.depth_scale = scene.depth_scale;
  out.T_base_camera = scene.T_base_camera;
  out.task = scene.task.empty() ? "rerender" : scene.task;
  out.instruction = "move the " + object;
  return out;
}

// The occluder of one frame: the real texture resized to 85 % of the object's box at the
// start of the occluded span, centred on the object's drawn pixels.
struct Occluder {
  cv::Mat source;
  cv::Mat patch;
  void paste(RerenderedFrame& frame) {
    const cv::Rect box = cv::boundingRect(frame.coverage);
    if (box.empty()) return;
    if (patch.empty())
      cv::resize(source, patch,
                 {std::max(8, box.width * 85 / 100), std::max(8, box.height * 85 / 100)}, 0, 0,
                 cv::INTER_AREA);
    paste_patch(frame.rgb, patch, {box.x + box.width / 2.0, box.y + box.height / 2.0});
  }
};

nlohmann::json write_candidate(const fs::path& video_path, const std::string& kind,
                               const RgbdRerenderer& object, const MotionFrame& motion_frame,
                               const Intrinsics& K_out, const RerenderCaseOptions& options,
                               const SceneBundle& scene) {
  cv::VideoWriter writer(video_path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                         options.fps, cv::Size(K_out.width, K_out.height));
  require_input(writer.isOpened(), video_path.string() + ": cannot open an mp4 writer");
  const std::vector<Pose> motion =
      rigid_motion(is_rigid_kind(kind) ? kind : "lift", motion_frame, options.frames);
  const cv::Size size = scene.rgb.size();
  Occluder occluder{scene.rgb(cv::Rect(static_cast<int>(kOccluderSource.x * size.width),
                                       static_cast<int>(kOccluderSource.y * size.height),
                                       static_cast<int>(kOccluderSource.width * size.width),
                                       static_cast<int>(kOccluderSource.height * size.height))),
                    {}};
  nlohmann::json frames = nlohmann::json::array();
  for (int t = 0; t < options.frames; ++t) {
    const double s = static_cast<double>(t) / (options.frames - 1);
    const Pose& dT = motion[static_cast<size_t>(t)];
    RerenderedFrame frame = is_rigid_kind(kind) || kind == "occluded"
                                ? object.render(dT, K_out)
                                : object.render(nonrigid_warp(kind, motion_frame, dT, s), K_out);
    if (kind == "occluded" && s >= kOccludedFrom && s < kOccludedTo) occluder.paste(frame);
    writer.write(frame.rgb);
    frames.push_back({{"t", t}, {"dT_camera", pose_to_row_major(dT)}});
  }
  return {{"name", kind}, {"kind", kind}, {"rigid", is_rigid_kind(kind)}, {"frames", frames}};
}

}  // namespace

Intrinsics candidate_intrinsics(const Intrinsics& observation, int scale, int aspect_width,
                                int aspect_height, AspectFraming framing) {
  require_input(scale >= 1, "rerender: the candidate scale must be at least 1");
  require_input((aspect_width > 0) == (aspect_height > 0) && aspect_width >= 0,
                "rerender: the aspect ratio needs two positive numbers W:H");
  Intrinsics K = observation.scaled_to(observation.width * scale, observation.height * scale);
  if (aspect_width == 0) return K;
  const double aspect = static_cast<double>(aspect_width) / aspect_height;
  const bool wider = aspect > static_cast<double>(K.width) / K.height;
  // extend grows the short side of the view, crop shrinks the long one.
  if (wider == (framing == AspectFraming::extend)) {
    const int width = static_cast<int>(std::lround(K.height * aspect));
    K.cx += (width - K.width) / 2;
    K.width = width;
  } else {
    const int height = static_cast<int>(std::lround(K.width / aspect));
    K.cy += (height - K.height) / 2;
    K.height = height;
  }
  return K;
}

RerenderCase write_rerender_case(const fs::path& out, const RerenderCaseOptions& options) {
  require_input(options.frames >= 2, "rerender: need at least 2 frames");
  require_input(options.observation_width >= 64 && options.observation_height >= 36,
                "rerender: observation size too small");
  for (const auto& kind : options.kinds) check_kind(kind);
  const SceneBundle scene = read_scene_bundle(options.scene_dir);
  const cv::Mat mask = wateringcan_scene_object_mask(scene, options.object);
  const RgbdRerenderer object(scene, mask);
  const MotionFrame motion_frame = make_motion_frame(
      object.centroid(), scene.intrinsics, fit_support_plane(scene, object.object_mask()));

  RerenderCase result;
  result.scene_dir = out / "scene";
  result.candidates_dir = out / "candidates";
  result.T_base_camera = scene.T_base_camera;
  const SceneBundle observation =
      observation_bundle(scene, object.object_mask(), options.object,
                         {options.observation_width, options.observation_height});
  write_scene_bundle(result.scene_dir, observation);
  result.observation = observation.intrinsics;
  result.candidate =
      candidate_intrinsics(result.observation, options.candidate_scale, options.aspect_width,
                           options.aspect_height, options.framing);
  fs::remove_all(result.candidates_dir);
  fs::create_directories(result.candidates_dir);
  nlohmann::json gt_candidates = nlohmann::json::array();
  for (const auto& kind : options.kinds)
    gt_candidates.push_back(write_candidate(result.candidates_dir / (kind + ".mp4"), kind, object,
                                            motion_frame, result.candidate, options, scene));
  write_json_file(out / "gt.json",
                  {{"candidates", gt_candidates},
                   {"note", "ground truth for evaluation only; verify never reads it"}});
  return result;
}

}  // namespace gv2r::core
