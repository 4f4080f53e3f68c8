#include "core/synthetic/textured_box_scene.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/synthetic/procedural_texture.hpp"

namespace gv2r::core {
namespace {

constexpr int kTextureSize = 256;
constexpr double kOccluderDepthM = 0.3;

cv::Matx33d to_cv(const Eigen::Matrix3d& M) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = M(r, c);
  return out;
}

}  // namespace

TexturedBoxScene::TexturedBoxScene(const Intrinsics& intrinsics, const Eigen::Vector3d& box_size_m,
                                   const Pose& T_camera_object, double wall_depth_m, uint64_t seed)
    : intrinsics_(intrinsics),
      half_extents_(box_size_m / 2.0),
      T_camera_object_(T_camera_object),
      wall_depth_m_(wall_depth_m) {
  const double a = half_extents_.x(), b = half_extents_.y(), c = half_extents_.z();
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  // front/back along z, top/bottom along y (y points down: top is -y), left/right along x.
  faces_ = {Face{-c * Z, X, Y, -Z, a, b}, Face{c * Z, -X, Y, Z, a, b},
            Face{-b * Y, X, Z, -Y, a, c}, Face{b * Y, X, -Z, Y, a, c},
            Face{-a * X, Z, Y, -X, c, b}, Face{a * X, -Z, Y, X, c, b}};
  const cv::Scalar bases[6] = {{60, 110, 200}, {90, 90, 90},   {80, 180, 90},
                               {70, 70, 70},   {200, 120, 60}, {170, 80, 170}};
  for (size_t f = 0; f < 6; ++f)
    face_textures_[f] = make_procedural_texture(kTextureSize, seed * 31 + f + 1, bases[f]);
  const int wall_size = std::max(intrinsics.width, intrinsics.height);
  wall_texture_ = make_procedural_texture(wall_size, seed * 31 + 100, {150, 150, 140})(
      cv::Rect(0, 0, intrinsics.width, intrinsics.height));
  occluder_texture_ = make_procedural_texture(wall_size, seed * 31 + 200, {90, 120, 170})(
      cv::Rect(0, 0, intrinsics.width, intrinsics.height));
  ray_x_.create(intrinsics.height, intrinsics.width, CV_32F);
  ray_y_.create(intrinsics.height, intrinsics.width, CV_32F);
  for (int v = 0; v < intrinsics.height; ++v)
    for (int u = 0; u < intrinsics.width; ++u) {
      ray_x_.at<float>(v, u) = static_cast<float>((u - intrinsics.cx) / intrinsics.fx);
      ray_y_.at<float>(v, u) = static_cast<float>((v - intrinsics.cy) / intrinsics.fy);
    }
}

