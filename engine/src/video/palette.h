// docksim video — a 256-colour palette for GIF frames: median cut over 5-bit-per-channel colour
// bins (Heckbert 1982), and the nearest palette colour of every bin. Deterministic (ties broken
// by bin index); no library.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "docksim/render.h"

namespace docksim::video_detail {

struct Palette {
  std::vector<std::array<std::uint8_t, 3>> colours;  // at most the requested number
  std::vector<std::uint8_t> nearest;                 // 32768 bins (r5 g5 b5) -> colour index
  std::uint8_t index(const std::uint8_t* rgb) const {
    return nearest[((rgb[0] >> 3) << 10) | ((rgb[1] >> 3) << 5) | (rgb[2] >> 3)];
  }
};

// At most max_colours (1..256) colours covering the pixels of the images, weighted by how often
// each bin occurs.
Palette median_cut(const std::vector<const Image*>& images, int max_colours);

}  // namespace docksim::video_detail
