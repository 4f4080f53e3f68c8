#include "experiments/report/trial_folder.hpp"

#include <algorithm>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "experiments/report/report_json.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;

std::string TrialFolder::problem(const std::string& piece) const {
  for (const auto& [p, text] : problems)
    if (p == piece) return text;
  return "";
}

const VerifiedBatch* TrialFolder::batch_of(const std::string& name) const {
  const VerifiedBatch* found = nullptr;
  for (const VerifiedBatch& b : batches)
    for (const core::CandidateResult& c : b.result.candidates)
      if (c.name == name) found = &b;
  return found;
}

const VerifiedBatch* TrialFolder::selected_batch() const {
  const nlohmann::json& selected = field(trial, "selected");
  return selected.is_string() ? batch_of(selected.get<std::string>()) : nullptr;
}

namespace {

nlohmann::json read_trial_json(const fs::path& dir) {
  core::require_input(fs::is_directory(dir), dir.string() + ": not a folder");
  const fs::path file = dir / "trial.json";
  core::require_input(fs::is_regular_file(file),
                      dir.string() + ": not a trial folder (no trial.json)");
  nlohmann::json trial = core::read_json_file(file);
  core::require_input(trial.is_object() && trial.contains("task") && trial["task"].is_string() &&
                          trial.contains("candidates") && trial["candidates"].is_array(),
                      file.string() + ": not a trial record (fields 'task' and 'candidates')");
  return trial;
}

void read_batches(TrialFolder& folder) {
  const fs::path verify = folder.dir / "verify";
  if (!fs::is_directory(verify)) {
    folder.problems.emplace_back("verify", "verify/: no verified batch in the trial folder");
    return;
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(verify))
    if (entry.is_directory() && entry.path().filename().string().rfind("batch", 0) == 0)
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  for (const std::string& name : names) {
    const fs::path file = verify / name / "result.json";
    try {
      folder.batches.push_back(
          {name, core::verification_result_from_json(core::read_json_file(file), file.string())});
    } catch (const std::exception& e) {
      folder.problems.emplace_back("verify", e.what());
    }
  }
  if (folder.batches.empty() && folder.problem("verify").empty())
    folder.problems.emplace_back("verify", "verify/: no batch<k>/result.json");
}

void find_videogen(TrialFolder& folder) {
  fs::path videogen = folder.dir / "videogen";
  const std::string dir = string_or(field(field(folder.trial, "evaluation"), "videogen"), "dir");
  if (!dir.empty()) {
    const fs::path recorded = dir;
    if (fs::is_directory(recorded)) videogen = recorded;
  }
  if (fs::is_directory(videogen / "candidates"))
    folder.candidates_dir = videogen / "candidates";
  else
    folder.problems.emplace_back("candidates",
                                 "videogen/candidates/: the candidate videos are not in the "
                                 "trial folder (a run on the user's videos keeps them elsewhere)");
  if (fs::is_directory(videogen / "ground_truth"))
    folder.ground_truth_dir = videogen / "ground_truth";
  else
    folder.problems.emplace_back("ground_truth",
                                 "videogen/ground_truth/: no ground truth (only the twin's "
                                 "generated-video stand-in has one)");
}

}  // namespace

TrialFolder read_trial_folder(const fs::path& dir) {
  TrialFolder folder;
  folder.dir = dir;
  folder.trial = read_trial_json(dir);
  if (folder.trial.contains("config") && folder.trial["config"].is_object()) {
    std::vector<std::string> ignored;  // keys of another version keep their defaults
    folder.config.merge_yaml(folder.trial["config"].dump(), "trial.json config", ignored);
  }
  try {
    folder.observation = core::read_scene_bundle(dir / "observation");
  } catch (const std::exception& e) {
    folder.problems.emplace_back("observation", e.what());
  }
  read_batches(folder);
  if (fs::is_regular_file(dir / "plan.json")) {
    try {
      folder.plan = core::read_json_file(dir / "plan.json");
    } catch (const std::exception& e) {
      folder.problems.emplace_back("plan", e.what());
    }
  } else {
    folder.problems.emplace_back("plan", "plan.json: no plan (the trial ended before planning)");
  }
  find_videogen(folder);
  return folder;
}

}  // namespace gv2r::exp
