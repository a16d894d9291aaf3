// docksim — off-screen renderer: scene description, cameras, images, PNG.
//
// Draws a RenderScene with OpenGL into an OSMesa off-screen buffer (Mesa llvmpipe, no display,
// no GPU). OSMesa and GL stay inside engine/src/render; this header has Eigen types only.
// Physics never includes this header: callers fill a RenderScene from a scenario, states and
// trajectories.
//
// World frame NED (x north, y east, z down; depth is +z), SI units. Pixels: an Image is stored
// row-major from the TOP row down; project() returns continuous pixel coordinates (col, row)
// where pixel (c, r) covers [c, c+1) x [r, r+1), so a point lands in pixel floor(col), floor(row).
//
// Cameras (all views are fitted to the scene bounds — meshes, translucent meshes, polylines,
// workspace, current arrow, fit_extra_W; NOT the seabed or the points — plus a margin, unless
// CameraDef::view_bounds_W):
//   kTop   orthographic, looking down (+z). A map: north (+x) is image UP, east (+y) image RIGHT.
//   kSide  orthographic, from the east looking west (-y). North (+x) is image RIGHT, depth (+z)
//          is image DOWN.
//   kIso   perspective from an elevated diagonal: camera to the south-west, above the scene,
//          looking north-east and 35 deg down; world up (-z) is image up.
//   kChase perspective from behind and above the vehicle pose (p_WB, R_WB), looking ahead of it;
//          only the heading counts (roll and pitch do not tilt the camera).
//
// ABI: this header holds no over-aligned Eigen types (no Matrix4d, Isometry3d, Quaterniond), so
// its structs have the same layout whatever -march a caller is compiled with.
//
// Determinism: the same scene and camera give identical pixels in a process and across runs
// (llvmpipe rasterises deterministically; tested for LP_NUM_THREADS=1, 2, 3 and the default, and
// for Renderers on parallel threads).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace docksim {

// ---------------------------------------------------------------------------------------------
// Scene description
// ---------------------------------------------------------------------------------------------

// A triangle mesh in the world frame. Lit with per-face normals (both faces lit), so winding and
// vertex normals do not matter. Opaque meshes ignore rgba[3]; translucent ones use it.
struct RenderMesh {
  std::vector<Eigen::Vector3d> vertices;           // [m] world NED
  std::vector<Eigen::Vector3i> triangles;          // indices into vertices
  Eigen::Vector4f rgba{0.75f, 0.75f, 0.72f, 1.f};  // [0..1] RGBA as written (no gamma)
};

// A polyline (trajectory) drawn as a line of constant pixel width, depth-tested but never fogged
// (it is data), with optional markers drawn on top of everything: a disc at the first point
// (colour rgba) and a square at the last point (colour end_rgba, e.g. green docked / red
// failed). Markers have a dark outline. Non-finite points are skipped.
struct RenderPolyline {
  std::vector<Eigen::Vector3d> points;  // [m] world NED; fewer than 2 points: markers only
  Eigen::Vector4f rgba{1.f, 0.78f, 0.2f, 1.f};
  float width_px = 2.5f;  // [px] in the output image (1..64)
  bool start_marker = true;
  bool end_marker = true;
  Eigen::Vector4f end_rgba{0.25f, 0.9f, 0.35f, 1.f};
  float marker_px = 6.f;  // [px] marker radius / half side in the output image
  bool fit = true;        // counted in the bounds the cameras fit (false: e.g. sonar rays)
};

// A flat seabed at a depth, with a square grid. Drawn over an area larger than the view.
struct RenderSeabed {
  double depth_m = 10.0;        // [m] z of the plane in the world (NED, positive down)
  double grid_spacing_m = 0.0;  // [m] grid pitch; 0: automatic, 1/2/5 x 10^k m
  Eigen::Vector4f rgba{0.40f, 0.39f, 0.32f, 1.f};
  Eigen::Vector4f grid_rgba{0.52f, 0.52f, 0.44f, 1.f};
};

