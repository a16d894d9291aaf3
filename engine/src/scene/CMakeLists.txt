# docksim_scene: figures of a scenario and its trajectories (CSV files, run directories) as
# RenderScenes, and the snapshot writer. Reads scenarios through libdocksim; no GL here.
add_library(docksim_scene
  figure_legend.cpp
  figure_time.cpp
  figure_video.cpp
  scene_builder.cpp
  snapshots.cpp
  sonar_rays.cpp
  trajectory_data.cpp
)
target_link_libraries(docksim_scene
  PUBLIC docksim docksim_render docksim_video
  PRIVATE docksim_sensing fmt::fmt nlohmann_json::nlohmann_json)  # sensing: recomputed sonar fans
