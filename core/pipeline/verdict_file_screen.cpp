#include "core/pipeline/verdict_file_screen.hpp"

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

VerdictFileScreen::VerdictFileScreen(const fs::path& verdict_dir) : dir_(verdict_dir) {
  require_input(fs::is_directory(verdict_dir),
                verdict_dir.string() + ": verdict directory does not exist");
}

ScreenVerdict VerdictFileScreen::screen(const CandidateVideo& candidate, const std::string&) {
  const fs::path file = dir_ / (candidate.name + ".screen.json");
  if (!fs::exists(file)) return {false, "no verdict"};
  const nlohmann::json j = read_json_file(file);
  require_input(j.is_object() && j.contains("pass") && j.at("pass").is_boolean(),
                file.string() + ": field 'pass' must be true or false");
  ScreenVerdict verdict{j.at("pass").get<bool>(), ""};
  if (j.contains("reason")) {
    require_input(j.at("reason").is_string(), file.string() + ": field 'reason' must be a string");
    verdict.reason = j.at("reason").get<std::string>();
  }
  if (!verdict.pass && verdict.reason.empty()) verdict.reason = "rejected by the VLM";
  return verdict;
}

std::string VerdictFileScreen::describe() const { return "VLM verdict files in " + dir_.string(); }

}  // namespace gv2r::core
