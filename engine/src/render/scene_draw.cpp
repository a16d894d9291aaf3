// docksim render — 3D scene drawing. See scene_draw.h.
#include "scene_draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace docksim::render_detail {
namespace {

// Interleaved GL_C4F_N3F_V3F vertex.
struct Vertex {
  float r, g, b, a, nx, ny, nz, x, y, z;
};

void push_triangle(std::vector<Vertex>& out, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                   const Eigen::Vector3d& p2, const Eigen::Vector4f& c) {
  Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
  const double len = n.norm();
  n = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, -1);
  for (const auto* p : {&p0, &p1, &p2})
    out.push_back({c[0], c[1], c[2], c[3], float(n.x()), float(n.y()), float(n.z()), float(p->x()),
                   float(p->y()), float(p->z())});
}

// Triangles of the meshes in local coordinates (relative to the view origin).
std::vector<Vertex> triangles_of(const std::vector<RenderMesh>& meshes,
                                 const Eigen::Vector3d& origin_W, bool keep_alpha) {
  std::vector<Vertex> out;
  for (const auto& m : meshes) {
    Eigen::Vector4f c = m.rgba;
    if (!keep_alpha) c[3] = 1.f;
    const int nv = int(m.vertices.size());
    for (const auto& t : m.triangles) {
      if ((t.array() < 0).any() || (t.array() >= nv).any()) continue;  // bad index: skip
      if (!m.vertices[t[0]].allFinite() || !m.vertices[t[1]].allFinite() ||
          !m.vertices[t[2]].allFinite())
        continue;
      push_triangle(out, m.vertices[t[0]] - origin_W, m.vertices[t[1]] - origin_W,
                    m.vertices[t[2]] - origin_W, c);
    }
  }
  return out;
}

void draw_triangles(const std::vector<Vertex>& v) {
  if (v.empty()) return;
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, v.data());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_lines(const std::vector<Eigen::Vector3f>& pts, GLenum mode, const Eigen::Vector4f& c,
                float width_px) {
  if (pts.size() < 2) return;
  glColor4fv(c.data());
  glLineWidth(std::clamp(width_px, 1.f, 255.f));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pts.data());
  glDrawArrays(mode, 0, GLsizei(pts.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Lights: a key light fixed to the camera (from its upper left) and a weaker fill from its
// right, so every view is modelled alike; a world-fixed light from above (tops brighter than
// bottoms); a bluish ambient. No specular: flat, print-friendly shading.
void setup_lights(const ViewSetup& view) {
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const float ambient[4] = {0.20f, 0.22f, 0.24f, 1.f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  struct Light {
    GLenum id;
    Eigen::Vector3f to_light;  // eye frame for key and fill, world frame (NED) for top
    float diffuse;
  };
  const Light key{GL_LIGHT0, {-0.40f, 0.50f, 0.77f}, 0.55f},
      fill{GL_LIGHT1, {0.60f, -0.10f, 0.80f}, 0.25f}, top{GL_LIGHT2, {0.f, 0.f, -1.f}, 0.20f};
  glMatrixMode(GL_MODELVIEW);
  for (const Light& l : {key, fill, top}) {
    if (l.id == GL_LIGHT2)
      glLoadMatrixd(view.view.data());
    else
      glLoadIdentity();
    const Eigen::Vector3f d = l.to_light.normalized();
    const float pos[4] = {d.x(), d.y(), d.z(), 0}, zero[4] = {0, 0, 0, 1},
                diffuse[4] = {l.diffuse, l.diffuse, l.diffuse * 0.97f, 1};
    glLightfv(l.id, GL_POSITION, pos);  // transformed by the modelview matrix loaded now
    glLightfv(l.id, GL_AMBIENT, zero);
    glLightfv(l.id, GL_SPECULAR, zero);
    glLightfv(l.id, GL_DIFFUSE, diffuse);
    glEnable(l.id);
  }
}

// The seabed is a slab: its top face at the seabed depth carries the grid; its side faces show
// as ground in the side view.
void draw_seabed(const RenderSeabed& bed, const ViewSetup& view, float s) {
  const Eigen::Vector2d c = view.seabed_centre_W - view.origin_W.head<2>();  // local
  const Eigen::Vector2d h = view.seabed_half_m;
  const double z = bed.depth_m - view.origin_W.z(), zb = z + h.maxCoeff();
  glEnable(GL_LIGHTING);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.f, 2.f);
  std::vector<Vertex> slab;
  auto corner = [&](int i, double depth) {
    return Eigen::Vector3d(c.x() + ((i == 1 || i == 2) ? h.x() : -h.x()),
                           c.y() + (i >= 2 ? h.y() : -h.y()), depth);
  };
  // Top face, then the four sides.
  push_triangle(slab, corner(0, z), corner(2, z), corner(1, z), bed.rgba);
  push_triangle(slab, corner(0, z), corner(3, z), corner(2, z), bed.rgba);
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    push_triangle(slab, corner(i, z), corner(j, z), corner(j, zb), bed.rgba);
    push_triangle(slab, corner(i, z), corner(j, zb), corner(i, zb), bed.rgba);
  }
  draw_triangles(slab);
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Grid at world multiples of the spacing, so it stays put when the camera moves.
  glDisable(GL_LIGHTING);
  double step = bed.grid_spacing_m > 0 ? bed.grid_spacing_m : nice_floor(view.extent_m / 8);
  while (2 * h.maxCoeff() / step > 400) step *= 2;
  std::vector<Eigen::Vector3f> lines;
  const Eigen::Vector2d lo = view.seabed_centre_W - h, hi = view.seabed_centre_W + h;
  const Eigen::Vector2d o = view.origin_W.head<2>();
  for (int axis = 0; axis < 2; ++axis)
    for (double g = std::ceil(lo[axis] / step) * step; g <= hi[axis]; g += step) {
      Eigen::Vector2d p0 = lo, p1 = hi;
      p0[axis] = p1[axis] = g;
      p0 -= o;
      p1 -= o;
      lines.emplace_back(float(p0.x()), float(p0.y()), float(z));
      lines.emplace_back(float(p1.x()), float(p1.y()), float(z));
    }
  draw_lines(lines, GL_LINES, bed.grid_rgba, 1.f * s);
}

void draw_box_outline(const Eigen::AlignedBox3d& box_W, const ViewSetup& view,
                      const Eigen::Vector4f& c, float s) {
  std::vector<Eigen::Vector3f> lines;
  const Eigen::Vector3d lo = box_W.min() - view.origin_W, hi = box_W.max() - view.origin_W;
  auto corner = [&](int i) {
    return Eigen::Vector3f(float((i & 1) ? hi.x() : lo.x()), float((i & 2) ? hi.y() : lo.y()),
                           float((i & 4) ? hi.z() : lo.z()));
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) {
        lines.push_back(corner(i));
        lines.push_back(corner(i | bit));
      }
  draw_lines(lines, GL_LINES, c, 1.5f * s);
}

// Back to front by eye depth of the triangle centroid; stable, so ties keep mesh order.
void sort_back_to_front(std::vector<Vertex>& v, const ViewSetup& view) {
  const std::size_t n = v.size() / 3;
  std::vector<double> depth(n);
  const Eigen::RowVector4d row = view.view.row(2);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector4d c = Eigen::Vector4d::Zero();
    for (int k = 0; k < 3; ++k)
      c += Eigen::Vector4d(v[3 * i + k].x, v[3 * i + k].y, v[3 * i + k].z, 1);
    depth[i] = -row.dot(c / 3);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  std::vector<Vertex> sorted;
  sorted.reserve(v.size());
  for (std::size_t i : order) sorted.insert(sorted.end(), v.begin() + 3 * i, v.begin() + 3 * i + 3);
  v.swap(sorted);
}

}  // namespace