// An arrow from origin_W to origin_W + vector_W (e.g. the water current, scaled by the caller),
// drawn on top of the scene with a fixed pixel width and head.
struct RenderArrow {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();   // [m] world NED
  Eigen::Vector3d vector_W = Eigen::Vector3d::UnitX();  // [m] world NED
  Eigen::Vector4f rgba{0.95f, 0.95f, 0.55f, 1.f};
  float width_px = 4.f;  // [px] shaft width in the output image
  std::string label;     // UTF-8, drawn past the tip, e.g. "0.25 m/s"; empty: none
};

// A point drawn on top of everything as a disc of a fixed pixel radius with a dark outline
// (e.g. a contact, sized by its impulse). Not part of the fitted view bounds.
struct RenderPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m] world NED
  float radius_px = 4.f;                          // [px] in the output image (1..64)
  Eigen::Vector4f rgba{1.f, 0.35f, 0.1f, 0.9f};
};

// One line of a legend: a swatch and its text.
struct LegendEntry {
  enum class Swatch {
    kLine,    // a short line of the colour (a path)
    kPatch,   // a filled square (a surface: station, region, obstacle)
    kDisc,    // an outlined disc of size_px radius (start marker, contact)
    kSquare,  // an outlined square of size_px half side (end marker)
    kArrow,   // an arrow (the current)
    kRay,     // a thin line ending in a small square (a sonar beam and its hit)
  };
  Swatch swatch = Swatch::kLine;
  Eigen::Vector4f rgba{1.f, 1.f, 1.f, 1.f};
  std::string text;     // UTF-8
  float size_px = 0.f;  // [px] kDisc / kSquare size; 0: the marker size of the legend's font
};

// Text and furniture drawn over the picture (real text: FreeType, the font docksim was
// configured with). Sizes follow the image: the body text is min(width, height) / 45 px
// (at least 10 px). Every empty field is left out.
struct RenderAnnotations {
  std::string title;       // top left, 1.25 x the body size
  std::string subtitle;    // under the title
  std::string time_stamp;  // top right, e.g. "t = 12.5 s"
  std::string banner;      // top centre on a box of banner_rgba, e.g. "DOCKED"
  Eigen::Vector4f banner_rgba{0.2f, 0.7f, 0.3f, 0.9f};
  std::vector<LegendEntry> legend;  // a box at the bottom right, one entry a line
  bool axes = false;  // the view direction in words under the title and an x/y/z axis triad
                      // (x north, y east, z down) at the bottom left, above the scale bar
};

struct RenderScene {
  std::vector<RenderMesh> meshes;       // opaque, drawn first
  std::vector<RenderMesh> translucent;  // docking region etc.: blended after everything 3D,
                                        // triangles sorted back to front, no depth writes
  std::vector<RenderPolyline> polylines;
  std::optional<RenderSeabed> seabed;
  std::optional<Eigen::AlignedBox3d> workspace_W;  // [m] outline of the workspace box
  Eigen::Vector4f workspace_rgba{0.85f, 0.92f, 0.95f, 0.9f};
  std::optional<RenderArrow> current;
  std::vector<RenderPoint> points;   // discs on top of everything (contacts)
  std::optional<Eigen::AlignedBox3d> fit_extra_W;  // [m] also counted as content when the view is
                                                   // fitted (e.g. the whole of paths drawn only up
                                                   // to a time), so frames of an animation share
                                                   // one view
  RenderAnnotations annotations;
  bool scale_bar = true;  // bottom-left bar of 1/2/5 x 10^k m (at most 22% of
                          // the width) with its label; orthographic cameras
                          // (top, side) only — a perspective view has no scale
  Eigen::Vector4f background_top{0.09f, 0.30f, 0.40f, 1.f};  // vertical gradient behind all
  Eigen::Vector4f background_bottom{0.02f, 0.11f, 0.17f, 1.f};
  Eigen::Vector4f fog_rgba{0.05f, 0.22f, 0.29f, 1.f};  // underwater tint colour
  double fog_visibility_m = 0.0;  // [m] distance past the nearest content at which the colour
                                  // is all fog (the nearest content gets ~17%); 0: automatic,
                                  // 2.5 x the depth range seen (ortho) or scene size (perspective)
                                  // + 5 m
};

