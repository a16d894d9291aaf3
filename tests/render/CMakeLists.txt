# Renderer tests: parse the PNGs back and check content. Sample images of a docking scene are
# written to ${CMAKE_CURRENT_BINARY_DIR}/samples for a human to look at.
add_executable(docksim_render_tests
  render_test_scenes.cpp
  test_render_camera.cpp
  test_render_image.cpp
  test_render_samples.cpp
  test_scene_builder.cpp
)
target_compile_definitions(docksim_render_tests PRIVATE
  DOCKSIM_RENDER_SAMPLE_DIR="${CMAKE_CURRENT_BINARY_DIR}/samples"
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_render_tests PRIVATE docksim_render docksim_scene GTest::gtest_main)
gtest_discover_tests(docksim_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
