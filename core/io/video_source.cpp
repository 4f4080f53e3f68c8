#include "core/io/video_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string_view>
#include <thread>

#include "core/common/error.hpp"
#include "core/io/image_file.hpp"
#include "core/io/strict_video_decoder.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;
namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_video_file(const fs::path& path) {
  static const char* const kExtensions[] = {".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v"};
  const std::string ext = lower_extension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* e) { return ext == e; });
}

bool is_frame_image(const fs::path& path) {
  static const char* const kExtensions[] = {".png", ".jpg",  ".jpeg", ".bmp",
                                            ".tif", ".tiff", ".webp"};
  const std::string ext = lower_extension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* e) { return ext == e; });
}

// Natural order: runs of digits compare as numbers, so 2.png < 10.png (zero-padded names keep
// their lexical order).
bool natural_less(const std::string& a, const std::string& b) {
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (!digit(a[i]) || !digit(b[j])) {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
      continue;
    }
    size_t end_a = i, end_b = j;
    while (end_a < a.size() && digit(a[end_a])) ++end_a;
    while (end_b < b.size() && digit(b[end_b])) ++end_b;
    // Strip leading zeros; then the longer run is the larger number.
    size_t start_a = i, start_b = j;
    while (start_a + 1 < end_a && a[start_a] == '0') ++start_a;
    while (start_b + 1 < end_b && b[start_b] == '0') ++start_b;
    const std::string_view run_a(a.data() + start_a, end_a - start_a);
    const std::string_view run_b(b.data() + start_b, end_b - start_b);
    if (run_a.size() != run_b.size()) return run_a.size() < run_b.size();
    if (run_a != run_b) return run_a < run_b;
    if (end_a - i != end_b - j) return end_a - i < end_b - j;  // fewer leading zeros first
    i = end_a, j = end_b;
  }
  return a.size() - i < b.size() - j;
}

std::vector<fs::path> frame_images_in(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!is_frame_image(entry.path())) continue;
    std::error_code status_error;
    const fs::file_status status = entry.status(status_error);
    require_input(!status_error || status_error != std::errc::too_many_symbolic_link_levels,
                  entry.path().string() + ": symbolic link cannot be followed (" +
                      status_error.message() + ")");
    if (fs::is_regular_file(status)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return natural_less(a.filename().string(), b.filename().string());
  });
  return files;
}

std::string size_text(cv::Size size) {
  std::ostringstream out;
  out << size.width << "x" << size.height;
  return out.str();
}

// Converts a decoded frame to CV_8UC3 BGR (folder images may be gray or carry alpha).
void to_bgr(const cv::Mat& in, cv::Mat& out) {
  if (in.type() == CV_8UC3) {
    out = in;
  } else if (in.type() == CV_8UC1) {
    cv::cvtColor(in, out, cv::COLOR_GRAY2BGR);
  } else if (in.type() == CV_8UC4) {
    cv::cvtColor(in, out, cv::COLOR_BGRA2BGR);
  } else {
    out.release();
  }
}

}  // namespace

FitMode parse_fit_mode(const std::string& text, const std::string& what) {
  if (text == "none") return FitMode::none;
  if (text == "resize") return FitMode::resize;
  if (text == "crop") return FitMode::crop;
  throw InputError(what + ": '" + text + "' is not a fit mode (none | resize | crop)");
}

const char* fit_mode_name(FitMode mode) {
  switch (mode) {
    case FitMode::none:
      return "none";
    case FitMode::resize:
      return "resize";
    case FitMode::crop:
      return "crop";
  }
  return "none";
}

std::vector<Candidate> list_candidates(const fs::path& dir) {
  std::error_code ec;
  require_input(fs::is_directory(dir, ec), dir.string() + ": candidates directory not found");
  std::vector<Candidate> candidates;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& path = entry.path();
    std::error_code status_error;
    const fs::file_status status = entry.status(status_error);
    // A link loop among the candidates, or a dangling link named like a video: refused.
    require_input(
        !status_error ||
            (status_error != std::errc::too_many_symbolic_link_levels && !is_video_file(path)),
        path.string() + ": symbolic link cannot be followed (" + status_error.message() + ")");
    if (fs::is_regular_file(status) && is_video_file(path)) {
      candidates.push_back({path.stem().string(), path, false});
    } else if (fs::is_directory(status) && !frame_images_in(path).empty()) {
      candidates.push_back({path.filename().string(), path, true});
    }
  }
  require_input(!candidates.empty(), dir.string() +
                                         ": no candidate video (.mp4 .avi .mov .mkv .webm .m4v) or "
                                         "frame folder in the candidates directory");
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.name < b.name; });
  for (size_t i = 1; i < candidates.size(); ++i)
    require_input(candidates[i].name != candidates[i - 1].name,
                  dir.string() + ": two candidates are named '" + candidates[i].name + "' (" +
                      candidates[i - 1].path.filename().string() + ", " +
                      candidates[i].path.filename().string() + ")");
  return candidates;
}

