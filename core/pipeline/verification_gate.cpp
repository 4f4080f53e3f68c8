#include "core/pipeline/verification_gate.hpp"

#include <limits>
#include <map>

#include "core/common/error.hpp"
#include "core/common/text_format.hpp"
#include "core/io/json_file.hpp"
#include "core/verify/candidate_statistics.hpp"
#include "core/verify/motion_jump.hpp"

namespace gv2r::core {
namespace {

const CandidateResult& selected_candidate(const VerificationResult& result,
                                          const VerifyParams& params, const std::string& what) {
  const std::string& name = *result.selected;
  const CandidateResult* candidate = nullptr;
  std::string names;
  for (const auto& c : result.candidates) {
    names += (names.empty() ? "" : ", ") + c.name;
    if (c.name == name) candidate = &c;
  }
  require_input(candidate != nullptr, what + ": \"selected\" names candidate '" + name +
                                          "', which is not among the candidates (" +
                                          (names.empty() ? "none" : names) + ")");
  require_input(candidate->accepted, what + ": \"selected\" names candidate '" + name +
                                         "', which verification rejected (" +
                                         candidate->reject_reason.value_or("no reason given") +
                                         ")");
  const CandidateStatistics stats = compute_statistics(candidate->frames);
  if (params.filter) {
    const auto failure = acceptance_failure(stats, params);
    require_input(!failure, what + ": selected candidate '" + name +
                                "' does not pass the acceptance gate with its frames: " +
                                failure.value_or(""));
    std::vector<Eigen::Vector3d> anchor_points;
    for (const auto& a : result.anchors) anchor_points.push_back(a.p_camera);
    const auto jump = motion_jump_failure(candidate->frames, anchor_points, params);
    require_input(!jump, what + ": selected candidate '" + name + "': " + jump.value_or(""));
  } else {
    require_input(stats.valid_frames >= 2,
                  what + ": selected candidate '" + name + "' has fewer than 2 valid frames");
  }
  return *candidate;
}

// t of the candidate's frames: >= 0 and strictly increasing; returns frame validity by t.
std::map<int, bool> frame_validity(const CandidateResult& candidate, const std::string& what) {
  std::map<int, bool> valid_at;
  int previous = -1;
  for (size_t i = 0; i < candidate.frames.size(); ++i) {
    const int t = candidate.frames[i].t;
    require_input(t > previous, what + ": candidate '" + candidate.name + "' frame " +
                                    std::to_string(i) + " has t=" + std::to_string(t) +
                                    " (t must be >= 0 and strictly increasing)");
    previous = t;
    valid_at[t] = candidate.frames[i].valid;
  }
  return valid_at;
}

void check_motion_times(const std::vector<MotionSample>& motion, const CandidateResult& candidate,
                        const std::string& what) {
  const std::map<int, bool> valid_at = frame_validity(candidate, what);
  int previous = -1;
  for (size_t i = 0; i < motion.size(); ++i) {
    const int t = motion[i].t;
    const std::string frame =
        what + ": motion frame " + std::to_string(i) + " (t=" + std::to_string(t) + ")";
    require_input(t > previous, frame + ": t must be >= 0 and strictly increasing");
    previous = t;
    const auto found = valid_at.find(t);
    require_input(found != valid_at.end(),
                  frame + ": candidate '" + candidate.name + "' has no frame with this t (" +
                      std::to_string(candidate.frames.size()) + " frames)");
    require_input(!motion[i].verified || found->second,
                  frame + ": marked verified, but the candidate's frame is not valid");
  }
}

void check_motion_rule(const std::vector<MotionSample>& motion, const VerifyParams& params,
                       const std::string& what) {
  require_input(!motion.empty(), what + ": a candidate is selected but \"motion\" is empty");
  std::vector<FrameEstimate> verified(motion.size());
  for (size_t i = 0; i < motion.size(); ++i) verified[i].valid = motion[i].verified;
  const CandidateStatistics stats = compute_statistics(verified);
  const std::string counted = std::to_string(stats.valid_frames) + " of " +
                              std::to_string(motion.size()) + " motion frames verified";
  if (!params.filter) {
    require_input(stats.valid_frames >= 2, what + ": " + counted + ", at least 2 needed");
    return;
  }
  require_input(stats.r_valid > params.eta_valid,
                what + ": " + counted +
                    format_numbers(" (%.3f), the gate needs more than verify.eta_valid %.3f",
                                   stats.r_valid, params.eta_valid));
  require_input(stats.L_invalid < params.max_invalid_run,
                what + ": " + std::to_string(stats.L_invalid) +
                    " consecutive unverified motion frames, the gate allows fewer than "
                    "verify.max_invalid_run " +
                    std::to_string(params.max_invalid_run));
}

// Every "t" of the objects in `items` is an integer in 0..INT_MAX, checked before narrowing.
void check_raw_times(const nlohmann::json& items, const std::string& where,
                     const std::string& what) {
  if (!items.is_array()) return;  // the parser names a missing or mistyped array
  for (size_t i = 0; i < items.size(); ++i) {
    const auto& item = items[i];
    if (!item.is_object() || !item.contains("t")) continue;
    const auto& t = item["t"];
    const bool in_range =
        (t.is_number_unsigned() && t.get<uint64_t>() <= std::numeric_limits<int>::max()) ||
        (t.is_number_integer() && !t.is_number_unsigned() && t.get<int64_t>() >= 0 &&
         t.get<int64_t>() <= std::numeric_limits<int>::max());
    require_input(in_range, what + ": " + where + "[" + std::to_string(i) + "].t = " + t.dump() +
                                " must be an integer in 0.." +
                                std::to_string(std::numeric_limits<int>::max()));
  }
}

}  // namespace

void check_plannable_verification(const VerificationResult& result, const VerifyParams& params,
                                  const std::string& what) {
  if (!result.selected) return;
  const CandidateResult& candidate = selected_candidate(result, params, what);
  check_motion_times(result.motion, candidate, what);
  check_motion_rule(result.motion, params, what);
}

VerificationResult read_verification_for_planning(const std::filesystem::path& path,
                                                  const VerifyParams& params) {
  const std::string what = path.string();
  const nlohmann::json document = read_json_file(path);
  require_input(document.is_object(), what + ": must be a JSON object (result.json)");
  if (document.contains("candidates") && document["candidates"].is_array()) {
    const auto& candidates = document["candidates"];
    for (size_t i = 0; i < candidates.size(); ++i)
      if (candidates[i].is_object() && candidates[i].contains("frames"))
        check_raw_times(candidates[i]["frames"], "candidates[" + std::to_string(i) + "].frames",
                        what);
  }
  if (document.contains("motion")) check_raw_times(document["motion"], "motion", what);
  VerificationResult result = verification_result_from_json(document, what);
  check_plannable_verification(result, params, what);
  return result;
}

}  // namespace gv2r::core
