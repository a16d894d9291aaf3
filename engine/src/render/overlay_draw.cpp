// docksim render — 2D overlays. See overlay_draw.h. All sizes below are output pixels; the
// buffer is `s` times larger per axis, so every coordinate is multiplied by s when emitted.
#include "overlay_draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "annotation_draw.h"
#include "overlay_prims.h"

namespace docksim::render_detail {
namespace {

void draw_arrow(const RenderArrow& arrow, const ViewSetup& view, double s, TextPainter& text) {
  const Eigen::Vector2d a = to_pixel(view, arrow.origin_W);
  const Eigen::Vector2d b = to_pixel(view, arrow.origin_W + arrow.vector_W);
  if (!a.allFinite() || !b.allFinite() || (b - a).norm() < 1.0) return;
  const Eigen::Vector2d u = (b - a).normalized();
  arrow_2d(s * a, s * b, s * std::clamp(double(arrow.width_px), 1.0, 32.0), arrow.rgba, s);
  if (!arrow.label.empty()) {
    const int px = body_text_px(view);
    const double tw = text_width(text, arrow.label, px, int(s)), th = line_height(text, px, int(s));
    const Eigen::Vector2d c = b + u * (0.5 * std::abs(u.x()) * tw + 0.5 * std::abs(u.y()) * th + 6);
    draw_text(text, arrow.label, c.x() - tw / 2, c.y() - th / 2, px, kWhite, view, int(s));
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

void draw_points(const std::vector<RenderPoint>& points, const ViewSetup& view, double s) {
  for (const RenderPoint& pt : points) {
    const Eigen::Vector2d p = to_pixel(view, pt.p_W) * s;
    if (!p.allFinite()) continue;
    const double r = std::clamp(double(pt.radius_px), 1.0, 64.0);
    disc(p, s * (r + 1.2), kOutline);
    disc(p, s * r, pt.rgba);
  }
}

// Bottom-left: a bar of 1/2/5 x 10^k m no longer than ~22% of the width, end ticks, label.
void draw_scale_bar(const ViewSetup& view, double s, TextPainter& text) {
  const double mpp = view.metres_per_px;
  if (!(mpp > 0)) return;
  const double length_m = nice_floor(0.22 * view.width * mpp);
  const double len = length_m / mpp;  // [output px]
  const double margin = scale_bar_margin(view);
  const double t = std::max(2.0, std::round(view.height / 240.0));  // bar thickness
  const double x0 = margin, y1 = view.height - margin, y0 = y1 - t, tick = 2.5 * t;
  for (const auto& [g, c] : {std::pair{1.0, kOutline}, std::pair{0.0, kWhite}}) {
    rect(s * (x0 - g), s * (y0 - g), s * (x0 + len + g), s * (y1 + g), c);
    rect(s * (x0 - g), s * (y1 - tick - g), s * (x0 + t + g), s * (y1 + g), c);
    rect(s * (x0 + len - t - g), s * (y1 - tick - g), s * (x0 + len + g), s * (y1 + g), c);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, length_m >= 1 ? "%.0f m" : "%g m", length_m);
  const int px = body_text_px(view);
  draw_text(text, buf, x0 + 2 * t, y1 - tick - t - line_height(text, px, int(s)), px, kWhite, view, int(s));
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

void draw_overlays(const RenderScene& scene, const ViewSetup& view, CameraDef::Kind kind, int samples,
                   TextPainter& text) {
  const double s = samples;
  begin_pixel_space(view, samples);
  if (scene.current) draw_arrow(*scene.current, view, s, text);
  for (const auto& line : scene.polylines) draw_markers(line, view, s);
  draw_points(scene.points, view, s);
  const bool bar = scene.scale_bar && view.orthographic;
  if (bar) draw_scale_bar(view, s, text);
  draw_annotations(scene.annotations, view, kind, bar, samples, text);
}

}  // namespace docksim::render_detail
