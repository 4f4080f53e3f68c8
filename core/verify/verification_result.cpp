#include "core/verify/verification_result.hpp"

#include <cmath>

#include "core/common/build_commit.hpp"
#include "core/common/error.hpp"

namespace gv2r::core {

namespace {

constexpr std::pair<FrameFault, const char*> kFaultNames[] = {
    {FrameFault::none, "none"},
    {FrameFault::lost_anchors, "lost_anchors"},
    {FrameFault::degenerate, "degenerate"},
    {FrameFault::reprojection, "reprojection"},
    {FrameFault::ambiguous, "ambiguous"},
    {FrameFault::ill_conditioned, "ill_conditioned"},
    {FrameFault::nonrigid, "nonrigid"},
};

// A finite number as itself, anything else (not measured, unbounded) as null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double number_or(const nlohmann::json& j, const char* key, double fallback) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : fallback;
}

nlohmann::json frame_to_json(const FrameEstimate& f) {
  return {{"t", f.t},
          {"valid", f.valid},
          {"fault", to_string(f.fault)},
          {"inliers", f.inliers},
          {"visible", f.visible},
          {"e", f.valid ? nlohmann::json(f.reprojection_error_px) : nlohmann::json(nullptr)},
          {"rotation_std_deg", finite_or_null(f.rotation_std_deg)},
          {"translation_std_mm", finite_or_null(f.translation_std_mm)},
          {"ambiguity_chi2", finite_or_null(f.ambiguity_chi2)},
          {"resolved_by_continuity", f.resolved_by_continuity},
          {"invalid_reason", f.invalid_reason},
          {"dT_camera", pose_to_row_major(f.dT_camera)}};
}

FrameEstimate frame_from_json(const nlohmann::json& f, const std::string& what) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  FrameEstimate frame;
  frame.t = f.at("t").get<int>();
  frame.valid = f.at("valid").get<bool>();
  // Optional fields: result.json files written before they existed lack them.
  if (f.contains("fault"))
    frame.fault = frame_fault_from_string(f.at("fault").get<std::string>(), what);
  frame.inliers = f.at("inliers").get<int>();
  frame.visible = f.value("visible", -1);
  frame.reprojection_error_px = number_or(f, "e", 0.0);
  frame.rotation_std_deg = number_or(f, "rotation_std_deg", nan);
  frame.translation_std_mm = number_or(f, "translation_std_mm", nan);
  frame.ambiguity_chi2 = number_or(f, "ambiguity_chi2", std::numeric_limits<double>::infinity());
  frame.resolved_by_continuity = f.value("resolved_by_continuity", false);
  frame.invalid_reason = f.value("invalid_reason", std::string());
  frame.dT_camera =
      pose_from_row_major(f.at("dT_camera").get<std::vector<double>>(), what + ": dT_camera");
  return frame;
}

}  // namespace

const char* to_string(FrameFault fault) {
  for (const auto& [value, name] : kFaultNames)
    if (value == fault) return name;
  return "none";
}

FrameFault frame_fault_from_string(const std::string& name, const std::string& what) {
  for (const auto& [value, text] : kFaultNames)
    if (name == text) return value;
  throw InputError(what + ": frame fault '" + name + "' is unknown");
}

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
    for (const auto& f : c.frames) frames.push_back(frame_to_json(f));
    candidates.push_back({{"name", c.name},
                          {"accepted", c.accepted},
                          {"reject_reason", c.reject_reason ? nlohmann::json(*c.reject_reason)
                                                            : nlohmann::json(nullptr)},
                          {"e_mean", c.e_mean},
                          {"e_max", c.e_max},
                          {"r_valid", c.r_valid},
                          {"L_invalid", c.L_invalid},
                          {"score", c.score},
                          {"score_terms",
                           {{"e_mean_px", c.e_mean},
                            {"e_max_px", c.e_max},
                            {"r_valid", c.r_valid},
                            {"smoothness_px", c.smoothness},
                            {"better",
                             "lower C = e_mean + lambda_max e_max - lambda_v r_valid + lambda_s "
                             "E_smooth (weights in the resolved config's verify section)"}}},
                          {"anchor_survival", finite_or_null(c.anchor_survival)},
                          {"frames", frames}});
  }
  nlohmann::json motion = nlohmann::json::array();
  for (const auto& m : result.motion)
    motion.push_back(
        {{"t", m.t}, {"dT_base", pose_to_row_major(m.dT_base)}, {"verified", m.verified}});
  return {
      {"commit", std::string(build_commit())},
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
      if (c.contains("score_terms"))
        candidate.smoothness = number_or(c.at("score_terms"), "smoothness_px", 0.0);
      // Optional (result.json files written before it existed); null = not measured.
      candidate.anchor_survival =
          number_or(c, "anchor_survival", std::numeric_limits<double>::quiet_NaN());
      for (const auto& f : c.at("frames")) candidate.frames.push_back(frame_from_json(f, what));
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
