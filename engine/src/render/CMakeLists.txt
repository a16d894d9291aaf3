# docksim_render: the OSMesa off-screen renderer. The ONLY code in docksim that includes OSMesa
# or GL headers (and FreeType's, in text_raster.cpp); its public header docksim/render.h has Eigen
# types only.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Text: FreeType (libfreetype-dev) with DejaVu Sans (fonts-dejavu-core), both Debian packages that
# tools/install-deps.sh installs. No fallback: without them the configure step stops here.
find_package(Freetype)
if(NOT FREETYPE_FOUND)
  message(FATAL_ERROR "FreeType not found: install Debian's libfreetype-dev (tools/install-deps.sh)")
endif()
find_file(DOCKSIM_FONT_FILE DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/local/share/fonts
  DOC "TrueType font of the renderer's text (Debian: fonts-dejavu-core)")
if(NOT DOCKSIM_FONT_FILE)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install Debian's fonts-dejavu-core "
                      "(tools/install-deps.sh), or give -DDOCKSIM_FONT_FILE=/path/to/font.ttf")
endif()
message(STATUS "Renderer font: ${DOCKSIM_FONT_FILE}")

add_library(docksim_render
  annotation_draw.cpp
  camera.cpp
  osmesa_context.cpp
  overlay_draw.cpp
  overlay_prims.cpp
  png_io.cpp
  renderer.cpp
  scene_draw.cpp
  shapes.cpp
  text_raster.cpp
)
set_source_files_properties(text_raster.cpp PROPERTIES COMPILE_DEFINITIONS "DOCKSIM_FONT_FILE=\"${DOCKSIM_FONT_FILE}\"")
target_include_directories(docksim_render
  PUBLIC ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksim_render
  PUBLIC Eigen3::Eigen docksim_flags
  PRIVATE docksim_core PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
