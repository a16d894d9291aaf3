# docksim_sensing: occupancy maps (OctoMap) and sonar. The only code in docksim that includes
# OctoMap headers; its public headers (docksim/occupancy_map.h, docksim/sonar.h) use Eigen only
# (scans drawn as rays, docksim/sonar_rays.h, are the figures': scene/sonar_rays.cpp).
# libdocksim links it privately (the environment's sonar observation); it stands on docksim_core
# alone (errors, meshes, random numbers, atomic files).
find_package(octomap REQUIRED)

add_library(docksim_sensing
  input_error.cpp
  triangle_box_overlap.cpp
  voxel_grid.cpp
  map_scene_def.cpp
  occupancy_map.cpp
  ray_cast.cpp
  sonar.cpp
)
target_include_directories(docksim_sensing PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(docksim_sensing PUBLIC docksim_core PRIVATE ${OCTOMAP_LIBRARIES} fmt::fmt)