void draw_scene_3d(const RenderScene& scene, const CameraDef& camera, const ViewSetup& view,
                   int samples) {
  const float s = float(samples);
  glViewport(0, 0, view.width * samples, view.height * samples);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(view.proj.data());
  setup_lights(view);  // leaves the view matrix loaded
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glShadeModel(GL_SMOOTH);  // per-face normals: lighting is flat anyway
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (camera.fog) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, float(view.fog_start));
    glFogf(GL_FOG_END, float(view.fog_end));
    glFogfv(GL_FOG_COLOR, scene.fog_rgba.data());
    glHint(GL_FOG_HINT, GL_NICEST);
  }

  if (scene.seabed) draw_seabed(*scene.seabed, view, s);

  glEnable(GL_LIGHTING);
  draw_triangles(triangles_of(scene.meshes, view.origin_W, false));

  glDisable(GL_LIGHTING);
  if (scene.workspace_W) draw_box_outline(*scene.workspace_W, view, scene.workspace_rgba, s);
  glDisable(GL_FOG);  // polylines are data: drawn at full colour, whatever their distance
  for (const auto& line : scene.polylines) {
    std::vector<Eigen::Vector3f> pts;
    for (const auto& p : line.points)
      if (p.allFinite()) pts.push_back((p - view.origin_W).cast<float>());
    draw_lines(pts, GL_LINE_STRIP, line.rgba, std::clamp(line.width_px, 1.f, 64.f) * s);
  }

  if (camera.fog) glEnable(GL_FOG);
  std::vector<Vertex> glass = triangles_of(scene.translucent, view.origin_W, true);
  sort_back_to_front(glass, view);
  glEnable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  draw_triangles(glass);
  glDepthMask(GL_TRUE);

  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace docksim::render_detail
