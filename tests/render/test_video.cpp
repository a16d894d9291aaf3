// Videos read back from the other side: an MP4 decoded with libavformat/libavcodec (frame count,
// size, colours), a GIF parsed by hand (screen, frames, palette, the first frame's pixels
// decompressed with our own LZW decoder), determinism, bad settings and atomic writing.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "docksim/video.h"

namespace docksim {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "docksim_video";
  fs::create_directories(dir);
  return (dir / name).string();
}

// Frame k: a uniform colour changing with k, and a white square moving right.
Image frame(int w, int h, int k) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(std::size_t(w) * h * 4);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      std::uint8_t* p = &im.rgba[(std::size_t(r) * w + c) * 4];
      const bool square = c >= 4 * k && c < 4 * k + 16 && r >= 20 && r < 36;
      p[0] = square ? 255 : std::uint8_t(200 - 10 * k);
      p[1] = square ? 255 : 40;
      p[2] = square ? 255 : std::uint8_t(30 + 10 * k);
      p[3] = 255;
    }
  return im;
}

std::vector<std::uint8_t> bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const std::string& path, VideoFormat f, int w, int h, int n) {
  VideoSettings s;
  s.format = f;
  s.width = w;
  s.height = h;
  s.fps = 10;
  auto v = open_video(path, s);
  for (int k = 0; k < n; ++k) v->add_frame(frame(w, h, k));
  v->finish();
}

struct Decoded {
  int width = 0, height = 0, frames = 0;
  std::string codec;
  std::vector<int> first_y;  // luma of the first frame's top-left pixel, per frame
};

Decoded decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(fmt, nullptr);
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodec* codec = avcodec_find_decoder(fmt->streams[si]->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, fmt->streams[si]->codecpar);
  ctx->thread_count = 1;
  avcodec_open2(ctx, codec, nullptr);
  d.codec = codec->name;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* f = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(ctx, f) == 0) {
      d.width = f->width;
      d.height = f->height;
      d.first_y.push_back(f->data[0][0]);
      ++d.frames;
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == si) {
      while (avcodec_send_packet(ctx, pkt) == AVERROR(EAGAIN)) drain();  // full: take frames out first
      drain();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  drain();
  av_frame_free(&f);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return d;
}

TEST(Video, Mp4DecodesToTheFramesWritten) {
  const std::string path = temp_path("a.mp4");
  write(path, VideoFormat::kMp4, 96, 64, 12);
  const Decoded d = decode(path);
  EXPECT_EQ(d.width, 96);
  EXPECT_EQ(d.height, 64);
  EXPECT_EQ(d.frames, 12);
  EXPECT_EQ(d.codec, mp4_codec_name() == "mpeg4" ? "mpeg4" : "h264");
  // The top-left pixel darkens in luma as red falls and blue rises: Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B)/255.
  ASSERT_EQ(d.first_y.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    const double y = 16 + 219 * (0.299 * (200 - 10 * k) + 0.587 * 40 + 0.114 * (30 + 10 * k)) / 255;
    EXPECT_NEAR(d.first_y[std::size_t(k)], y, 6) << "frame " << k;
  }
  const std::string again = temp_path("b.mp4");
  write(again, VideoFormat::kMp4, 96, 64, 12);
  EXPECT_EQ(bytes(path), bytes(again));  // bit-identical
}

// ---- a GIF reader of our own: blocks, and LZW for the first frame ----
struct Gif {
  int width = 0, height = 0, frames = 0, colours = 0;
  std::vector<std::array<int, 3>> palette;
  std::vector<int> first;  // indices of the first frame (full screen)
  std::vector<int> delays;
};

std::vector<int> lzw_decode(const std::vector<std::uint8_t>& data, int min_size, std::size_t n) {
  std::vector<int> out;
  const int clear = 1 << min_size, eoi = clear + 1;
  std::vector<std::vector<int>> dict;
  auto reset = [&] {
    dict.assign(std::size_t(clear + 2), {});
    for (int i = 0; i < clear; ++i) dict[std::size_t(i)] = {i};
  };
  reset();
  int size = min_size + 1, prev = -1;
  std::size_t bit = 0;
  while (out.size() < n && bit + std::size_t(size) <= data.size() * 8) {
    int code = 0;
    for (int i = 0; i < size; ++i, ++bit) code |= ((data[bit / 8] >> (bit % 8)) & 1) << i;
    if (code == clear) {
      reset();
      size = min_size + 1;
      prev = -1;
      continue;
    }
    if (code == eoi) break;
    std::vector<int> entry;
    if (code < int(dict.size())) {
      entry = dict[std::size_t(code)];
      if (prev >= 0) {
        auto e = dict[std::size_t(prev)];
        e.push_back(entry[0]);
        dict.push_back(e);
      }
    } else {
      entry = dict[std::size_t(prev)];
      entry.push_back(entry[0]);
      dict.push_back(entry);
    }
    out.insert(out.end(), entry.begin(), entry.end());
    prev = code;
    if (int(dict.size()) == (1 << size) && size < 12) ++size;
  }
  return out;
}

