// docksim render — a tiny built-in 5x7 bitmap font: digits, '.', '-', 'm', 's', '/' and space,
// enough for scale-bar and arrow labels ("0.5 m", "0.2 m/s").
#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace docksim::render_detail {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;  // [font cells]

// Lit cells (column, row from the top) of a text laid out left to right; unknown characters
// leave a blank.
std::vector<std::pair<int, int>> font_cells(std::string_view text);

}  // namespace docksim::render_detail
