// docksim render — the 2D primitives overlays are made of, in pixel space (x right, y down, in
// BUFFER pixels: output pixels times the supersampling factor s; callers multiply).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "camera.h"
#include "text_raster.h"

namespace docksim::render_detail {

inline const Eigen::Vector4f kOutline{0.03f, 0.05f, 0.07f, 0.85f};  // dark edge around overlays
inline const Eigen::Vector4f kWhite{0.97f, 0.97f, 0.95f, 1.f};

// The font and the text already drawn: a line's RGBA sprite (text over its halo) is made once
// per (text, size, colour) and kept, so the legend of a video is rasterised once, not per frame.
struct TextPainter {
  explicit TextPainter(const std::string& font_file) : raster(font_file) {}
  struct Sprite {
    int width = 0, height = 0, halo = 0;  // [buffer px]
    double advance = 0;                   // [output px] width of the text
    std::vector<std::uint8_t> rgba;       // bottom row first
  };
  TextRaster raster;
  std::map<std::tuple<std::string, int, std::uint32_t>, Sprite> sprites;  // at most kMaxSprites
  static constexpr std::size_t kMaxSprites = 4096;
};

// Projection x right, y down, in buffer pixels; no depth, lighting or fog; alpha blending.
void begin_pixel_space(const ViewSetup& view, int s);
void rect(double x0, double y0, double x1, double y1, const Eigen::Vector4f& c);
void disc(const Eigen::Vector2d& c, double r, const Eigen::Vector4f& rgba);
// A thick segment from a to b of full width w.
void segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w, const Eigen::Vector4f& c);
// Arrow a -> b with a shaft of width w and a head, outlined (all in buffer pixels).
void arrow_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w, const Eigen::Vector4f& c, double s);

// [output px] body text size of a view: min(width, height) / 45, at least 10.
int body_text_px(const ViewSetup& view);

// Draws one line of text with its top-left corner at (x, y) [OUTPUT px], `px` [output px] high
// (font size), in `colour` with a dark halo; returns its width [output px]. Window-positioned
// pixels (glWindowPos + glDrawPixels), so text at the image edges is clipped, never dropped.
double draw_text(TextPainter& painter, const std::string& text, double x, double y, int px,
                 const Eigen::Vector4f& colour, const ViewSetup& view, int s);
// [output px] width and line height of a text at size px.
double text_width(TextPainter& painter, const std::string& text, int px, int s);
double line_height(TextPainter& painter, int px, int s);

}  // namespace docksim::render_detail