RenderedFrame TexturedBoxScene::render(const Pose& dT_camera, const Distortion& distortion) const {
  const cv::Size size(intrinsics_.width, intrinsics_.height);
  RenderedFrame frame;
  frame.rgb = wall_texture_.clone();
  frame.depth_m = cv::Mat(size, CV_32F, cv::Scalar(wall_depth_m_));
  frame.part_id = cv::Mat::zeros(size, CV_8U);
  const Pose T = dT_camera * T_camera_object_;
  const Eigen::Matrix3d K = intrinsics_.K();
  const cv::Mat white(kTextureSize, kTextureSize, CV_8U, cv::Scalar(255));
  for (size_t f = 0; f < faces_.size(); ++f) {
    const Face& face = faces_[f];
    const Pose T_face = T * distortion.face_motion_object[f];
    const Eigen::Vector3d centre = T_face * face.centre_object;
    const Eigen::Vector3d e1 = T_face.linear() * face.axis1_object;
    const Eigen::Vector3d e2 = T_face.linear() * face.axis2_object;
    const Eigen::Vector3d normal = T_face.linear() * face.normal_object;
    if (normal.dot(centre) >= 0.0) continue;  // back face: the camera sits at the origin
    // Texture pixel (s, t) -> camera point: origin at the face corner, scaled axes.
    auto face_map = [&](const Eigen::Vector2d& offset_m, double scale) {
      Eigen::Matrix3d A;
      A.col(0) = e1 * (2.0 * scale * face.half1 / kTextureSize);
      A.col(1) = e2 * (2.0 * scale * face.half2 / kTextureSize);
      A.col(2) = centre - scale * (face.half1 * e1 + face.half2 * e2) + offset_m.x() * e1 +
                 offset_m.y() * e2;
      return to_cv(K * A);
    };
    cv::Mat face_mask, face_rgb;
    cv::warpPerspective(white, face_mask, face_map(Eigen::Vector2d::Zero(), 1.0), size,
                        cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    cv::warpPerspective(
        face_textures_[f], face_rgb,
        face_map(distortion.face_texture_offset_m[f], distortion.face_texture_scale[f]), size,
        cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
    // Depth of the face plane along each pixel ray: z = (n . c) / (n . ray).
    const cv::Mat denominator = normal.x() * ray_x_ + normal.y() * ray_y_ + normal.z();
    cv::Mat face_depth;
    cv::divide(normal.dot(centre), denominator, face_depth);
    const cv::Mat visible = face_mask & (face_depth < frame.depth_m) & (face_depth > 0.0f);
    face_rgb.copyTo(frame.rgb, visible);
    face_depth.copyTo(frame.depth_m, visible);
    frame.part_id.setTo(static_cast<int>(f + 1), visible);
  }
  if (distortion.occluder_radius_px > 0.0) {
    cv::Mat disc = cv::Mat::zeros(size, CV_8U);
    cv::circle(disc,
               cv::Point(cvRound(distortion.occluder_centre_px.x()),
                         cvRound(distortion.occluder_centre_px.y())),
               cvRound(distortion.occluder_radius_px), 255, cv::FILLED);
    occluder_texture_.copyTo(frame.rgb, disc);
    frame.depth_m.setTo(kOccluderDepthM, disc);
    frame.part_id.setTo(0, disc);
  }
  return frame;
}

SceneBundle TexturedBoxScene::observation(const Pose& T_base_camera) const {
  const RenderedFrame frame = render(Pose::Identity());
  SceneBundle bundle;
  bundle.rgb = frame.rgb;
  // What a 16-bit millimetre depth PNG can hold.
  bundle.depth_scale = 0.001;
  cv::Mat depth_mm;
  frame.depth_m.convertTo(depth_mm, CV_16U, 1000.0);
  depth_mm.convertTo(bundle.depth_m, CV_32F, 0.001);
  bundle.intrinsics = intrinsics_;
  bundle.T_base_camera = T_base_camera;
  for (size_t f = 0; f < kFaceNames.size(); ++f) {
    const cv::Mat mask = frame.part_id == static_cast<int>(f + 1);
    if (cv::countNonZero(mask) >= 200) bundle.parts.push_back({kFaceNames[f], mask});
  }
  bundle.task = "synthetic";
  bundle.instruction = "move the textured box";
  return bundle;
}

std::vector<Pose> eased_motion(int frames, const Eigen::Vector3d& pivot_camera,
                               const Eigen::Vector3d& axis, double max_angle_rad,
                               const Eigen::Vector3d& max_translation_m) {
  std::vector<Pose> motion;
  motion.reserve(static_cast<size_t>(frames));
  for (int t = 0; t < frames; ++t) {
    const double s = frames > 1 ? static_cast<double>(t) / (frames - 1) : 0.0;
    const double eased = s * s * (3.0 - 2.0 * s);  // smoothstep: zero velocity at both ends
    const Pose rotation = make_pose(Eigen::Vector3d::Zero(), axis, eased * max_angle_rad);
    Pose dT = Pose::Identity();
    dT.linear() = rotation.linear();
    dT.translation() = pivot_camera + eased * max_translation_m - rotation.linear() * pivot_camera;
    motion.push_back(dT);
  }
  return motion;
}

}  // namespace gv2r::core