Eigen::Vector2d VideoToCamera::apply(const Eigen::Vector2d& uv_video) const {
  return {M(0, 0) * uv_video.x() + M(0, 1) * uv_video.y() + M(0, 2),
          M(1, 0) * uv_video.x() + M(1, 1) * uv_video.y() + M(1, 2)};
}

VideoSource::VideoSource(const fs::path& path, cv::Size camera_size, FitMode fit,
                         double aspect_tolerance)
    : path_(path.filename().empty() ? path.parent_path() : path),  // "c0/" -> "c0"
      camera_size_(camera_size) {
  std::error_code ec;
  if (fs::is_directory(path_, ec)) {
    kind_ = Kind::frame_folder;
    name_ = path_.filename().string();
    frame_files_ = frame_images_in(path_);
  } else {
    kind_ = Kind::video_file;
    name_ = path_.stem().string();
    require_input(fs::is_regular_file(path_, ec), path_.string() + ": video file not found");
  }
  open_and_validate(fit, aspect_tolerance);
}

VideoSource::VideoSource(const Candidate& candidate, cv::Size camera_size, FitMode fit,
                         double aspect_tolerance)
    : VideoSource(candidate.path, camera_size, fit, aspect_tolerance) {
  name_ = candidate.name;
}

VideoSource::VideoSource(std::vector<cv::Mat> frames, const std::string& name, cv::Size camera_size,
                         FitMode fit, double aspect_tolerance)
    : kind_(Kind::memory),
      name_(name),
      path_(name),
      memory_frames_(std::move(frames)),
      camera_size_(camera_size) {
  open_and_validate(fit, aspect_tolerance);
}

// The queue between decode_ahead()'s thread and read(): a frame, the end, or the error read()
// would have thrown at that frame.
struct VideoSource::Ahead {
  struct Item {
    cv::Mat frame;
    bool end = false;
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Item> queue;
  size_t depth = 8;
  bool stop = false;
  bool running = false;  // the thread may still add items
  std::thread thread;

  void push(Item item) {
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return stop || queue.size() < depth; });
    queue.push_back(std::move(item));
    changed.notify_all();
  }
};

VideoSource::AheadHandle::AheadHandle(AheadHandle&& other) noexcept {
  other.stop();
  ahead = std::move(other.ahead);
}

VideoSource::AheadHandle& VideoSource::AheadHandle::operator=(AheadHandle&& other) noexcept {
  stop();
  other.stop();
  ahead = std::move(other.ahead);
  return *this;
}

VideoSource::AheadHandle::~AheadHandle() { stop(); }

void VideoSource::AheadHandle::stop() noexcept {
  if (!ahead || !ahead->thread.joinable()) return;
  {
    const std::lock_guard lock(ahead->mutex);
    ahead->stop = true;
    ahead->changed.notify_all();
  }
  ahead->thread.join();
  const std::lock_guard lock(ahead->mutex);
  ahead->running = false;
  ahead->stop = false;
}

void VideoSource::decode_ahead(int depth) {
  require_input(depth >= 1, "decode_ahead: depth must be >= 1");
  if (ahead_thread_.ahead && ahead_thread_.ahead->thread.joinable()) return;
  if (!ahead_thread_.ahead) ahead_thread_.ahead = std::make_unique<Ahead>();
  Ahead& a = *ahead_thread_.ahead;
  a.depth = static_cast<size_t>(depth);
  a.running = true;
  a.thread = std::thread([this, &a] {
    for (;;) {
      Ahead::Item item;
      try {
        item.end = !read_direct(item.frame);
      } catch (...) {
        item.error = std::current_exception();
      }
      const bool last = item.end || item.error;
      a.push(std::move(item));  // even when stopping: the decoder has moved past this frame
      const std::lock_guard lock(a.mutex);
      if (last) {
        a.running = false;
        a.changed.notify_all();
        return;
      }
      if (a.stop) return;  // stop() clears `running`; read() then decodes the rest itself
    }
  });
}

