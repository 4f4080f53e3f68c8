#include "hardware/camera_calibration.hpp"

#include <cmath>
#include <set>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::hw {

CameraCalibration read_camera_calibration(const std::filesystem::path& path) {
  const nlohmann::json file = core::read_json_file(path);
  const std::string what = path.string();
  core::require_input(file.is_object(), what + ": must be a JSON object");
  std::vector<std::string> problems;
  CameraCalibration calibration;

  static const std::set<std::string> kKnown = {
      "T_base_camera",         "method", "camera_serial", "date", "residual_translation_mm",
      "residual_rotation_deg", "notes"};
  for (const auto& [key, value] : file.items())
    if (!kKnown.count(key)) problems.push_back("unknown field '" + key + "'");

  if (!file.contains("T_base_camera")) {
    problems.push_back("missing field 'T_base_camera' (16 numbers, row-major)");
  } else {
    const auto& values = file["T_base_camera"];
    bool numbers = values.is_array() && values.size() == 16;
    std::vector<double> row_major;
    if (numbers)
      for (const auto& v : values) {
        if (!v.is_number())
          numbers = false;
        else
          row_major.push_back(v.get<double>());
      }
    if (!numbers) {
      problems.push_back("field 'T_base_camera' must be an array of 16 numbers (row-major)");
    } else {
      try {
        calibration.T_base_camera = core::pose_from_row_major(row_major, "field 'T_base_camera'");
      } catch (const core::InputError& e) {
        problems.push_back(e.what());
      }
    }
  }

  if (!file.contains("method")) {
    problems.push_back("missing field 'method' (how the calibration was obtained)");
  } else if (!file["method"].is_string() || file["method"].get<std::string>().empty()) {
    problems.push_back("field 'method' must be a non-empty string");
  } else {
    calibration.method = file["method"].get<std::string>();
  }

  for (const auto& [key, out] : {std::pair{"camera_serial", &calibration.camera_serial},
                                 std::pair{"date", &calibration.date}}) {
    if (!file.contains(key)) continue;
    if (file[key].is_string())
      *out = file[key].get<std::string>();
    else
      problems.push_back(std::string("field '") + key + "' must be a string");
  }
  for (const auto& [key, out] :
       {std::pair{"residual_translation_mm", &calibration.residual_translation_mm},
        std::pair{"residual_rotation_deg", &calibration.residual_rotation_deg}}) {
    if (!file.contains(key)) continue;
    const auto& value = file[key];
    if (value.is_number() && std::isfinite(value.get<double>()) && value.get<double>() >= 0.0)
      *out = value.get<double>();
    else
      problems.push_back(std::string("field '") + key + "' must be a number >= 0");
  }

  if (!problems.empty()) {
    std::string line = what + ": ";
    for (std::size_t i = 0; i < problems.size(); ++i) line += (i ? "; " : "") + problems[i];
    throw core::InputError(line);
  }
  return calibration;
}

void write_camera_calibration(const std::filesystem::path& path,
                              const CameraCalibration& calibration) {
  nlohmann::json file;
  const auto row_major = core::pose_to_row_major(calibration.T_base_camera);
  file["T_base_camera"] = std::vector<double>(row_major.begin(), row_major.end());
  file["method"] = calibration.method;
  if (!calibration.camera_serial.empty()) file["camera_serial"] = calibration.camera_serial;
  if (!calibration.date.empty()) file["date"] = calibration.date;
  if (calibration.residual_translation_mm)
    file["residual_translation_mm"] = *calibration.residual_translation_mm;
  if (calibration.residual_rotation_deg)
    file["residual_rotation_deg"] = *calibration.residual_rotation_deg;
  core::write_json_file(path, file);
}

}  // namespace gv2r::hw
