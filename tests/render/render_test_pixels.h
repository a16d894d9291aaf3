// Pixel access for the renderer tests.
#pragma once

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "docksim/render.h"

namespace docksim::render_test {

struct Rgb {
  int r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};
inline std::ostream& operator<<(std::ostream& os, const Rgb& c) {
  return os << "rgb(" << c.r << ", " << c.g << ", " << c.b << ")";
}

// Colour of the pixel a continuous (col, row) position falls in.
inline Rgb pixel_at(const Image& image, const Eigen::Vector2d& px) {
  const int c = int(std::floor(px.x())), r = int(std::floor(px.y()));
  if (!px.allFinite() || c < 0 || r < 0 || c >= image.width || r >= image.height)
    throw std::out_of_range("pixel outside the image");
  const auto* p = image.at(c, r);
  return {p[0], p[1], p[2]};
}

inline bool is_red(const Rgb& c) { return c.r > 50 && c.r > 2 * c.g && c.r > 2 * c.b; }
inline bool is_blue(const Rgb& c) { return c.b > 200 && c.r < 100; }
inline bool is_green(const Rgb& c) { return c.g > 100 && c.g > c.r + 40 && c.g > c.b + 40; }
inline bool is_magenta(const Rgb& c) { return c.r > 200 && c.b > 200 && c.g < 90; }

}  // namespace docksim::render_test
