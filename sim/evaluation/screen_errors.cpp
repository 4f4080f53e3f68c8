#include "sim/evaluation/screen_errors.hpp"

#include "sim/videogen/semantic_oracle.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim {

nlohmann::json ScreenErrors::to_json() const {
  return {{"screened", screened},
          {"rejected", rejected},
          {"semantically_wrong", semantically_wrong},
          {"false_accepts", false_accepts},
          {"false_rejects", false_rejects},
          {"selected_wrong_semantics", selected_wrong_semantics
                                           ? nlohmann::json(*selected_wrong_semantics)
                                           : nlohmann::json(nullptr)}};
}

ScreenErrors screen_errors(const hw::TrialResult& result,
                           const std::filesystem::path& ground_truth_dir) {
  ScreenErrors e;
  const std::optional<std::string>& selected = result.verification.selected;
  for (const hw::ScreenRecord& s : result.screened) {
    const bool wrong =
        has_semantic_failure(read_ground_truth(ground_truth_dir, s.name), s.name + ".json");
    ++e.screened;
    e.rejected += s.pass ? 0 : 1;
    e.semantically_wrong += wrong ? 1 : 0;
    e.false_accepts += wrong && s.pass ? 1 : 0;
    e.false_rejects += !wrong && !s.pass ? 1 : 0;
    if (selected && *selected == s.name) e.selected_wrong_semantics = wrong;
  }
  return e;
}

}  // namespace gv2r::sim
