// docksim render — annotations. See annotation_draw.h. Positions in output pixels; the
// primitives take buffer pixels (times s).
#include "annotation_draw.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "overlay_prims.h"

namespace docksim::render_detail {
namespace {

const Eigen::Vector4f kBox{0.02f, 0.06f, 0.09f, 0.72f};     // legend background
const Eigen::Vector4f kBoxEdge{0.55f, 0.65f, 0.70f, 0.6f};  // legend border
const Eigen::Vector4f kCaption{0.80f, 0.88f, 0.92f, 1.f};

void swatch(const LegendEntry& e, double x, double y_mid, double w, double px, double s) {
  const Eigen::Vector2d a(s * x, s * y_mid), b(s * (x + w), s * y_mid);
  switch (e.swatch) {
    case LegendEntry::Swatch::kLine:
      segment(a, b, s * std::max(2.0, 0.18 * px), e.rgba);
      break;
    case LegendEntry::Swatch::kPatch: {
      const double h = 0.36 * px;
      rect(s * (x + 0.15 * w - 1), s * (y_mid - h - 1), s * (x + 0.85 * w + 1), s * (y_mid + h + 1), kOutline);
      rect(s * (x + 0.15 * w), s * (y_mid - h), s * (x + 0.85 * w), s * (y_mid + h), e.rgba);
      break;
    }
    case LegendEntry::Swatch::kDisc: {
      const double r = e.size_px > 0 ? e.size_px : 0.32 * px;
      const Eigen::Vector2d c(s * (x + w / 2), s * y_mid);
      disc(c, s * (r + 1.3), kOutline);
      disc(c, s * r, e.rgba);
      break;
    }
    case LegendEntry::Swatch::kSquare: {
      const double r = e.size_px > 0 ? e.size_px : 0.3 * px, cx = x + w / 2;
      rect(s * (cx - r - 1.5), s * (y_mid - r - 1.5), s * (cx + r + 1.5), s * (y_mid + r + 1.5), kOutline);
      rect(s * (cx - r), s * (y_mid - r), s * (cx + r), s * (y_mid + r), e.rgba);
      break;
    }
    case LegendEntry::Swatch::kArrow:
      arrow_2d(a, b, s * std::max(2.0, 0.2 * px), e.rgba, s);
      break;
    case LegendEntry::Swatch::kRay: {
      segment(a, b, s * std::max(1.0, 0.07 * px), e.rgba);
      const double r = 0.14 * px;
      rect(s * (x + w - r), s * (y_mid - r), s * (x + w + r), s * (y_mid + r), e.rgba);
      break;
    }
  }
}

// Bottom right; entries that do not fit the height are left out (the last line then says so).
void draw_legend(const std::vector<LegendEntry>& entries, const ViewSetup& view, double margin, int s,
                 TextPainter& text) {
  if (entries.empty()) return;
  const int px = std::max(9, int(std::lround(0.85 * body_text_px(view))));  // a little smaller than the title
  const double lh = 1.2 * line_height(text, px, s), pad = 0.5 * px, sw = 1.9 * px;
  const double room = view.height - 2 * margin - 2 * pad - 3.5 * px;  // below the top-right text
  std::size_t n = std::min(entries.size(), std::size_t(std::max(1.0, std::floor(room / lh))));
  const bool cut = n < entries.size();
  if (cut && n > 1) --n;  // room for the "... more" line
  const std::string more = "… " + std::to_string(entries.size() - n) + " more";
  double tw = cut ? text_width(text, more, px, s) : 0.0;
  for (std::size_t i = 0; i < n; ++i) tw = std::max(tw, text_width(text, entries[i].text, px, s));
  const double rows = double(n) + (cut ? 1 : 0);
  const double w = pad + sw + 0.4 * px + tw + pad, h = 2 * pad + rows * lh;
  const double x0 = view.width - margin - w, y0 = view.height - margin - h;
  rect(s * (x0 - 1), s * (y0 - 1), s * (x0 + w + 1), s * (y0 + h + 1), kBoxEdge);
  rect(s * x0, s * y0, s * (x0 + w), s * (y0 + h), kBox);
  const double asc = line_height(text, px, s);
  for (std::size_t i = 0; i < n; ++i) {
    const double y = y0 + pad + double(i) * lh;
    swatch(entries[i], x0 + pad, y + 0.5 * lh, sw, px, s);
    draw_text(text, entries[i].text, x0 + pad + sw + 0.4 * px, y + 0.5 * (lh - asc), px, kWhite, view, s);
  }
  if (cut)
    draw_text(text, more, x0 + pad + sw + 0.4 * px, y0 + pad + double(n) * lh + 0.5 * (lh - asc), px, kCaption,
              view, s);
}

// x north, y east, z down as seen from the camera: the world axes rotated into eye space; an
// axis along the view is a dot (towards the viewer) or a cross (away).
void draw_triad(const ViewSetup& view, double cx, double cy, double L, int s, TextPainter& text) {
  const int px = body_text_px(view);
  const Eigen::Matrix3d R = view.view.block<3, 3>(0, 0);  // eye from world (local) directions
  const char* names[3] = {"x N", "y E", "z down"};
  const Eigen::Vector4f colours[3] = {{1.f, 0.45f, 0.40f, 1.f}, {0.45f, 0.95f, 0.45f, 1.f}, {0.50f, 0.70f, 1.f, 1.f}};
  const Eigen::Vector2d c(cx, cy);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = R * Eigen::Vector3d::Unit(i);
    const Eigen::Vector2d d(e.x(), -e.y());  // image y is down
    const double lh = line_height(text, px, s), tw = text_width(text, names[i], px, s);
    if (d.norm() < 0.2) {  // along the view: dot = towards the viewer, cross = away
      const double r = 0.3 * px;
      disc(s * c, s * (r + 1.2), kOutline);
      disc(s * c, s * r, colours[i]);
      if (e.z() < 0) {  // eye looks along -z: pointing away from the viewer
        segment(s * (c + Eigen::Vector2d(-r, -r)), s * (c + Eigen::Vector2d(r, r)), s * 1.5, kOutline);
        segment(s * (c + Eigen::Vector2d(-r, r)), s * (c + Eigen::Vector2d(r, -r)), s * 1.5, kOutline);
      } else {
        disc(s * c, s * 0.35 * r, kOutline);
      }
      draw_text(text, names[i], cx - r - 4 - tw, cy - lh / 2, px, colours[i], view, s);  // left of the origin
      continue;
    }
    const Eigen::Vector2d tip = c + L * d;
    arrow_2d(s * c, s * tip, s * std::max(2.0, 0.16 * px), colours[i], s);
    const Eigen::Vector2d u = d.normalized();
    const Eigen::Vector2d at = tip + u * (0.5 * std::abs(u.x()) * tw + 0.5 * std::abs(u.y()) * lh + 4);
    draw_text(text, names[i], at.x() - tw / 2, at.y() - lh / 2, px, colours[i], view, s);
  }
}

}  // namespace

