// docksim render — 2D overlays. See overlay_draw.h. All sizes below are output pixels; the
// buffer is `s` times larger per axis, so every coordinate is multiplied by s when emitted.
#include "overlay_draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "font5x7.h"

namespace docksim::render_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector4f kOutline{0.03f, 0.05f, 0.07f, 0.85f};  // dark edge around overlays
const Eigen::Vector4f kWhite{0.97f, 0.97f, 0.95f, 1.f};

// Pixel-space projection: x right, y down, in buffer pixels.
void begin_pixel_space(const ViewSetup& view, int s) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, view.width * s, view.height * s, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void rect(double x0, double y0, double x1, double y1, const Eigen::Vector4f& c) {
  glColor4fv(c.data());
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void disc(const Eigen::Vector2d& c, double r, const Eigen::Vector4f& rgba) {
  glColor4fv(rgba.data());
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x(), c.y());
  for (int i = 0; i <= 32; ++i)
    glVertex2d(c.x() + r * std::cos(2 * kPi * i / 32), c.y() + r * std::sin(2 * kPi * i / 32));
  glEnd();
}

// Text with its top-left corner at (x, y) [output px], cell size k [output px], outlined.
void text(const std::string& str, double x, double y, double k, double s) {
  const auto cells = font_cells(str);
  for (const auto& [pass, colour] : {std::pair{1.0, kOutline}, std::pair{0.0, kWhite}})
    for (const auto& [cx, cy] : cells)
      rect(s * (x + cx * k - pass), s * (y + cy * k - pass), s * (x + (cx + 1) * k + pass),
           s * (y + (cy + 1) * k + pass), colour);
}

double font_scale(const ViewSetup& view) {
  return std::max(1.0, std::round(std::min(view.width, view.height) / 300.0));
}

void draw_arrow(const RenderArrow& arrow, const ViewSetup& view, double s) {
  const Eigen::Vector2d a = to_pixel(view, arrow.origin_W);
  const Eigen::Vector2d b = to_pixel(view, arrow.origin_W + arrow.vector_W);
  if (!a.allFinite() || !b.allFinite() || (b - a).norm() < 1.0) return;
  const Eigen::Vector2d u = (b - a).normalized(), n(-u.y(), u.x());
  const double len = (b - a).norm(), w = std::clamp(double(arrow.width_px), 1.0, 32.0);
  const double hl = std::min(0.4 * len, std::max(4.0 * w, 12.0));  // head length
  for (const auto& [grow, colour] : {std::pair{1.2, kOutline}, std::pair{0.0, arrow.rgba}}) {
    const Eigen::Vector2d tail = a - grow * u, neck = b - (hl - grow) * u, tip = b + 2 * grow * u;
    const double hw = w / 2 + grow, head = 0.6 * hl + 2 * grow;
    glColor4fv(colour.data());
    glBegin(GL_TRIANGLES);
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(tail + hw * n), Eigen::Vector2d(tail - hw * n),
          Eigen::Vector2d(neck - hw * n), Eigen::Vector2d(tail + hw * n),
          Eigen::Vector2d(neck - hw * n), Eigen::Vector2d(neck + hw * n),
          Eigen::Vector2d(neck + head * n), Eigen::Vector2d(neck - head * n), tip})
      glVertex2d(s * p.x(), s * p.y());
    glEnd();
  }
  if (!arrow.label.empty()) {
    const double k = font_scale(view);
    const double tw = k * (kGlyphAdvance * double(arrow.label.size()) - 1), th = k * kGlyphHeight;
    const Eigen::Vector2d c = b + u * (0.5 * std::abs(u.x()) * tw + 0.5 * std::abs(u.y()) * th + 6);
    text(arrow.label, c.x() - tw / 2, c.y() - th / 2, k, s);
  }
}

void draw_markers(const RenderPolyline& line, const ViewSetup& view, double s) {
  auto first =
      std::find_if(line.points.begin(), line.points.end(), [](auto& p) { return p.allFinite(); });
  auto last =
      std::find_if(line.points.rbegin(), line.points.rend(), [](auto& p) { return p.allFinite(); });
  if (first == line.points.end()) return;
  const double r = std::clamp(double(line.marker_px), 1.0, 64.0);
  if (line.start_marker) {
    const Eigen::Vector2d p = to_pixel(view, *first) * s;
    if (p.allFinite()) {
      disc(p, s * (r + 1.5), kOutline);
      disc(p, s * r, line.rgba);
    }
  }
  if (line.end_marker) {
    const Eigen::Vector2d p = to_pixel(view, *last);
    if (p.allFinite()) {
      rect(s * (p.x() - r - 1.5), s * (p.y() - r - 1.5), s * (p.x() + r + 1.5),
           s * (p.y() + r + 1.5), kOutline);
      rect(s * (p.x() - r), s * (p.y() - r), s * (p.x() + r), s * (p.y() + r), line.end_rgba);
    }
  }
}

// Bottom-left: a bar of 1/2/5 x 10^k m no longer than ~22% of the width, end ticks, label.
void draw_scale_bar(const ViewSetup& view, double s) {
  const double mpp = view.metres_per_px;
  if (!(mpp > 0)) return;
  const double length_m = nice_floor(0.22 * view.width * mpp);
  const double len = length_m / mpp;  // [output px]
  const double margin = std::max(12.0, std::round(0.03 * std::min(view.width, view.height)));
  const double t = std::max(2.0, std::round(view.height / 240.0));  // bar thickness
  const double x0 = margin, y1 = view.height - margin, y0 = y1 - t, tick = 2.5 * t;
  for (const auto& [g, c] : {std::pair{1.0, kOutline}, std::pair{0.0, kWhite}}) {
    rect(s * (x0 - g), s * (y0 - g), s * (x0 + len + g), s * (y1 + g), c);
    rect(s * (x0 - g), s * (y1 - tick - g), s * (x0 + t + g), s * (y1 + g), c);
    rect(s * (x0 + len - t - g), s * (y1 - tick - g), s * (x0 + len + g), s * (y1 + g), c);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, length_m >= 1 ? "%.0f m" : "%g m", length_m);
  const double k = font_scale(view);
  text(buf, x0 + 2 * t, y1 - tick - t - k * kGlyphHeight, k, s);
}

}  // namespace

void draw_background(const RenderScene& scene, const ViewSetup& view, int samples) {
  begin_pixel_space(view, samples);
  glDisable(GL_BLEND);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor4fv(scene.background_top.data());
  glVertex2d(0, 0);
  glVertex2d(view.width * samples, 0);
  glColor4fv(scene.background_bottom.data());
  glVertex2d(view.width * samples, view.height * samples);
  glVertex2d(0, view.height * samples);
  glEnd();
}

void draw_overlays(const RenderScene& scene, const ViewSetup& view, int samples) {
  const double s = samples;
  begin_pixel_space(view, samples);
  if (scene.current) draw_arrow(*scene.current, view, s);
  for (const auto& line : scene.polylines) draw_markers(line, view, s);
  if (scene.scale_bar && view.orthographic) draw_scale_bar(view, s);
}

}  // namespace docksim::render_detail
