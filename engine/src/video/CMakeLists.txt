# docksim_video: frames into MP4 (FFmpeg: libavcodec, libavformat, libswscale — only
# mp4_writer.cpp includes them) and animated GIF (giflib — only gif_writer.cpp). Its public
# header docksim/video.h has docksim's Image only. Debian packages: libavcodec-dev
# libavformat-dev libswscale-dev libgif-dev (tools/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(GIF REQUIRED)

add_library(docksim_video
  gif_writer.cpp
  mp4_writer.cpp
  palette.cpp
  video_writer.cpp
)
target_include_directories(docksim_video
  PUBLIC ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksim_video
  PUBLIC docksim_render docksim_flags
  PRIVATE docksim_core PkgConfig::LIBAV GIF::GIF)
