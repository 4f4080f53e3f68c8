#include "apps/genvid2robot/run_summary.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/log.hpp"
#include "core/verify/selection_explanation.hpp"

namespace gv2r::app {
namespace {

double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                                                : std::nan("");
}

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[512];
  std::snprintf(text, sizeof(text), pattern, args...);
  return text;
}

// One line per drawn candidate: the screen's verdict, else the verification's.
void log_candidates(const hw::TrialResult& result) {
  for (const hw::ScreenRecord& s : result.screened) {
    std::string verdict = "screen rejected (" + s.reason + ")";
    if (s.pass) {
      verdict = "not estimated";
      for (const core::CandidateResult& c : result.estimated)
        if (c.name == s.name) verdict = core::candidate_verdict(c);
    }
    core::log_result("  " + s.name + ": " + verdict);
  }
}

}  // namespace

void log_run_summary(const hw::TrialResult& result, const nlohmann::json& trial,
                     const core::VerifyParams& params, const std::filesystem::path& out) {
  core::log_result(format("run: %s, method %s, seed %llu, layout %s",
                          trial["task"].get<std::string>().c_str(),
                          trial["method"].get<std::string>().c_str(),
                          static_cast<unsigned long long>(trial["seed"].get<std::uint64_t>()),
                          trial["perturb"].get<std::string>().c_str()));
  int accepted = 0, screened_out = 0;
  for (const auto& c : trial["candidates"]) {
    if (!c["screen_pass"].get<bool>()) ++screened_out;
    if (c.value("accepted", false)) ++accepted;
  }
  core::log_result(
      format("candidates: %d drawn, %d rejected by the semantic screen, %d accepted; selected %s",
             trial["candidates_drawn"].get<int>(), screened_out, accepted,
             trial["selected"].is_null() ? "none" : trial["selected"].get<std::string>().c_str()));
  log_candidates(result);
  if (!result.verification.candidates.empty())
    core::log_result(core::selection_explanation(result.verification.candidates,
                                                 result.verification.selected, params));
  if (const auto& m = trial["motion_error"]; m.is_object())
    core::log_result(
        format("motion error (recovered vs true, evaluation only): %.2f deg, %.1f mm "
               "mean",
               number_or_nan(m, "rotation_deg"), number_or_nan(m, "translation_mm")));
  if (const auto& e = trial["execution_error"]; e.is_object())
    core::log_result(format("execution error along the camera axis: %.1f mm RMS (compensation %s)",
                            number_or_nan(e, "depth_axis_mm"),
                            e.value("compensated", false) ? "on" : "off"));
  if (const auto& c = trial["task_check"]; c.is_object())
    core::log_result("task check: " + c["summary"].get<std::string>());
  const auto& t = trial["timings_s"];
  core::log_result(
      format("timings: video %.2f s, anchors %.2f s, tracking %.2f s, pnp %.2f s, grasp %.2f s, "
             "ik %.2f s, execution %.2f s, total %.2f s",
             number_or_nan(t, "video"), number_or_nan(t, "anchors"), number_or_nan(t, "tracking"),
             number_or_nan(t, "pnp"), number_or_nan(t, "grasp"), number_or_nan(t, "ik"),
             number_or_nan(t, "execution"), number_or_nan(t, "total")));
  core::log_result("wrote " + (out / "trial.json").string() + ", " + (out / "log.txt").string() +
                   (std::filesystem::exists(out / "execution.mp4")
                        ? ", " + (out / "execution.mp4").string()
                        : ""));
  if (trial["success"].get<bool>())
    core::log_final("outcome: SUCCESS");
  else
    core::log_final("outcome: FAILED (" + trial["failure"].get<std::string>() + ", stage " +
                    trial.value("stage", "") + ") -- " +
                    trial["failure_detail"].get<std::string>());
}

}  // namespace gv2r::app
