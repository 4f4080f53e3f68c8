#include "experiments/report/candidate_sheet.hpp"

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/io/video_source.hpp"
#include "experiments/report/png_data_uri.hpp"
#include "experiments/report/report_json.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

constexpr int kThumbWidth = 174;

struct Thumbnails {
  std::string first, last;
  int frames = 0;
  std::string problem;
};

cv::Mat thumbnail(const cv::Mat& frame) {
  cv::Mat small;
  const double s = static_cast<double>(kThumbWidth) / frame.cols;
  cv::resize(frame, small, cv::Size(), s, s, cv::INTER_AREA);
  return small;
}

// `size`: the observation's image size (the frames are shown as the pipeline saw them).
Thumbnails read_thumbnails(const core::Candidate& candidate, cv::Size size) {
  Thumbnails t;
  try {
    core::VideoSource video(candidate.path, size, core::FitMode::resize);
    cv::Mat frame, last;
    while (video.read(frame)) {
      if (t.frames == 0) t.first = png_data_uri(thumbnail(frame));
      last = frame;
      ++t.frames;
    }
    if (!last.empty()) t.last = png_data_uri(thumbnail(last));
  } catch (const std::exception& e) {
    t.problem = e.what();
  }
  return t;
}

std::string fmt(double v, int decimals = 2) {
  return std::isfinite(v) ? svg_number(v, decimals) : "n/a";
}

// The terms of C_n (result.json score_terms) and the statistics acceptance is decided on.
std::string score_terms(const core::CandidateResult& c) {
  std::string t =
      "<table class=\"terms\"><tr><th>e_mean px</th><th>e_max px</th><th>r_valid</th>"
      "<th>L_inv</th><th>E_smooth</th><th>C_n</th></tr><tr>";
  for (const std::string& cell : {fmt(c.e_mean), fmt(c.e_max), fmt(100 * c.r_valid, 0) + " %",
                                  std::to_string(c.L_invalid), fmt(c.smoothness), fmt(c.score, 3)})
    t += "<td class=\"num\">" + cell + "</td>";
  return t + "</tr></table>";
}

std::string card(const TrialFolder& folder, const nlohmann::json& c,
                 const std::map<std::string, core::Candidate>& videos,
                 const std::string& selected) {
  const std::string name = string_or(c, "name", "?");
  const bool screened_in = bool_or(c, "screen_pass", false);
  const bool accepted = bool_or(c, "accepted", false);
  std::string cls = "card";
  if (accepted) cls += " accepted";
  if (name == selected) cls += " selected";
  std::string h = "<div class=\"" + cls + "\" id=\"card-" + escape_xml(name) + "\"><b>" +
                  escape_xml(name) + "</b>" + (name == selected ? " &mdash; SELECTED" : "") +
                  "<br>";
  if (auto it = videos.find(name); it != videos.end()) {
    const cv::Size size = folder.observation ? folder.observation->rgb.size() : cv::Size(640, 480);
    const Thumbnails t = read_thumbnails(it->second, size);
    if (!t.first.empty())
      h += "<img alt=\"" + escape_xml(name) + " first frame\" src=\"" + t.first + "\"><img alt=\"" +
           escape_xml(name) + " last frame\" src=\"" + t.last + "\"><br><span class=\"small\">" +
           "first and last of " + std::to_string(t.frames) + " frames</span><br>";
    else
      h += "<p class=\"missing\">video unreadable: " + escape_xml(t.problem) + "</p>";
  } else {
    h += "<p class=\"missing\">no video of this candidate in the trial folder</p>";
  }
  h += "screen: " + std::string(screened_in ? "<span class=\"ok\">pass</span>"
                                            : "<span class=\"bad\">reject</span>");
  if (!string_or(c, "screen_reason").empty())
    h += " (" + escape_xml(string_or(c, "screen_reason")) + ")";
  h += "<br>verification: ";
  if (!c.contains("accepted"))
    h += "not estimated";
  else if (accepted)
    h += "<span class=\"ok\">accepted</span>";
  else
    h += "<span class=\"bad\">rejected</span>: " + escape_xml(string_or(c, "reject_reason"));
  const VerifiedBatch* batch = folder.batch_of(name);
  if (batch)
    for (const core::CandidateResult& r : batch->result.candidates)
      if (r.name == name)
        h += "<br>" + score_terms(r) + "<span class=\"small\">" + batch->name + "</span>";
  return h + "</div>\n";
}

}  // namespace

void add_candidate_sheet(const TrialFolder& folder, HtmlPage& page) {
  const auto& candidates = folder.trial["candidates"];
  if (candidates.empty()) {
    page.missing("No candidate was drawn in this trial.");
    return;
  }
  std::map<std::string, core::Candidate> videos;
  if (!folder.candidates_dir.empty()) {
    try {
      for (const core::Candidate& c : core::list_candidates(folder.candidates_dir))
        videos[c.name] = c;
    } catch (const std::exception& e) {
      page.missing(std::string("Candidate videos not listed: ") + e.what());
    }
  } else {
    page.missing("No thumbnails: " + folder.problem("candidates"));
  }
  const std::string selected = string_or(folder.trial, "selected");
  std::string sheet = "<div class=\"sheet\" id=\"fig-candidates\">\n";
  for (const auto& c : candidates) sheet += card(folder, c, videos, selected);
  page.raw(sheet + "</div>\n");
}

}  // namespace gv2r::exp
