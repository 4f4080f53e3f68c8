#include "core/verify/verification_result.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {

nlohmann::json to_json(const VerificationResult& result) {
  nlohmann::json anchors = nlohmann::json::array();
  for (const auto& a : result.anchors)
    anchors.push_back({{"id", a.id},
                       {"part", a.part},
                       {"uv", {a.uv.x(), a.uv.y()}},
                       {"p_camera", {a.p_camera.x(), a.p_camera.y(), a.p_camera.z()}}});
  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& c : result.candidates) {
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : c.frames)
      frames.push_back({{"t", f.t},
                        {"valid", f.valid},
                        {"inliers", f.inliers},
                        {"visible", f.visible},
                        {"e", f.reprojection_error_px},
                        {"dT_camera", pose_to_row_major(f.dT_camera)}});
    candidates.push_back(
        {{"name", c.name},
         {"accepted", c.accepted},
         {"reject_reason",
          c.reject_reason ? nlohmann::json(*c.reject_reason) : nlohmann::json(nullptr)},
         {"e_mean", c.e_mean},
         {"e_max", c.e_max},
         {"r_valid", c.r_valid},
         {"L_invalid", c.L_invalid},
         {"score", c.score},
         {"anchor_survival", std::isfinite(c.anchor_survival) ? nlohmann::json(c.anchor_survival)
                                                              : nlohmann::json(nullptr)},
         {"frames", frames}});
  }
  nlohmann::json motion = nlohmann::json::array();
  for (const auto& m : result.motion)
    motion.push_back(
        {{"t", m.t}, {"dT_base", pose_to_row_major(m.dT_base)}, {"verified", m.verified}});
  return {
      {"anchors", anchors},
      {"candidates", candidates},
      {"selected", result.selected ? nlohmann::json(*result.selected) : nlohmann::json(nullptr)},
      {"motion", motion}};
}

VerificationResult verification_result_from_json(const nlohmann::json& j, const std::string& what) {
  VerificationResult result;
  try {
    for (const auto& a : j.at("anchors")) {
      const auto uv = a.at("uv").get<std::vector<double>>();
      const auto p = a.at("p_camera").get<std::vector<double>>();
      require_input(uv.size() == 2 && p.size() == 3, what + ": anchor uv/p_camera of wrong length");
      result.anchors.push_back({a.at("id").get<int>(),
                                a.at("part").get<std::string>(),
                                {uv[0], uv[1]},
                                {p[0], p[1], p[2]}});
    }
    for (const auto& c : j.at("candidates")) {
      CandidateResult candidate;
      candidate.name = c.at("name").get<std::string>();
      candidate.accepted = c.at("accepted").get<bool>();
      if (!c.at("reject_reason").is_null())
        candidate.reject_reason = c.at("reject_reason").get<std::string>();
      candidate.e_mean = c.at("e_mean").get<double>();
      candidate.e_max = c.at("e_max").get<double>();
      candidate.r_valid = c.at("r_valid").get<double>();
      candidate.L_invalid = c.at("L_invalid").get<int>();
      candidate.score = c.at("score").get<double>();
      // Optional (result.json files written before it existed); null = not measured.
      if (c.contains("anchor_survival") && c.at("anchor_survival").is_number())
        candidate.anchor_survival = c.at("anchor_survival").get<double>();
      for (const auto& f : c.at("frames")) {
        FrameEstimate frame;
        frame.t = f.at("t").get<int>();
        frame.valid = f.at("valid").get<bool>();
        frame.inliers = f.at("inliers").get<int>();
        frame.visible = f.value("visible", -1);
        frame.reprojection_error_px = f.at("e").get<double>();
        frame.dT_camera =
            pose_from_row_major(f.at("dT_camera").get<std::vector<double>>(), what + ": dT_camera");
        candidate.frames.push_back(frame);
      }
      result.candidates.push_back(candidate);
    }
    if (!j.at("selected").is_null()) result.selected = j.at("selected").get<std::string>();
    for (const auto& m : j.at("motion"))
      result.motion.push_back(
          {m.at("t").get<int>(),
           pose_from_row_major(m.at("dT_base").get<std::vector<double>>(), what + ": dT_base"),
           m.at("verified").get<bool>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what + ": malformed verification result (" + e.what() + ")");
  }
  return result;
}

}  // namespace gv2r::core
