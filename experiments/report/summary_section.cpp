#include "experiments/report/summary_section.hpp"

#include <cmath>

#include "experiments/report/bar_chart.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

std::string num(double v, int decimals, const std::string& unit) {
  return std::isfinite(v) ? svg_number(v, decimals) + unit : "n/a";
}

std::vector<std::vector<std::string>> summary_rows(const nlohmann::json& t) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"task / method", string_or(t, "task") + " / " + string_or(t, "method")});
  rows.push_back({"seed / layout",
                  (t.contains("seed") ? t["seed"].dump() : "?") + " / " + string_or(t, "perturb")});
  rows.push_back({"commit", string_or(t, "commit", "not recorded")});
  const bool success = bool_or(t, "success", false);
  rows.push_back({"outcome", success ? "SUCCESS"
                                     : "FAILED (" + string_or(t, "failure", "?") + ") " +
                                           string_or(t, "failure_detail")});
  int screened_out = 0, accepted = 0;
  for (const auto& c : t["candidates"]) {
    screened_out += bool_or(c, "screen_pass", true) ? 0 : 1;
    accepted += bool_or(c, "accepted", false) ? 1 : 0;
  }
  rows.push_back({"candidates", num(number_or_nan(t, "candidates_drawn"), 0, "") + " drawn, " +
                                    std::to_string(screened_out) + " rejected by the screen, " +
                                    std::to_string(accepted) + " accepted; selected " +
                                    string_or(t, "selected", "none")});
  if (field(t, "task_check").is_object())
    rows.push_back({"task check", string_or(field(t, "task_check"), "summary")});
  if (const auto& m = field(t, "motion_error"); m.is_object())
    rows.push_back({"motion error (evaluation only)",
                    num(number_or_nan(m, "rotation_deg"), 2, " deg") + ", " +
                        num(number_or_nan(m, "translation_mm"), 1, " mm") + " mean"});
  if (const auto& e = field(t, "execution_error"); e.is_object())
    rows.push_back({"execution error along the camera axis",
                    num(number_or_nan(e, "depth_axis_mm"), 1, " mm RMS") + " (compensation " +
                        (bool_or(e, "compensated", false) ? "on" : "off") + ", max correction " +
                        num(number_or_nan(e, "max_correction_mm"), 1, " mm") + ")"});
  return rows;
}

BarChart timing_chart(const nlohmann::json& timings) {
  BarChart chart;
  chart.id = "fig-timings";
  chart.title = "Time per module";
  chart.y_label = "seconds";
  chart.unit = " s";
  for (const char* key :
       {"snapshot", "video", "anchors", "tracking", "pnp", "grasp", "ik", "execution"})
    chart.bars.push_back({key, number_or_nan(timings, key), "#4c78a8"});
  return chart;
}

BarChart r_valid_chart(const nlohmann::json& trial, double eta_valid) {
  BarChart chart;
  chart.id = "fig-rvalid";
  chart.title = "Valid frames r_valid per estimated candidate";
  chart.y_label = "r_valid (%)";
  chart.unit = " %";
  chart.decimals = 0;
  chart.y_max = 100.0;
  chart.thresholds.push_back({100.0 * eta_valid, "eta_v", "#d62728"});
  for (const auto& c : trial["candidates"])
    if (c.contains("r_valid"))
      chart.bars.push_back({string_or(c, "name"), 100.0 * number_or_nan(c, "r_valid"),
                            bool_or(c, "accepted", false) ? "#2ca02c" : "#d62728"});
  return chart;
}

}  // namespace

void add_summary_section(const TrialFolder& folder, HtmlPage& page) {
  const nlohmann::json& t = folder.trial;
  std::string table = "<table id=\"summary\">";
  for (const auto& row : summary_rows(t))
    table += "<tr><th>" + escape_xml(row[0]) + "</th><td>" + escape_xml(row[1]) + "</td></tr>";
  page.raw(table + "</table>\n");
  if (field(t, "timings_s").is_object())
    page.figure(render_bar_chart(timing_chart(field(t, "timings_s"))),
                "Wall-clock time per module (trial.json timings_s); total " +
                    num(number_or_nan(field(t, "timings_s"), "total"), 2, " s") + ".");
  else
    page.missing("No timings: trial.json has no timings_s.");
  const BarChart r_valid = r_valid_chart(t, folder.config.get<double>("verify.eta_valid"));
  if (!r_valid.bars.empty())
    page.figure(render_bar_chart(r_valid),
                "Green: accepted, red: rejected. A candidate needs r_valid >= eta_v (and the "
                "error bounds) to be accepted.");
  else
    page.missing("No candidate was estimated (the semantic screen rejected all).");
}

}  // namespace gv2r::exp
