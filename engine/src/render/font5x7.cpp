// docksim render — 5x7 bitmap font. Rows top to bottom, bit 4 is the leftmost column.
#include "font5x7.h"

#include <array>
#include <cstdint>

namespace docksim::render_detail {
namespace {

using Glyph = std::array<std::uint8_t, kGlyphHeight>;

const Glyph* glyph(char c) {
  static constexpr Glyph kDigits[10] = {
      {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
      {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
      {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
      {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}};
  static constexpr Glyph kDot = {0, 0, 0, 0, 0, 0x0C, 0x0C};
  static constexpr Glyph kMinus = {0, 0, 0, 0x1F, 0, 0, 0};
  static constexpr Glyph kM = {0, 0, 0x1A, 0x15, 0x15, 0x11, 0x11};
  static constexpr Glyph kS = {0, 0, 0x0F, 0x10, 0x0E, 0x01, 0x1E};
  static constexpr Glyph kSlash = {0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10};
  if (c >= '0' && c <= '9') return &kDigits[c - '0'];
  switch (c) {
    case '.':
      return &kDot;
    case '-':
      return &kMinus;
    case 'm':
      return &kM;
    case 's':
      return &kS;
    case '/':
      return &kSlash;
    default:
      return nullptr;
  }
}

}  // namespace

std::vector<std::pair<int, int>> font_cells(std::string_view text) {
  std::vector<std::pair<int, int>> cells;
  int x0 = 0;
  for (char c : text) {
    if (const Glyph* g = glyph(c))
      for (int row = 0; row < kGlyphHeight; ++row)
        for (int col = 0; col < kGlyphWidth; ++col)
          if ((*g)[row] & (0x10 >> col)) cells.emplace_back(x0 + col, row);
    x0 += kGlyphAdvance;
  }
  return cells;
}

}  // namespace docksim::render_detail