// ---------------------------------------------------------------------------------------------
// Camera
// ---------------------------------------------------------------------------------------------

struct CameraDef {
  enum class Kind { kTop, kSide, kIso, kChase };
  Kind kind = Kind::kTop;
  int width = 1280;      // [px] 1..8192
  int height = 720;      // [px] 1..8192
  int samples = 2;       // anti-aliasing: supersampling factor per axis, 1..4 (draws
                         // samples^2 times the pixels, then box-filters; OSMesa has no
                         // MSAA). Reduced silently while the buffer would exceed the
                         // OSMesa maximum (16384 px here) or 8192^2 pixels in all
  bool fog = true;       // underwater tint / fog with distance
  double margin = 0.06;  // [-] 0..1: top/side add this fraction of the largest fitted
                         // extent on each side; iso shrinks the frame by 1/(1+2 margin)
  std::optional<Eigen::AlignedBox3d> view_bounds_W;  // [m] fit these bounds instead of the scene
  double fov_y_deg = 45.0;  // [deg] vertical field of view, perspective cameras
  // kChase only: the vehicle pose and where the camera sits relative to it.
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();      // [m] body origin in the world (NED)
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // body orientation in the world
  double chase_distance_m = 6.0;                       // [m] behind the vehicle, along its heading
  double chase_height_m = 2.5;                         // [m] above the vehicle (world up, -z)
  double chase_look_ahead_m = 3.0;  // [m] the camera looks at this point ahead of the vehicle
};

// ---------------------------------------------------------------------------------------------
// Images and rendering
// ---------------------------------------------------------------------------------------------

struct Image {
  int width = 0;                   // [px]
  int height = 0;                  // [px]
  std::vector<std::uint8_t> rgba;  // width*height*4 bytes, row-major, top row first
  const std::uint8_t* at(int col, int row) const {  // 4 bytes, unchecked
    return &rgba[(std::size_t(row) * width + col) * 4];
  }
};

// Keeps one OSMesa context (and its buffers) for a sequence of frames. Creating the context
// costs ~0.1 s with llvmpipe; keep a Renderer to draw many frames. A Renderer is used by one
// thread at a time (it makes its context current on the calling thread in every render call);
// use one Renderer per thread to render in parallel (tested). A moved-from Renderer may only be
// destroyed or assigned to.
class Renderer {
 public:
  Renderer();  // throws std::runtime_error if no OSMesa context can be made
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Throws std::invalid_argument for a size outside 1..8192 (or the OSMesa maximum) or samples
  // outside 1..4, naming the value.
  Image render(const RenderScene& scene, const CameraDef& camera);
  void render(const RenderScene& scene, const CameraDef& camera, Image& out);  // reuses out

  int max_size_px() const;  // [px] OSMesa's maximum buffer width/height

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot: creates a context, renders, destroys it (context and the first frame's shader
// compilation cost ~0.1-0.3 s; keep a Renderer for sequences). No DISPLAY needed.
Image render(const RenderScene& scene, const CameraDef& camera);

// The bounds the cameras fit (see the camera table above): meshes, translucent meshes,
// polylines, workspace, current arrow and fit_extra_W; a unit box at the origin if empty.
Eigen::AlignedBox3d content_bounds(const RenderScene& scene);

// Where a world point lands: continuous pixel (col, row) of the output image, computed with the
// same matrices as render() (samples do not change it). NaN for a point behind a perspective
// camera. Checks the camera like render() does (but not the OSMesa maximum, which needs a
// context; it is 16384 px with Mesa 22 llvmpipe, above the 8192 px limit).
Eigen::Vector2d project(const RenderScene& scene, const CameraDef& camera,
                        const Eigen::Vector3d& p_W);

// PNG through libpng (8-bit RGBA, default zlib level). write_png writes path + ".tmp<pid>" next
// to it and renames it over path, so a reader never sees a half-written file. Both throw
// std::runtime_error naming the file (write_png: std::invalid_argument for an inconsistent Image).
void write_png(const Image& image, const std::string& path);
Image read_png(const std::string& path);

}  // namespace docksim