VideoSource::~VideoSource() { ahead_thread_.stop(); }
VideoSource::VideoSource(VideoSource&&) noexcept = default;
VideoSource& VideoSource::operator=(VideoSource&&) noexcept = default;

void VideoSource::open_and_validate(FitMode fit, double aspect_tolerance) {
  const std::string what = path_.string();
  if (camera_size_.width <= 0 || camera_size_.height <= 0)
    throw std::invalid_argument("VideoSource: camera size must be positive");
  if (kind_ == Kind::video_file) {
    decoder_ = std::make_unique<StrictVideoDecoder>(path_);
    container_frame_count_ = decoder_->frame_count();
    fps_ = decoder_->fps();
  } else if (kind_ == Kind::frame_folder) {
    container_frame_count_ = static_cast<int>(frame_files_.size());
  } else {
    container_frame_count_ = static_cast<int>(memory_frames_.size());
  }

  // Decode the first two frames now: an empty or one-frame video is an error before any work.
  ahead_.resize(2);
  require_input(read_raw(ahead_[0]),
                what + (kind_ == Kind::frame_folder ? ": frame folder holds no frame image"
                                                    : ": video is empty (no frame decoded)"));
  require_input(read_raw(ahead_[1]),
                what + ": video has only one frame (a motion needs at least two)");
  video_size_ = ahead_[0].size();
  require_input(ahead_[1].size() == video_size_, what + ": frame 1 is " +
                                                     size_text(ahead_[1].size()) +
                                                     " but frame 0 is " + size_text(video_size_));

  crop_ = cv::Rect(0, 0, video_size_.width, video_size_.height);
  passthrough_ = video_size_ == camera_size_;
  const double aspect_video = static_cast<double>(video_size_.width) / video_size_.height;
  const double aspect_camera = static_cast<double>(camera_size_.width) / camera_size_.height;
  const bool same_aspect = std::abs(aspect_video / aspect_camera - 1.0) <= aspect_tolerance;
  if (!passthrough_ && !same_aspect) {
    std::ostringstream message;
    message.precision(4);
    message << what << ": video is " << size_text(video_size_) << " (aspect " << aspect_video
            << ") but the camera is " << size_text(camera_size_) << " (aspect " << aspect_camera
            << "); set tracking.fit_mode=crop or tracking.fit_mode=resize";
    require_input(fit != FitMode::none, message.str());
    if (fit == FitMode::crop) {
      if (aspect_video > aspect_camera) {
        const int width =
            std::clamp(static_cast<int>(std::lround(video_size_.height * aspect_camera)), 1,
                       video_size_.width);
        crop_ = cv::Rect((video_size_.width - width) / 2, 0, width, video_size_.height);
      } else {
        const int height =
            std::clamp(static_cast<int>(std::lround(video_size_.width / aspect_camera)), 1,
                       video_size_.height);
        crop_ = cv::Rect(0, (video_size_.height - height) / 2, video_size_.width, height);
      }
    }
  }
  // cv::resize maps pixel centres: u_cam + 0.5 = (u_vid - x0 + 0.5) * s.
  const double sx = static_cast<double>(camera_size_.width) / crop_.width;
  const double sy = static_cast<double>(camera_size_.height) / crop_.height;
  video_to_camera_.M = cv::Matx23d(sx, 0, (0.5 - crop_.x) * sx - 0.5,  //
                                   0, sy, (0.5 - crop_.y) * sy - 0.5);
}

void VideoSource::check_timestamp(double t_ms) {
  if (!std::isfinite(t_ms)) return;
  if (last_timestamp_ms_ && t_ms < *last_timestamp_ms_) {
    std::ostringstream message;
    message << path_.string() << ": frame " << next_raw_ << " has timestamp " << t_ms
            << " ms, before frame " << next_raw_ - 1 << " at " << *last_timestamp_ms_
            << " ms (non-monotone frame timestamps: a damaged or re-muxed container)";
    throw InputError(message.str());
  }
  last_timestamp_ms_ = t_ms;
}