Gif parse_gif(const std::vector<std::uint8_t>& d) {
  Gif g;
  EXPECT_EQ(std::string(d.begin(), d.begin() + 6), "GIF89a");
  g.width = d[6] | d[7] << 8;
  g.height = d[8] | d[9] << 8;
  std::size_t pos = 13;
  if (d[10] & 0x80) {
    g.colours = 2 << (d[10] & 7);
    for (int i = 0; i < g.colours; ++i) g.palette.push_back({d[pos + 3 * i], d[pos + 3 * i + 1], d[pos + 3 * i + 2]});
    pos += std::size_t(3 * g.colours);
  }
  auto sub_blocks = [&](std::size_t p, std::vector<std::uint8_t>* data) {
    while (d[p] != 0) {
      if (data) data->insert(data->end(), d.begin() + std::ptrdiff_t(p + 1), d.begin() + std::ptrdiff_t(p + 1 + d[p]));
      p += 1 + d[p];
    }
    return p + 1;
  };
  while (pos < d.size() && d[pos] != 0x3B) {
    if (d[pos] == 0x21) {
      if (d[pos + 1] == 0xF9) g.delays.push_back(d[pos + 4] | d[pos + 5] << 8);
      pos = sub_blocks(pos + 2, nullptr);
    } else if (d[pos] == 0x2C) {
      const int w = d[pos + 5] | d[pos + 6] << 8, h = d[pos + 7] | d[pos + 8] << 8;
      pos += 10;
      const int min_size = d[pos];
      std::vector<std::uint8_t> data;
      pos = sub_blocks(pos + 1, &data);
      if (g.frames == 0) g.first = lzw_decode(data, min_size, std::size_t(w) * h);
      ++g.frames;
    } else {
      ADD_FAILURE() << "unexpected GIF block " << int(d[pos]) << " at " << pos;
      break;
    }
  }
  return g;
}

TEST(Video, GifParsesToTheFramesWritten) {
  const std::string path = temp_path("a.gif");
  write(path, VideoFormat::kGif, 80, 48, 7);
  const Gif g = parse_gif(bytes(path));
  EXPECT_EQ(g.width, 80);
  EXPECT_EQ(g.height, 48);
  EXPECT_EQ(g.frames, 7);
  EXPECT_EQ(g.colours, 256);
  EXPECT_EQ(g.delays, std::vector<int>(7, 10));  // 10 fps
  // The first frame decodes to its colours (within the 5-bit bins of the palette).
  ASSERT_EQ(g.first.size(), 80u * 48u);
  const Image f0 = frame(80, 48, 0);
  for (std::size_t i = 0; i < g.first.size(); i += 37) {
    const auto& c = g.palette[std::size_t(g.first[i])];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[std::size_t(k)], f0.rgba[4 * i + std::size_t(k)], 8) << "pixel " << i;
  }
  const std::string again = temp_path("b.gif");
  write(again, VideoFormat::kGif, 80, 48, 7);
  EXPECT_EQ(bytes(path), bytes(again));
}

TEST(Video, BadSettingsThrowAndWriteNothing) {
  VideoSettings s;
  s.width = 333;
  s.height = 177;
  EXPECT_THROW(open_video(temp_path("odd.mp4"), s), std::invalid_argument);  // 4:2:0 needs even sizes
  s.width = 320;
  s.height = 180;
  s.fps = 0;
  EXPECT_THROW(open_video(temp_path("fps.mp4"), s), std::invalid_argument);
  s.format = VideoFormat::kGif;
  s.fps = 60;
  EXPECT_THROW(open_video(temp_path("fps.gif"), s), std::invalid_argument);
  EXPECT_FALSE(fs::exists(temp_path("odd.mp4")));
  EXPECT_EQ(video_format_from_path("x/y.MP4"), VideoFormat::kMp4);
  EXPECT_EQ(video_format_from_path("y.gif"), VideoFormat::kGif);
  EXPECT_FALSE(video_format_from_path("y.png"));
}

TEST(Video, UnfinishedVideoLeavesNoFile) {
  const std::string path = temp_path("unfinished.gif");
  fs::remove(path);
  {
    VideoSettings s;
    s.format = VideoFormat::kGif;
    s.width = 32;
    s.height = 32;
    auto v = open_video(path, s);
    v->add_frame(frame(32, 32, 0));
    EXPECT_THROW(v->add_frame(frame(16, 32, 0)), std::invalid_argument);
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(e.path().filename().string().find("unfinished.gif.tmp"), std::string::npos);
}

}  // namespace
}  // namespace docksim
