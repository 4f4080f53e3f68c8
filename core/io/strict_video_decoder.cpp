#include "core/io/strict_video_decoder.hpp"

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <utility>

#include "core/common/error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

namespace gv2r::core {
namespace {

struct FormatCloser {
  void operator()(AVFormatContext* context) const { avformat_close_input(&context); }
};
struct CodecFreer {
  void operator()(AVCodecContext* context) const { avcodec_free_context(&context); }
};
struct PacketFreer {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct FrameFreer {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct ScalerFreer {
  void operator()(SwsContext* context) const { sws_freeContext(context); }
};

std::string error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

std::string frame_error_text(const AVFrame& frame) {
  const int flags = frame.decode_error_flags;
  if (flags & FF_DECODE_ERROR_CONCEALMENT_ACTIVE) return "the decoder concealed damaged blocks";
  if (flags & FF_DECODE_ERROR_INVALID_BITSTREAM) return "invalid bitstream";
  if (flags & FF_DECODE_ERROR_MISSING_REFERENCE) return "a reference frame is missing";
  if (flags & FF_DECODE_ERROR_DECODE_SLICES) return "slices failed to decode";
  if (flags != 0) return "decode errors (flags " + std::to_string(flags) + ")";
  if (frame.flags & AV_FRAME_FLAG_CORRUPT) return "the decoder marked the frame corrupt";
  return {};
}

double seconds(AVRational r) { return r.den == 0 ? 0.0 : static_cast<double>(r.num) / r.den; }

/// A decoder for stream `index` of `format` that treats every detectable error as fatal.
std::unique_ptr<AVCodecContext, CodecFreer> strict_decoder(const AVFormatContext& format,
                                                           int index) {
  const AVCodec* codec = avcodec_find_decoder(format.streams[index]->codecpar->codec_id);
  if (!codec) return nullptr;
  std::unique_ptr<AVCodecContext, CodecFreer> context(avcodec_alloc_context3(codec));
  if (!context || avcodec_parameters_to_context(context.get(), format.streams[index]->codecpar) < 0)
    return nullptr;
  context->err_recognition = AV_EF_CRCCHECK | AV_EF_BITSTREAM | AV_EF_BUFFER | AV_EF_EXPLODE;
  context->thread_count = 1;  // frame threading would report damage out of frame order
  if (avcodec_open2(context.get(), codec, nullptr) < 0) return nullptr;
  return context;
}

/// Clockwise quarter turns that make the stream's frames upright (its display matrix), as
/// OpenCV's FFmpeg backend applies them.
int upright_rotation_deg(const AVStream& stream) {
  const uint8_t* matrix = av_stream_get_side_data(&stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr);
  if (!matrix) return 0;
  const double counter_clockwise =
      av_display_rotation_get(reinterpret_cast<const int32_t*>(matrix));
  if (!std::isfinite(counter_clockwise)) return 0;
  int degrees = -static_cast<int>(std::lround(counter_clockwise));
  degrees = ((degrees % 360) + 360) % 360;
  return degrees % 90 == 0 ? degrees : 0;
}

}  // namespace

struct StrictVideoDecoder::State {
  std::unique_ptr<AVFormatContext, FormatCloser> format;
  std::unique_ptr<AVCodecContext, CodecFreer> codec;
  std::unique_ptr<AVPacket, PacketFreer> packet{av_packet_alloc()};
  std::unique_ptr<AVPacket, PacketFreer> ahead{av_packet_alloc()};  // the next packet of the file
  std::unique_ptr<AVFrame, FrameFreer> frame{av_frame_alloc()};
  std::unique_ptr<SwsContext, ScalerFreer> scaler;
  int stream = -1;
  int ahead_status = 0;  // av_read_frame's result for `ahead`
  bool flushed = false, ended = false, damaged = false;
  int frames = 0;  // clean frames returned so far
  int rotation_deg = 0;
  VideoDamage damage;
  std::optional<int> frame_count;
  std::optional<double> fps;

  /// Reads the next packet of the video stream into `ahead`.
  void read_ahead() {
    while ((ahead_status = av_read_frame(format.get(), ahead.get())) >= 0 &&
           ahead->stream_index != stream)
      av_packet_unref(ahead.get());
  }

  /// Sends the next packet to the decoder (or the flush at the end). Packets are read one
  /// ahead, so that damage in the file's last packet reads as truncation.
  std::optional<VideoDamage> feed() {
    if (ahead_status == AVERROR_EOF) {
      if (flushed) return VideoDamage{frames, "the decoder asks for data after the end"};
      flushed = true;
      avcodec_send_packet(codec.get(), nullptr);
      return std::nullopt;
    }
    if (ahead_status < 0)
      return VideoDamage{frames,
                         "the container cannot be read on (" + error_text(ahead_status) + ")"};
    std::swap(packet, ahead);
    read_ahead();
    const bool last = ahead_status == AVERROR_EOF;
    const bool corrupt = (packet->flags & AV_PKT_FLAG_CORRUPT) != 0;
    const int sent = corrupt ? 0 : avcodec_send_packet(codec.get(), packet.get());
    av_packet_unref(packet.get());
    if (corrupt)
      return VideoDamage{frames, last ? "the file ends inside it (truncated)"
                                      : "the container flags its data corrupt"};
    if (sent < 0 && sent != AVERROR_EOF)
      return VideoDamage{frames, "the decoder refused its data (" + error_text(sent) + ")"};
    return std::nullopt;
  }