bool VideoSource::decode_next(cv::Mat& decoded) {
  double t_ms = 0;
  const auto status = decoder_->next(&decoded, t_ms);
  const std::string count =
      container_frame_count_ ? " of " + std::to_string(*container_frame_count_) : std::string();
  if (status == StrictVideoDecoder::Status::damaged)
    throw InputError(path_.string() + ": frame " + std::to_string(decoder_->damage().frame) +
                     count + " is damaged: " + decoder_->damage().reason +
                     " (a corrupted file; its pixels would be the decoder's guess)");
  if (status == StrictVideoDecoder::Status::end) {
    // Fewer frames than the container states: a truncated or corrupted file.
    if (container_frame_count_ && static_cast<int>(next_raw_) < *container_frame_count_)
      throw InputError(path_.string() +
                       ": stream shorter than its container says: " + std::to_string(next_raw_) +
                       count + " frames decode (truncated or corrupted file)");
    return false;
  }
  check_timestamp(t_ms);
  ++next_raw_;
  return true;
}

bool VideoSource::read_raw(cv::Mat& raw) {
  cv::Mat decoded;
  switch (kind_) {
    case Kind::video_file:
      if (!decode_next(decoded)) return false;
      break;
    case Kind::frame_folder: {
      if (next_raw_ >= frame_files_.size()) return false;
      const fs::path& file = frame_files_[next_raw_++];
      std::string unreadable;
      decoded = read_image_file(file, cv::IMREAD_COLOR, unreadable);
      require_input(!decoded.empty(), unreadable);
      if (video_size_.width > 0)
        require_input(decoded.size() == video_size_,
                      file.string() + ": frame is " + size_text(decoded.size()) +
                          " but the first frame of " + path_.string() + " is " +
                          size_text(video_size_));
      break;
    }
    case Kind::memory: {
      if (next_raw_ >= memory_frames_.size()) return false;
      decoded = memory_frames_[next_raw_];
      // Release our reference as we go: a streamed frame is not held twice.
      memory_frames_[next_raw_++] = cv::Mat();
      require_input(decoded.type() == CV_8UC3 || decoded.type() == CV_8UC1,
                    path_.string() + ": in-memory frames must be CV_8UC3 or CV_8UC1");
      break;
    }
  }
  // Every frame of a video or of memory has frame 0's size (a folder's images are checked
  // above, naming the image file).
  if (kind_ != Kind::frame_folder && video_size_.width > 0)
    require_input(decoded.size() == video_size_,
                  path_.string() + ": frame " + std::to_string(next_raw_ - 1) + " is " +
                      size_text(decoded.size()) + " but frame 0 is " + size_text(video_size_));
  to_bgr(decoded, raw);
  require_input(!raw.empty(), path_.string() + ": frames are not 8-bit images");
  return true;
}

void VideoSource::map_to_camera(const cv::Mat& raw, cv::Mat& frame_bgr) const {
  if (passthrough_) {
    frame_bgr = raw;
    return;
  }
  const cv::Mat region = raw(crop_);
  const bool shrinking = camera_size_.width < crop_.width && camera_size_.height < crop_.height;
  cv::Mat resized;  // a fresh buffer: a frame the caller kept must not be overwritten
  cv::resize(region, resized, camera_size_, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  frame_bgr = resized;
}

bool VideoSource::read(cv::Mat& frame_bgr) {
  if (Ahead* a = ahead_thread_.ahead.get()) {
    std::unique_lock lock(a->mutex);
    a->changed.wait(lock, [&] { return !a->queue.empty() || !a->running || a->stop; });
    if (!a->queue.empty()) {
      Ahead::Item item = std::move(a->queue.front());
      a->queue.pop_front();
      a->changed.notify_all();
      if (item.error) std::rethrow_exception(item.error);
      if (item.end) return false;
      frame_bgr = item.frame;
      ++frames_read_;
      return true;
    }
    // The thread was stopped (the source moved) and its frames are used up: decode here.
  }
  if (!read_direct(frame_bgr)) return false;
  ++frames_read_;
  return true;
}

bool VideoSource::read_direct(cv::Mat& frame_bgr) {
  if (ahead_next_ < ahead_.size()) {
    map_to_camera(ahead_[ahead_next_], frame_bgr);
    ahead_[ahead_next_++] = cv::Mat();  // hold no frame longer than needed
    if (ahead_next_ == ahead_.size()) {
      ahead_.clear();
      ahead_next_ = 0;
    }
    return true;
  }
  cv::Mat raw;
  if (!read_raw(raw)) return false;
  map_to_camera(raw, frame_bgr);
  return true;
}

std::optional<int> VideoSource::frame_count() const { return container_frame_count_; }

std::optional<double> VideoSource::fps() const { return fps_; }

}  // namespace gv2r::core
