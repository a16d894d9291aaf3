// docksim video — the animated GIF writer (giflib; gif_writer.cpp is the only file that includes
// gif_lib.h). See docksim/video.h.
#pragma once

#include <memory>
#include <string>

#include "docksim/video.h"

namespace docksim::video_detail {

std::unique_ptr<VideoWriter> open_gif(const std::string& path, const VideoSettings& settings);

}  // namespace docksim::video_detail
