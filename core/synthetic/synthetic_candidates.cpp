#include "core/synthetic/synthetic_candidates.hpp"

#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/synthetic/textured_box_scene.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

namespace {

// The camera of the synthetic scene sits 0.9 m in front of the robot base looking back at it
// (any rigid transform would do; verify only uses it to express the motion in the base frame).
Pose synthetic_T_base_camera() {
  Pose T = Pose::Identity();
  T.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  T.translation() = Eigen::Vector3d(0.9, 0.0, 0.4);
  return T;
}

Distortion distortion_for(const std::string& kind, int t, int frames, const Intrinsics& K,
                          const Eigen::Vector2d& object_centre_px) {
  Distortion d;
  const double s = frames > 1 ? static_cast<double>(t) / (frames - 1) : 0.0;
  if (kind == "nonrigid") {
    // The parts move relative to each other while the box as a whole follows the rigid
    // motion: the top hinges open about its edge with the front, the sides slide down, and
    // the front's texture stretches. Each part then follows its own motion, so no single
    // SE(3) explains a majority of the anchors.
    const double ramp = std::min(1.0, 2.0 * s);       // fully deformed by mid-video
    const Eigen::Vector3d hinge(0.0, -0.045, -0.05);  // front-top edge, object frame
    const Pose open_lid = make_pose(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.1 * ramp);
    Pose about_hinge = Pose::Identity();
    about_hinge.linear() = open_lid.linear();
    about_hinge.translation() = hinge - open_lid.linear() * hinge;
    d.face_motion_object[2] = about_hinge;  // top
    d.face_motion_object[4] = make_pose({0.0, 0.07 * ramp, 0.0}, Eigen::Quaterniond::Identity());
    d.face_motion_object[5] = make_pose({0.0, 0.07 * ramp, 0.0}, Eigen::Quaterniond::Identity());
    d.face_texture_scale[0] = 1.0 + 0.4 * ramp;  // front
  } else if (kind == "occluded") {
    // A disc covers the whole object for the middle quarter of the video.
    if (s >= 0.35 && s < 0.62) {
      d.occluder_centre_px = object_centre_px;
      d.occluder_radius_px = 0.3 * std::max(K.width, K.height);
    }
  } else if (kind != "rigid") {
    throw InputError("synthetic candidate kind '" + kind +
                     "' is unknown (rigid, nonrigid, occluded)");
  }
  return d;
}

}  // namespace

SyntheticCase write_synthetic_case(const fs::path& out, const SyntheticCaseOptions& options) {
  require_input(options.width >= 64 && options.height >= 48, "synth: image size too small");
  require_input(options.frames >= 2, "synth: need at least 2 frames");
  // D435-like colour intrinsics (the Intel RealSense D400-series datasheet), scaled to the
  // requested size.
  const Intrinsics K =
      Intrinsics{640, 480, 612.41, 610.65, 314.25, 237.78}.scaled_to(options.width, options.height);
  const Pose T_camera_object = make_pose(
      {0.0, 0.02, 0.62}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitX())));
  const TexturedBoxScene scene(K, {0.12, 0.09, 0.10}, T_camera_object, 1.1, options.seed);

  SyntheticCase result;
  result.scene_dir = out / "scene";
  result.candidates_dir = out / "candidates";
  result.T_base_camera = synthetic_T_base_camera();
  write_scene_bundle(result.scene_dir, scene.observation(result.T_base_camera));
  fs::create_directories(result.candidates_dir);

  const Eigen::Vector3d pivot = T_camera_object.translation();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.25, 0.35, 1.0).normalized();  // mostly in-plane
  result.true_dT_camera = eased_motion(options.frames, pivot, axis,
                                       options.rotation_deg * M_PI / 180.0, options.translation_m);
  nlohmann::json gt_candidates = nlohmann::json::array();
  for (const auto& kind : options.candidates) {
    const fs::path video_path = result.candidates_dir / (kind + ".mp4");
    cv::VideoWriter writer(video_path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30.0,
                           cv::Size(options.width, options.height));
    require_input(writer.isOpened(), video_path.string() + ": cannot open an mp4 writer");
    nlohmann::json frames = nlohmann::json::array();
    for (int t = 0; t < options.frames; ++t) {
      const Pose& dT = result.true_dT_camera[static_cast<size_t>(t)];
      const Eigen::Vector2d centre_px = K.project(dT * pivot);
      writer.write(scene.render(dT, distortion_for(kind, t, options.frames, K, centre_px)).rgb);
      frames.push_back({{"t", t}, {"dT_camera", pose_to_row_major(dT)}});
    }
    gt_candidates.push_back(
        {{"name", kind}, {"kind", kind}, {"rigid", kind == "rigid"}, {"frames", frames}});
  }
  write_json_file(out / "gt.json",
                  {{"candidates", gt_candidates},
                   {"note", "ground truth for evaluation only; verify never reads it"}});
  return result;
}

}  // namespace gv2r::core
