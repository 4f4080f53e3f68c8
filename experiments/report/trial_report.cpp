#include "experiments/report/trial_report.hpp"

#include <fstream>
#include <optional>

#include "core/common/error.hpp"
#include "core/kinematics/tool_frame.hpp"
#include "experiments/report/candidate_sheet.hpp"
#include "experiments/report/execution_film.hpp"
#include "experiments/report/execution_plots.hpp"
#include "experiments/report/html_page.hpp"
#include "experiments/report/motion_plots.hpp"
#include "experiments/report/observation_figure.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/summary_section.hpp"
#include "experiments/report/svg_canvas.hpp"
#include "experiments/report/verification_plots.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;

std::string render_trial_report(const TrialFolder& folder, const core::KinematicChain* chain) {
  const nlohmann::json& t = folder.trial;
  HtmlPage page("Trial report: " + string_or(t, "task") + ", " + string_or(t, "method") +
                ", seed " + (t.contains("seed") ? t["seed"].dump() : "?"));
  page.raw("<p class=\"small\">Trial folder " + escape_xml(fs::absolute(folder.dir).string()) +
           ". Every figure is drawn from the files in it; ground truth appears only where "
           "labelled (evaluation only).</p>\n");
  page.section("summary", "Outcome");
  add_summary_section(folder, page);
  page.section("observation", "First frame O0: masks, anchors, grasp, TCP path");
  add_observation_figure(folder, page);
  page.section("candidates", "Candidates: screen, verification, score terms");
  add_candidate_sheet(folder, page);
  page.section("verification", "Per-frame verification");
  add_verification_plots(folder, page);
  page.section("motion", "Object motion and TCP");
  add_object_motion_plots(folder, page);
  add_tcp_plot(folder, page);
  page.section("joints", "Joint trajectories and limits");
  add_joint_plots(folder, chain, page);
  page.section("depth", "Depth compensation");
  add_depth_plot(folder, page);
  page.section("execution", "Execution as filmed");
  add_execution_films(folder, page);
  return page.str();
}

fs::path write_trial_report(const fs::path& trial_dir, const fs::path& out, const fs::path& urdf) {
  const TrialFolder folder = read_trial_folder(trial_dir);
  std::optional<core::KinematicChain> chain;
  try {
    chain = core::KinematicChain::from_urdf_file(
        urdf.empty() ? core::KinematicChain::default_urdf_path() : urdf,
        core::ToolFrame::from_config(folder.config));
  } catch (const std::exception&) {
    chain.reset();  // the joint figures say the limits are missing
  }
  std::string html;
  try {
    html = render_trial_report(folder, chain ? &*chain : nullptr);
  } catch (const nlohmann::json::exception& e) {  // a field of another type than written
    throw core::InputError(trial_dir.string() + ": malformed trial folder: " + e.what());
  }
  const fs::path path = out.empty() ? trial_dir / "report.html" : out;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream file(path, std::ios::binary);
  file << html;
  file.close();
  core::require_input(static_cast<bool>(file), "--out " + path.string() + ": cannot be written");
  return path;
}

}  // namespace gv2r::exp
