# docksim_render: the OSMesa off-screen renderer. The ONLY code in docksim that includes OSMesa
# or GL headers; its public header docksim/render.h has Eigen types only.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(docksim_render STATIC
  camera.cpp
  font5x7.cpp
  osmesa_context.cpp
  overlay_draw.cpp
  png_io.cpp
  renderer.cpp
  scene_draw.cpp
  shapes.cpp
)
target_include_directories(docksim_render
  PUBLIC ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksim_render
  PUBLIC Eigen3::Eigen docksim_flags
  PRIVATE PkgConfig::OSMESA PNG::PNG)

# docksim_scene: figures of a scenario and its trajectories (CSV files, run directories) as
# RenderScenes, and the snapshot writer. Reads scenarios through libdocksim; no GL here.
add_library(docksim_scene STATIC
  scene_builder.cpp
  snapshots.cpp
  trajectory_data.cpp
)
target_link_libraries(docksim_scene
  PUBLIC docksim docksim_render
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
