// docksim — videos from rendered frames (docksim/render.h Images): MP4 or animated GIF.
//
//   MP4  through Debian's FFmpeg libraries (libavcodec, libavformat, libswscale): H.264 by
//        libx264 when the libavcodec has it (Debian 12's does), else MPEG-4 Part 2 (its own
//        encoder); yuv420p (BT.601, limited range), constant frame rate, one encoder thread,
//        bit-exact muxing. Width and height must be even (4:2:0 chroma).
//   GIF  through giflib: one global palette of 255 colours chosen once by median cut (5 bits per
//        channel) over the first frame and the palette hints, each pixel mapped to its nearest
//        palette colour (no dithering); after the first frame only the rectangle that changed is
//        stored, unchanged pixels transparent (index 255); loops forever. Frame delays are
//        1/100 s units, rounded without drift (fps 30 shows 3, 4, 3, 3, 4, 3, ... cs).
// Deterministic: the same frames give the same bytes. The file is written under a temporary name
// next to the target and renamed over it by finish(); a writer destroyed before finish() removes
// the temporary. The libraries' types stay inside engine/src/video (one file each).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksim/render.h"

namespace docksim {

enum class VideoFormat { kMp4, kGif };

// By the file's extension (.mp4, .gif; any case); nullopt for anything else.
std::optional<VideoFormat> video_format_from_path(const std::string& path);

struct VideoSettings {
  VideoFormat format = VideoFormat::kMp4;
  int width = 1280, height = 720;  // [px] every frame must have this size
  int fps = 10;                    // [1/s] 1..60 (GIF: 1..50)
  std::vector<const Image*> palette_hints;  // GIF: frames whose colours the palette must cover
                                            // besides the first (e.g. the last frame)
};

class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  virtual void add_frame(const Image& frame) = 0;  // throws std::invalid_argument for a wrong size
  virtual void finish() = 0;                       // flushes, closes and renames into place
  virtual std::string codec() const = 0;           // "h264 (libx264)", "mpeg4", "gif"
  virtual int frames() const = 0;
};

// Checks the settings (std::invalid_argument naming the value: size, odd MP4 size, fps) and opens
// the temporary file (std::runtime_error naming the file).
std::unique_ptr<VideoWriter> open_video(const std::string& path, const VideoSettings& settings);

// The MP4 codec open_video uses on this build: "h264 (libx264)" or "mpeg4".
std::string mp4_codec_name();

}  // namespace docksim
