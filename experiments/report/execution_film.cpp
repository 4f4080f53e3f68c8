#include "experiments/report/execution_film.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/io/strict_video_decoder.hpp"
#include "experiments/report/png_data_uri.hpp"
#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace fs = std::filesystem;
namespace {

constexpr int kFilmWidth = 464;  // px of a stored frame (shown at half size: sharp on HiDPI)

struct Film {
  std::vector<cv::Mat> frames;  // every frame, at kFilmWidth
  double fps = 0.0;
  std::string problem;  // why the video could not be read to its end
};

Film read_film(const fs::path& path) {
  Film film;
  try {
    core::StrictVideoDecoder decoder(path);
    film.fps = decoder.fps().value_or(0.0);
    cv::Mat frame;
    double timestamp_ms = 0.0;
    core::StrictVideoDecoder::Status status;
    while ((status = decoder.next(&frame, timestamp_ms)) ==
           core::StrictVideoDecoder::Status::frame) {
      cv::Mat small;
      const double s = static_cast<double>(kFilmWidth) / frame.cols;
      cv::resize(frame, small, cv::Size(), s, s, cv::INTER_AREA);
      film.frames.push_back(small);
    }
    if (status == core::StrictVideoDecoder::Status::damaged)
      film.problem = "frame " + std::to_string(decoder.damage().frame) +
                     " is damaged: " + decoder.damage().reason;
  } catch (const std::exception& e) {
    film.problem = e.what();
  }
  return film;
}

std::string strip(const Film& film, const std::string& id, const std::string& what) {
  const int n = static_cast<int>(film.frames.size());
  const int shown = std::min(n, kFilmFrames);
  std::string h = "<div class=\"film\" id=\"" + id + "\">";
  for (int i = 0; i < shown; ++i) {
    const int k = shown == 1 ? 0 : static_cast<int>(std::lround(i * (n - 1.0) / (shown - 1)));
    const std::string when = film.fps > 0 ? svg_number(k / film.fps, 1) + " s" : "";
    h += "<figure><img alt=\"" + escape_xml(what) + " frame " + std::to_string(k) + "\" src=\"" +
         png_data_uri(film.frames[static_cast<size_t>(k)]) + "\"><figcaption>frame " +
         std::to_string(k) + (when.empty() ? "" : ", " + when) + "</figcaption></figure>";
  }
  return h + "</div>\n";
}

void add_film(const TrialFolder& folder, const std::string& file, const std::string& id,
              const std::string& what, const std::string& caption, HtmlPage& page) {
  const fs::path path = folder.dir / file;
  if (!fs::is_regular_file(path)) {
    page.missing("No " + what + ": " + file + " is not in the trial folder.");
    return;
  }
  const Film film = read_film(path);
  if (film.frames.empty()) {
    page.missing("No " + what + ": " + file + " holds no readable frame" +
                 (film.problem.empty() ? "" : " (" + film.problem + ")") + ".");
    return;
  }
  const size_t shown = std::min<size_t>(film.frames.size(), kFilmFrames);
  page.figure(strip(film, id, what), caption + " " + std::to_string(shown) + " of " +
                                         std::to_string(film.frames.size()) + " frames.");
  page.raw("<p class=\"small\">The whole video: <a href=\"" + escape_xml(file) + "\">" +
           escape_xml(file) + "</a>" +
           (film.problem.empty() ? "" : " (read up to: " + escape_xml(film.problem) + ")") +
           "</p>\n");
}

}  // namespace

void add_execution_films(const TrialFolder& folder, HtmlPage& page) {
  add_film(folder, "execution.mp4", "fig-film-execution", "execution camera view",
           "The camera the pipeline reads, at every camera read of the execution; in the follow "
           "phase each held anchor is drawn where the nominal motion predicts it (yellow cross) "
           "and where Phase 5 found it (green ring; red cross: not found), with the measured "
           "depth error e_d and the correction.",
           page);
  add_film(folder, "execution_witness.mp4", "fig-film-witness", "third-person view",
           "A third-person camera of the twin (evaluation only: the pipeline never sees it).",
           page);
}

}  // namespace gv2r::exp
