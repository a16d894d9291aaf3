// docksim video — MP4 through FFmpeg. See docksim/video.h.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "docksim/temp_files.h"
#include "mp4_writer.h"

namespace docksim::video_detail {
namespace {

const AVCodec* find_codec() {
  if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
  return avcodec_find_encoder(AV_CODEC_ID_MPEG4);
}

std::string av_error(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

class Mp4Writer final : public VideoWriter {
 public:
  Mp4Writer(const std::string& path, const VideoSettings& s)
      : path_(path), tmp_(unique_temp_name(path)), width_(s.width), height_(s.height) {
    try {
      open(s);
    } catch (...) {
      release();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
      throw;
    }
  }

  ~Mp4Writer() override {
    release();
    if (!finished_) {
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }

 private:
  void open(const VideoSettings& s) {
    av_log_set_level(AV_LOG_ERROR);  // no encoder statistics on stderr; errors come back as exceptions
    const AVCodec* codec = find_codec();
    if (!codec) throw std::runtime_error("video: this libavcodec has neither libx264 nor an MPEG-4 encoder");
    x264_ = std::string(codec->name) == "libx264";
    if (avformat_alloc_output_context2(&fmt_, nullptr, "mp4", tmp_.c_str()) < 0 || !fmt_)
      throw std::runtime_error("video: libavformat has no mp4 muxer");
    fmt_->flags |= AVFMT_FLAG_BITEXACT;  // no library versions or times in the file
    stream_ = avformat_new_stream(fmt_, nullptr);
    ctx_ = avcodec_alloc_context3(codec);
    if (!stream_ || !ctx_) fail("out of memory");
    ctx_->width = width_;
    ctx_->height = height_;
    ctx_->time_base = AVRational{1, s.fps};
    ctx_->framerate = AVRational{s.fps, 1};
    ctx_->pix_fmt = AV_PIX_FMT_YUV420P;
    ctx_->gop_size = 2 * s.fps;
    ctx_->thread_count = 1;  // one core, and the same bytes every time
    ctx_->flags |= AV_CODEC_FLAG_BITEXACT;
    ctx_->colorspace = AVCOL_SPC_SMPTE170M;  // what swscale's default matrix is (BT.601)
    ctx_->color_primaries = AVCOL_PRI_SMPTE170M;
    ctx_->color_trc = AVCOL_TRC_SMPTE170M;
    ctx_->color_range = AVCOL_RANGE_MPEG;
    if (x264_) {
      av_opt_set(ctx_->priv_data, "preset", "veryfast", 0);
      av_opt_set(ctx_->priv_data, "crf", "23", 0);
    } else {
      ctx_->flags |= AV_CODEC_FLAG_QSCALE;
      ctx_->global_quality = FF_QP2LAMBDA * 3;
    }
    if (fmt_->oformat->flags & AVFMT_GLOBALHEADER) ctx_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (int err = avcodec_open2(ctx_, codec, nullptr); err < 0) fail("cannot open the encoder: " + av_error(err));
    avcodec_parameters_from_context(stream_->codecpar, ctx_);
    stream_->time_base = ctx_->time_base;
    if (int err = avio_open(&fmt_->pb, tmp_.c_str(), AVIO_FLAG_WRITE); err < 0)
      fail("cannot write " + tmp_ + ": " + av_error(err));
    if (int err = avformat_write_header(fmt_, nullptr); err < 0) fail("cannot write the header: " + av_error(err));
    sws_ = sws_getContext(width_, height_, AV_PIX_FMT_RGBA, width_, height_, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                          nullptr, nullptr, nullptr);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!sws_ || !frame_ || !packet_) fail("out of memory");
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = width_;
    frame_->height = height_;
    if (av_frame_get_buffer(frame_, 0) < 0) fail("out of memory");
  }

 public:
  void add_frame(const Image& image) override {
    if (image.width != width_ || image.height != height_)
      throw std::invalid_argument("video: frame of " + std::to_string(image.width) + "x" +
                                  std::to_string(image.height) + " px in a " + std::to_string(width_) + "x" +
                                  std::to_string(height_) + " video");
    if (av_frame_make_writable(frame_) < 0) fail("out of memory");
    const std::uint8_t* src[1] = {image.rgba.data()};
    const int stride[1] = {4 * width_};
    sws_scale(sws_, src, stride, 0, height_, frame_->data, frame_->linesize);
    frame_->pts = frames_++;
    encode(frame_);
  }

  void finish() override {
    encode(nullptr);
    if (int err = av_write_trailer(fmt_); err < 0) fail("cannot finish the file: " + av_error(err));
    avio_closep(&fmt_->pb);
    release();
    std::error_code ec;
    rename_temp(tmp_, path_, ec);
    if (ec) throw std::runtime_error("video: cannot rename " + tmp_ + " to " + path_ + ": " + ec.message());
    finished_ = true;
  }

  std::string codec() const override { return x264_ ? "h264 (libx264)" : "mpeg4"; }
  int frames() const override { return int(frames_); }

 private:
  [[noreturn]] void fail(const std::string& what) { throw std::runtime_error("video: " + path_ + ": " + what); }

  void encode(AVFrame* frame) {
    if (int err = avcodec_send_frame(ctx_, frame); err < 0) fail("encoding failed: " + av_error(err));
    for (;;) {
      const int err = avcodec_receive_packet(ctx_, packet_);
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
      if (err < 0) fail("encoding failed: " + av_error(err));
      if (packet_->duration <= 0) packet_->duration = 1;  // one frame: else the edit list drops the last one
      av_packet_rescale_ts(packet_, ctx_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      if (int e = av_interleaved_write_frame(fmt_, packet_); e < 0) fail("cannot write: " + av_error(e));
    }
  }

  void release() {
    if (packet_) av_packet_free(&packet_);
    if (frame_) av_frame_free(&frame_);
    if (sws_) sws_freeContext(sws_), sws_ = nullptr;
    if (ctx_) avcodec_free_context(&ctx_);
    if (fmt_) {
      if (fmt_->pb) avio_closep(&fmt_->pb);
      avformat_free_context(fmt_);
      fmt_ = nullptr;
    }
  }

  std::string path_, tmp_;
  int width_, height_;
  bool x264_ = false, finished_ = false;
  std::int64_t frames_ = 0;
  AVFormatContext* fmt_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* ctx_ = nullptr;
  SwsContext* sws_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
};

}  // namespace

std::unique_ptr<VideoWriter> open_mp4(const std::string& path, const VideoSettings& s) {
  return std::make_unique<Mp4Writer>(path, s);
}

std::string mp4_codec() {
  const AVCodec* c = find_codec();
  return !c ? "none" : std::string(c->name) == "libx264" ? "h264 (libx264)" : "mpeg4";
}

}  // namespace docksim::video_detail
