#include "core/anchors/anchor_set.hpp"

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::core {

void write_anchors_json(const std::filesystem::path& path, const AnchorSet& anchors) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& a : anchors)
    list.push_back({{"id", a.id},
                    {"part", a.part},
                    {"uv", {a.uv.x(), a.uv.y()}},
                    {"p_camera", {a.p_camera.x(), a.p_camera.y(), a.p_camera.z()}},
                    {"depth_spread_m", a.depth_spread_m}});
  write_json_file(path, {{"anchors", list}});
}

AnchorSet read_anchors_json(const std::filesystem::path& path) {
  const auto doc = read_json_file(path);
  const std::string what = path.string();
  require_input(doc.contains("anchors") && doc["anchors"].is_array(),
                what + ": missing array 'anchors'");
  AnchorSet anchors;
  for (const auto& a : doc["anchors"]) {
    try {
      Anchor anchor;
      anchor.id = a.at("id").get<int>();
      anchor.part = a.at("part").get<std::string>();
      const auto uv = a.at("uv").get<std::vector<double>>();
      const auto p = a.at("p_camera").get<std::vector<double>>();
      require_input(uv.size() == 2 && p.size() == 3, what + ": anchor uv/p_camera of wrong length");
      anchor.uv = {uv[0], uv[1]};
      anchor.p_camera = {p[0], p[1], p[2]};
      anchor.depth_spread_m = a.value("depth_spread_m", 0.0);
      anchors.push_back(anchor);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(what + ": malformed anchor entry (" + e.what() + ")");
    }
  }
  return anchors;
}

}  // namespace gv2r::core
