// docksim video — choosing and checking the writer. See docksim/video.h.
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "docksim/video.h"
#include "gif_writer.h"
#include "mp4_writer.h"

namespace docksim {

std::optional<VideoFormat> video_format_from_path(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == "mp4") return VideoFormat::kMp4;
  if (ext == "gif") return VideoFormat::kGif;
  return std::nullopt;
}

std::unique_ptr<VideoWriter> open_video(const std::string& path, const VideoSettings& s) {
  if (s.width < 1 || s.height < 1 || s.width > 8192 || s.height > 8192)
    throw std::invalid_argument("video: size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                                " px is out of range (1..8192)");
  const int max_fps = s.format == VideoFormat::kGif ? 50 : 60;
  if (s.fps < 1 || s.fps > max_fps)
    throw std::invalid_argument("--fps: " + std::to_string(s.fps) + " is out of range (expected 1.." +
                                std::to_string(max_fps) + (s.format == VideoFormat::kGif ? " for a GIF)" : ")"));
  if (s.format == VideoFormat::kMp4) {
    if (s.width % 2 || s.height % 2)
      throw std::invalid_argument("--size: an MP4 needs an even width and height (got " + std::to_string(s.width) +
                                  "x" + std::to_string(s.height) + ")");
    return video_detail::open_mp4(path, s);
  }
  return video_detail::open_gif(path, s);
}

std::string mp4_codec_name() { return video_detail::mp4_codec(); }

}  // namespace docksim
