#include "sim/videogen/semantic_oracle.hpp"

#include <optional>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/random.hpp"
#include "core/io/json_file.hpp"
#include "sim/videogen/artifacts.hpp"

namespace gv2r::sim {
namespace {

bool is_rate(double r) { return r >= 0 && r <= 1; }

// What makes the candidate semantically wrong (its last artifact that is a semantic failure,
// is_semantic_failure), as the screen's reason; nullopt when nothing does.
std::optional<std::string> semantic_failure(const nlohmann::json& gt, const std::string& where) {
  std::optional<std::string> reason;
  try {
    for (const auto& a : gt.at("artifacts")) {
      const ArtifactKind kind = parse_artifact_kind(a.at("kind").get<std::string>(), where);
      if (!is_semantic_failure(kind)) continue;
      reason = kind == ArtifactKind::kIdentity
                   ? "wrong object: it changes identity mid-video"
                   : "wrong semantics: the object moves the wrong way (" +
                         a.value("variant", std::string()) + ")";
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(where + ": artifacts: " + e.what());
  }
  return reason;
}

}  // namespace

OracleScreenOptions OracleScreenOptions::from_config(const core::Config& config) {
  OracleScreenOptions o;
  o.false_accept_rate = config.get<double>("videogen.oracle.false_accept_rate");
  o.false_reject_rate = config.get<double>("videogen.oracle.false_reject_rate");
  o.seed = config.get<std::uint64_t>("videogen.oracle.seed");
  o.validate("config videogen.oracle");
  return o;
}

void OracleScreenOptions::validate(const std::string& where) const {
  core::require_input(is_rate(false_accept_rate), where + ": false_accept_rate must be in [0, 1]");
  core::require_input(is_rate(false_reject_rate), where + ": false_reject_rate must be in [0, 1]");
}

bool has_semantic_failure(const nlohmann::json& ground_truth, const std::string& where) {
  return semantic_failure(ground_truth, where).has_value();
}

OracleSemanticScreen::OracleSemanticScreen(std::filesystem::path ground_truth_dir,
                                           OracleScreenOptions options)
    : ground_truth_dir_(std::move(ground_truth_dir)), options_(options) {
  options_.validate("semantic oracle");
}

core::ScreenVerdict OracleSemanticScreen::screen(const core::CandidateVideo& candidate,
                                                 const std::string& /*instruction*/) {
  const std::filesystem::path path = ground_truth_dir_ / (candidate.name + ".json");
  const std::optional<std::string> failure =
      semantic_failure(core::read_json_file(path), path.string());
  const bool wrong = failure.has_value();
  core::Random random(core::Random::derive(options_.seed, core::Random::label(candidate.name)));
  const bool errs =
      random.uniform() < (wrong ? options_.false_accept_rate : options_.false_reject_rate);
  core::ScreenVerdict verdict;
  verdict.pass = wrong == errs;  // a wrong one passes only by error, a right one fails only so
  if (!verdict.pass)
    verdict.reason = errs ? "oracle false reject (a semantically correct video failed)" : *failure;
  return verdict;
}

std::string OracleSemanticScreen::describe() const {
  std::ostringstream s;
  s << "semantic ORACLE over sim videogen ground truth (false accept " << options_.false_accept_rate
    << ", false reject " << options_.false_reject_rate << ", seed " << options_.seed << ")";
  return s.str();
}

}  // namespace gv2r::sim
