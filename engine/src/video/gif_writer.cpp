// docksim video — animated GIF through giflib. See docksim/video.h.
#include "gif_writer.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "docksim/temp_files.h"
#include "palette.h"

namespace docksim::video_detail {
namespace {

constexpr int kTransparent = 255;  // palette index of "unchanged" pixels after the first frame

class GifWriter final : public VideoWriter {
 public:
  GifWriter(const std::string& path, const VideoSettings& s)
      : path_(path), tmp_(unique_temp_name(path)), width_(s.width), height_(s.height), fps_(s.fps),
        hints_(s.palette_hints) {
    // Opened here, not by EGifOpenFileName (which creates files 0600): 0666 less the umask.
    const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) throw std::runtime_error("video: cannot write " + tmp_ + ": " + std::strerror(errno));
    int err = 0;
    gif_ = EGifOpenFileHandle(fd, &err);  // closes fd when the GIF is closed
    if (!gif_) {
      ::close(fd);
      std::filesystem::remove(tmp_);
      throw std::runtime_error("video: cannot write " + tmp_ + ": " + GifErrorString(err));
    }
    EGifSetGifVersion(gif_, true);  // GIF89a: delays, transparency, looping
  }

  ~GifWriter() override {
    if (gif_) {
      int err = 0;
      EGifCloseFile(gif_, &err);
    }
    if (!finished_) {
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }

  void add_frame(const Image& image) override {
    if (image.width != width_ || image.height != height_)
      throw std::invalid_argument("video: frame of " + std::to_string(image.width) + "x" +
                                  std::to_string(image.height) + " px in a " + std::to_string(width_) + "x" +
                                  std::to_string(height_) + " video");
    if (frames_ == 0) start(image);
    // Indexed frame, and the rectangle that differs from the previous one.
    std::vector<std::uint8_t> idx(std::size_t(width_) * height_);
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = palette_.index(&image.rgba[4 * i]);
    int x0 = 0, y0 = 0, x1 = width_, y1 = height_;  // [x0, x1) x [y0, y1)
    if (frames_ > 0) {
      x0 = width_, y0 = height_, x1 = 0, y1 = 0;
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
          if (idx[std::size_t(y) * width_ + x] != prev_[std::size_t(y) * width_ + x]) {
            x0 = std::min(x0, x), x1 = std::max(x1, x + 1), y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
          }
      if (x1 <= x0) x0 = y0 = 0, x1 = y1 = 1;  // nothing changed: one transparent pixel
    }
    // Delay in 1/100 s, rounded without drift.
    const int delay = int(std::lround((frames_ + 1) * 100.0 / fps_) - std::lround(frames_ * 100.0 / fps_));
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay;
    gcb.TransparentColor = frames_ == 0 ? NO_TRANSPARENT_COLOR : kTransparent;
    GifByteType ext[4];
    const size_t n = EGifGCBToExtension(&gcb, ext);
    check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, int(n), ext));
    check(EGifPutImageDesc(gif_, x0, y0, x1 - x0, y1 - y0, false, nullptr));
    std::vector<GifPixelType> row(std::size_t(x1 - x0));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = std::size_t(y) * width_ + x;
        row[std::size_t(x - x0)] = frames_ > 0 && idx[i] == prev_[i] ? kTransparent : idx[i];
      }
      check(EGifPutLine(gif_, row.data(), x1 - x0));
    }
    prev_ = std::move(idx);
    ++frames_;
  }

  void finish() override {
    int err = 0;
    const int rc = EGifCloseFile(gif_, &err);
    gif_ = nullptr;
    if (rc != GIF_OK) throw std::runtime_error("video: cannot finish " + tmp_ + ": " + GifErrorString(err));
    std::error_code ec;
    rename_temp(tmp_, path_, ec);
    if (ec) throw std::runtime_error("video: cannot rename " + tmp_ + " to " + path_ + ": " + ec.message());
    finished_ = true;
  }

  std::string codec() const override { return "gif"; }
  int frames() const override { return frames_; }

 private:
  void check(int rc) {
    if (rc != GIF_OK) throw std::runtime_error("video: writing " + tmp_ + " failed: " + GifErrorString(gif_->Error));
  }

  // The palette (from the first frame and the hints), the screen and the loop extension.
  void start(const Image& first) {
    std::vector<const Image*> images{&first};
    for (const Image* h : hints_)
      if (h && h->width == width_ && h->height == height_) images.push_back(h);
    palette_ = median_cut(images, 255);
    std::vector<GifColorType> colours(256, GifColorType{0, 0, 0});
    for (std::size_t k = 0; k < palette_.colours.size(); ++k)
      colours[k] = GifColorType{palette_.colours[k][0], palette_.colours[k][1], palette_.colours[k][2]};
    ColorMapObject* map = GifMakeMapObject(256, colours.data());
    const int rc = EGifPutScreenDesc(gif_, width_, height_, 8, 0, map);
    GifFreeMapObject(map);
    check(rc);
    static const GifByteType kNetscape[] = "NETSCAPE2.0";
    const GifByteType loop[3] = {1, 0, 0};  // loop forever
    check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE));
    check(EGifPutExtensionBlock(gif_, 11, kNetscape));
    check(EGifPutExtensionBlock(gif_, 3, loop));
    check(EGifPutExtensionTrailer(gif_));
  }

  std::string path_, tmp_;
  int width_, height_, fps_;
  std::vector<const Image*> hints_;
  GifFileType* gif_ = nullptr;
  Palette palette_;
  std::vector<std::uint8_t> prev_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<VideoWriter> open_gif(const std::string& path, const VideoSettings& s) {
  return std::make_unique<GifWriter>(path, s);
}

}  // namespace docksim::video_detail
