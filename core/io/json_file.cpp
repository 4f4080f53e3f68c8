#include "core/io/json_file.hpp"

#include <cmath>
#include <fstream>

#include "core/common/error.hpp"

namespace gv2r::core {

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::error_code error;
  require_input(!std::filesystem::is_directory(path, error),
                path.string() + ": is a directory, expected a JSON file");
  std::ifstream in(path);
  require_input(in.good(), path.string() + ": missing or unreadable");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 for a number beyond double ("1e999").
    throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

void write_json_file(const std::filesystem::path& path, const nlohmann::json& value) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << value.dump(2) << "\n";
    require_input(out.good(), tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

double json_number(const nlohmann::json& object, const std::string& key, const std::string& what) {
  require_input(object.is_object() && object.contains(key), what + ": missing field '" + key + "'");
  require_input(object[key].is_number(), what + ": field '" + key + "' must be a number");
  const double value = object[key].get<double>();
  require_input(std::isfinite(value), what + ": field '" + key + "' must be finite");
  return value;
}

}  // namespace gv2r::core