  void convert(cv::Mat& bgr) {
    const AVFrame& f = *frame;
    scaler.reset(sws_getCachedContext(scaler.release(), f.width, f.height,
                                      static_cast<AVPixelFormat>(f.format), f.width, f.height,
                                      AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr));
    require_input(scaler != nullptr,
                  "video: cannot convert pixel format " + std::to_string(f.format) + " to BGR");
    cv::Mat out(f.height, f.width, CV_8UC3);
    uint8_t* planes[1] = {out.data};
    const int steps[1] = {static_cast<int>(out.step)};
    sws_scale(scaler.get(), f.data, f.linesize, 0, f.height, planes, steps);
    if (rotation_deg == 90) cv::rotate(out, out, cv::ROTATE_90_CLOCKWISE);
    if (rotation_deg == 180) cv::rotate(out, out, cv::ROTATE_180);
    if (rotation_deg == 270) cv::rotate(out, out, cv::ROTATE_90_COUNTERCLOCKWISE);
    bgr = out;
  }

  double timestamp_ms() const {
    const int64_t pts = frame->best_effort_timestamp;
    if (pts == AV_NOPTS_VALUE) return std::numeric_limits<double>::quiet_NaN();
    const AVStream& s = *format->streams[stream];
    const int64_t start = s.start_time == AV_NOPTS_VALUE ? 0 : s.start_time;
    return static_cast<double>(pts - start) * seconds(s.time_base) * 1000.0;
  }

  void read_counts() {
    const AVStream& s = *format->streams[stream];
    const double rate =
        seconds(av_guess_frame_rate(format.get(), format->streams[stream], nullptr));
    if (std::isfinite(rate) && rate > 0) fps = rate;
    int64_t count = s.nb_frames;
    if (count <= 0 && fps) {  // no index: OpenCV's estimate from the duration
      double duration = static_cast<double>(format->duration) / AV_TIME_BASE;
      if (duration < 1e-6) duration = static_cast<double>(s.duration) * seconds(s.time_base);
      count = static_cast<int64_t>(std::floor(duration * *fps + 0.5));
    }
    if (count > 0 && count < std::numeric_limits<int>::max()) frame_count = static_cast<int>(count);
  }
};

StrictVideoDecoder::StrictVideoDecoder(const std::filesystem::path& path)
    : state_(std::make_unique<State>()) {
  // The decoder's own complaints would print a line per damaged macroblock; damage is reported
  // through next() instead.
  av_log_set_level(AV_LOG_FATAL);
  const std::string unopenable = path.string() + ": cannot be opened as a video";
  AVFormatContext* raw_format = nullptr;
  require_input(avformat_open_input(&raw_format, path.c_str(), nullptr, nullptr) >= 0, unopenable);
  state_->format.reset(raw_format);
  require_input(avformat_find_stream_info(raw_format, nullptr) >= 0, unopenable);
  state_->stream = av_find_best_stream(raw_format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  require_input(state_->stream >= 0, unopenable + " (no video stream)");
  state_->codec = strict_decoder(*raw_format, state_->stream);
  require_input(state_->codec != nullptr, unopenable + " (no decoder for its stream)");
  require_input(state_->packet && state_->ahead && state_->frame, "video: out of memory");
  state_->rotation_deg = upright_rotation_deg(*raw_format->streams[state_->stream]);
  state_->read_counts();
  state_->read_ahead();
}

StrictVideoDecoder::~StrictVideoDecoder() = default;
StrictVideoDecoder::StrictVideoDecoder(StrictVideoDecoder&&) noexcept = default;
StrictVideoDecoder& StrictVideoDecoder::operator=(StrictVideoDecoder&&) noexcept = default;

StrictVideoDecoder::Status StrictVideoDecoder::next(cv::Mat* bgr, double& timestamp_ms) {
  State& s = *state_;
  if (s.damaged) return Status::damaged;
  if (s.ended) return Status::end;
  const auto fail = [&](VideoDamage damage) {
    s.damage = std::move(damage);
    s.damaged = true;
    return Status::damaged;
  };
  while (true) {
    const int received = avcodec_receive_frame(s.codec.get(), s.frame.get());
    if (received == AVERROR_EOF) {
      s.ended = true;
      return Status::end;
    }
    if (received == AVERROR(EAGAIN)) {
      if (auto damage = s.feed()) return fail(std::move(*damage));
      continue;
    }
    if (received < 0) return fail({s.frames, "the decoder failed (" + error_text(received) + ")"});
    const std::string reason = frame_error_text(*s.frame);
    if (!reason.empty()) {
      av_frame_unref(s.frame.get());
      return fail({s.frames, reason});
    }
    timestamp_ms = s.timestamp_ms();
    if (bgr) s.convert(*bgr);
    av_frame_unref(s.frame.get());
    ++s.frames;
    return Status::frame;
  }
}

std::optional<int> StrictVideoDecoder::frame_count() const { return state_->frame_count; }
std::optional<double> StrictVideoDecoder::fps() const { return state_->fps; }
const VideoDamage& StrictVideoDecoder::damage() const { return state_->damage; }

std::optional<VideoDamage> find_video_damage(const std::filesystem::path& path) {
  std::optional<StrictVideoDecoder> decoder;
  try {
    decoder.emplace(path);
  } catch (const InputError&) {
    return std::nullopt;
  }
  double timestamp_ms = 0;
  while (true) {
    const auto status = decoder->next(nullptr, timestamp_ms);
    if (status == StrictVideoDecoder::Status::end) return std::nullopt;
    if (status == StrictVideoDecoder::Status::damaged) return decoder->damage();
  }
}

}  // namespace gv2r::core
