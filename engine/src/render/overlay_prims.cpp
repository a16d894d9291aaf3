// docksim render — 2D overlay primitives. See overlay_prims.h.
#include "overlay_prims.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace docksim::render_detail {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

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

void segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w, const Eigen::Vector4f& c) {
  if ((b - a).norm() < 1e-9) return;
  const Eigen::Vector2d u = (b - a).normalized(), n(-u.y() * w / 2, u.x() * w / 2);
  glColor4fv(c.data());
  glBegin(GL_QUADS);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(a + n), Eigen::Vector2d(b + n), Eigen::Vector2d(b - n),
                                   Eigen::Vector2d(a - n)})
    glVertex2d(p.x(), p.y());
  glEnd();
}

void arrow_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w, const Eigen::Vector4f& colour,
              double s) {
  const double len = (b - a).norm();
  if (len < 1.0) return;
  const Eigen::Vector2d u = (b - a) / len, n(-u.y(), u.x());
  const double hl = std::min(0.4 * len, std::max(4.0 * w, 12.0 * s));  // head length
  for (const auto& [grow, c] : {std::pair{1.2 * s, kOutline}, std::pair{0.0, colour}}) {
    const Eigen::Vector2d tail = a - grow * u, neck = b - (hl - grow) * u, tip = b + 2 * grow * u;
    const double hw = w / 2 + grow, head = 0.6 * hl + 2 * grow;
    glColor4fv(c.data());
    glBegin(GL_TRIANGLES);
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(tail + hw * n), Eigen::Vector2d(tail - hw * n), Eigen::Vector2d(neck - hw * n),
          Eigen::Vector2d(tail + hw * n), Eigen::Vector2d(neck - hw * n), Eigen::Vector2d(neck + hw * n),
          Eigen::Vector2d(neck + head * n), Eigen::Vector2d(neck - head * n), tip})
      glVertex2d(p.x(), p.y());
    glEnd();
  }
}

int body_text_px(const ViewSetup& view) {
  return std::max(10, int(std::lround(std::min(view.width, view.height) / 45.0)));
}

double text_width(TextPainter& painter, const std::string& text, int px, int s) {
  return double(painter.raster.measure(text, px * s)) / s;
}

double line_height(TextPainter& painter, int px, int s) {
  return double(painter.raster.ascent(px * s) + painter.raster.descent(px * s)) / s;
}

namespace {

// Text over its halo: the coverage dilated by r buffer pixels (a square neighbourhood) in the
// outline colour under the text, so text reads on any background.
TextPainter::Sprite make_sprite(TextRaster& raster, const std::string& text, int px, const Eigen::Vector4f& colour, int s) {
  const TextBitmap bm = raster.rasterize(text, px * s);
  const int r = std::max(1, int(std::lround(0.09 * px * s)));
  const int W = bm.width + 2 * r, H = bm.height + 2 * r;
  std::vector<std::uint8_t> row_max(std::size_t(W) * bm.height, 0), halo(std::size_t(W) * H, 0);
  for (int y = 0; y < bm.height; ++y)
    for (int x = 0; x < W; ++x) {
      std::uint8_t m = 0;
      for (int k = std::max(0, x - 2 * r); k <= std::min(bm.width - 1, x); ++k)
        m = std::max(m, bm.coverage[std::size_t(y) * bm.width + k]);
      row_max[std::size_t(y) * W + x] = m;
    }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      std::uint8_t m = 0;
      for (int k = std::max(0, y - 2 * r); k <= std::min(bm.height - 1, y); ++k)
        m = std::max(m, row_max[std::size_t(k) * W + x]);
      halo[std::size_t(y) * W + x] = m;
    }
  TextPainter::Sprite sp;
  sp.width = W;
  sp.height = H;
  sp.halo = r;
  sp.advance = double(bm.width) / s;
  sp.rgba.resize(std::size_t(W) * H * 4);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int bx = x - r, by = y - r;
      const double a_t =
          (bx >= 0 && by >= 0 && bx < bm.width && by < bm.height ? bm.coverage[std::size_t(by) * bm.width + bx] : 0) /
          255.0 * colour[3];
      const double a_h = halo[std::size_t(y) * W + x] / 255.0 * kOutline[3];
      const double a = a_t + a_h * (1 - a_t);
      std::uint8_t* p = &sp.rgba[(std::size_t(H - 1 - y) * W + x) * 4];
      for (int c = 0; c < 3; ++c) {
        const double v = a > 0 ? (colour[c] * a_t + kOutline[c] * a_h * (1 - a_t)) / a : 0.0;
        p[c] = std::uint8_t(std::lround(255 * std::clamp(v, 0.0, 1.0)));
      }
      p[3] = std::uint8_t(std::lround(255 * a));
    }
  return sp;
}

std::uint32_t pack(const Eigen::Vector4f& c) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = (v << 8) | std::uint32_t(std::lround(255 * std::clamp(c[k], 0.f, 1.f)));
  return v;
}

}  // namespace

double draw_text(TextPainter& painter, const std::string& text, double x, double y, int px,
                 const Eigen::Vector4f& colour, const ViewSetup& view, int s) {
  if (text.empty()) return 0.0;
  const auto key = std::tuple{text, px * s, pack(colour)};
  auto it = painter.sprites.find(key);
  if (it == painter.sprites.end()) {
    if (painter.sprites.size() >= TextPainter::kMaxSprites) painter.sprites.clear();
    it = painter.sprites.emplace(key, make_sprite(painter.raster, text, px, colour, s)).first;
  }
  const TextPainter::Sprite& sp = it->second;
  const int X = int(std::lround(x * s)) - sp.halo, Y_top = int(std::lround(y * s)) - sp.halo;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(X, view.height * s - Y_top - sp.height);
  glDrawPixels(sp.width, sp.height, GL_RGBA, GL_UNSIGNED_BYTE, sp.rgba.data());
  return sp.advance;
}

}  // namespace docksim::render_detail
