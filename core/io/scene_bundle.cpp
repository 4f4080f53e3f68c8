#include "core/io/scene_bundle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "core/common/error.hpp"
#include "core/io/image_file.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

cv::Mat SceneBundle::object_mask() const {
  cv::Mat mask = cv::Mat::zeros(rgb.size(), CV_8U);
  for (const auto& part : parts) mask |= part.mask;
  return mask;
}

namespace {

// Collects problems so that a user sees all of them in one line.
class Problems {
 public:
  void add(const std::string& problem) { problems_.push_back(problem); }
  void throw_if_any() const {
    if (problems_.empty()) return;
    std::string line;
    for (size_t i = 0; i < problems_.size(); ++i) line += (i ? "; " : "") + problems_[i];
    throw InputError(line);
  }

 private:
  std::vector<std::string> problems_;
};

// Farther than any RGB-D sensor measures (a saturated 16-bit depth.png reads as 65.5 m).
constexpr float kMaxSensorDepthM = 20.0f;
constexpr const char* kDepthBeyondRange =
    ": depth.png inside the mask is beyond 20 m, out of any RGB-D sensor's range";
constexpr const char* kNoValidDepth = ": no valid depth inside the mask";

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

void read_camera_json(const fs::path& path, SceneBundle& bundle, Problems& problems) {
  nlohmann::json camera;
  try {
    camera = read_json_file(path);
  } catch (const InputError& e) {
    problems.add(e.what());
    return;
  }
  const std::string what = path.string();
  auto number = [&](const char* key, double& out) {
    try {
      out = json_number(camera, key, what);
    } catch (const InputError& e) {
      problems.add(e.what());
      out = std::nan("");
    }
  };
  double width = 0, height = 0;
  number("width", width);
  number("height", height);
  number("fx", bundle.intrinsics.fx);
  number("fy", bundle.intrinsics.fy);
  number("cx", bundle.intrinsics.cx);
  number("cy", bundle.intrinsics.cy);
  number("depth_scale", bundle.depth_scale);
  for (const auto& [name, value] :
       {std::pair{"fx", bundle.intrinsics.fx}, std::pair{"fy", bundle.intrinsics.fy},
        std::pair{"depth_scale", bundle.depth_scale}, std::pair{"width", width},
        std::pair{"height", height}}) {
    if (!std::isnan(value) && !(std::isfinite(value) && value > 0.0))
      problems.add(what + ": '" + name + "' must be finite and positive");
  }
  // Sizes beyond 2^16 pixels are no camera's and would overflow the pixel arithmetic.
  constexpr double kMaxSidePx = 65535;
  for (auto [name, value] : {std::pair{"width", &width}, std::pair{"height", &height}}) {
    if (std::isfinite(*value) && *value > 0.0 &&
        (*value != std::floor(*value) || *value > kMaxSidePx)) {
      problems.add(what + ": '" + name + "' must be an integer in 1.." +
                   std::to_string(static_cast<int>(kMaxSidePx)));
      *value = std::nan("");
    }
  }
  // The principal point lies inside the image: [0, width] x [0, height].
  for (const auto& [name, value, side] : {std::tuple{"cx", bundle.intrinsics.cx, width},
                                          std::tuple{"cy", bundle.intrinsics.cy, height}}) {
    if (std::isnan(value)) continue;
    if (!std::isfinite(value))
      problems.add(what + ": '" + name + "' must be finite");
    else if (std::isfinite(side) && side > 0.0 && !(value >= 0.0 && value <= side))
      problems.add(what + ": '" + name + "' = " + format_number(value) +
                   " is outside the image (0.." + format_number(side) + ")");
  }
  bundle.intrinsics.width = std::isfinite(width) && width > 0 ? static_cast<int>(width) : 0;
  bundle.intrinsics.height = std::isfinite(height) && height > 0 ? static_cast<int>(height) : 0;
  if (!camera.contains("T_base_camera") || !camera["T_base_camera"].is_array()) {
    problems.add(what + ": missing array field 'T_base_camera'");
    return;
  }
  try {
    std::vector<double> values;
    for (const auto& v : camera["T_base_camera"]) {
      require_input(v.is_number(), what + ": T_base_camera must hold numbers");
      values.push_back(v.get<double>());
    }
    bundle.T_base_camera = pose_from_row_major(values, what + ": T_base_camera");
  } catch (const InputError& e) {
    problems.add(e.what());
  }
}

std::vector<std::string> part_order(const fs::path& dir,
                                    const std::vector<std::string>& from_task) {
  std::vector<std::string> names;
  const fs::path masks = dir / "masks";
  if (fs::is_directory(masks)) {
    for (const auto& entry : fs::directory_iterator(masks))
      if (entry.path().extension() == ".png") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  if (from_task.empty()) return names;
  // task.json order first, then any extra mask files.
  std::vector<std::string> ordered;
  for (const auto& n : from_task)
    if (std::find(names.begin(), names.end(), n) != names.end()) ordered.push_back(n);
  for (const auto& n : names)
    if (std::find(ordered.begin(), ordered.end(), n) == ordered.end()) ordered.push_back(n);
  return ordered;
}

// The part mask at `path` as 0/255, or an empty Mat after adding what is wrong with it.
cv::Mat read_part_mask(const fs::path& path, const SceneBundle& bundle, const cv::Mat& beyond_range,
                       Problems& problems) {
  std::string unreadable;
  cv::Mat mask = read_image_file(path, cv::IMREAD_GRAYSCALE, unreadable);
  if (mask.empty()) {
    problems.add(unreadable);
    return {};
  }
  if (!bundle.rgb.empty() && mask.size() != bundle.rgb.size()) {
    problems.add(path.string() + ": size differs from rgb.png");
    return {};
  }
  mask = mask > 0;
  const int pixels = cv::countNonZero(mask);
  if (pixels == 0) {
    problems.add(path.string() + ": mask is empty");
    return {};
  }
  if (pixels < kMinPartMaskPixels) {
    problems.add(path.string() + ": mask too small to sample anchors: " + std::to_string(pixels) +
                 " of at least " + std::to_string(kMinPartMaskPixels) + " pixels");
    return {};
  }
  if (!bundle.depth_m.empty() && bundle.depth_m.size() == mask.size()) {
    const cv::Mat valid = (bundle.depth_m > 0.0f) & mask;
    if (cv::countNonZero(valid) == 0) {
      const bool out_of_range = cv::countNonZero(beyond_range & mask) > 0;
      problems.add(path.string() + (out_of_range ? kDepthBeyondRange : kNoValidDepth));
      return {};
    }
  }
  return mask;
}

}  // namespace

SceneBundle read_scene_bundle(const fs::path& dir) {
  require_input(fs::is_directory(dir), dir.string() + ": scene directory does not exist");
  SceneBundle bundle;
  Problems problems;

  const fs::path rgb_path = dir / "rgb.png";
  std::string unreadable;
  bundle.rgb = read_image_file(rgb_path, cv::IMREAD_COLOR, unreadable);
  if (bundle.rgb.empty()) problems.add(unreadable);

  const fs::path depth_path = dir / "depth.png";
  const cv::Mat depth_raw = read_image_file(depth_path, cv::IMREAD_UNCHANGED, unreadable);
  if (depth_raw.empty()) {
    problems.add(unreadable);
  } else if (depth_raw.type() != CV_16UC1) {
    problems.add(depth_path.string() + ": depth must be 16-bit single-channel PNG");
  } else if (!bundle.rgb.empty() && depth_raw.size() != bundle.rgb.size()) {
    problems.add(depth_path.string() + ": size " + std::to_string(depth_raw.cols) + "x" +
                 std::to_string(depth_raw.rows) + " differs from rgb.png " +
                 std::to_string(bundle.rgb.cols) + "x" + std::to_string(bundle.rgb.rows));
  }

  read_camera_json(dir / "camera.json", bundle, problems);
  if (!bundle.rgb.empty() && bundle.intrinsics.width > 0 &&
      (bundle.intrinsics.width != bundle.rgb.cols || bundle.intrinsics.height != bundle.rgb.rows)) {
    problems.add((dir / "camera.json").string() + ": width/height differ from rgb.png");
  }
  cv::Mat beyond_range;  // valid-looking depth no RGB-D sensor measures: treated as invalid
  if (!depth_raw.empty() && depth_raw.type() == CV_16UC1 && std::isfinite(bundle.depth_scale) &&
      bundle.depth_scale > 0) {
    depth_raw.convertTo(bundle.depth_m, CV_32F, bundle.depth_scale);
    beyond_range = bundle.depth_m > kMaxSensorDepthM;
    bundle.depth_m.setTo(0.0f, beyond_range);
  }

  std::vector<std::string> task_parts;
  const fs::path task_path = dir / "task.json";
  if (fs::exists(task_path)) {
    try {
      const auto task = read_json_file(task_path);
      bundle.task = task.value("task", "");
      bundle.instruction = task.value("instruction", "");
      if (task.contains("parts") && task["parts"].is_array())
        for (const auto& p : task["parts"]) task_parts.push_back(p.get<std::string>());
    } catch (const std::exception& e) {
      problems.add(task_path.string() + ": " + e.what());
    }
  }

  const auto names = part_order(dir, task_parts);
  if (names.empty()) problems.add((dir / "masks").string() + ": no part mask (masks/<part>.png)");
  for (const auto& name : task_parts)
    if (std::find(names.begin(), names.end(), name) == names.end())
      problems.add(task_path.string() + ": part '" + name + "' has no mask file (masks/" + name +
                   ".png)");
  for (const auto& name : names) {
    cv::Mat mask = read_part_mask(dir / "masks" / (name + ".png"), bundle, beyond_range, problems);
    if (!mask.empty()) bundle.parts.push_back({name, mask});
  }
  problems.throw_if_any();
  return bundle;
}

void write_scene_bundle(const fs::path& dir, const SceneBundle& bundle) {
  // Masks of an earlier bundle in the same place would otherwise become parts of this one.
  fs::remove_all(dir / "masks");
  fs::create_directories(dir / "masks");
  require_input(cv::imwrite((dir / "rgb.png").string(), bundle.rgb),
                (dir / "rgb.png").string() + ": cannot write");
  cv::Mat depth_raw;
  // Round to the nearest depth unit; invalid stays 0.
  bundle.depth_m.convertTo(depth_raw, CV_16U, 1.0 / bundle.depth_scale, 0.0);
  require_input(cv::imwrite((dir / "depth.png").string(), depth_raw),
                (dir / "depth.png").string() + ": cannot write");
  nlohmann::json camera = {{"width", bundle.intrinsics.width},
                           {"height", bundle.intrinsics.height},
                           {"fx", bundle.intrinsics.fx},
                           {"fy", bundle.intrinsics.fy},
                           {"cx", bundle.intrinsics.cx},
                           {"cy", bundle.intrinsics.cy},
                           {"depth_scale", bundle.depth_scale},
                           {"T_base_camera", pose_to_row_major(bundle.T_base_camera)}};
  write_json_file(dir / "camera.json", camera);
  nlohmann::json part_names = nlohmann::json::array();
  for (const auto& part : bundle.parts) {
    require_input(cv::imwrite((dir / "masks" / (part.name + ".png")).string(), part.mask),
                  (dir / "masks" / (part.name + ".png")).string() + ": cannot write");
    part_names.push_back(part.name);
  }
  if (!bundle.task.empty()) {
    write_json_file(
        dir / "task.json",
        {{"task", bundle.task}, {"instruction", bundle.instruction}, {"parts", part_names}});
  }
}

}  // namespace gv2r::core
