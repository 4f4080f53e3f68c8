#include "core/io/video_damage.hpp"

#include <memory>
#include <utility>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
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

/// One decoder over one stream, counting the frames it returns.
class DamageScan {
 public:
  explicit DamageScan(AVCodecContext* codec) : codec_(codec), frame_(av_frame_alloc()) {}

  /// Feeds one packet (nullptr flushes) and inspects every frame it releases.
  /// `last`: no packet follows in the file.
  std::optional<VideoDamage> feed(const AVPacket* packet, bool last) {
    if (packet && (packet->flags & AV_PKT_FLAG_CORRUPT))
      return VideoDamage{frames_, last ? "the file ends inside it (truncated)"
                                       : "the container flags its data corrupt"};
    const int sent = avcodec_send_packet(codec_, packet);
    if (sent < 0 && sent != AVERROR(EAGAIN) && sent != AVERROR_EOF)
      return VideoDamage{frames_, "the decoder refused its data (" + error_text(sent) + ")"};
    while (true) {
      const int received = avcodec_receive_frame(codec_, frame_.get());
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return std::nullopt;
      if (received < 0)
        return VideoDamage{frames_, "the decoder failed (" + error_text(received) + ")"};
      const std::string reason = frame_error_text(*frame_);
      av_frame_unref(frame_.get());
      if (!reason.empty()) return VideoDamage{frames_, reason};
      ++frames_;
    }
  }

  int frames() const { return frames_; }  ///< clean frames decoded so far

 private:
  AVCodecContext* codec_;
  std::unique_ptr<AVFrame, FrameFreer> frame_;
  int frames_ = 0;
};

/// A decoder for stream `index` of `format` that treats every detectable error as fatal.
std::unique_ptr<AVCodecContext, CodecFreer> strict_decoder(const AVFormatContext& format, int index,
                                                           const AVCodec* codec) {
  std::unique_ptr<AVCodecContext, CodecFreer> context(avcodec_alloc_context3(codec));
  if (!context || avcodec_parameters_to_context(context.get(), format.streams[index]->codecpar) < 0)
    return nullptr;
  context->err_recognition = AV_EF_CRCCHECK | AV_EF_BITSTREAM | AV_EF_BUFFER | AV_EF_EXPLODE;
  context->thread_count = 1;  // frame threading would report damage out of frame order
  if (avcodec_open2(context.get(), codec, nullptr) < 0) return nullptr;
  return context;
}

}  // namespace

std::optional<VideoDamage> find_video_damage(const std::filesystem::path& path) {
  // The decoder's own complaints would print a line per damaged macroblock; the damage is
  // reported through the return value instead.
  av_log_set_level(AV_LOG_FATAL);
  AVFormatContext* raw_format = nullptr;
  if (avformat_open_input(&raw_format, path.c_str(), nullptr, nullptr) < 0) return std::nullopt;
  std::unique_ptr<AVFormatContext, FormatCloser> format(raw_format);
  if (avformat_find_stream_info(format.get(), nullptr) < 0) return std::nullopt;
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || !codec) return std::nullopt;
  const auto decoder = strict_decoder(*format, index, codec);
  if (!decoder) return std::nullopt;

  // Packets are read one ahead, so that damage in the file's last packet reads as truncation.
  DamageScan scan(decoder.get());
  std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc()), next(av_packet_alloc());
  int read = av_read_frame(format.get(), packet.get());
  while (read >= 0) {
    const int read_next = av_read_frame(format.get(), next.get());
    std::optional<VideoDamage> damage;
    if (packet->stream_index == index) damage = scan.feed(packet.get(), read_next == AVERROR_EOF);
    av_packet_unref(packet.get());
    if (damage) return damage;
    std::swap(packet, next);
    read = read_next;
  }
  if (read != AVERROR_EOF)
    return VideoDamage{scan.frames(), "the container cannot be read on (" + error_text(read) + ")"};
  return scan.feed(nullptr, true);
}

}  // namespace gv2r::core
