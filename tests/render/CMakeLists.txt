# Renderer tests: parse the PNGs back and check content. Sample images of a docking scene are
# written to ${CMAKE_CURRENT_BINARY_DIR}/samples for a human to look at.
add_executable(docksim_render_tests
  render_test_scenes.cpp
  test_figure_time.cpp
  test_render_annotations.cpp
  test_render_camera.cpp
  test_render_image.cpp
  test_render_samples.cpp
  test_scene_builder.cpp
)
target_compile_definitions(docksim_render_tests PRIVATE
  DOCKSIM_RENDER_SAMPLE_DIR="${CMAKE_CURRENT_BINARY_DIR}/samples"
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_render_tests PRIVATE docksim_render docksim_scene docksim_sensing GTest::gtest_main)
gtest_discover_tests(docksim_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Videos, read back with FFmpeg's decoder and a GIF parser of the test's own.
pkg_check_modules(LIBAV_TEST REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
add_executable(docksim_video_tests test_video.cpp)
target_link_libraries(docksim_video_tests PRIVATE docksim_video PkgConfig::LIBAV_TEST GTest::gtest_main)
gtest_discover_tests(docksim_video_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
