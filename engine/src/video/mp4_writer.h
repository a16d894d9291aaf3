// docksim video — the MP4 writer (FFmpeg's libavcodec/libavformat/libswscale; the only file
// that includes them is mp4_writer.cpp). See docksim/video.h.
#pragma once

#include <memory>
#include <string>

#include "docksim/video.h"

namespace docksim::video_detail {

std::unique_ptr<VideoWriter> open_mp4(const std::string& path, const VideoSettings& settings);
std::string mp4_codec();

}  // namespace docksim::video_detail
