#include "experiments/report/experiment_report.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "core/common/error.hpp"
#include "experiments/chart_colours.hpp"
#include "experiments/paper_reference.hpp"
#include "experiments/report/experiment_charts.hpp"
#include "experiments/report/experiment_tables.hpp"
#include "experiments/report/html_page.hpp"
#include "experiments/report/svg_canvas.hpp"
#include "experiments/report/trial_report.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;
namespace {

std::string overrides_text(const std::vector<ConfigOverride>& overrides) {
  if (overrides.empty()) return "none";
  std::string text;
  for (const ConfigOverride& o : overrides)
    text += (text.empty() ? "" : ", ") + o.key + ": " + o.value_yaml;
  return text;
}

std::string row(const std::string& key, const std::string& value_markup) {
  return "<tr><th>" + escape_xml(key) + "</th><td>" + value_markup + "</td></tr>\n";
}

std::string trial_count_text(const ExperimentFolder& folder) {
  int succeeded = 0, errors = 0;
  for (const ExperimentTrial& t : folder.trials) {
    succeeded += t.record->success ? 1 : 0;
    errors += t.record->failure == core::TrialFailure::error ? 1 : 0;
  }
  std::string text = std::to_string(folder.trials.size()) + " of " +
                     std::to_string(folder.definition.planned_trial_count()) +
                     " planned trials ran (" + std::to_string(succeeded) + " succeeded";
  if (errors > 0) text += ", " + std::to_string(errors) + " raised an internal error";
  text += ")";
  if (folder.unplanned_records > 0)
    text += "; " + std::to_string(folder.unplanned_records) +
            " rows of trials the definition does not plan are ignored";
  return text;
}

// The builds that ran the recorded trials (trials.csv's commit column), most trials first.
std::string commits_text(const ExperimentFolder& folder) {
  std::map<std::string, int> count;
  for (const ExperimentTrial& trial : folder.trials)
    if (trial.record) ++count[trial.record->commit];
  if (count.empty()) return "no trial recorded yet";
  std::vector<std::pair<std::string, int>> sorted(count.begin(), count.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  const auto name = [](const std::string& commit) {
    return commit.empty() ? std::string("not recorded (a trials.csv row from before the column)")
                          : commit;
  };
  if (sorted.size() == 1) return name(sorted[0].first) + " (every trial)";
  std::string text =
      "trials from " + std::to_string(sorted.size()) + " builds, so the tables mix them: ";
  for (size_t i = 0; i < sorted.size(); ++i)
    text += (i ? "; " : "") + name(sorted[i].first) + " (" + std::to_string(sorted[i].second) +
            (sorted[i].second == 1 ? " trial)" : " trials)");
  return text;
}

void add_summary(const ExperimentFolder& folder, HtmlPage& page) {
  const ExperimentDefinition& d = folder.definition;
  std::string t = "<table class=\"summary\">\n";
  t += row("Experiment", escape_xml(d.name));
  if (!d.description.empty()) t += row("Description", escape_xml(d.description));
  if (!d.paper.empty()) t += row("Reproduces", escape_xml(plain_paper_reference(d.paper)));
  t += row("Trials", escape_xml(trial_count_text(folder)));
  std::string levels;
  for (const std::string& level : d.perturb) levels += (levels.empty() ? "" : ", ") + level;
  std::string tasks;
  for (const std::string& task : d.tasks) tasks += (tasks.empty() ? "" : ", ") + task;
  t += row("Plan", escape_xml(tasks + "; " + std::to_string(d.trials_per_task) +
                              " trials per task and level; levels " + levels + "; base seed " +
                              std::to_string(d.base_seed)));
  t += row("Commit", escape_xml(commits_text(folder)));
  t += row("Config (every variant)", escape_xml(overrides_text(d.config)));
  page.raw(t + "</table>\n");
  if (!folder.has_trials_csv) page.missing("No trials.csv in the folder: no trial ran yet.");
}

void add_variants(const ExperimentFolder& folder, const fs::path& link_base, HtmlPage& page) {
  std::string t =
      "<table id=\"variants\"><tr><th>Variant</th><th>Method</th><th>Overrides</th>"
      "<th>Resolved config</th></tr>\n";
  for (const Variant& v : folder.definition.variants) {
    const fs::path config = fs::path("config") / (v.name + ".yaml");
    const bool present =
        std::find(folder.configs.begin(), folder.configs.end(), config) != folder.configs.end();
    t += "<tr><td>" + escape_xml(v.display_label()) +
         "</td><td><span class=\"swatch\" style=\"background:" +
         escape_xml(method_colour(v.method)) + "\"></span> " + escape_xml(v.method) + "</td><td>" +
         escape_xml(overrides_text(v.overrides)) + "</td><td>" +
         (present ? "<a href=\"" +
                        escape_xml((link_base / config).lexically_normal().generic_string()) +
                        "\">" + escape_xml(config.generic_string()) + "</a>"
                  : std::string("<span class=\"note\">not recorded</span>")) +
         "</td></tr>\n";
  }
  page.raw(t + "</table>\n");
}

std::string report_cell(const ExperimentTrial& trial, const fs::path& link_base) {
  switch (trial.state) {
    case TrialFolderState::report:
      return "<a href=\"" +
             escape_xml(
                 (link_base / trial.folder / "report.html").lexically_normal().generic_string()) +
             "\">report</a>";
    case TrialFolderState::record:
      return "<span class=\"note\">no report.html yet (genvid2robot report " +
             escape_xml(trial.folder.generic_string()) + ")</span>";
    case TrialFolderState::no_record:
      return "<span class=\"note\">no trial record (trial.json) in " +
             escape_xml(trial.folder.generic_string()) + "</span>";
    case TrialFolderState::missing:
      return "<span class=\"note\">no trial folder " + escape_xml(trial.folder.generic_string()) +
             "</span>";
  }
  return "";
}

void add_trial_links(const ExperimentFolder& folder, const fs::path& link_base, HtmlPage& page) {
  if (folder.trials.empty()) {
    page.missing("No planned trial is recorded in trials.csv yet.");
    return;
  }
  int linked = 0;
  for (const ExperimentTrial& t : folder.trials) linked += t.state == TrialFolderState::report;
  if (linked < static_cast<int>(folder.trials.size()))
    page.missing(std::to_string(folder.trials.size() - linked) + " of " +
                 std::to_string(folder.trials.size()) +
                 " recorded trials have no trial report: their folder is missing (a dry run, or "
                 "trials taken from another run or shard), holds no trial.json or has no "
                 "report.html yet (`genvid2robot experiment --trial-reports`, or `genvid2robot "
                 "report` on the trial folder).");
  std::string t =
      "<table id=\"trials\"><tr><th>Variant</th><th>Task</th><th>Level</th>"
      "<th>Trial</th><th>Seed</th><th>Outcome</th><th>Trial report</th></tr>\n";
  for (const ExperimentTrial& trial : folder.trials) {
    const TrialRecord& r = *trial.record;
    t += "<tr><td>" + escape_xml(r.variant) + "</td><td>" + escape_xml(r.task) + "</td><td>" +
         escape_xml(r.perturb) + "</td><td class=\"num\">" + std::to_string(r.trial_index) +
         "</td><td class=\"num\">" + std::to_string(r.seed) + "</td><td>" +
         escape_xml(r.success ? "success" : std::string(to_string(r.failure))) + "</td><td>" +
         report_cell(trial, link_base) + "</td></tr>\n";
  }
  page.raw(t + "</table>\n");
}

}  // namespace

std::string render_experiment_report(const ExperimentFolder& folder, const fs::path& link_base) {
  HtmlPage page("Experiment report: " + folder.definition.name);
  page.raw("<p class=\"small\">Experiment folder " + escape_xml(fs::absolute(folder.dir).string()) +
           ". Tables and charts are computed from its trials.csv alone (as `genvid2robot tables` "
           "does).</p>\n");
  page.section("experiment", "Experiment");
  add_summary(folder, page);
  add_variants(folder, link_base, page);
  page.section("tables", "Tables");
  add_experiment_tables(folder, page);
  page.section("charts", "Charts");
  add_experiment_charts(folder, page);
  page.section("trials", "Trials");
  add_trial_links(folder, link_base, page);
  return page.str();
}

fs::path write_experiment_report(const fs::path& dir, const ExperimentReportOptions& options,
                                 std::ostream& log) {
  ExperimentFolder folder = read_experiment_folder(dir, log);
  if (options.trial_reports)
    for (ExperimentTrial& trial : folder.trials) {
      if (trial.state != TrialFolderState::record && trial.state != TrialFolderState::report)
        continue;
      try {
        write_trial_report(dir / trial.folder, {}, options.urdf);
      } catch (const std::exception& e) {
        log << "warning: trial report of " << (dir / trial.folder).string() << ": " << e.what()
            << "\n";
      }
      trial.state = trial_folder_state(dir / trial.folder);
    }
  const fs::path path = options.out.empty() ? dir / "report.html" : options.out;
  const fs::path report_dir = fs::absolute(path).parent_path().lexically_normal();
  fs::path link_base = fs::absolute(dir).lexically_normal().lexically_relative(report_dir);
  if (link_base.empty()) link_base = fs::absolute(dir).lexically_normal();
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream file(path, std::ios::binary);
  file << render_experiment_report(folder, link_base);
  file.close();
  core::require_input(static_cast<bool>(file), path.string() + ": cannot be written");
  return path;
}

}  // namespace gv2r::exp
