#include "sim/videogen/semantic_oracle.hpp"

#include <sstream>

#include "core/common/error.hpp"
#include "core/common/random.hpp"
#include "core/io/json_file.hpp"

namespace gv2r::sim {
OracleScreenOptions OracleScreenOptions::from_config(const core::Config& config) {
  OracleScreenOptions o;
  o.error_rate = config.get<double>("videogen.oracle.error_rate");
  o.seed = config.get<std::uint64_t>("videogen.oracle.seed");
  core::require_input(o.error_rate >= 0 && o.error_rate <= 1,
                      "config videogen.oracle.error_rate: must be in [0, 1]");
  return o;
}

OracleSemanticScreen::OracleSemanticScreen(std::filesystem::path ground_truth_dir,
                                           OracleScreenOptions options)
    : ground_truth_dir_(std::move(ground_truth_dir)), options_(options) {
  core::require_input(options_.error_rate >= 0 && options_.error_rate <= 1,
                      "semantic oracle: error_rate must be in [0, 1]");
}

core::ScreenVerdict OracleSemanticScreen::screen(const core::CandidateVideo& candidate,
                                                 const std::string& /*instruction*/) {
  const std::filesystem::path path = ground_truth_dir_ / (candidate.name + ".json");
  const nlohmann::json gt = core::read_json_file(path);
  bool wrong = false;
  std::string kinds;
  try {
    for (const auto& a : gt.at("artifacts"))
      if (a.at("kind").get<std::string>() == "wrong_semantics") {
        wrong = true;
        kinds = a.at("variant").get<std::string>();
      }
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(path.string() + ": artifacts: " + e.what());
  }
  core::Random random(core::Random::derive(options_.seed, core::Random::label(candidate.name)));
  const bool flipped = random.uniform() < options_.error_rate;
  core::ScreenVerdict verdict;
  verdict.pass = wrong == flipped;
  if (!verdict.pass)
    verdict.reason = flipped ? "oracle error (flipped verdict of a semantically correct video)"
                             : "wrong semantics: the object moves the wrong way (" + kinds + ")";
  return verdict;
}

std::string OracleSemanticScreen::describe() const {
  std::ostringstream s;
  s << "semantic ORACLE over sim videogen ground truth (error rate " << options_.error_rate
    << ", seed " << options_.seed << ")";
  return s.str();
}

}  // namespace gv2r::sim
