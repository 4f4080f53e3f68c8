// The semantic screen's errors of a trial against the stand-in's ground truth: each drawn
// candidate counted once, as a false accept (wrong, passed), a false reject (right, failed) or
// neither, and the selection's truth.

#include "sim/evaluation/screen_errors.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

void write_truth(const fs::path& dir, const std::string& name, bool wrong) {
  nlohmann::json artifacts = nlohmann::json::array();
  if (wrong)
    artifacts.push_back({{"kind", "wrong_semantics"}, {"severity", 1.0}, {"variant", "mirrored"}});
  else
    artifacts.push_back({{"kind", "shake"}, {"severity", 0.5}, {"variant", ""}});
  core::write_json_file(dir / (name + ".json"), {{"name", name}, {"artifacts", artifacts}});
}

TEST(ScreenErrors, CountsEachVerdictAgainstTheGroundTruth) {
  const fs::path dir = testing::fresh_output_dir("screen_errors");
  // c0 wrong, failed; c1 right, failed (false reject); c2 wrong, passed (false accept);
  // c3 right, passed; c4 wrong, passed (false accept) and selected.
  const std::vector<std::pair<bool, bool>> wrong_pass = {
      {true, false}, {false, false}, {true, true}, {false, true}, {true, true}};
  hw::TrialResult result;
  for (std::size_t i = 0; i < wrong_pass.size(); ++i) {
    const std::string name = "c" + std::to_string(i);
    write_truth(dir, name, wrong_pass[i].first);
    result.screened.push_back({name, wrong_pass[i].second, ""});
  }
  ScreenErrors e = screen_errors(result, dir);
  EXPECT_EQ(e.screened, 5);
  EXPECT_EQ(e.rejected, 2);
  EXPECT_EQ(e.semantically_wrong, 3);
  EXPECT_EQ(e.false_accepts, 2);
  EXPECT_EQ(e.false_rejects, 1);
  EXPECT_EQ(e.selected_wrong_semantics, std::nullopt);  // nothing selected
  EXPECT_TRUE(e.to_json()["selected_wrong_semantics"].is_null());

  result.verification.selected = "c4";
  e = screen_errors(result, dir);
  EXPECT_EQ(e.selected_wrong_semantics, std::optional<bool>(true));
  result.verification.selected = "c3";
  e = screen_errors(result, dir);
  EXPECT_EQ(e.selected_wrong_semantics, std::optional<bool>(false));
  const nlohmann::json j = e.to_json();
  EXPECT_EQ(j["false_accepts"], 2);
  EXPECT_EQ(j["false_rejects"], 1);
  EXPECT_EQ(j["semantically_wrong"], 3);
  EXPECT_EQ(j["rejected"], 2);
  EXPECT_EQ(j["screened"], 5);
  EXPECT_EQ(j["selected_wrong_semantics"], false);

  result.screened.push_back({"c9", true, ""});  // no ground truth
  EXPECT_THROW(screen_errors(result, dir), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
