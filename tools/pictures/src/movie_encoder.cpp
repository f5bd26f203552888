#include "pace/pictures/movie_encoder.h"

#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fmt/core.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "pace/base/atomic_file.h"
#include "pace/image/srgb.h"

namespace pace::pictures {
namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const std::string& path, const char* what) {
  if (code < 0) throw std::runtime_error(fmt::format("{}: {}: {}", path, what, av_message(code)));
}

struct CodecContextFree {
  void operator()(AVCodecContext* context) const noexcept { avcodec_free_context(&context); }
};
struct FrameFree {
  void operator()(AVFrame* frame) const noexcept { av_frame_free(&frame); }
};
struct PacketFree {
  void operator()(AVPacket* packet) const noexcept { av_packet_free(&packet); }
};
struct ScaleFree {
  void operator()(SwsContext* context) const noexcept { sws_freeContext(context); }
};
struct FormatFree {
  void operator()(AVFormatContext* format) const noexcept {
    if (format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

// 8-bit sRGB RGB rows of a linear frame, padded to even sides by repeating the last column and row.
std::vector<std::uint8_t> display_rgb(const image::Image& image, int width, int height) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec3 linear = image.pixel(std::min(x, image.width - 1), std::min(y, image.height - 1));
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x);
      for (int c = 0; c < 3; ++c) rgb[at + c] = image::encode_srgb8(linear[c]);
    }
  }
  return rgb;
}

class Mp4Writer {
 public:
  Mp4Writer(const std::string& file, const std::string& name, int width, int height, const MovieSettings& settings)
      : name_(name), width_(width), height_(height) {
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (codec == nullptr)
      throw std::runtime_error(fmt::format("{}: this libavcodec has no libx264 H.264 encoder", name));
    AVFormatContext* format = nullptr;
    check(avformat_alloc_output_context2(&format, nullptr, "mp4", file.c_str()), name, "cannot make an MP4");
    format_.reset(format);
    stream_ = avformat_new_stream(format, nullptr);
    codec_.reset(avcodec_alloc_context3(codec));
    if (stream_ == nullptr || !codec_) throw std::runtime_error(fmt::format("{}: out of memory", name));

    AVCodecContext& context = *codec_;
    context.width = width;
    context.height = height;
    context.pix_fmt = AV_PIX_FMT_YUV420P;
    context.time_base = AVRational{settings.rate.denominator, settings.rate.numerator};  // one tick a frame
    context.framerate = AVRational{settings.rate.numerator, settings.rate.denominator};
    context.color_range = AVCOL_RANGE_MPEG;
    context.colorspace = AVCOL_SPC_BT709;
    context.color_primaries = AVCOL_PRI_BT709;
    context.color_trc = AVCOL_TRC_IEC61966_2_1;
    if ((format->oformat->flags & AVFMT_GLOBALHEADER) != 0) context.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(av_opt_set(context.priv_data, "crf", std::to_string(settings.crf).c_str(), 0), name, "crf");
    check(av_opt_set(context.priv_data, "preset", "medium", 0), name, "preset");
    check(avcodec_open2(&context, codec, nullptr), name, "cannot open the H.264 encoder");
    check(avcodec_parameters_from_context(stream_->codecpar, &context), name, "stream parameters");
    stream_->time_base = context.time_base;
    stream_->avg_frame_rate = context.framerate;
    stream_->r_frame_rate = context.framerate;

    frame_.reset(av_frame_alloc());
    packet_.reset(av_packet_alloc());
    if (!frame_ || !packet_) throw std::runtime_error(fmt::format("{}: out of memory", name));
    frame_->format = context.pix_fmt;
    frame_->width = width;
    frame_->height = height;
    frame_->color_range = context.color_range;
    frame_->colorspace = context.colorspace;
    frame_->color_primaries = context.color_primaries;
    frame_->color_trc = context.color_trc;
    check(av_frame_get_buffer(frame_.get(), 0), name, "frame buffer");

    // Full-range sRGB-encoded RGB to limited-range BT.709 Y'CbCr, chroma filtered from every pixel.
    scale_.reset(sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                                SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr));
    if (!scale_) throw std::runtime_error(fmt::format("{}: libswscale cannot convert RGB to yuv420p", name));
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scale_.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);

    check(avio_open(&format->pb, file.c_str(), AVIO_FLAG_WRITE), name, "cannot write");
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);  // the index first, so a browser plays it at once
    const int written = avformat_write_header(format, &options);
    av_dict_free(&options);
    check(written, name, "cannot write the MP4 header");
  }

  // One frame of padded 8-bit RGB, width × height × 3 bytes.
  void add(const std::vector<std::uint8_t>& rgb) {
    check(av_frame_make_writable(frame_.get()), name_, "frame buffer");
    const std::uint8_t* source[1] = {rgb.data()};
    const int stride[1] = {3 * width_};
    sws_scale(scale_.get(), source, stride, 0, height_, frame_->data, frame_->linesize);
    frame_->pts = next_pts_++;
    check(avcodec_send_frame(codec_.get(), frame_.get()), name_, "encoding");
    drain();
  }

  void finish() {
    check(avcodec_send_frame(codec_.get(), nullptr), name_, "encoding");
    drain();
    check(av_write_trailer(format_.get()), name_, "cannot finish the MP4");
    check(avio_closep(&format_->pb), name_, "cannot close");
  }

 private:
  void drain() {
    for (;;) {
      const int received = avcodec_receive_packet(codec_.get(), packet_.get());
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      check(received, name_, "encoding");
      if (packet_->duration == 0) packet_->duration = 1;  // one frame, so the last one lasts too
      av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(format_.get(), packet_.get()), name_, "cannot write");
    }
  }

  std::string name_;
  int width_, height_;
  std::unique_ptr<AVFormatContext, FormatFree> format_;
  std::unique_ptr<AVCodecContext, CodecContextFree> codec_;
  std::unique_ptr<AVFrame, FrameFree> frame_;
  std::unique_ptr<AVPacket, PacketFree> packet_;
  std::unique_ptr<SwsContext, ScaleFree> scale_;
  AVStream* stream_ = nullptr;  // owned by format_
  std::int64_t next_pts_ = 0;
};

}  // namespace

void write_movie(const std::vector<SequenceFrame>& frames, const std::string& path, const MovieSettings& settings) {
  if (frames.empty()) throw std::invalid_argument(fmt::format("{}: no frames to write", path));
  av_log_set_level(AV_LOG_ERROR);  // x264 reports its settings at the info level
  image::Image image = read_sequence_frame(frames.front());
  const int width = image.width, height = image.height;
  base::AtomicFile file(path);
  {
    Mp4Writer writer(file.temporary().string(), path, padded_side(width), padded_side(height), settings);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i > 0) image = read_sequence_frame(frames[i], width, height);
      writer.add(display_rgb(image, padded_side(width), padded_side(height)));
    }
    writer.finish();
  }
  file.commit();
}

}  // namespace pace::pictures