double scale_bar_margin(const ViewSetup& view) {
  return std::max(12.0, std::round(0.03 * std::min(view.width, view.height)));
}

const char* view_caption(CameraDef::Kind kind) {
  switch (kind) {
    case CameraDef::Kind::kTop:
      return "top view: looking down (+z), north up";
    case CameraDef::Kind::kSide:
      return "side view: from the east looking west, north right, depth down";
    case CameraDef::Kind::kIso:
      return "iso view: from the south-west and above, looking north-east";
    default:
      return "chase view: behind and above the vehicle";
  }
}

void draw_annotations(const RenderAnnotations& a, const ViewSetup& view, CameraDef::Kind kind,
                      bool scale_bar_drawn, int s, TextPainter& text) {
  const double m = scale_bar_margin(view);
  const int px = body_text_px(view), px_title = int(std::lround(1.25 * px));
  // ---- top left: title, subtitle, view ----
  double y = m;
  if (!a.title.empty()) {
    draw_text(text, a.title, m, y, px_title, kWhite, view, s);
    y += 1.1 * line_height(text, px_title, s);
  }
  if (!a.subtitle.empty()) {
    draw_text(text, a.subtitle, m, y, px, kCaption, view, s);
    y += 1.1 * line_height(text, px, s);
  }
  if (a.axes) draw_text(text, view_caption(kind), m, y, px, kCaption, view, s);
  // ---- top right: time stamp, banner ----
  double y_right = m;
  if (!a.time_stamp.empty()) {
    const double w = text_width(text, a.time_stamp, px_title, s);
    draw_text(text, a.time_stamp, view.width - m - w, y_right, px_title, kWhite, view, s);
    y_right += 1.25 * line_height(text, px_title, s);
  }
  if (!a.banner.empty()) {
    const double w = text_width(text, a.banner, px_title, s), h = line_height(text, px_title, s);
    const double pad = 0.35 * px_title, x1 = view.width - m, x0 = x1 - w - 2 * pad;
    rect(s * (x0 - 1.5), s * (y_right - 1.5), s * (x1 + 1.5), s * (y_right + h + 2 * pad * 0.6 + 1.5), kOutline);
    rect(s * x0, s * y_right, s * x1, s * (y_right + h + 2 * pad * 0.6), a.banner_rgba);
    draw_text(text, a.banner, x0 + pad, y_right + 0.6 * pad, px_title, kWhite, view, s);
  }
  // ---- bottom: legend (right), axis triad (left, above the scale bar) ----
  draw_legend(a.legend, view, m, s, text);
  if (a.axes) {
    const double L = 2.4 * px, lh = line_height(text, px, s);
    const double bar = scale_bar_drawn ? 2.5 * lh + 8 : 0.0;
    draw_triad(view, m + L + 0.6 * px, view.height - m - bar - L - lh, L, s, text);
  }
}

}  // namespace docksim::render_detail
